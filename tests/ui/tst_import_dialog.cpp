// The import dialog against what the reader does with a file's defaults: accelerometer columns
// (by name, unit-less "Accel_X" too, or by unit) are labelled and never ticked; the rate is not
// offered "from time column" when there is none; a rate stated in the file's comments is filled
// in and named ("100 Hz from the file's comment line 1") and left to the reader; a file with
// neither a time column nor a rate (or a unit-less time column that fits several units) keeps
// OK disabled with a hint until the setting is given. Then the ADIS16405 layout (Gyro_*,
// Accel_*, "100 Hz" in the first comment, no time column) opened through the dialog and as from
// the command line: three gyro axes at 100 Hz, and what the reader said shown under the
// coefficient table, in the dataset's tooltip and in the status bar.
#include <QAbstractItemModel>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QComboBox>
#include <QFile>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QSettings>
#include <QScreen>
#include <QStandardPaths>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest>
#include <random>

#include "gyroprint/io/recording_reader.hpp"
#include "gzip_file.hpp"
#include "main/main_window.hpp"
#include "session/dataset.hpp"
#include "widgets/coefficient_table.hpp"
#include "widgets/import_dialog.hpp"
#include "ui_test_support.hpp"

using namespace gp;
using namespace gp::ui;
using namespace gp::ui::test;

namespace {

const QString kBad = QStringLiteral(GYROPRINT_TEST_DATA "/bad");

// An ADIS16405-like export: the comment line, six columns, no time column.
QString writeAdis(const QTemporaryDir& dir, const QString& header, int rows = 4000) {
    const QString path = dir.filePath(QStringLiteral("adis_like.csv"));
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly)) return {};
    f.write(
        "# ADIS16405 IMU (unit 3), static, 100 Hz, 4000 samples, no time column; gyro deg/s, accel "
        "g\n");
    f.write(header.toUtf8() + '\n');
    std::mt19937 rng(7);
    std::normal_distribution<double> g(0, 0.5);
    for (int i = 0; i < rows; ++i)
        f.write(QStringLiteral("%1,%2,%3,%4,%5,%6\n")
                    .arg(g(rng), 0, 'f', 3)
                    .arg(g(rng), 0, 'f', 3)
                    .arg(g(rng), 0, 'f', 3)
                    .arg(0.01 * g(rng), 0, 'f', 5)
                    .arg(0.01 * g(rng), 0, 'f', 5)
                    .arg(-1 + 0.01 * g(rng), 0, 'f', 5)
                    .toUtf8());
    return path;
}

// GYROPRINT_TEST_SHOTS=DIR: the dialogs as PNG there, to look at (as tst_ecosystem).
void shot(ImportDialog& d, const char* name) {
    const QString dir = qEnvironmentVariable("GYROPRINT_TEST_SHOTS");
    if (dir.isEmpty()) return;
    d.show();
    QTest::qWait(50);
    d.grab().save(dir + QLatin1Char('/') + QLatin1String(name) + QStringLiteral(".png"));
}

QPushButton* okButton(ImportDialog& d) {
    auto* bb = d.findChild<QDialogButtonBox*>();
    return bb ? bb->button(QDialogButtonBox::Ok) : nullptr;
}

QStringList ticked(ImportDialog& d) {
    QStringList out;
    auto* list = d.findChild<QListWidget*>(QStringLiteral("axisColumns"));
    for (int i = 0; list && i < list->count(); ++i)
        if (list->item(i)->checkState() == Qt::Checked)
            out << list->item(i)->data(Qt::UserRole).toString();
    return out;
}

}   // namespace

