#include "widgets/import_dialog.hpp"

#include <QComboBox>
#include <QCryptographicHash>
#include <QDir>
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
#include <QPushButton>
#include <QTableWidget>
#include <QScreen>
#include <QTemporaryFile>
#include <QVBoxLayout>

#include <cmath>

#include "session/display_text.hpp"
#include "gyroprint/common/error.hpp"
#include "gyroprint/recording/sensor_columns.hpp"

namespace gp::ui {

bool isHdf5File(const QString& path) {
    // Only a regular file is opened: open() of a FIFO would block the GUI thread until a
    // writer appears. Anything else goes on to the readers, which refuse it with a message.
    if (!QFileInfo(path).isFile()) return false;
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) return false;
    return f.read(8) == QByteArray("\x89HDF\r\n\x1a\n", 8);
}

static QString sv(std::string_view s) { return QString::fromUtf8(s.data(), int(s.size())); }

// "Accel_X [g]" -> ("Accel_X", "g"); "gyro_rad[0]" -> ("gyro_rad", "0").
static std::pair<QString, QString> nameAndUnit(const QString& h) {
    const int open = h.indexOf(QRegularExpression(QStringLiteral("[\\[(]")));
    if (open <= 0) return {h.trimmed(), QString()};
    const QChar close = h[open] == QLatin1Char('[') ? QLatin1Char(']') : QLatin1Char(')');
    const int end = h.indexOf(close, open + 1);
    return {h.left(open).trimmed(),
            h.mid(open + 1, (end < 0 ? h.size() : end) - open - 1).trimmed()};
}

static QString formatHz(double hz) { return QString::number(hz, 'g', 10); }

static QString capitalised(QString s) {
    if (!s.isEmpty()) s[0] = s[0].toUpper();
    return s;
}

// Accelerometer columns, as the reader recognises them: by name (Accel_X, acc_x, a_RS_S_x, an
// ax/ay/az triad) or by unit (g, m/s^2).
std::vector<bool> ImportDialog::accelerometerColumns(const TextPreview& p) {
    std::vector<std::string> stems;
    std::vector<QString> units;
    for (const auto& h : p.header) {
        const auto [name, unit] = nameAndUnit(QString::fromStdString(h));
        stems.push_back(name.toStdString());
        units.push_back(unit);
    }
    std::vector<bool> acc = accelerometer_names(stems);
    acc.resize(p.header.size(), false);
    for (std::size_t c = 0; c < units.size(); ++c)
        if (!units[c].isEmpty() && is_acceleration_unit(units[c].toStdString())) acc[c] = true;
    return acc;
}

QStringList ImportDialog::unreadAccelerometers(const QString& path, const ReadOptions& opts) {
    QStringList out;
    if (opts.columns.empty() || isHdf5File(path)) return out;
    TextPreview p;
    try {
        p = preview_text(path.toStdString(), 1);
    } catch (...) { return out; }
    const std::vector<bool> acc = accelerometerColumns(p);
    for (std::size_t c = 0; c < acc.size(); ++c) {
        if (!acc[c]) continue;
        bool chosen = false;
        for (const auto& spec : opts.columns)
            chosen |= spec == std::to_string(c + 1) || spec == p.header[c];
        if (!chosen) out << QString::fromStdString(p.header[c]);
    }
    return out;
}

