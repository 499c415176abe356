// gyroprint-cli on the import-profile samples: `noise --format csv` gives one row per gyro axis,
// and --profile overrides the detection.
#include <QProcess>
#include <QtTest>

#include "cli_process.hpp"

namespace {

using Run = gp::test::CliRun;
Run cli(const QStringList& args) { return gp::test::run_cli(args); }

QString sample(const char* name) {
    return QStringLiteral(GYROPRINT_TEST_DATA) + "/profiles/" + name;
}

}   // namespace

class TstProfilesCli : public QObject {
    Q_OBJECT

private slots:
    void threeAxes_data() {
        QTest::addColumn<QString>("file");
        QTest::addColumn<QStringList>("axes");
        QTest::newRow("euroc") << sample("euroc_imu0.csv")
                               << QStringList{"w_RS_S_x", "w_RS_S_y", "w_RS_S_z"};
        QTest::newRow("xsens") << sample("xsens_mtmanager.txt")
                               << QStringList{"Gyr_X", "Gyr_Y", "Gyr_Z"};
        QTest::newRow("xsens-counter")
            << sample("xsens_packetcounter_degs.txt") << QStringList{"Gyr_X", "Gyr_Y", "Gyr_Z"};
        QTest::newRow("px4") << sample("px4_sensor_combined.csv") << QStringList{"x", "y", "z"};
    }
    void threeAxes() {
        QFETCH(QString, file);
        QFETCH(QStringList, axes);
        Run r = cli({"noise", "--format", "csv", file});
        QVERIFY2(r.status == 0, r.err.constData());
        const auto lines = QString::fromUtf8(r.out).split('\n', Qt::SkipEmptyParts);
        QCOMPARE(lines.size(), 4);   // header + 3 axes
        QVERIFY(lines[0].startsWith("axis,"));
        for (int a = 0; a < 3; ++a) QCOMPARE(lines[a + 1].section(',', 0, 0), axes[a]);
        QVERIFY2(!r.err.contains("warning"), r.err.constData());   // ignored columns are silent
    }

    void profileOption() {
        // Forced generic on a PX4 file: the extra numeric columns become channels.
        Run g = cli({"noise", "--format", "csv", "--profile", "generic",
                     sample("px4_sensor_combined.csv")});
        if (g.status == 0)
            QVERIFY(QString::fromUtf8(g.out).split('\n', Qt::SkipEmptyParts).size() != 4);
        Run p = cli(
            {"noise", "--format", "csv", "--profile", "px4", sample("px4_sensor_combined.csv")});
        QVERIFY2(p.status == 0, p.err.constData());
        Run bad = cli({"noise", "--profile", "ulog", sample("px4_sensor_combined.csv")});
        QCOMPARE(bad.status, 2);
        Run wrong = cli({"noise", "--profile", "xsens", sample("px4_sensor_combined.csv")});
        QCOMPARE(wrong.status, 1);
        QVERIFY2(wrong.err.contains("Gyr_X"), wrong.err.constData());
    }
};

QTEST_APPLESS_MAIN(TstProfilesCli)
#include "tst_profiles_cli.moc"
