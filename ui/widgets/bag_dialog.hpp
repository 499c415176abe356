#pragma once
// Import dialog for ROS 2 bags (rosbag2 folder with metadata.yaml + .db3/.mcap, a single .db3,
// or an .mcap file): the bag's topics (list_bag_topics) with type and message count; the user
// picks the sensor_msgs/msg/Imu topic whose angular_velocity is read, optionally a sensor label
// and a unit override.
#include <QDialog>

#include "gyroprint/io/read_options.hpp"
#include "gyroprint/io/ros_bag.hpp"

QT_BEGIN_NAMESPACE
class QComboBox;
class QLineEdit;
class QTreeWidget;
class QLabel;
class QPushButton;
QT_END_NAMESPACE

namespace gp::ui {

class BagDialog : public QDialog {
    Q_OBJECT
public:
    explicit BagDialog(const QString& path, QWidget* parent = nullptr);
    bool valid() const { return valid_; }
    QString error() const { return error_; }
    QString topic() const;   // the chosen topic
    ReadOptions options() const;
    const std::vector<BagTopic>& topics() const { return topics_; }
    bool selectTopic(const QString& name);
    QTreeWidget* topicList() const { return list_; }

    static bool isImuType(const std::string& type);
    // The topic used without a dialog: the only Imu topic, else "" (let the reader decide/fail).
    static QString defaultTopic(const std::vector<BagTopic>& topics);

private:
    void updateOk();
    QString path_;
    std::vector<BagTopic> topics_;
    bool valid_ = false;
    QString error_;
    QTreeWidget* list_ = nullptr;
    QComboBox* unit_ = nullptr;
    QLineEdit* label_ = nullptr;
    QLabel* hint_ = nullptr;
    QPushButton* ok_ = nullptr;
};

}   // namespace gp::ui