class TestImportDialog : public QObject {
    Q_OBJECT
private slots:
    void init() {
        QStandardPaths::setTestModeEnabled(true);
        QSettings().clear();   // no remembered layout
    }
    void accelerometerColumnsAreNotTicked_data();
    void accelerometerColumnsAreNotTicked();
    void rateFromTheComment();
    void noTimeColumnNoRateKeepsOkDisabled();
    void conflictingRatesKeepOkDisabled();
    void timeColumnOffersItsRate();
    void unitlessTimeColumnAsksForTheUnit();
    void adisThroughTheDialogAndTheCommandLine();
    void realAdisRecording();
    void tenThousandColumns();
    void tenMegabyteHeaderName();
    void oneHugeLine();
};

void TestImportDialog::accelerometerColumnsAreNotTicked_data() {
    QTest::addColumn<QString>("header");
    QTest::addColumn<QStringList>("gyro");
    const QStringList first3{QStringLiteral("1"), QStringLiteral("2"), QStringLiteral("3")};
    QTest::newRow("ADIS, unit-less Accel_X")
        << QStringLiteral("Gyro_X,Gyro_Y,Gyro_Z,Accel_X,Accel_Y,Accel_Z") << first3;
    QTest::newRow("acc by unit g") << QStringLiteral("gx,gy,gz,x [g],y [g],z [g]") << first3;
    QTest::newRow("ax ay az") << QStringLiteral("wx,wy,wz,ax,ay,az") << first3;
}

void TestImportDialog::accelerometerColumnsAreNotTicked() {
    QFETCH(QString, header);
    QFETCH(QStringList, gyro);
    QTemporaryDir dir;
    ImportDialog d(writeAdis(dir, header));
    QVERIFY(d.valid());
    QCOMPARE(ticked(d), gyro);
    auto* list = d.findChild<QListWidget*>(QStringLiteral("axisColumns"));
    QVERIFY(list && list->count() == 6);
    for (int c = 0; c < 6; ++c) {
        QCOMPARE(d.isAccelerometerColumn(c), c >= 3);
        QCOMPARE(list->item(c)->text().contains(QStringLiteral("accelerometer")), c >= 3);
    }
    std::vector<std::string> want;
    for (const auto& g : gyro) want.push_back(g.toStdString());
    QCOMPARE(d.options().columns, want);
}

void TestImportDialog::rateFromTheComment() {
    QTemporaryDir dir;
    ImportDialog d(writeAdis(dir, QStringLiteral("Gyro_X,Gyro_Y,Gyro_Z,Accel_X,Accel_Y,Accel_Z")));
    auto* rate = d.findChild<QDoubleSpinBox*>(QStringLiteral("rateSpin"));
    auto* time = d.findChild<QComboBox*>(QStringLiteral("timeColumnCombo"));
    QVERIFY(rate && time);
    QCOMPARE(time->currentIndex(), 0);   // no time column
    QCOMPARE(rate->value(), 100.0);
    QVERIFY2(d.rateNote().contains(QStringLiteral("100 Hz from the file's comment line 1")),
             qPrintable(d.rateNote()));
    QVERIFY2(okButton(d)->isEnabled(), qPrintable(d.hint()));
    QVERIFY(d.hint().isEmpty());
    shot(d, "adis_like");
    // Left to the reader, which then reports where the rate came from.
    QVERIFY(!d.options().rate_hz);
    // Another rate typed in overrides it, and the note says so.
    rate->setValue(200);
    QCOMPARE(d.options().rate_hz.value_or(0), 200.0);
    QVERIFY2(d.rateNote().startsWith(QStringLiteral("overrides 100 Hz")), qPrintable(d.rateNote()));
    // The corpus file of the reader's tests.
    ImportDialog c(kBad + QStringLiteral("/rate_in_comment.txt"));
    QVERIFY(okButton(c)->isEnabled());
    QVERIFY2(c.rateNote().contains(QStringLiteral("100 Hz from the file's comment line 1")),
             qPrintable(c.rateNote()));
}