ImportProbe ImportDialog::probe(const QString& path, const ReadOptions& opts) {
    ImportProbe out;
    // The first lines (comments, header and some rows), cut at a line end: enough for the
    // reader to find the time column, the rate in the comments and the columns, and quick on
    // a file of any size.
    QFile in(path);
    if (!in.open(QIODevice::ReadOnly)) return out;
    constexpr qint64 kMaxBytes = 256 * 1024;
    constexpr int kMaxLines = 300;
    QByteArray head = in.read(kMaxBytes);
    const bool whole = in.atEnd();
    int lines = 0;
    qsizetype cut = -1;
    for (qsizetype i = 0; i < head.size(); ++i)
        if (head[i] == '\n' && ++lines == kMaxLines) {
            cut = i + 1;
            break;
        }
    if (cut > 0)
        head.truncate(cut);
    else if (!whole)
        head.truncate(head.lastIndexOf('\n') + 1);
    QTemporaryFile tmp(QDir::temp().filePath(
        QStringLiteral("gyroprint-import-XXXXXX.") +
        (QFileInfo(path).suffix().isEmpty() ? QStringLiteral("txt") : QFileInfo(path).suffix())));
    if (head.isEmpty() || !tmp.open() || tmp.write(head) != head.size() || !tmp.flush()) return out;
    tmp.close();
    try {
        const Recording rec = read_text_recording(tmp.fileName().toStdString(), opts);
        out.read = true;
        out.hasTimeColumn = rec.timing.has_time_column;
        if (!out.hasTimeColumn && !opts.rate_hz) {
            out.rateHz = rec.sample_rate_hz;
            const QString c = QString::fromStdString(rec.timing.rate_from_comment);
            // "line 1: \"100 Hz\"" (recording.hpp)
            const auto m =
                QRegularExpression(QStringLiteral("^line (\\d+): \"?(.*?)\"?$")).match(c);
            if (m.hasMatch()) {
                out.rateSource = tr("comment line %1").arg(m.captured(1));
                out.rateText = m.captured(2);
            } else if (!c.isEmpty()) {
                out.rateSource = tr("comments (%1)").arg(c);
            } else {
                out.rateSource =
                    tr("%1 preamble").arg(QString::fromStdString(rec.detected_profile));
            }
        }
    } catch (const NeedsOptionError& e) {
        out.needsRate = e.option() == NeedsOptionError::Option::SampleRate;
        out.needsTimeUnit = e.option() == NeedsOptionError::Option::TimeUnit;
        out.problem = QString::fromStdString(e.problem());
        out.likely = QString::fromStdString(e.likely());
    } catch (const std::exception&) {
        // Anything else the reader will say on the whole file, with the file's name.
    }
    return out;
}

QString ImportDialog::layoutKey(const TextPreview& p) {
    QByteArray raw;
    for (const auto& h : p.header) raw += QByteArray::fromStdString(h) + '\x1f';
    raw += p.delimiter;
    raw += QByteArray::number(p.rows.empty() ? 0 : qsizetype(p.rows.front().size()));
    return QString::fromLatin1(
        QCryptographicHash::hash(raw, QCryptographicHash::Sha1).toHex().left(16));
}

std::optional<ReadOptions> ImportDialog::remembered(const QString& path) {
    if (isHdf5File(path)) return std::nullopt;
    TextPreview p;
    try {
        p = preview_text(path.toStdString(), 5);
    } catch (...) { return std::nullopt; }
    QSettings s;
    s.beginGroup(QStringLiteral("import/") + layoutKey(p));
    if (!s.contains(QStringLiteral("columns"))) return std::nullopt;
    ReadOptions o;
    for (const auto& c : s.value(QStringLiteral("columns")).toStringList())
        o.columns.push_back(c.toStdString());
    const QString tc = s.value(QStringLiteral("time_column")).toString();
    if (!tc.isEmpty()) o.time_column = tc.toStdString();
    if (auto u = parse_rate_unit(s.value(QStringLiteral("unit")).toString().toStdString()))
        o.unit = *u;
    if (auto tu = parse_time_unit(s.value(QStringLiteral("time_unit")).toString().toStdString()))
        o.time_unit = *tu;
    const double rate = s.value(QStringLiteral("rate_hz"), 0.0).toDouble();
    if (rate > 0) o.rate_hz = rate;
    return o;
}

ImportPreview ImportDialog::readPreview(const QString& path) {
    ImportPreview out;
    try {
        out.preview = preview_text(path.toStdString(), 20);
        out.valid = true;
    } catch (const std::exception& e) { out.error = QString::fromUtf8(e.what()); }
    return out;
}

ImportDialog::ImportDialog(const QString& path, QWidget* parent)
    : ImportDialog(path, readPreview(path), parent) {}

