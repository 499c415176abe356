// gyroprint-cli noise on 6-axis IMU logs: known-truth EuRoC-format recordings with Kalibr-unit
// densities, the four Kalibr values recovered, accelerometers never feeding a gyro value, and
// the same SI numbers from a log in g as from the same log in m/s^2.
#include <QDir>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "cli_process.hpp"
#include "synthetic.hpp"

namespace {

using Run = gp::test::CliRun;
Run cli(const QStringList& args) { return gp::test::run_cli(args, 300000); }

constexpr double kRate = 100;
constexpr std::size_t kSamples = 100000;   // 1000 s
constexpr double kG = 9.80665;
// Kalibr units: density per sqrt(Hz), random walk per sqrt(Hz); z the noisiest axis.
constexpr double kGyroN[3] = {1.6e-4, 1.8e-4, 2.0e-4};   // rad/s/sqrt(Hz)
constexpr double kGyroK[3] = {6e-5, 7e-5, 8e-5};         // rad/s^2/sqrt(Hz)
constexpr double kAccN[3] = {2.0e-3, 2.5e-3, 1.5e-3};    // m/s^2/sqrt(Hz), y the noisiest
constexpr double kAccK[3] = {3e-3, 2e-3, 4e-3};          // m/s^3/sqrt(Hz), z the noisiest

// Six columns: white noise of sigma_d * sqrt(rate) plus a bias walking by sigma_b * sqrt(dt).
std::vector<std::vector<double>> imu_truth() {
    std::vector<std::vector<double>> cols(6, std::vector<double>(kSamples));
    for (int a = 0; a < 6; ++a) {
        const double n = a < 3 ? kGyroN[a] : kAccN[a - 3], k = a < 3 ? kGyroK[a] : kAccK[a - 3];
        const auto w = gp::test::white_noise(kSamples, 1000 + a),
                   b = gp::test::white_noise(kSamples, 2000 + a);
        double bias = a < 3 ? 0.0 : (a == 5 ? kG : 0.0);   // gravity on z: a constant, not noise
        for (std::size_t i = 0; i < kSamples; ++i) {
            cols[a][i] = bias + n * std::sqrt(kRate) * w[i];
            bias += k * std::sqrt(1 / kRate) * b[i];
        }
    }
    return cols;
}

void write_euroc(const QString& path, const std::vector<std::vector<double>>& cols, bool in_g) {
    std::ofstream f(path.toStdString());
    const char* u = in_g ? "g" : "m s^-2";
    f << "#timestamp [ns],w_RS_S_x [rad s^-1],w_RS_S_y [rad s^-1],w_RS_S_z [rad s^-1],a_RS_S_x ["
      << u << "],a_RS_S_y [" << u << "],a_RS_S_z [" << u << "]\n";
    char buf[64];
    for (std::size_t i = 0; i < kSamples; ++i) {
        f << 1403636579758555392LL + static_cast<long long>(i) * 10000000LL;
        for (int a = 0; a < 6; ++a) {
            std::snprintf(buf, sizeof buf, ",%.17g", a >= 3 && in_g ? cols[a][i] / kG : cols[a][i]);
            f << buf;
        }
        f << "\n";
    }
}

double field(const QString& yaml, const QString& key) {
    QRegularExpression re("^\\s*" + key + ": ([^ ]+)", QRegularExpression::MultilineOption);
    const auto m = re.match(yaml);
    return m.hasMatch() ? m.captured(1).toDouble() : std::nan("");
}

}   // namespace

class TestImuNoiseCli : public QObject {
    Q_OBJECT
    QTemporaryDir dir;
    QString ms2, g;
    QString kalibr;

private slots:
    void initTestCase() {
        QVERIFY(dir.isValid());
        const auto cols = imu_truth();
        ms2 = dir.filePath("imu_ms2.csv");
        g = dir.filePath("imu_g.csv");
        write_euroc(ms2, cols, false);
        write_euroc(g, cols, true);
    }