void TestImportDialog::noTimeColumnNoRateKeepsOkDisabled() {
    for (const char* file : {"constant_no_time.txt", "short_for_emd.txt"}) {
        ImportDialog d(kBad + QLatin1Char('/') + QLatin1String(file));
        QVERIFY(d.valid());
        auto* rate = d.findChild<QDoubleSpinBox*>(QStringLiteral("rateSpin"));
        QCOMPARE(rate->value(), 0.0);
        // No "from time column" without one; no silent 1 Hz.
        QVERIFY2(!rate->specialValueText().contains(QStringLiteral("time column")),
                 qPrintable(rate->specialValueText()));
        QVERIFY2(!okButton(d)->isEnabled(), file);
        QVERIFY2(d.hint().contains(QStringLiteral("no time column")) &&
                     d.hint().contains(QStringLiteral("enter the sample rate")),
                 qPrintable(d.hint()));
        shot(d, file);
        auto* hint = d.findChild<QLabel*>(QStringLiteral("importHint"));
        QVERIFY(hint && !hint->isHidden());
        // Clicking the disabled OK does nothing.
        okButton(d)->click();
        QCOMPARE(d.result(), int(QDialog::Rejected));
        QVERIFY(!d.isVisible() || d.result() == QDialog::Rejected);
        rate->setValue(100);
        QVERIFY(okButton(d)->isEnabled());
        QVERIFY(d.hint().isEmpty());
        QCOMPARE(d.options().rate_hz.value_or(0), 100.0);
    }
}

void TestImportDialog::conflictingRatesKeepOkDisabled() {
    ImportDialog d(kBad + QStringLiteral("/rates_conflict.txt"));
    QVERIFY(!okButton(d)->isEnabled());
    QVERIFY2(d.hint().contains(QStringLiteral("different sample rates")) &&
                 d.hint().contains(QStringLiteral("1000 Hz")),
             qPrintable(d.hint()));
    d.findChild<QDoubleSpinBox*>(QStringLiteral("rateSpin"))->setValue(100);
    QVERIFY(okButton(d)->isEnabled());
}

void TestImportDialog::timeColumnOffersItsRate() {
    ImportDialog d(kBad + QStringLiteral("/valid_canonical.csv"));
    auto* rate = d.findChild<QDoubleSpinBox*>(QStringLiteral("rateSpin"));
    auto* time = d.findChild<QComboBox*>(QStringLiteral("timeColumnCombo"));
    QVERIFY(time->currentIndex() > 0);
    QCOMPARE(rate->specialValueText(), QStringLiteral("from time column"));
    QVERIFY(okButton(d)->isEnabled());
    // Dropping the time column: the file states no rate, so one is needed.
    time->setCurrentIndex(0);
    QVERIFY2(!rate->specialValueText().contains(QStringLiteral("time column")),
             qPrintable(rate->specialValueText()));
    QVERIFY(!okButton(d)->isEnabled());
    QVERIFY2(d.hint().contains(QStringLiteral("enter the sample rate")), qPrintable(d.hint()));
}

void TestImportDialog::unitlessTimeColumnAsksForTheUnit() {
    ImportDialog d(kBad + QStringLiteral("/time_ms_unitless.csv"));
    QVERIFY(!okButton(d)->isEnabled());
    QVERIFY2(d.hint().contains(QStringLiteral("choose the time unit")) &&
                 d.hint().contains(QStringLiteral("likely ms")),
             qPrintable(d.hint()));
    shot(d, "time_ms_unitless");
    auto* unit = d.findChild<QComboBox*>(QStringLiteral("timeUnitCombo"));
    unit->setCurrentIndex(unit->findData(QStringLiteral("ms")));
    QVERIFY(okButton(d)->isEnabled());
    QCOMPARE(int(d.options().time_unit.value_or(TimeUnit::Seconds)), int(TimeUnit::Milliseconds));
}

