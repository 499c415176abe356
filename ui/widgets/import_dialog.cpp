#include "widgets/import_dialog.hpp"

#include <QComboBox>
#include <QCryptographicHash>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QRegularExpression>
#include <QSettings>
#include <QTableWidget>
#include <QVBoxLayout>

namespace gp::ui {

bool isHdf5File(const QString& path) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) return false;
    return f.read(8) == QByteArray("\x89HDF\r\n\x1a\n", 8);
}

static QString sv(std::string_view s) { return QString::fromUtf8(s.data(), int(s.size())); }

QString ImportDialog::layoutKey(const TextPreview& p) {
    QByteArray raw;
    for (const auto& h : p.header) raw += QByteArray::fromStdString(h) + '\x1f';
    raw += p.delimiter;
    raw += QByteArray::number(p.rows.empty() ? 0 : qsizetype(p.rows.front().size()));
    return QString::fromLatin1(QCryptographicHash::hash(raw, QCryptographicHash::Sha1).toHex().left(16));
}

std::optional<ReadOptions> ImportDialog::remembered(const QString& path) {
    if (isHdf5File(path)) return std::nullopt;
    TextPreview p;
    try {
        p = preview_text(path.toStdString(), 5);
    } catch (...) {
        return std::nullopt;
    }
    QSettings s;
    s.beginGroup(QStringLiteral("import/") + layoutKey(p));
    if (!s.contains(QStringLiteral("columns"))) return std::nullopt;
    ReadOptions o;
    for (const auto& c : s.value(QStringLiteral("columns")).toStringList()) o.columns.push_back(c.toStdString());
    const QString tc = s.value(QStringLiteral("time_column")).toString();
    if (!tc.isEmpty()) o.time_column = tc.toStdString();
    if (auto u = parse_rate_unit(s.value(QStringLiteral("unit")).toString().toStdString())) o.unit = *u;
    if (auto tu = parse_time_unit(s.value(QStringLiteral("time_unit")).toString().toStdString())) o.time_unit = *tu;
    const double rate = s.value(QStringLiteral("rate_hz"), 0.0).toDouble();
    if (rate > 0) o.rate_hz = rate;
    return o;
}

