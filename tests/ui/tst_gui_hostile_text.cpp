// Strings from a file reach the window as plain, short text. A recording whose label is 100 KB
// of HTML and whose channel names are `<img src="/dev/zero">` tags is opened in the real main
// window and analysed; every place that shows them (ADEV chart title and legend, axis tabs and
// their tool tips, the dataset table, the window title) must show the text literally (escaped
// where Qt would parse HTML) and at most kDisplayTextMax characters. Without that Qt lays out the
// label for tens of seconds and reads /dev/zero on the GUI thread for the image.
#include <QTabBar>
#include <QTableView>
#include <QTemporaryDir>
#include <QtCharts/QChart>
#include <QtCharts/QLegendMarker>
#include <QtCharts/QLineSeries>
#include <QtTest>

#include <cmath>
#include <string>

#include "charts/adev_chart.hpp"
#include "gyroprint/io/hdf5_writer.hpp"
#include "main/main_window.hpp"
#include "session/display_text.hpp"
#include "ui_test_support.hpp"

using namespace gp;
using namespace gp::ui;

namespace {

const std::string kImg = "<img src=\"/dev/zero\">";

// No text shown may hold a live tag or be longer than the cap (+ the window's own words).
void checkShown(const QString& shown, int allowance, const char* where) {
    QVERIFY2(!shown.contains(QStringLiteral("<img")),
             qPrintable(QStringLiteral("%1 holds a live tag: %2").arg(where, shown.left(200))));
    QVERIFY2(shown.size() <= kDisplayTextMax * 6 + allowance,
             qPrintable(QStringLiteral("%1 is %2 characters long").arg(where).arg(shown.size())));
}

}   // namespace

class TestHostileText : public QObject {
    Q_OBJECT
private slots:
    void displayTextIsPlainAndShort();
    void hostileLabelsInTheWindow();
};

void TestHostileText::displayTextIsPlainAndShort() {
    QCOMPARE(displayText(std::string_view("Gyro X")), QStringLiteral("Gyro X"));
    // Control characters, line breaks and bidi overrides become single spaces; edges trimmed.
    QCOMPARE(displayText(std::string_view("  a\nb\t\tc\0d\xe2\x80\xae"
                                          "e  ",
                                          16)),
             QStringLiteral("a b c d e"));
    // Invalid UTF-8 is replaced, not dropped silently.
    QCOMPARE(displayText(std::string_view("ab\xff"
                                          "c")),
             QStringLiteral("ab\uFFFDc"));
    // Long text is cut at the cap and says so.
    const QString cut = displayText(std::string(10'000'000, 'a'));
    QCOMPARE(cut.size(), kDisplayTextMax + 1);
    QVERIFY(cut.endsWith(QChar(0x2026)));
    QCOMPARE(displayText(QString(kDisplayTextMax, QLatin1Char('b'))).size(), kDisplayTextMax);
    // A character outside the BMP counts once and is never split.
    const QString emoji = displayText(std::string_view("\xf0\x9f\x98\x80\xf0\x9f\x98\x80"), 1);
    QCOMPARE(emoji, QString::fromUtf8("\xf0\x9f\x98\x80\xe2\x80\xa6"));
    // Tags stay text: escaped for rich-text sinks, and tool tips show them literally.
    QCOMPARE(richEscaped(QString::fromStdString(kImg)),
             QStringLiteral("&lt;img src=&quot;/dev/zero&quot;&gt;"));
    QVERIFY(plainToolTip(QString::fromStdString(kImg)).contains(QStringLiteral("&lt;img")));
    QVERIFY(!plainToolTip(QString::fromStdString(kImg)).contains(QStringLiteral("<img")));
}

void TestHostileText::hostileLabelsInTheWindow() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const std::string path = dir.filePath(QStringLiteral("hostile.h5")).toStdString();
    std::string label;
    while (label.size() < 100'000) label += "<b>big</b>" + kImg + "\n";
    const std::size_t n = 20000, c = 2;
    std::vector<double> data(n * c);
    std::uint64_t s = 12345;
    for (auto& v : data) {   // white noise, any generator will do
        s = s * 6364136223846793005ULL + 1442695040888963407ULL;
        v = 1e-3 * (double(s >> 11) / 9007199254740992.0 - 0.5);
    }
    write_hdf5_file(path, "recording", [&](Hdf5Builder& b) {
        b.matrix("/recording/rate", data.data(), n, c);
        b.attribute("/recording/rate", "sample_rate_hz", 100.0);
        b.attribute("/recording/rate", "units", "deg/s");
        b.attribute("/recording/rate", "label", label);
        b.attribute("/recording/rate", "channel_names",
                    std::vector<std::string>{kImg, kImg + std::string(50000, 'x')});
    });

    MainWindow w(test::testOptions());
    w.setSuppressDialogs(true);
    w.resize(1280, 800);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    w.openFiles({QString::fromStdString(path)}, false);
    QVERIFY(test::waitIdle(w));
    auto d = w.currentDataset();
    QVERIFY(d);
    QVERIFY2(d->result, qPrintable(d->status));

    // What the window keeps is already short and plain.
    QVERIFY(d->recording.label.size() <= std::size_t(kDisplayTextMax) * 4 + 3);
    QVERIFY(d->recording.label.find('\n') == std::string::npos);
    for (const auto& ch : d->recording.channels)
        QVERIFY(ch.name.size() <= std::size_t(kDisplayTextMax) * 4 + 3);
    QCOMPARE(QString::fromStdString(d->recording.channels[0].name), QString::fromStdString(kImg));

    // Qt Charts texts are rich text: the label must arrive escaped.
    QChart* chart = w.adevChart()->chart();
    QVERIFY(chart);
    checkShown(chart->title(), 80, "ADEV chart title");
    QVERIFY(chart->title().contains(QStringLiteral("&lt;img")));
    for (auto* m : chart->legend()->markers()) checkShown(m->label(), 80, "ADEV legend");

    // Tabs are plain text (shown as typed); their tool tips are escaped rich text.
    QTabBar* tabs = w.axisTabs();
    QVERIFY(tabs && tabs->count() == 2);
    QCOMPARE(tabs->tabText(0), QString::fromStdString(kImg));
    QVERIFY(tabs->tabText(1).size() <= kDisplayTextMax + 1);
    for (int i = 0; i < tabs->count(); ++i)
        checkShown(tabs->tabToolTip(i), 120, "axis tab tool tip");

    // Dataset table and window title.
    const QModelIndex sensor = w.datasetView()->model()->index(0, 1);
    QVERIFY(w.datasetView()->model()->data(sensor).toString().size() <= kDisplayTextMax + 1);
    QVERIFY(w.windowTitle().size() <= kDisplayTextMax + 40);
}

QTEST_MAIN(TestHostileText)
#include "tst_gui_hostile_text.moc"