void TestImportDialog::adisThroughTheDialogAndTheCommandLine() {
    QTemporaryDir dir;
    const QString path =
        writeAdis(dir, QStringLiteral("Gyro_X,Gyro_Y,Gyro_Z,Accel_X,Accel_Y,Accel_Z"), 20000);
    struct Case {
        bool interactive, analyse;
    };
    for (const auto [interactive, analyse] :
         {Case{true, true}, Case{false, true}, Case{false, false}}) {
        QSettings().clear();
        MainWindow::Options o = testOptions();
        o.autoRun = analyse;   // not analysed: the notes show all the same
        MainWindow w(o);
        w.resize(1400, 900);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        DialogWatcher dialogs;
        // interactive: File > Open / a drop (the dialog, accepted with OK); else the command line.
        w.openFiles({path}, interactive);
        QTRY_VERIFY_WITH_TIMEOUT(w.datasets()->rowCount() == 1, 30000);
        QVERIFY(waitIdle(w));
        QVERIFY2(dialogs.boxes.isEmpty(), qPrintable(dialogs.boxes.join(QStringLiteral(" | "))));
        QVERIFY(dialogs.blockedImports.isEmpty());
        QCOMPARE(dialogs.importDialogs > 0, interactive);
        const auto d = w.datasets()->all().front();
        const auto& rec = d->recording;
        QCOMPARE(rec.channels.size(), std::size_t(3));
        for (int i = 0; i < 3; ++i)
            QVERIFY(
                QString::fromStdString(rec.channels[i].name).startsWith(QStringLiteral("Gyro_")));
        QCOMPARE(rec.sample_rate_hz, 100.0);
        QCOMPARE(rec.samples(), std::size_t(20000));
        QVERIFY2(!rec.timing.rate_from_comment.empty(), "the rate was not left to the reader");
        // What the reader said, where the user sees it: under the coefficient table ...
        const QString notes = w.coefficientNotes()->text();
        QVERIFY2(notes.contains(QStringLiteral("100 Hz from the file's comment line 1")),
                 qPrintable(notes));
        QVERIFY2(notes.contains(
                     QStringLiteral("accelerometer columns not read: Accel_X, Accel_Y, Accel_Z")),
                 qPrintable(notes));
        QVERIFY(w.coefficientNotes()->isVisible());
        QCOMPARE(d->result != nullptr, analyse);
        QCOMPARE(notes.contains(QStringLiteral("Run an analysis")), !analyse);
        // ... and in the dataset's tooltip, every warning in the reader's words.
        const QString tip = w.datasets()
                                ->data(w.datasets()->index(0, DatasetModel::Name), Qt::ToolTipRole)
                                .toString();
        for (const auto& warning : rec.timing.warnings)
            QVERIFY2(tip.contains(QString::fromStdString(warning)), qPrintable(tip));
        QVERIFY(tip.contains(QStringLiteral("Accel_X")));
    }
}

// The real ADIS16405 export (tests/data/real, 1e6 rows): the dialog on the whole file, then
// the window reading it with the dialog's options.
void TestImportDialog::realAdisRecording() {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("adis16405_unit3.csv"));
    QVERIFY(gyroprint::test::gunzip_file(GYROPRINT_TEST_DATA "/real/adis16405_unit3.csv.gz",
                                         path.toStdString()));
    ImportDialog d(path);
    QVERIFY2(d.valid(), qPrintable(d.error()));
    QCOMPARE(ticked(d),
             QStringList({QStringLiteral("1"), QStringLiteral("2"), QStringLiteral("3")}));
    QVERIFY2(d.rateNote().contains(QStringLiteral("100 Hz from the file's comment line 1")),
             qPrintable(d.rateNote()));
    QVERIFY(okButton(d)->isEnabled());
    const auto rec = read_recording(path.toStdString(), d.options());
    QCOMPARE(rec.channels.size(), std::size_t(3));
    QCOMPARE(rec.sample_rate_hz, 100.0);
    QCOMPARE(rec.samples(), std::size_t(1000000));
    QVERIFY(!rec.timing.rate_from_comment.empty());
    QCOMPARE(ImportDialog::unreadAccelerometers(path, d.options()),
             QStringList({QStringLiteral("Accel_X"), QStringLiteral("Accel_Y"),
                          QStringLiteral("Accel_Z")}));
}

