#include "session/dataset.hpp"

#include <QApplication>
#include <QCoreApplication>
#include <QFileInfo>
#include <QRegularExpression>
#include <QStyle>

#include "session/display_text.hpp"

namespace gp::ui {

QString Dataset::label() const {
    QString l = QString::fromStdString(recording.label);
    if (l.isEmpty()) l = name;
    if (recording.channels.size() > 1 && axis >= 0 && axis < int(recording.channels.size()))
        l += QStringLiteral(" [%1]").arg(QString::fromStdString(recording.channels[axis].name));
    return l;
}

RateUnit Dataset::unit() const {
    if (axis >= 0 && axis < int(recording.channels.size())) return recording.channels[axis].unit;
    return RateUnit::DegPerSec;
}

void Dataset::storeResult(int ax, std::shared_ptr<const EmdavResult> r, const AnalysisSettings& s) {
    const std::size_t n = std::max<std::size_t>(recording.channels.size(), std::size_t(ax) + 1);
    if (axis_results.size() < n) axis_results.resize(n);
    if (axis_settings.size() < n) axis_settings.resize(n);
    axis_results[ax] = std::move(r);
    axis_settings[ax] = s;
    if (ax == axis) showAxis(ax);
}

void Dataset::showAxis(int ax) {
    axis = ax;
    if (axisAnalysed(ax)) {
        result = axis_results[ax];
        analysed_with = axis_settings[ax];
        analysed_axis = ax;
    } else if (analysed_axis != ax) {
        result.reset();
        analysed_axis = -1;
    }
}

bool Dataset::axisAnalysed(int ax) const {
    return ax >= 0 && ax < int(axis_results.size()) && axis_results[ax] != nullptr;
}

int Dataset::analysedAxes() const {
    int n = 0;
    for (const auto& r : axis_results) n += r != nullptr;
    return n;
}

QStringList recordingNotes(const Recording& rec, const QStringList& unreadAccelerometers) {
    QStringList out, accel = unreadAccelerometers;
    const auto& t = rec.timing;
    // text_column_plan.cpp: "skipped column 4 ("Accel_X"): an accelerometer column (by its name), not a gyro axis"
    static const QRegularExpression skipped(
        QStringLiteral("^skipped (.+): an accelerometer column.*, not a gyro axis$"));
    static const QRegularExpression quoted(QStringLiteral("^column \\d+ \\(\"(.+)\"\\)$"));
    for (const auto& w : t.warnings) {
        const QString s = QString::fromStdString(w);
        // Said below in fewer words.
        if (!t.rate_from_comment.empty() &&
            s.startsWith(QLatin1String("no time column: the sample rate")))
            continue;
        if (const auto m = skipped.match(s); m.hasMatch()) {
            const auto q = quoted.match(m.captured(1));
            const QString name = q.hasMatch() ? q.captured(1) : m.captured(1);
            if (!accel.contains(name)) accel << name;
            continue;
        }
        out << s;
    }
    if (!t.rate_from_comment.empty()) {
        QString where = QString::fromStdString(t.rate_from_comment);   // line 1: "100 Hz"
        where.replace(QRegularExpression(QStringLiteral("^line (\\d+): ")),
                      QStringLiteral("line \\1 ("));
        if (where.endsWith(QLatin1Char('"'))) where += QLatin1Char(')');
        out.prepend(QCoreApplication::translate("gp::ui::Dataset",
                                                "sample rate %1 Hz from the file's comment %2")
                        .arg(QString::number(rec.sample_rate_hz, 'g', 10), where));
    }
    if (!accel.isEmpty())
        out << QCoreApplication::translate("gp::ui::Dataset", "accelerometer columns not read: %1")
                   .arg(accel.join(QStringLiteral(", ")));
    return out;
}

DatasetModel::DatasetModel(QObject* parent) : QAbstractTableModel(parent) {}

int DatasetModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : int(items_.size());
}
int DatasetModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : ColumnCount;
}