    void kalibrRecoversAllFourValues() {
        const auto run = cli({"noise", ms2, "--format", "kalibr"});
        QVERIFY2(run.status == 0, run.err.constData());
        kalibr = QString::fromUtf8(run.out);
        const double an = field(kalibr, "accelerometer_noise_density"),
                     ak = field(kalibr, "accelerometer_random_walk");
        const double gn = field(kalibr, "gyroscope_noise_density"),
                     gk = field(kalibr, "gyroscope_random_walk");
        const QString got =
            QString("acc N %1 K %2, gyro N %3 K %4\n").arg(an).arg(ak).arg(gn).arg(gk) + kalibr;
        QVERIFY2(std::abs(an / kAccN[1] - 1) < 0.05, qPrintable(got));
        QVERIFY2(std::abs(gn / kGyroN[2] - 1) < 0.05, qPrintable(got));
        QVERIFY2(std::abs(ak / kAccK[2] - 1) < 0.30, qPrintable(got));
        QVERIFY2(std::abs(gk / kGyroK[2] - 1) < 0.30, qPrintable(got));
        QCOMPARE(field(kalibr, "update_rate"), kRate);
        QVERIFY(kalibr.contains("\nrostopic: /imu0\n"));
        QVERIFY2(
            kalibr.contains(
                "# accelerometer_noise_density is the value of a_RS_S_y (the largest of a_RS_S_x, "
                "a_RS_S_y, a_RS_S_z)"),
            qPrintable(kalibr));
        QVERIFY2(kalibr.contains("# gyroscope_noise_density is the value of w_RS_S_z"),
                 qPrintable(kalibr));
        QVERIFY(kalibr.contains("# values: as measured (not inflated)"));
        for (const char* axis :
             {"w_RS_S_x", "w_RS_S_y", "w_RS_S_z", "a_RS_S_x", "a_RS_S_y", "a_RS_S_z"})
            QVERIFY2(kalibr.contains(QString("#   %1: noise density ").arg(axis)), axis);
    }

    // The accelerometer is ten times noisier: a gyro value from it would be far off. Gyro-only
    // analysis (--sensor gyro) must give the same gyroscope values.
    void accelerometerNeverFeedsAGyroValue() {
        const auto gyro = cli({"noise", ms2, "--format", "kalibr", "--sensor", "gyro"});
        QVERIFY2(gyro.status == 0, gyro.err.constData());
        const QString y = QString::fromUtf8(gyro.out);
        QVERIFY(!y.contains("a_RS_S"));
        QVERIFY(!y.contains("accelerometer_noise_density"));
        QCOMPARE(field(y, "gyroscope_noise_density"), field(kalibr, "gyroscope_noise_density"));
        QCOMPARE(field(y, "gyroscope_random_walk"), field(kalibr, "gyroscope_random_walk"));
        const QString gyroLines =
            kalibr.section("# gyroscope per axis", 1, 1).section("# accelerometer per axis", 0, 0);
        QVERIFY2(!gyroLines.contains("a_RS_S") && gyroLines.contains("w_RS_S_x"),
                 qPrintable(gyroLines));
    }

    void aLogInGGivesTheSameSiNumbers() {
        for (const QString& format : {QString("kalibr"), QString("csv")}) {
            QStringList extra = format == "csv" ? QStringList{"--sensor", "accel"} : QStringList{};
            const auto a = cli(QStringList{"noise", ms2, "--format", format} + extra);
            const auto b = cli(QStringList{"noise", g, "--format", format} + extra);
            QVERIFY2(a.status == 0 && b.status == 0, (a.err + b.err).constData());
            if (format == "kalibr") {
                for (const char* key : {"accelerometer_noise_density", "accelerometer_random_walk"})
                    QVERIFY2(std::abs(field(QString::fromUtf8(b.out), key) /
                                          field(QString::fromUtf8(a.out), key) -
                                      1) < 1e-6,
                             key);
                continue;
            }
            const auto ra = QString::fromUtf8(a.out).split('\n', Qt::SkipEmptyParts);
            const auto rb = QString::fromUtf8(b.out).split('\n', Qt::SkipEmptyParts);
            QCOMPARE(ra.size(), 4);
            QCOMPARE(ra.first(), rb.first());
            QVERIFY(ra.first().startsWith(
                "axis,Q_m_per_s,N_m_per_s_per_sqrt_h,N_m_per_s2_per_sqrt_Hz,B_ug,"));
            for (int i = 1; i < 4; ++i) {
                const auto ca = ra[i].split(','), cb = rb[i].split(',');
                QCOMPARE(ca.last(), cb.last());
                QCOMPARE(cb[cb.size() - 2], QString("g"));
                for (int c = 1; c < ca.size() - 2; ++c) {
                    QCOMPARE(ca[c].isEmpty(), cb[c].isEmpty());
                    if (!ca[c].isEmpty())
                        QVERIFY2(std::abs(cb[c].toDouble() / ca[c].toDouble() - 1) < 1e-9,
                                 qPrintable(ra[i] + "\n" + rb[i]));
                }
                // N in m/s/sqrt(h) is 60 x N in m/s^2/sqrt(Hz).
                QVERIFY(std::abs(ca[2].toDouble() / (60 * ca[3].toDouble()) - 1) < 1e-12);
                QVERIFY2(std::abs(ca[3].toDouble() / kAccN[i - 1] - 1) < 0.05, qPrintable(ra[i]));
            }
        }
    }