ImportDialog::ImportDialog(const QString& path, ImportPreview preview, QWidget* parent)
    : QDialog(parent),
      path_(path),
      preview_(std::move(preview.preview)),
      valid_(preview.valid),
      error_(preview.error) {
    setWindowTitle(tr("Import %1").arg(displayText(QFileInfo(path).fileName())));
    setObjectName(QStringLiteral("importDialog"));
    auto* v = new QVBoxLayout(this);
    if (!valid_) {
        auto* msg = new QLabel(tr("Cannot preview this file:\n%1").arg(error_), this);
        msg->setTextFormat(Qt::PlainText);   // the message quotes the file
        v->addWidget(msg);
        auto* bb = new QDialogButtonBox(QDialogButtonBox::Close, this);
        connect(bb, &QDialogButtonBox::rejected, this, &QDialog::reject);
        v->addWidget(bb);
        return;
    }
    auto* first =
        new QLabel(tr("First rows of %1 (delimiter '%2'):")
                       .arg(displayText(path, 200))
                       .arg(preview_.delimiter == '\t' ? QStringLiteral("\\t")
                                                       : QString(QChar(preview_.delimiter))),
                   this);
    first->setTextFormat(Qt::PlainText);
    v->addWidget(first);
    table_ = new QTableWidget(this);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->setMinimumHeight(220);
    // Compact rows (the default height showed 8 of the 20 rows) and columns filling the width.
    table_->verticalHeader()->setDefaultSectionSize(fontMetrics().height() + 6);
    table_->verticalHeader()->setSectionResizeMode(QHeaderView::Fixed);
    table_->setAlternatingRowColors(true);
    table_->setWordWrap(false);
    v->addWidget(table_, 1);
    columnsNote_ = new QLabel(this);
    columnsNote_->setObjectName(QStringLiteral("previewColumnsNote"));
    columnsNote_->hide();
    v->addWidget(columnsNote_);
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
    for (auto u :
         {TimeUnit::Seconds, TimeUnit::Milliseconds, TimeUnit::Microseconds, TimeUnit::Nanoseconds})
        timeUnit_->addItem(sv(unit_name(u)), sv(unit_name(u)));
    timeNote_ = new QLabel(this);
    timeNote_->setObjectName(QStringLiteral("timeUnitNote"));
    timeNote_->setWordWrap(true);
    timeNote_->hide();
    auto* tuRow = new QVBoxLayout;
    tuRow->setContentsMargins(0, 0, 0, 0);
    tuRow->addWidget(timeUnit_);
    tuRow->addWidget(timeNote_);
    form->addRow(tr("Time unit:"), tuRow);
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
    // Where the rate comes from: "100 Hz from the file's comment line 1".
    rateNote_ = new QLabel(this);
    rateNote_->setObjectName(QStringLiteral("rateNote"));
    rateNote_->setWordWrap(true);
    auto* rateRow = new QHBoxLayout;
    rateRow->setContentsMargins(0, 0, 0, 0);
    rateRow->addWidget(rate_);
    rateRow->addWidget(rateNote_, 1);
    form->addRow(tr("Sample rate:"), rateRow);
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
    // What the file lacks before it can be read (OK stays disabled until it is given).
    hint_ = new QLabel(this);
    hint_->setObjectName(QStringLiteral("importHint"));
    hint_->setWordWrap(true);
    hint_->setStyleSheet(QStringLiteral("QLabel { color: #b00020; font-weight: bold; }"));
    hint_->hide();
    v->addWidget(hint_);
    auto* bb = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    ok_ = bb->button(QDialogButtonBox::Ok);
    connect(bb, &QDialogButtonBox::accepted, this, [this] {
        if (!ok_->isEnabled()) return;
        remember();
        accept();
    });
    connect(bb, &QDialogButtonBox::rejected, this, &QDialog::reject);
    v->addWidget(bb);
    fill();
    connect(time_, &QComboBox::currentIndexChanged, this, [this] { updateState(); });
    connect(timeUnit_, &QComboBox::currentIndexChanged, this, [this] { updateState(); });
    connect(rate_, &QDoubleSpinBox::valueChanged, this, [this] { updateState(); });
    updateState();
    resize(760, 580);
    // Never wider or taller than the screen: OK and Cancel must stay reachable.
    if (const QScreen* sc = screen()) setMaximumSize(sc->availableGeometry().size());
}