static QString durationText(double s) {
    if (s >= 3600) return QStringLiteral("%1 h").arg(s / 3600, 0, 'f', 2);
    if (s >= 120) return QStringLiteral("%1 min").arg(s / 60, 0, 'f', 1);
    return QStringLiteral("%1 s").arg(s, 0, 'f', 1);
}

QVariant DatasetModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || index.row() >= int(items_.size())) return {};
    const auto& d = *items_[index.row()];
    if (role == Qt::ToolTipRole) {
        // The path, then what the reader said (every warning, in its words).
        QString tip = d.path;
        for (const auto& w : d.recording.timing.warnings)
            tip += QStringLiteral("\n• ") + QString::fromStdString(w);
        if (!d.unread_accelerometers.isEmpty())
            tip += QStringLiteral("\n• ") +
                   tr("not read (accelerometer columns, not chosen): %1")
                       .arg(d.unread_accelerometers.join(QStringLiteral(", ")));
        return tip;
    }
    if (role == Qt::DecorationRole && index.column() == Name &&
        (!d.recording.timing.warnings.empty() || !d.unread_accelerometers.isEmpty()))
        return QApplication::style()->standardIcon(QStyle::SP_MessageBoxInformation);
    if (role == Qt::UserRole) return d.id;
    if (role != Qt::DisplayRole) return {};
    switch (index.column()) {
        case Name:
            return d.name;
        case Sensor:
            return QString::fromStdString(d.recording.label);
        case Axes: {
            QStringList names;
            for (const auto& c : d.recording.channels)
                names << QStringLiteral("%1 [%2]").arg(
                    QString::fromStdString(c.name),
                    QString::fromUtf8(unit_name(c.unit).data(), int(unit_name(c.unit).size())));
            return names.join(QStringLiteral(", "));
        }
        case Rate:
            return QStringLiteral("%1 Hz").arg(d.recording.sample_rate_hz, 0, 'g', 6);
        case Duration:
            return durationText(d.recording.duration_s());
        case Samples:
            return QString::number(qulonglong(d.recording.samples()));
        case Status:
            return d.status;
    }
    return {};
}

QVariant DatasetModel::headerData(int section, Qt::Orientation o, int role) const {
    if (o != Qt::Horizontal || role != Qt::DisplayRole) return {};
    static const char* names[] = {"Name",     "Sensor",  "Axes",  "Rate",
                                  "Duration", "Samples", "Status"};
    return section >= 0 && section < ColumnCount ? QString::fromLatin1(names[section]) : QVariant();
}

DatasetPtr DatasetModel::add(Recording rec, ReadOptions opts, const QString& path) {
    auto d = std::make_shared<Dataset>();
    d->id = next_id_++;
    d->path = path;
    d->name = displayText(QFileInfo(path).fileName());
    d->recording = std::move(rec);
    makeDisplaySafe(d->recording);
    d->options = std::move(opts);
    d->status = tr("not analysed");
    beginInsertRows({}, int(items_.size()), int(items_.size()));
    items_.push_back(d);
    endInsertRows();
    return d;
}

void DatasetModel::remove(int row) {
    if (row < 0 || row >= int(items_.size())) return;
    beginRemoveRows({}, row, row);
    items_.erase(items_.begin() + row);
    endRemoveRows();
}

DatasetPtr DatasetModel::at(int row) const {
    return row >= 0 && row < int(items_.size()) ? items_[row] : nullptr;
}

DatasetPtr DatasetModel::byId(int id) const {
    for (const auto& d : items_)
        if (d->id == id) return d;
    return nullptr;
}

int DatasetModel::rowOf(int id) const {
    for (int i = 0; i < int(items_.size()); ++i)
        if (items_[i]->id == id) return i;
    return -1;
}

void DatasetModel::changed(int id) {
    int r = rowOf(id);
    if (r >= 0) emit dataChanged(index(r, 0), index(r, ColumnCount - 1));
}

}   // namespace gp::ui