    void openvinsVinsAndInflation() {
        const auto ov = cli({"noise", ms2, "--format", "openvins"});
        QVERIFY2(ov.status == 0, ov.err.constData());
        const QString o = QString::fromUtf8(ov.out);
        QVERIFY(o.startsWith("%YAML:1.0\n"));
        QVERIFY(o.contains("\nimu0:\n  T_i_b:\n"));
        for (const char* key : {"accelerometer_noise_density", "accelerometer_random_walk",
                                "gyroscope_noise_density", "gyroscope_random_walk", "update_rate"})
            QCOMPARE(field(o, key), field(kalibr, key));
        const auto vi = cli({"noise", ms2, "--format", "vins", "--inflate", "3"});
        QVERIFY2(vi.status == 0, vi.err.constData());
        const QString v = QString::fromUtf8(vi.out);
        QVERIFY(v.contains("# values: the measured ones multiplied by 3 (inflated on request"));
        const struct {
            const char *vins, *kalibr;
        } keys[] = {{"acc_n", "accelerometer_noise_density"},
                    {"acc_w", "accelerometer_random_walk"},
                    {"gyr_n", "gyroscope_noise_density"},
                    {"gyr_w", "gyroscope_random_walk"}};
        for (const auto& k : keys)
            QVERIFY2(std::abs(field(v, k.vins) / (3 * field(kalibr, k.kalibr)) - 1) < 1e-5, k.vins);
        QVERIFY(v.contains("\ng_norm: 9.80665"));
        QCOMPARE(cli({"noise", ms2, "--format", "csv", "--inflate", "2"}).status, 2);
        QCOMPARE(cli({"noise", ms2, "--sensor", "all"}).status, 2);
    }

    // An accelerometer column without a unit is not guessed: default output stays gyro-only,
    // --sensor accel asks for the unit, --accel-units gives it.
    void unitlessAccelerometerNeedsItsUnit() {
        const QString in = dir.filePath("adis.csv");
        std::ofstream f(in.toStdString());
        f << "# 100 Hz\nGyro_X,Gyro_Y,Gyro_Z,Accel_X,Accel_Y,Accel_Z\n";
        const auto w = gp::test::white_noise(6 * 20000, 5);
        for (std::size_t i = 0; i < 20000; ++i) {
            for (int a = 0; a < 6; ++a)
                f << (a ? "," : "") << w[6 * i + a] * (a < 3 ? 0.01 : 0.001);
            f << "\n";
        }
        f.close();
        const auto def = cli({"noise", in, "--format", "kalibr"});
        QVERIFY2(def.status == 0, def.err.constData());
        QVERIFY(!def.out.contains("accelerometer_noise_density"));
        QVERIFY2(def.err.contains("states no acceleration unit"), def.err.constData());
        const auto need = cli({"noise", in, "--format", "kalibr", "--sensor", "all"});
        QCOMPARE(need.status, 1);
        const auto given =
            cli({"noise", in, "--format", "kalibr", "--sensor", "all", "--accel-units", "g"});
        QVERIFY2(given.status == 0, given.err.constData());
        // 0.001 g white at 100 Hz: N = 0.001 g / sqrt(100 Hz).
        const double an = field(QString::fromUtf8(given.out), "accelerometer_noise_density");
        QVERIFY2(std::abs(an / (0.001 * kG / 10) - 1) < 0.1, qPrintable(QString::number(an)));
        QCOMPARE(
            cli({"noise", in, "--sensor", "accel", "--format", "csv", "--accel-units", "furlong"})
                .status,
            2);
    }
};

QTEST_GUILESS_MAIN(TestImuNoiseCli)
#include "tst_imu_noise_cli.moc"