void ImportDialog::fill() {
    int ncol = int(preview_.header.size());
    for (const auto& r : preview_.rows) ncol = std::max(ncol, int(r.size()));
    // The table shows the first columns only (a logger's 10,000-column file would take a minute
    // to lay out); every column stays selectable in the lists below. Cells and names are cut
    // to a width a table can show.
    const int shown = std::min(ncol, kPreviewColumns);
    table_->setColumnCount(shown);
    table_->setRowCount(int(preview_.rows.size()));
    QStringList names;
    for (int c = 0; c < ncol; ++c)
        names << (c < int(preview_.header.size()) && !preview_.header[c].empty()
                      ? displayText(preview_.header[c], kNameChars)
                      : tr("column %1").arg(c + 1));
    table_->setHorizontalHeaderLabels(names.mid(0, shown));
    for (int r = 0; r < int(preview_.rows.size()); ++r)
        for (int c = 0; c < std::min(shown, int(preview_.rows[r].size())); ++c) {
            auto* it = new QTableWidgetItem(displayText(preview_.rows[r][c], kNameChars));
            it->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
            table_->setItem(r, c, it);
        }
    // Few columns: share the width; many: size to contents and scroll.
    table_->horizontalHeader()->setSectionResizeMode(shown <= 8 ? QHeaderView::Stretch
                                                                : QHeaderView::ResizeToContents);
    if (shown < ncol) {
        columnsNote_->setText(
            tr("The table shows the first %1 of %2 columns; all of them can be chosen below.")
                .arg(shown)
                .arg(ncol));
        columnsNote_->show();
    }

    accel_ = accelerometerColumns(preview_);
    accel_.resize(std::size_t(ncol), false);
    probe_ = probe(path_);
    if (!probe_.read && !probe_.needsRate && !probe_.needsTimeUnit) {
        // The default columns did not do (e.g. only accelerometers): the rate is still wanted.
        ReadOptions o;
        for (int c = 0; c < ncol; ++c)
            if (c != preview_.time_column && !preview_.rows.empty() &&
                c < int(preview_.rows.front().size())) {
                bool num = false;
                QString::fromStdString(preview_.rows.front()[std::size_t(c)])
                    .trimmed()
                    .toDouble(&num);
                if (num) o.columns.push_back(std::to_string(c + 1));
            }
        if (!o.columns.empty()) probe_ = probe(path_, o);
    }

    time_->addItem(tr("none (use sample rate)"), QStringLiteral("none"));
    for (int c = 0; c < ncol; ++c) time_->addItem(names[c], QString::number(c + 1));
    time_->setCurrentIndex(preview_.time_column >= 0 ? preview_.time_column + 1 : 0);
    detectedTime_ = time_->currentIndex();
    for (int c = 0; c < ncol; ++c) {
        const bool acc = accel_[std::size_t(c)];
        auto* it =
            new QListWidgetItem(acc ? tr("%1 — accelerometer").arg(names[c]) : names[c], columns_);
        it->setData(Qt::UserRole, QString::number(c + 1));
        it->setFlags(it->flags() | Qt::ItemIsUserCheckable);
        it->setCheckState(c != preview_.time_column && !acc && likelyRateColumn(c) ? Qt::Checked
                                                                                   : Qt::Unchecked);
        if (acc)
            it->setToolTip(
                tr("An accelerometer column (by its name or unit): not a gyro axis, so not ticked. "
                   "Tick it only if it really holds angular rates."));
    }
    if (probe_.rateHz) {
        rate_->setValue(
            *probe_.rateHz);   // the rate the file states; options() leaves it to the reader
    }
    if (auto o = remembered(path_)) {
        for (int i = 0; i < columns_->count(); ++i) {
            auto* it = columns_->item(i);
            bool on = false;
            for (const auto& c : o->columns)
                on |= QString::fromStdString(c) == it->data(Qt::UserRole).toString();
            it->setCheckState(on ? Qt::Checked : Qt::Unchecked);
        }
        if (o->time_column) {
            int i = time_->findData(QString::fromStdString(*o->time_column));
            if (i >= 0) time_->setCurrentIndex(i);
        }
        if (o->unit) unit_->setCurrentIndex(std::max(0, unit_->findData(sv(unit_name(*o->unit)))));
        if (o->time_unit)
            timeUnit_->setCurrentIndex(
                std::max(0, timeUnit_->findData(sv(unit_name(*o->time_unit)))));
        if (o->rate_hz) rate_->setValue(*o->rate_hz);
    }
}