// A logger's 10,000-column export: the table shows the first columns, every column can be
// chosen, and the dialog fits the screen.
void TestImportDialog::tenThousandColumns() {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("wide.csv"));
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    constexpr int kCols = 10000;
    QByteArray header = "# 100 Hz\n";
    for (int c = 0; c < kCols; ++c)
        header += (c ? "," : "") + QByteArray("gyro_") + QByteArray::number(c);
    f.write(header + '\n');
    for (int r = 0; r < 30; ++r) {
        QByteArray row;
        for (int c = 0; c < kCols; ++c)
            row += (c ? "," : "") + QByteArray::number(0.001 * ((r * 7 + c) % 13));
        f.write(row + '\n');
    }
    f.close();
    ImportDialog d(path);
    QVERIFY2(d.valid(), qPrintable(d.error()));
    auto* table = d.findChild<QTableWidget*>();
    QVERIFY(table);
    QCOMPARE(table->columnCount(), ImportDialog::kPreviewColumns);
    auto* note = d.findChild<QLabel*>(QStringLiteral("previewColumnsNote"));
    QVERIFY(note && !note->isHidden());
    QVERIFY(note->text().contains(QStringLiteral("10000")));
    auto* list = d.findChild<QListWidget*>(QStringLiteral("axisColumns"));
    QVERIFY(list && list->count() == kCols);
    auto* time = d.findChild<QComboBox*>(QStringLiteral("timeColumnCombo"));
    QVERIFY(time && time->count() == kCols + 1);
    d.show();
    QVERIFY(QTest::qWaitForWindowExposed(&d));
    QVERIFY(d.width() <= d.screen()->availableGeometry().width());
}

// A 10 MB header name is shown cut, and the dialog (OK, Cancel) stays on the screen.
void TestImportDialog::tenMegabyteHeaderName() {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("long_name.csv"));
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("# 100 Hz\n");
    f.write(QByteArray(10 << 20, 'g') + ",gyro_y\n");
    for (int r = 0; r < 50; ++r)
        f.write(QByteArray::number(0.01 * r) + "," + QByteArray::number(-0.01 * r) + "\n");
    f.close();
    ImportDialog d(path);
    QVERIFY2(d.valid(), qPrintable(d.error()));
    auto* time = d.findChild<QComboBox*>(QStringLiteral("timeColumnCombo"));
    QVERIFY(time && time->count() == 3);
    QVERIFY(time->itemText(1).size() <= ImportDialog::kNameChars + 1);
    auto* list = d.findChild<QListWidget*>(QStringLiteral("axisColumns"));
    QVERIFY(list && list->item(0)->text().size() <= ImportDialog::kNameChars + 40);
    d.show();
    QVERIFY(QTest::qWaitForWindowExposed(&d));
    const QRect screen = d.screen()->availableGeometry();
    QVERIFY(d.width() <= screen.width());
    auto* ok = d.findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok);
    QVERIFY(ok->isVisible());
    QVERIFY(ok->mapTo(&d, QPoint(ok->width(), 0)).x() <= d.width());
    QCOMPARE(d.options().columns, (std::vector<std::string>{"1", "2"}));
}

// One line of 64 MiB without a line end: the preview reads a bounded prefix and says why it
// cannot show the file, without reading the rest.
void TestImportDialog::oneHugeLine() {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("one_line.csv"));
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    const QByteArray block(1 << 20, '7');
    for (int i = 0; i < 64; ++i) f.write(block);
    f.close();
    const ImportPreview p = ImportDialog::readPreview(path);
    QVERIFY(!p.valid);
    QVERIFY2(p.error.contains(QStringLiteral("one_line.csv:1")), qPrintable(p.error));
    QVERIFY2(p.error.contains(QStringLiteral("longer than 16 MiB")), qPrintable(p.error));
}

QTEST_MAIN(TestImportDialog)
#include "tst_import_dialog.moc"