ImportDialog::ImportDialog(const QString& path, QWidget* parent) : QDialog(parent), path_(path) {
    setWindowTitle(tr("Import %1").arg(QFileInfo(path).fileName()));
    setObjectName(QStringLiteral("importDialog"));
    try {
        preview_ = preview_text(path.toStdString(), 20);
        valid_ = true;
    } catch (const std::exception& e) {
        error_ = QString::fromUtf8(e.what());
    }
    auto* v = new QVBoxLayout(this);
    if (!valid_) {
        v->addWidget(new QLabel(tr("Cannot preview this file:\n%1").arg(error_), this));
        auto* bb = new QDialogButtonBox(QDialogButtonBox::Close, this);
        connect(bb, &QDialogButtonBox::rejected, this, &QDialog::reject);
        v->addWidget(bb);
        return;
    }
    v->addWidget(new QLabel(tr("First rows of %1 (delimiter '%2'):").arg(path)
                                .arg(preview_.delimiter == '\t' ? QStringLiteral("\\t") : QString(QChar(preview_.delimiter))), this));
    table_ = new QTableWidget(this);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->setMinimumHeight(220);
    // Compact rows (the default height showed 8 of the 20 rows) and columns filling the width.
    table_->verticalHeader()->setDefaultSectionSize(fontMetrics().height() + 6);
    table_->verticalHeader()->setSectionResizeMode(QHeaderView::Fixed);
    table_->setAlternatingRowColors(true);
    table_->setWordWrap(false);
    v->addWidget(table_, 1);
    auto* h = new QHBoxLayout;
    auto* form = new QFormLayout;
    time_ = new QComboBox(this);
    time_->setObjectName(QStringLiteral("timeColumnCombo"));
    form->addRow(tr("Time column:"), time_);
    timeUnit_ = new QComboBox(this);
    timeUnit_->setObjectName(QStringLiteral("timeUnitCombo"));
    // Default: the unit in the header (or the profile's), seconds without one. Forcing "s"
    // here made a "time [ms]" file 1000 times too slow and hid a wrong-unit error.
    timeUnit_->addItem(tr("from header / s"), QString());
    for (auto u : {TimeUnit::Seconds, TimeUnit::Milliseconds, TimeUnit::Microseconds, TimeUnit::Nanoseconds})
        timeUnit_->addItem(sv(unit_name(u)), sv(unit_name(u)));
    form->addRow(tr("Time unit:"), timeUnit_);
    unit_ = new QComboBox(this);
    unit_->setObjectName(QStringLiteral("unitCombo"));
    unit_->addItem(tr("from header / deg/s"), QString());
    for (auto u : {RateUnit::DegPerSec, RateUnit::DegPerHour, RateUnit::RadPerSec})
        unit_->addItem(sv(unit_name(u)), sv(unit_name(u)));
    form->addRow(tr("Rate unit:"), unit_);
    rate_ = new QDoubleSpinBox(this);
    rate_->setObjectName(QStringLiteral("rateSpin"));
    rate_->setRange(0, 1e6);
    rate_->setDecimals(3);
    rate_->setSpecialValueText(tr("from time column"));
    rate_->setSuffix(QStringLiteral(" Hz"));
    form->addRow(tr("Sample rate:"), rate_);
    label_ = new QLineEdit(this);
    label_->setPlaceholderText(QFileInfo(path).completeBaseName());
    form->addRow(tr("Sensor label:"), label_);
    h->addLayout(form, 1);
    auto* cv = new QVBoxLayout;
    cv->addWidget(new QLabel(tr("Axis columns:"), this));
    columns_ = new QListWidget(this);
    columns_->setObjectName(QStringLiteral("axisColumns"));
    columns_->setMaximumHeight(150);
    cv->addWidget(columns_);
    h->addLayout(cv, 1);
    v->addLayout(h);
    auto* bb = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    connect(bb, &QDialogButtonBox::accepted, this, [this] { remember(); accept(); });
    connect(bb, &QDialogButtonBox::rejected, this, &QDialog::reject);
    v->addWidget(bb);
    fill();
    resize(760, 560);
}

void ImportDialog::fill() {
    int ncol = int(preview_.header.size());
    for (const auto& r : preview_.rows) ncol = std::max(ncol, int(r.size()));
    table_->setColumnCount(ncol);
    table_->setRowCount(int(preview_.rows.size()));
    QStringList names;
    for (int c = 0; c < ncol; ++c)
        names << (c < int(preview_.header.size()) && !preview_.header[c].empty()
                      ? QString::fromStdString(preview_.header[c]) : tr("column %1").arg(c + 1));
    table_->setHorizontalHeaderLabels(names);
    for (int r = 0; r < int(preview_.rows.size()); ++r)
        for (int c = 0; c < int(preview_.rows[r].size()); ++c)
            table_->setItem(r, c, new QTableWidgetItem(QString::fromStdString(preview_.rows[r][c])));
    // Few columns: share the width; many: size to contents and scroll.
    table_->horizontalHeader()->setSectionResizeMode(ncol <= 8 ? QHeaderView::Stretch : QHeaderView::ResizeToContents);
    for (int c = 0; c < ncol; ++c)
        for (int r = 0; r < table_->rowCount(); ++r)
            if (auto* it = table_->item(r, c)) it->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);

    time_->addItem(tr("none (use sample rate)"), QStringLiteral("none"));
    for (int c = 0; c < ncol; ++c) time_->addItem(names[c], QString::number(c + 1));
    time_->setCurrentIndex(preview_.time_column >= 0 ? preview_.time_column + 1 : 0);
    detectedTime_ = time_->currentIndex();
    for (int c = 0; c < ncol; ++c) {
        auto* it = new QListWidgetItem(names[c], columns_);
        it->setData(Qt::UserRole, QString::number(c + 1));
        it->setFlags(it->flags() | Qt::ItemIsUserCheckable);
        it->setCheckState(c != preview_.time_column && likelyRateColumn(c) ? Qt::Checked : Qt::Unchecked);
    }
    if (auto o = remembered(path_)) {
        for (int i = 0; i < columns_->count(); ++i) {
            auto* it = columns_->item(i);
            bool on = false;
            for (const auto& c : o->columns) on |= QString::fromStdString(c) == it->data(Qt::UserRole).toString();
            it->setCheckState(on ? Qt::Checked : Qt::Unchecked);
        }
        if (o->time_column) {
            int i = time_->findData(QString::fromStdString(*o->time_column));
            if (i >= 0) time_->setCurrentIndex(i);
        }
        if (o->unit) unit_->setCurrentIndex(std::max(0, unit_->findData(sv(unit_name(*o->unit)))));
        if (o->time_unit) timeUnit_->setCurrentIndex(std::max(0, timeUnit_->findData(sv(unit_name(*o->time_unit)))));
        if (o->rate_hz) rate_->setValue(*o->rate_hz);
    }
}

