#include "widgets/bag_dialog.hpp"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QFileInfo>
#include <QFormLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTreeWidget>
#include <QVBoxLayout>

#include "gyroprint/recording/units.hpp"

namespace gp::ui {

static QString sv(std::string_view s) { return QString::fromUtf8(s.data(), int(s.size())); }

bool BagDialog::isImuType(const std::string& type) {
    return type == "sensor_msgs/msg/Imu" || type == "sensor_msgs/Imu";
}

QString BagDialog::defaultTopic(const std::vector<BagTopic>& topics) {
    QString found;
    int n = 0;
    for (const auto& t : topics)
        if (isImuType(t.type)) {
            found = QString::fromStdString(t.name);
            ++n;
        }
    return n == 1 ? found : QString();
}

BagDialog::BagDialog(const QString& path, QWidget* parent) : QDialog(parent), path_(path) {
    setObjectName(QStringLiteral("bagDialog"));
    const QFileInfo fi(path);
    setWindowTitle(tr("Import ROS 2 bag %1").arg(fi.fileName()));
    try {
        topics_ = list_bag_topics(path.toStdString());
        valid_ = true;
    } catch (const std::exception& e) { error_ = QString::fromUtf8(e.what()); }
    auto* v = new QVBoxLayout(this);
    if (!valid_) {
        auto* msg = new QLabel(tr("Cannot read this bag:\n%1").arg(error_), this);
        msg->setTextFormat(Qt::PlainText);   // the message quotes the file
        v->addWidget(msg);
        auto* bb = new QDialogButtonBox(QDialogButtonBox::Close, this);
        connect(bb, &QDialogButtonBox::rejected, this, &QDialog::reject);
        v->addWidget(bb);
        return;
    }
    auto* intro =
        new QLabel(tr("<b>%1</b><br>Pick the <tt>sensor_msgs/msg/Imu</tt> topic to read: its "
                      "<tt>angular_velocity</tt> x, y, z become the axes (rad/s), timestamps come "
                      "from <tt>header.stamp</tt>.")
                       .arg(path.toHtmlEscaped()),
                   this);
    intro->setWordWrap(true);
    intro->setTextInteractionFlags(Qt::TextSelectableByMouse);
    v->addWidget(intro);
    list_ = new QTreeWidget(this);
    list_->setObjectName(QStringLiteral("bagTopics"));
    list_->setRootIsDecorated(false);
    list_->setAlternatingRowColors(true);
    list_->setHeaderLabels({tr("Topic"), tr("Type"), tr("Messages")});
    list_->setMinimumHeight(160);
    QTreeWidgetItem* first = nullptr;
    const QString preferred = defaultTopic(topics_);
    for (const auto& t : topics_) {
        auto* it = new QTreeWidgetItem(list_);
        it->setText(0, QString::fromStdString(t.name));
        it->setText(1, t.type.empty() ? tr("(no schema)") : QString::fromStdString(t.type));
        it->setText(2, QString::number(qulonglong(t.messages)));
        it->setTextAlignment(2, Qt::AlignRight | Qt::AlignVCenter);
        const bool imu = isImuType(t.type);
        if (!imu) {
            it->setFlags(it->flags() & ~Qt::ItemIsSelectable);
            it->setForeground(0, palette().color(QPalette::Disabled, QPalette::Text));
            it->setForeground(1, palette().color(QPalette::Disabled, QPalette::Text));
            it->setForeground(2, palette().color(QPalette::Disabled, QPalette::Text));
            it->setToolTip(0, tr("not an IMU topic"));
        }
        if (imu && (!first || it->text(0) == preferred)) first = it;
    }
    list_->header()->setSectionResizeMode(0, QHeaderView::Stretch);
    list_->header()->setSectionResizeMode(1, QHeaderView::ResizeToContents);
    list_->header()->setSectionResizeMode(2, QHeaderView::ResizeToContents);
    list_->header()->setStretchLastSection(false);
    v->addWidget(list_, 1);
    hint_ = new QLabel(this);
    hint_->setObjectName(QStringLiteral("bagHint"));
    hint_->setWordWrap(true);
    v->addWidget(hint_);

    auto* form = new QFormLayout;
    unit_ = new QComboBox(this);
    unit_->setObjectName(QStringLiteral("bagUnitCombo"));
    unit_->addItem(tr("rad/s (as declared by sensor_msgs/Imu)"), QString());
    for (auto u : {RateUnit::DegPerSec, RateUnit::DegPerHour})
        unit_->addItem(tr("%1 (the logger wrote other units)").arg(sv(unit_name(u))),
                       sv(unit_name(u)));
    form->addRow(tr("Rate unit:"), unit_);
    label_ = new QLineEdit(this);
    label_->setObjectName(QStringLiteral("bagLabel"));
    label_->setPlaceholderText(fi.isDir() ? fi.fileName() : fi.completeBaseName());
    form->addRow(tr("Sensor label:"), label_);
    v->addLayout(form);

    auto* bb = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    ok_ = bb->button(QDialogButtonBox::Ok);
    ok_->setText(tr("Open topic"));
    connect(bb, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(bb, &QDialogButtonBox::rejected, this, &QDialog::reject);
    v->addWidget(bb);
    connect(list_, &QTreeWidget::itemSelectionChanged, this, &BagDialog::updateOk);
    connect(list_, &QTreeWidget::itemDoubleClicked, this, [this](QTreeWidgetItem* it) {
        if (it && (it->flags() & Qt::ItemIsSelectable)) accept();
    });
    if (first) list_->setCurrentItem(first);
    updateOk();
    resize(720, 400);
}

void BagDialog::updateOk() {
    const bool ok = !topic().isEmpty();
    if (ok_) ok_->setEnabled(ok);
    int imu = 0;
    for (const auto& t : topics_) imu += isImuType(t.type);
    if (imu == 0)
        hint_->setText(tr("This bag has no sensor_msgs/msg/Imu topic."));
    else if (!ok)
        hint_->setText(tr("Select an IMU topic."));
    else
        hint_->setText(
            tr("%1 IMU topic(s); other topics are listed for reference and cannot be read.")
                .arg(imu));
}

QString BagDialog::topic() const {
    if (!list_) return {};
    auto sel = list_->selectedItems();
    if (sel.isEmpty()) return {};
    return sel.first()->text(0);
}

bool BagDialog::selectTopic(const QString& name) {
    if (!list_) return false;
    for (int i = 0; i < list_->topLevelItemCount(); ++i) {
        auto* it = list_->topLevelItem(i);
        if (it->text(0) == name && (it->flags() & Qt::ItemIsSelectable)) {
            list_->setCurrentItem(it);
            return true;
        }
    }
    return false;
}

ReadOptions BagDialog::options() const {
    ReadOptions o;
    if (!valid_) return o;
    if (auto u = parse_rate_unit(unit_->currentData().toString().toStdString())) o.unit = *u;
    o.label = label_->text().trimmed().toStdString();
    return o;
}

}   // namespace gp::ui
