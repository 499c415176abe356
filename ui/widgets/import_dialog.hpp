#pragma once
// Import dialog: the first rows of a text recording, the time column, the axis columns,
// their units and the sample rate. The choice is remembered per file layout (the header
// names, delimiter and column count), so the next file of the same logger opens directly.
#include <QDialog>
#include <optional>

#include "gyroprint/io/read_options.hpp"
#include "gyroprint/io/recording_reader.hpp"

QT_BEGIN_NAMESPACE
class QComboBox;
class QDoubleSpinBox;
class QListWidget;
class QTableWidget;
class QLineEdit;
class QLabel;
QT_END_NAMESPACE

namespace gp::ui {

bool isHdf5File(const QString& path);

class ImportDialog : public QDialog {
    Q_OBJECT
public:
    explicit ImportDialog(const QString& path, QWidget* parent = nullptr);
    bool valid() const { return valid_; }
    QString error() const { return error_; }
    ReadOptions options() const;
    void remember() const;   // store this choice for the file's layout

    static QString layoutKey(const TextPreview& p);
    // The stored choice for this file's layout, if any (text files only).
    static std::optional<ReadOptions> remembered(const QString& path);

private:
    void fill();
    bool likelyRateColumn(int c) const;
    QString path_;
    TextPreview preview_;
    bool valid_ = false;
    QString error_;
    QTableWidget* table_ = nullptr;
    QComboBox* time_ = nullptr;
    QComboBox* timeUnit_ = nullptr;
    QComboBox* unit_ = nullptr;
    QListWidget* columns_ = nullptr;
    QDoubleSpinBox* rate_ = nullptr;
    QLineEdit* label_ = nullptr;
    int detectedTime_ = 0;   // index of the time combo as detected
};

} // namespace gp::ui