// What the reader would take by itself: a column whose first preview cell is a number and
// whose header names no unit other than an angular rate (EuRoC's "a_RS_S_x [m s^-2]" is not).
bool ImportDialog::likelyRateColumn(int c) const {
    if (!preview_.rows.empty()) {
        const auto& row = preview_.rows.front();
        if (c >= int(row.size())) return false;
        bool ok = false;
        QString::fromStdString(row[std::size_t(c)]).trimmed().toDouble(&ok);
        if (!ok) return false;
    }
    if (c < int(preview_.header.size())) {
        const QString h = QString::fromStdString(preview_.header[std::size_t(c)]);
        const int open = h.indexOf(QRegularExpression(QStringLiteral("[\\[(]")));
        if (open > 0) {
            const QChar close = h[open] == QLatin1Char('[') ? QLatin1Char(']') : QLatin1Char(')');
            const int end = h.indexOf(close, open + 1);
            const QString unit = h.mid(open + 1, (end < 0 ? h.size() : end) - open - 1).trimmed();
            // "gyro_rad[0]" (PX4): an array index, not a unit.
            const bool index = QRegularExpression(QStringLiteral("^\\d+$")).match(unit).hasMatch();
            if (!unit.isEmpty() && !index && !parse_rate_unit(unit.toStdString())) return false;
        }
    }
    return true;
}

ReadOptions ImportDialog::options() const {
    ReadOptions o;
    if (!valid_) return o;
    for (int i = 0; i < columns_->count(); ++i)
        if (columns_->item(i)->checkState() == Qt::Checked)
            o.columns.push_back(columns_->item(i)->data(Qt::UserRole).toString().toStdString());
    // The detected time column stays automatic, so an import profile keeps its time base
    // (Xsens SampleTimeFine ticks, PX4 microseconds); a changed choice is explicit.
    if (time_->currentIndex() != detectedTime_) o.time_column = time_->currentData().toString().toStdString();
    if (auto u = parse_rate_unit(unit_->currentData().toString().toStdString())) o.unit = *u;
    if (auto tu = parse_time_unit(timeUnit_->currentData().toString().toStdString())) o.time_unit = *tu;
    if (rate_->value() > 0) o.rate_hz = rate_->value();
    o.label = label_->text().trimmed().toStdString();
    return o;
}

void ImportDialog::remember() const {
    if (!valid_) return;
    const ReadOptions o = options();
    QSettings s;
    s.beginGroup(QStringLiteral("import/") + layoutKey(preview_));
    QStringList cols;
    for (const auto& c : o.columns) cols << QString::fromStdString(c);
    s.setValue(QStringLiteral("columns"), cols);
    s.setValue(QStringLiteral("time_column"), o.time_column ? QString::fromStdString(*o.time_column) : QString());
    s.setValue(QStringLiteral("unit"), o.unit ? sv(unit_name(*o.unit)) : QString());
    s.setValue(QStringLiteral("time_unit"), o.time_unit ? sv(unit_name(*o.time_unit)) : QString());
    s.setValue(QStringLiteral("rate_hz"), o.rate_hz.value_or(0.0));
}

} // namespace gp::ui