bool ImportDialog::rateFromFile() const {
    const ImportProbe& p = time_->currentIndex() == detectedTime_ ? probe_ : probeNoTime_;
    return time_->currentIndex() == 0 && p.rateHz && rate_->value() > 0 &&
           std::abs(rate_->value() - *p.rateHz) <= 0.5 * std::pow(10.0, -rate_->decimals());
}

void ImportDialog::updateState() {
    if (!valid_) return;
    const bool noTime = time_->currentIndex() == 0;
    // The rate the file states when there is no time column: the defaults' probe, or (the
    // user chose "none" on a file with a time column) one with the time column set to none.
    if (noTime && detectedTime_ != 0 && !probedNoTime_) {
        ReadOptions o;
        o.time_column = "none";
        probeNoTime_ = probe(path_, o);
        probedNoTime_ = true;
    }
    const ImportProbe& p = !noTime || detectedTime_ == 0 ? probe_ : probeNoTime_;
    // "from time column" only where there is one to take it from.
    rate_->setSpecialValueText(!noTime    ? tr("from time column")
                               : p.rateHz ? tr("from the file")
                                          : tr("not set"));
    QString note;
    if (noTime && p.rateHz) {
        const QString stated = tr("%1 Hz").arg(formatHz(*p.rateHz));
        const QString from = tr("the file's %1").arg(p.rateSource);
        note = rateFromFile() || rate_->value() <= 0 ? tr("%1 from %2").arg(stated, from)
                                                     : tr("overrides %1 from %2").arg(stated, from);
        if (!p.rateText.isEmpty())
            rateNote_->setToolTip(tr("The file states it as \"%1\".").arg(p.rateText));
    } else if (noTime) {
        note = tr("needed: the file has no time column");
    }
    rateNote_->setText(note);
    rateNote_->setVisible(!note.isEmpty());

    QString block;
    QString timeNote;
    if (noTime) {
        // The reader's word on it (a file it refuses for another reason gets its error box).
        if (rate_->value() <= 0 && !p.rateHz && p.needsRate)
            block = tr("%1: enter the sample rate to open it.").arg(capitalised(p.problem));
    } else if (probe_.needsTimeUnit && time_->currentIndex() == detectedTime_ &&
               timeUnit_->currentIndex() == 0 && rate_->value() <= 0) {
        block =
            tr("%1: choose the time unit%2 (or enter the sample rate) to open it.")
                .arg(capitalised(probe_.problem),
                     probe_.likely.isEmpty() ? QString() : tr(", likely %1").arg(probe_.likely));
        timeNote = tr("needed: the header names no unit");
    }
    timeNote_->setText(timeNote);
    timeNote_->setVisible(!timeNote.isEmpty());
    hint_->setText(block);
    hint_->setVisible(!block.isEmpty());
    ok_->setEnabled(block.isEmpty());
    ok_->setToolTip(block);
}

QString ImportDialog::hint() const {
    return hint_ && !hint_->isHidden() ? hint_->text() : QString();
}
QString ImportDialog::rateNote() const {
    return rateNote_ && !rateNote_->isHidden() ? rateNote_->text() : QString();
}
bool ImportDialog::isAccelerometerColumn(int column) const {
    return column >= 0 && column < int(accel_.size()) && accel_[std::size_t(column)];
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
    if (time_->currentIndex() != detectedTime_)
        o.time_column = time_->currentData().toString().toStdString();
    if (auto u = parse_rate_unit(unit_->currentData().toString().toStdString())) o.unit = *u;
    if (auto tu = parse_time_unit(timeUnit_->currentData().toString().toStdString()))
        o.time_unit = *tu;
    // The rate the file states is left to the reader, which then reports where it came from.
    if (rate_->value() > 0 && !rateFromFile()) o.rate_hz = rate_->value();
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
    s.setValue(QStringLiteral("time_column"),
               o.time_column ? QString::fromStdString(*o.time_column) : QString());
    s.setValue(QStringLiteral("unit"), o.unit ? sv(unit_name(*o.unit)) : QString());
    s.setValue(QStringLiteral("time_unit"), o.time_unit ? sv(unit_name(*o.time_unit)) : QString());
    s.setValue(QStringLiteral("rate_hz"), o.rate_hz.value_or(0.0));
}

}   // namespace gp::ui
