// The gyroprint-cli contract (issue: "this contract is exact"), exercised as a user would:
// run the real executable on files written here and parse what it prints.
#include <QJsonDocument>
#include <QJsonObject>
#include <QJsonArray>
#include <QProcess>
#include <QDir>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QtTest>

#include "cli_process.hpp"

#include <cmath>
#include <fstream>

#include "synthetic.hpp"
#include "gyroprint/common/build_info.hpp"
#include "gyroprint/emd/emd.hpp"
#include "gyroprint/io/hdf5_writer.hpp"

namespace {

using Run = gp::test::CliRun;
Run cli(const QStringList& args) { return gp::test::run_cli(args); }

std::vector<std::vector<QString>> parse_csv(const QByteArray& text, QStringList* header) {
    std::vector<std::vector<QString>> rows;
    const auto lines = QString::fromUtf8(text).split('\n', Qt::SkipEmptyParts);
    for (int i = 0; i < lines.size(); ++i) {
        auto cells = lines[i].split(',');
        if (i == 0) {
            if (header) *header = cells;
            continue;
        }
        rows.emplace_back(cells.begin(), cells.end());
    }
    return rows;
}

// An ADIS16405-like export: a comment line stating the rate, no time column, three gyro axes
// (deg/s, white noise of `gyro_sigma`) and three accelerometer axes ten times noisier.
std::string adis_like(std::size_t n, double gyro_sigma) {
    std::string text = "# ADIS16405 IMU (unit 3), static, 100 Hz, " + std::to_string(n) +
                       " samples, no time column; gyro deg/s, accel g\n"
                       "Gyro_X,Gyro_Y,Gyro_Z,Accel_X,Accel_Y,Accel_Z\n";
    std::vector<std::vector<double>> col;
    for (int k = 0; k < 6; ++k) col.push_back(gp::test::white_noise(n, 100 + k));
    char buf[64];
    for (std::size_t i = 0; i < n; ++i) {
        for (int k = 0; k < 6; ++k) {
            std::snprintf(buf, sizeof buf, "%s%.9g", k ? "," : "",
                          col[k][i] * gyro_sigma * (k < 3 ? 1 + 0.1 * k : 10));
            text += buf;
        }
        text += "\n";
    }
    return text;
}

QByteArray read_file(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

// The NBS14 1000-point frequency data (tests/reference/README.md).
std::vector<double> nbs14_1000() {
    std::vector<double> y;
    std::uint64_t n = 1234567890;
    for (int i = 0; i < 1000; ++i) {
        y.push_back(double(n) / 2147483647.0);
        n = (16807 * n) % 2147483647;
    }
    return y;
}

}   // namespace

class TestCli : public QObject {
    Q_OBJECT
    QTemporaryDir dir;

    QString write(const QString& name, const std::string& content) {
        QString path = dir.filePath(name);
        std::ofstream(path.toStdString(), std::ios::binary) << content;
        return path;
    }

private slots:
    void allanMatchesNbs14Published() {
        std::string text;
        for (double v : nbs14_1000()) {
            char buf[40];
            std::snprintf(buf, sizeof buf, "%.17g\n", v);
            text += buf;
        }
        QString in = write("nbs14.txt", text);
        // SP 1065 values, 1000-point set, tau0 = 1 s.
        struct Row {
            const char* est;
            int m;
            double dev;
        };
        const Row rows[] = {{"adev", 1, 2.922319e-01},
                            {"oadev", 10, 9.159953e-02},
                            {"mdev", 100, 2.170921e-02},
                            {"totdev", 1, 2.922319e-01}};
        for (const auto& r : rows) {
            auto run = cli(
                {"allan", in, "--rate", "1", "--estimator", r.est, "--taus", QString::number(r.m)});
            QCOMPARE(run.status, 0);
            QStringList header;
            auto csv = parse_csv(run.out, &header);
            QCOMPARE(header, QStringList({"tau_s", "m", "n", "dev"}));
            QCOMPARE(int(csv.size()), 1);
            QCOMPARE(csv[0][1].toInt(), r.m);
            const double dev = csv[0][3].toDouble();
            QVERIFY2(std::abs(dev / r.dev - 1) < 1e-6,
                     qPrintable(QString("%1 m=%2: %3").arg(r.est).arg(r.m).arg(dev)));
        }
    }

    // The total family through the CLI: SP 1065's printed (bias-corrected) NBS14 values with
    // --bias-correction, the uncorrected ones (published * sqrt(0.73)) without; theo1's
    // effective tau and even m; the theo1 error on a record with no even m.
    void allanTotalAndTheoContract() {
        std::string text;
        for (double v : nbs14_1000()) {
            char buf[40];
            std::snprintf(buf, sizeof buf, "%.17g\n", v);
            text += buf;
        }
        QString in = write("nbs14_tot.txt", text);
        struct Row {
            const char* est;
            int m;
            double dev;
            bool bias;
        };
        const Row rows[] = {{"mtotdev", 10, 6.499161e-02, true},
                            {"mtotdev", 10, 6.499161e-02 * std::sqrt(0.73), false},
                            {"ttotdev", 100, 1.320847e+00, true},
                            {"htotdev", 100, 3.058103e-02, true},
                            {"htotdev", 1, 2.943883e-01, false}};
        for (const auto& r : rows) {
            QStringList args{"allan",       in,    "--rate", "1",
                             "--estimator", r.est, "--taus", QString::number(r.m)};
            if (r.bias) args << "--bias-correction";
            auto run = cli(args);
            QCOMPARE(run.status, 0);
            auto csv = parse_csv(run.out, nullptr);
            QCOMPARE(int(csv.size()), 1);
            const double dev = csv[0][3].toDouble();
            QVERIFY2(std::abs(dev / r.dev - 1) < 1e-6,
                     qPrintable(QString("%1 m=%2: %3").arg(r.est).arg(r.m).arg(dev)));
        }
        auto theo = cli(
            {"allan", in, "--rate", "1", "--estimator", "theo1", "--taus", "3,10,1000", "--ci"});
        QCOMPARE(theo.status, 0);
        auto csv = parse_csv(theo.out, nullptr);
        QCOMPARE(int(csv.size()), 2);           // m = 3 is odd: dropped
        QCOMPARE(csv[0][0].toDouble(), 10.0);   // tau_s = m tau0
        QCOMPARE(csv[1][0].toDouble(), 1000.0);
        QCOMPARE(csv[1][2].toInt(), 1);
        QString two = write("two.txt", "1\n2\n");
        auto bad = cli({"allan", two, "--rate", "1", "--estimator", "theo1", "--taus", "1,3"});
        QCOMPARE(bad.status, 1);
        QVERIFY2(bad.err.contains("theo1 needs an even m"), bad.err.constData());
    }

    void allanCiColumnsAndTermCounts() {
        auto y = gp::test::white_noise(4096, 7);
        std::string text = "time [s],rate [deg/s]\n";
        for (std::size_t i = 0; i < y.size(); ++i)
            text += std::to_string(i * 0.01) + "," + std::to_string(y[i]) + "\n";
        QString in = write("white.csv", text);
        auto run = cli({"allan", in, "--ci"});
        QCOMPARE(run.status, 0);
        QStringList header;
        auto csv = parse_csv(run.out, &header);
        QCOMPARE(header,
                 QStringList({"tau_s", "m", "n", "dev", "dev_lo", "dev_hi", "edf", "alpha"}));
        QVERIFY(csv.size() >= 10);
        for (const auto& row : csv) {
            const int m = row[1].toInt();
            QCOMPARE(row[0].toDouble(), m * 0.01);    // rate from the time column
            QCOMPARE(row[2].toInt(), 4097 - 2 * m);   // oadev terms: N_phase - 2m
            QVERIFY(row[4].toDouble() < row[3].toDouble());
            QVERIFY(row[5].toDouble() > row[3].toDouble());
        }
    }

    void noiseRecoversAngleRandomWalk() {
        gp::test::SyntheticGyro g;
        g.rate_hz = 100;
        g.N = 1e-4;   // rad/sqrt(s)
        auto rate = gp::test::synthesize_rate(g, 200000, 11);
        std::string text = "gyro [rad/s]\n";
        for (double v : rate) {
            char buf[40];
            std::snprintf(buf, sizeof buf, "%.17g\n", v);
            text += buf;
        }
        QString in = write("arw.csv", text);
        for (const char* method : {"fit", "slope"}) {
            auto run = cli({"noise", in, "--rate", "100", "--method", method});
            QCOMPARE(run.status, 0);
            auto j = QJsonDocument::fromJson(run.out).object();
            for (auto key : {"Q_arcsec", "N_deg_per_sqrt_h", "B_deg_per_h",
                             "K_deg_per_h_per_sqrt_h", "R_deg_per_h2"})
                QVERIFY2(j.contains(key), key);
            QCOMPARE(j["method"].toString(), QString(method));
            const double expected = 1e-4 * 180 / M_PI * 60;   // deg/sqrt(h)
            QVERIFY2(std::abs(j["N_deg_per_sqrt_h"].toDouble() / expected - 1) < 0.05,
                     qPrintable(QString::fromUtf8(run.out)));
            // Pure white rate noise: no ramp can be observed.
            QVERIFY2(j["R_deg_per_h2"].isNull(), qPrintable(QString::fromUtf8(run.out)));
        }
    }

    // The noise JSON's additive keys on a sensor-like file (0.01 deg/s LSB, a 20 Hz tone,
    // a 4-tap averaging filter), the user's tau limits, and EMDAV level 0 = noise.
    void noiseJsonCarriesRangesBoundsAndFeatures() {
        const std::size_t n = 120000;
        auto w = gp::test::white_noise(n, 31);
        std::string text = "gyro_z [deg/s]\n";
        double acc = 0;
        std::vector<double> raw(n);
        for (std::size_t i = 0; i < n; ++i)
            raw[i] = 0.2 * w[i] + 0.1 * std::sin(2 * M_PI * 20 * double(i) / 100);
        char buf[40];
        for (std::size_t i = 0; i < n; ++i) {
            acc += raw[i] - (i >= 4 ? raw[i - 4] : 0);
            const double v = 0.01 * std::round(acc / 4 / 0.01) + 0.5;
            std::snprintf(buf, sizeof buf, "%.2f\n", v);
            text += buf;
        }
        const QString in = write("sensor.csv", text);
        auto run = cli({"noise", in, "--rate", "100"});
        QCOMPARE(run.status, 0);
        const auto j = QJsonDocument::fromJson(run.out).object();
        const QString all = QString::fromUtf8(run.out);
        const QStringList keys = {"Q_arcsec", "N_deg_per_sqrt_h", "B_deg_per_h",
                                  "K_deg_per_h_per_sqrt_h", "R_deg_per_h2"};
        QVERIFY2(j["N_deg_per_sqrt_h"].isDouble(), qPrintable(all));
        for (const auto& k : keys) {
            QVERIFY2(j["upper_95"].toObject().contains(k), qPrintable(k));
            // Exactly one of value and bound.
            QVERIFY2(j[k].isNull() != j["upper_95"].toObject()[k].isNull(),
                     qPrintable(k + ": " + all));
            const auto r = j["tau_range_s"].toObject()[k].toArray();
            QCOMPARE(r.size(), 2);
            QVERIFY(r[0].toDouble() > 0 && r[1].toDouble() >= r[0].toDouble());
        }
        QVERIFY(j["B_deg_per_h"].isNull() &&
                j["upper_95"].toObject()["B_deg_per_h"].toDouble() > 0);
        const auto low = j["adev_min"].toObject();
        QVERIFY(low["tau_s"].toDouble() > 0 && low["dev"].toDouble() > 0);
        const auto tones = j["tones"].toArray();
        QCOMPARE(tones.size(), 1);
        QVERIFY(std::abs(tones[0].toObject()["freq_hz"].toDouble() - 20) < 0.2);
        QVERIFY(std::abs(j["lsb"].toDouble() - 0.01) < 1e-9);
        QVERIFY(j["warnings"].toArray().size() >= 2);
        QVERIFY(j["fit_tau_range_s"].toArray()[0].toDouble() > 0.01);   // the filter's start is out

        auto lim = cli({"noise", in, "--rate", "100", "--tau-min", "0.5", "--tau-max", "50"});
        QCOMPARE(lim.status, 0);
        const auto r = QJsonDocument::fromJson(lim.out).object()["fit_tau_range_s"].toArray();
        QVERIFY(r[0].toDouble() >= 0.5 && r[1].toDouble() <= 50);
        QCOMPARE(cli({"noise", in, "--rate", "100", "--tau-min", "5", "--tau-max", "1"}).status, 2);

        // One answer: EMDAV level 0 is the noise command's estimate.
        const QString out = dir.filePath("sensor-emdav");
        QCOMPARE(cli({"emdav", in, "--rate", "100", "--output", out}).status, 0);
        QStringList header;
        const auto rows = parse_csv(read_file(out + "/coefficients.csv"), &header);
        QVERIFY(!rows.empty());
        for (const auto& k : keys) {
            const QString cell = rows[0][header.indexOf(k)];
            if (j[k].isNull())
                QVERIFY2(cell.isEmpty(), qPrintable(k));
            else
                QCOMPARE(cell.toDouble(), j[k].toDouble());
        }
    }

    // psd: freq_hz,psd without the DC bin; white noise integrates to its variance.
    void psdOfWhiteNoise() {
        const auto w = gp::test::white_noise(65536, 41);
        std::string text = "rate\n";
        char buf[40];
        for (double v : w) {
            std::snprintf(buf, sizeof buf, "%.17g\n", v);
            text += buf;
        }
        const QString in = write("white.csv", text);
        auto run = cli({"psd", in, "--rate", "200", "--segment", "1000"});
        QCOMPARE(run.status, 0);
        QStringList header;
        const auto rows = parse_csv(run.out, &header);
        QCOMPARE(header, (QStringList{"freq_hz", "psd"}));
        QCOMPARE(rows.size(), std::size_t(256));   // segment rounded down to 512
        QCOMPARE(rows.front()[0].toDouble(), 200.0 / 512);
        double var = 0;
        for (const auto& r : rows) var += r[1].toDouble() * 200.0 / 512;
        QVERIFY2(std::abs(var - 1) < 0.03, qPrintable(QString::number(var)));
    }

    void emdCsvSumsToInputAndSdZeroSiftsExactly() {
        std::string text;
        std::vector<double> x;
        for (int i = 0; i < 2000; ++i) {
            double t = i / 100.0;
            x.push_back(std::sin(2 * M_PI * t) + 0.3 * std::sin(2 * M_PI * 13 * t) + 0.01 * t);
            char buf[40];
            std::snprintf(buf, sizeof buf, "%.17g\n", x.back());
            text += buf;
        }
        QString in = write("tones.txt", text);
        QString out = dir.filePath("imfs.csv");
        auto run =
            cli({"emd", in, "--rate", "100", "--sd", "0", "--max-sifts", "10", "--output", out});
        QVERIFY2(run.status == 0, run.err.constData());
        QStringList header;
        auto csv = parse_csv(read_file(out), &header);
        QCOMPARE(int(csv.size()), 2000);
        QVERIFY(header.size() >= 3);
        QCOMPARE(header.front(), QString("imf1"));
        QCOMPARE(header.back(), QString("residue"));
        for (std::size_t i = 0; i < csv.size(); ++i) {
            double sum = 0;
            for (const auto& c : csv[i]) sum += c.toDouble();
            QVERIFY(std::abs(sum - x[i]) < 1e-12 * 2);
        }
    }

    // EMD to HDF5 (written while the EMD runs, each IMF from the sift buffer): the same IMFs and
    // residue, bit for bit, as emd() in process with the same rule, and the /emd attributes.
    void emdHdf5MatchesInProcess() {
        const auto x = gp::test::white_noise(30000, 21);
        std::string text;
        for (double v : x) {
            char buf[40];
            std::snprintf(buf, sizeof buf, "%.17g\n", v);
            text += buf;
        }
        QString in = write("noise30k.txt", text);
        for (const char* stop : {"fixed-imf", "fixed"}) {
            QString out = dir.filePath(QString("imfs-%1.h5").arg(stop));
            auto run = cli({"emd", in, "--rate", "100", "--stop", stop, "--output", out});
            QVERIFY2(run.status == 0, run.err.constData());
            gp::EmdSettings s;
            if (std::string(stop) == "fixed") s.rule = gp::StopRule::FixedSifts;
            const auto d = gp::emd(x, s);
            const auto [imfs, residue] = gp::read_hdf5_decomposition(out.toStdString());
            QCOMPARE(imfs.size(), d.imfs.size());
            QVERIFY(imfs == d.imfs);
            QVERIFY(residue == d.residue);
            QCOMPARE(
                gp::read_hdf5_number_attribute(out.toStdString(), "/emd", "imf_count").value_or(-1),
                double(d.imf_count()));
            QCOMPARE(gp::read_hdf5_number_attribute(out.toStdString(), "/emd", "sample_rate_hz")
                         .value_or(-1),
                     100.0);
            QCOMPARE(
                gp::read_hdf5_string_attribute(out.toStdString(), "/emd", "settings").value_or(""),
                d.settings_description);
        }
    }

    // A constant has no extrema: exit 0, one residue column equal to the input, and a note.
    void emdOfConstantSaysThereIsNoImf() {
        std::string text;
        for (int i = 0; i < 500; ++i) text += "2.5\n";
        QString in = write("constant.txt", text);
        QString out = dir.filePath("constant_imfs.csv");
        auto run = cli({"emd", in, "--rate", "100", "--output", out});
        QVERIFY2(run.status == 0, run.err.constData());
        QVERIFY2(run.err.contains("too few extrema"), run.err.constData());
        QStringList header;
        auto csv = parse_csv(read_file(out), &header);
        QCOMPARE(header, QStringList{QStringLiteral("residue")});
        QCOMPARE(int(csv.size()), 500);
        for (const auto& row : csv) QCOMPARE(row.front().toDouble(), 2.5);
    }

    void emdavWritesTheThreeFiles() {
        QString in = QStringLiteral(GYROPRINT_TEST_DATA "/../../resources/demo/fog_demo.csv");
        QString out = dir.filePath("emdav");
        auto run = cli({"emdav", in, "--output", out});
        QVERIFY2(run.status == 0, run.err.constData());
        QStringList header;
        auto av = parse_csv(read_file(out + "/av.csv"), &header);
        QCOMPARE(header, QStringList({"level", "tau_s", "m", "n", "avar", "adev"}));
        QVERIFY(!av.empty());
        for (const auto& row : av)
            QVERIFY(std::abs(row[4].toDouble() - row[5].toDouble() * row[5].toDouble()) <=
                    1e-12 * row[4].toDouble());
        auto coeffs = parse_csv(read_file(out + "/coefficients.csv"), &header);
        QCOMPARE(header, QStringList({"level", "mean_freq_hz", "Q_arcsec", "N_deg_per_sqrt_h",
                                      "B_deg_per_h", "K_deg_per_h_per_sqrt_h", "R_deg_per_h2"}));
        QVERIFY(coeffs.size() >= 8);   // level 0 plus about log2(60000) IMFs
        for (std::size_t k = 0; k < coeffs.size(); ++k) QCOMPARE(coeffs[k][0].toInt(), int(k));
        // Mean frequencies fall with level, except in the last two levels of the default rule: of
        // 600 s of data they hold only ~5 oscillations each (the rule gives ~log2 N levels).
        for (std::size_t k = 2; k + 2 < coeffs.size(); ++k)
            QVERIFY2(coeffs[k][1].toDouble() < coeffs[k - 1][1].toDouble(),
                     qPrintable(QString("level %1").arg(k)));
        auto summary = QJsonDocument::fromJson(read_file(out + "/summary.json")).object();
        QVERIFY(summary.contains("recommended_level"));
        QCOMPARE(summary["levels"].toArray().size(), int(coeffs.size()));
        // SD + IMF condition (fewer, wider levels): the mean frequency falls at every level.
        const QString out2 = dir.filePath("emdav-sd-imf");
        run = cli({"emdav", in, "--stop", "sd-imf", "--output", out2});
        QVERIFY2(run.status == 0, run.err.constData());
        coeffs = parse_csv(read_file(out2 + "/coefficients.csv"), &header);
        QVERIFY(coeffs.size() >= 8);
        for (std::size_t k = 2; k < coeffs.size(); ++k)
            QVERIFY(coeffs[k][1].toDouble() < coeffs[k - 1][1].toDouble());
    }

    void noiseFormatsCoverEveryAxis() {
        // Three axes with different ARW: csv gives one row each, kalibr takes the largest.
        const double n_axis[3] = {1e-4, 2e-4, 4e-4};
        std::vector<std::vector<double>> axes;
        for (int a = 0; a < 3; ++a) {
            gp::test::SyntheticGyro g;
            g.rate_hz = 100;
            g.N = n_axis[a];
            axes.push_back(gp::test::synthesize_rate(g, 100000, 20 + a));
        }
        std::string text =
            "#timestamp [ns],w_RS_S_x [rad s^-1],w_RS_S_y [rad s^-1],w_RS_S_z [rad s^-1]\n";
        for (std::size_t i = 0; i < axes[0].size(); ++i) {
            char buf[160];
            std::snprintf(buf, sizeof buf, "%llu,%.17g,%.17g,%.17g\n",
                          1403636579758555392ull + i * 10000000ull, axes[0][i], axes[1][i],
                          axes[2][i]);
            text += buf;
        }
        QString in = write("euroc.csv", text);
        auto csv = cli({"noise", in, "--format", "csv"});
        QVERIFY2(csv.status == 0, csv.err.constData());
        QStringList header;
        auto rows = parse_csv(csv.out, &header);
        QCOMPARE(header.front(), QString("axis"));
        QCOMPARE(int(rows.size()), 3);
        for (int a = 0; a < 3; ++a) {
            QCOMPARE(rows[a][0], QString("w_RS_S_%1").arg(QChar('x' + a)));
            const double expected = n_axis[a] * 180 / M_PI * 60;
            QVERIFY(std::abs(rows[a][2].toDouble() / expected - 1) < 0.05);
        }
        auto kalibr = cli({"noise", in, "--format", "kalibr"});
        QCOMPARE(kalibr.status, 0);
        const QString yaml = QString::fromUtf8(kalibr.out);
        QRegularExpression density("^gyroscope_noise_density: ([^ ]+)",
                                   QRegularExpression::MultilineOption);
        auto m = density.match(yaml);
        QVERIFY2(m.hasMatch(), qPrintable(yaml));
        QVERIFY(std::abs(m.captured(1).toDouble() / 4e-4 - 1) <
                0.05);   // rad/s/sqrt(Hz), largest axis
        QVERIFY(yaml.contains(
            QRegularExpression("^update_rate: 100", QRegularExpression::MultilineOption)));
        QVERIFY(yaml.contains(
            QRegularExpression("^gyroscope_random_walk: ", QRegularExpression::MultilineOption)));
    }

    void batchSummarisesAFolder() {
        QDir(dir.path()).mkpath("bench");
        const QString bench = dir.filePath("bench");
        for (int k = 0; k < 3; ++k) {
            gp::test::SyntheticGyro g;
            g.rate_hz = 50;
            g.N = 1e-4 * (k + 1);
            auto x = gp::test::synthesize_rate(g, 20000, 40 + k);
            std::string text = "rate [rad/s]\n";
            for (double v : x) text += std::to_string(v) + "\n";
            std::ofstream((bench + QString("/gyro%1.csv").arg(k)).toStdString()) << text;
        }
        std::ofstream((bench + "/broken.csv").toStdString()) << "rate\n1\nfoo\n";
        const QString out = dir.filePath("batch-out");
        auto run = cli({"batch", bench, "--output", out, "--rate", "50"});
        QVERIFY2(run.status == 0, run.err.constData());
        QStringList header;
        auto rows = parse_csv(read_file(out + "/summary.csv"), &header);
        QCOMPARE(header.at(0), QString("file"));
        QCOMPARE(int(rows.size()), 4);
        int ok = 0;
        for (const auto& r : rows) {
            const int status = header.indexOf("status");
            if (r[status] == "ok")
                ++ok;
            else
                QVERIFY(QStringList(r.begin(), r.end()).join(",").contains("broken.csv:3"));
        }
        QCOMPARE(ok, 3);
        QVERIFY(QFile::exists(out + "/gyro0.csv.rate.gyroprint.h5"));
    }

    // A text file without a time column says its rate or gets one; there is no 1 Hz default
    // (a 100 Hz file read at 1 Hz gave taus 100 times too long and N 10 times too small).
    void noTimeColumnNeedsARate() {
        std::string text = "gyro_x\n";
        for (double v : gp::test::white_noise(400, 3)) text += std::to_string(v) + "\n";
        const QString in = write("no_rate.csv", text);
        const QString want =
            "no_rate.csv: the file has no time column and states no sample rate; give --rate HZ or "
            "--tau0 S, or add a time column, or a comment line such as \"# sample_rate: 100 Hz\" "
            "before the data";
        for (const QString& cmd : QStringList{"allan", "noise", "emd", "emdav"}) {
            QStringList args{cmd, in};
            if (cmd == "emd") args << "--output" << dir.filePath("nr.csv");
            if (cmd == "emdav") args << "--output" << dir.filePath("nr-emdav");
            const auto run = cli(args);
            QVERIFY2(run.status == 1, qPrintable(cmd + ": " + run.err));
            QVERIFY2(QString::fromUtf8(run.err).contains(want), qPrintable(cmd + ": " + run.err));
            args << "--rate"
                 << "100";
            const auto ok = cli(args);
            QVERIFY2(ok.status == 0, qPrintable(cmd + ": " + ok.err));
        }
        QDir(dir.path()).mkpath("norate-bench");
        QFile::copy(in, dir.filePath("norate-bench/no_rate.csv"));
        const auto batch =
            cli({"batch", dir.filePath("norate-bench"), "--output", dir.filePath("norate-out")});
        QCOMPARE(batch.status, 1);
        QVERIFY2(read_file(dir.filePath("norate-out/summary.csv"))
                     .contains("give --rate HZ or --tau0 S"),
                 read_file(dir.filePath("norate-out/summary.csv")).constData());
    }

    // The rate stated in the file's comments is used and said; accelerometer columns are not
    // gyro axes; --column takes a list where a command analyses several axes.
    void rateFromCommentsAndAccelerometerColumns() {
        const QString in = write("adis.csv", adis_like(20000, 0.5));
        auto allan = cli({"allan", in, "--taus", "1,2"});
        QVERIFY2(allan.status == 0, allan.err.constData());
        QStringList header;
        auto rows = parse_csv(allan.out, &header);
        QCOMPARE(rows.at(0).at(0).toDouble(), 0.01);   // 100 Hz, from the comment
        QVERIFY2(allan.err.contains("warning: " + in.toUtf8() +
                                    ": no time column: the sample rate 100 Hz is taken "
                                    "from the comments (line 1: \"100 Hz\")"),
                 allan.err.constData());
        for (const QStringList& extra : {QStringList{}, QStringList{"--units", "deg/s"}}) {
            auto csv = cli(QStringList{"noise", in, "--format", "csv"} + extra);
            QVERIFY2(csv.status == 0, csv.err.constData());
            rows = parse_csv(csv.out, &header);
            QCOMPARE(int(rows.size()), 3);
            for (int a = 0; a < 3; ++a)
                QCOMPARE(rows[a][0], QString("Gyro_%1").arg(QChar('X' + a)));
            QVERIFY2(csv.err.contains("skipped column 4 (\"Accel_X\"): an accelerometer column (by "
                                      "its name), not a gyro axis"),
                     csv.err.constData());
        }
        // Kalibr: the noisiest gyro axis (Gyro_Z, 1.2 x Gyro_X), never an accelerometer (10 x).
        auto kalibr = cli({"noise", in, "--format", "kalibr"});
        QVERIFY2(kalibr.status == 0, kalibr.err.constData());
        const QString yaml = QString::fromUtf8(kalibr.out);
        QVERIFY2(yaml.contains("# gyroscope_noise_density is the value of Gyro_Z (the largest of "
                               "Gyro_X, Gyro_Y, Gyro_Z)"),
                 qPrintable(yaml));
        QVERIFY(yaml.contains("update_rate: 100 "));
        QVERIFY(yaml.contains(
            "update_rate as stated in the comments of the recording (line 1: \"100 Hz\")"));
        QVERIFY(!yaml.contains("Accel"));
        // White noise of sigma deg/s at 100 Hz: N = sigma / sqrt(100) deg/sqrt(s), in rad.
        QRegularExpression density("^gyroscope_noise_density: ([^ ]+)",
                                   QRegularExpression::MultilineOption);
        const double n = density.match(yaml).captured(1).toDouble();
        const double want = 0.5 * 1.2 / 10 * M_PI / 180;
        QVERIFY2(std::abs(n / want - 1) < 0.1, qPrintable(QString::number(n)));
        // --column lists: by name or index, in the given order; an accelerometer only if chosen.
        for (const QString& list :
             {QString("Gyro_X,Gyro_Z"), QString("1,3"), QString(" Gyro_X , 3 ")}) {
            auto two = cli({"noise", in, "--format", "csv", "--column", list});
            QVERIFY2(two.status == 0, two.err.constData());
            rows = parse_csv(two.out, &header);
            QCOMPARE(int(rows.size()), 2);
            QCOMPARE(rows[0][0], QString("Gyro_X"));
            QCOMPARE(rows[1][0], QString("Gyro_Z"));
        }
        auto chosen = cli({"noise", in, "--format", "kalibr", "--column", "Gyro_X,Accel_X"});
        QVERIFY2(chosen.status == 0, chosen.err.constData());
        QVERIFY(
            chosen.out.contains("#   Accel_X: skipped, an accelerometer axis (not a gyroscope)"));
        QVERIFY(chosen.err.contains("column 4 (\"Accel_X\") looks like an accelerometer column"));
        // One-column commands: a list is a usage error naming the command.
        for (const QString& cmd : QStringList{"allan", "noise", "emd", "emdav"}) {
            QStringList args{cmd, in, "--column", "Gyro_X,Gyro_Z"};
            if (cmd == "emd" || cmd == "emdav") args << "--output" << dir.filePath("list-out.csv");
            auto run = cli(args);
            QCOMPARE(run.status, 2);
            const QString name = cmd == "noise" ? QString("noise --format json") : cmd;
            QVERIFY2(run.err.contains(
                         ("error: --column Gyro_X,Gyro_Z: " + name + " analyses one column, got 2")
                             .toUtf8()),
                     run.err.constData());
        }
        auto empty = cli({"noise", in, "--format", "csv", "--column", "1,,3"});
        QCOMPARE(empty.status, 2);
        QVERIFY(empty.err.contains("an empty name in the list"));
        // batch: every gyro axis by default, or the --column list.
        QDir(dir.path()).mkpath("adis-bench");
        QVERIFY(QFile::copy(in, dir.filePath("adis-bench/adis.csv")));
        for (const QString& list : {QString(), QString("Gyro_X,Gyro_Z")}) {
            QStringList args{"batch",
                             dir.filePath("adis-bench"),
                             "--output",
                             dir.filePath("adis-out"),
                             "--no-results",
                             "--max-imfs",
                             "2"};
            if (!list.isEmpty()) args << "--column" << list;
            auto run = cli(args);
            QVERIFY2(run.status == 0, run.err.constData());
            rows = parse_csv(read_file(dir.filePath("adis-out/summary.csv")), &header);
            QStringList axes;
            for (const auto& r : rows) axes << r[1];
            QCOMPARE(axes.join(','), list.isEmpty() ? QString("Gyro_X,Gyro_Y,Gyro_Z") : list);
            for (const auto& r : rows) QCOMPARE(r[2].toDouble(), 100.0);
        }
    }

    // --tau0 and --rate that look like each other: a warning from one sample every 10 s on,
    // an error (usage, suggesting the other option) outside 1e-3 Hz .. 1e7 Hz.
    void implausibleRateOptions() {
        std::string text = "gyro_x\n";
        for (double v : gp::test::white_noise(64, 9)) text += std::to_string(v) + "\n";
        const QString in = write("slow.csv", text);
        struct Case {
            QStringList args;
            int status;
            QString err;
        };
        const Case cases[] = {
            {{"--tau0", "1"}, 0, ""},
            {{"--tau0", "5"}, 0, ""},
            {{"--rate", "0.5"}, 0, ""},
            {{"--tau0", "100"},
             0,
             "warning: --tau0 100 s means one sample every 100 s (0.01 Hz); if 100 is the sample "
             "rate in Hz, give --rate 100\n"},
            {{"--rate", "0.01"},
             0,
             "warning: --rate 0.01 Hz means one sample every 100 s; if 0.01 s is the sample "
             "interval, give --tau0 0.01 (= --rate 100)\n"},
            {{"--tau0", "2000"},
             2,
             "error: --tau0 2000: one sample every 33.3 min (0.0005 Hz) is outside 0.001 Hz to "
             "1e+07 Hz, implausible for a gyro recording; if 2000 is the sample rate in Hz, give "
             "--rate 2000\n"},
            {{"--rate", "0.0005"},
             2,
             "error: --rate 0.0005: one sample every 33.3 min is outside 0.001 Hz to 1e+07 Hz, "
             "implausible for a gyro recording; if 0.0005 s is the sample interval, give --tau0 "
             "0.0005 (= --rate 2000)\n"},
            {{"--rate", "2e7"}, 2, "error: --rate 2e+07 Hz is outside 0.001 Hz to 1e+07 Hz"},
            {{"--tau0", "1e-8"}, 2, "error: --tau0 1e-08 s (1e+08 Hz) is outside"},
        };
        for (const auto& c : cases) {
            const auto run = cli(QStringList{"allan", in} + c.args);
            QVERIFY2(run.status == c.status, qPrintable(c.args.join(' ') + ": " + run.err));
            if (c.err.isEmpty())
                QVERIFY2(run.err.isEmpty(), qPrintable(c.args.join(' ') + ": " + run.err));
            else
                QVERIFY2(QString::fromUtf8(run.err).startsWith(c.err),
                         qPrintable(c.args.join(' ') + ": " + run.err));
        }
        // batch checks once, before any file.
        QDir(dir.path()).mkpath("slow-bench");
        QVERIFY(QFile::copy(in, dir.filePath("slow-bench/slow.csv")));
        auto batch = cli({"batch", dir.filePath("slow-bench"), "--output", dir.filePath("slow-out"),
                          "--tau0", "2000"});
        QCOMPARE(batch.status, 2);
        QVERIFY(batch.err.contains("give --rate 2000"));
        QVERIFY(!QFile::exists(dir.filePath("slow-out/summary.csv")));
        // An explicit rate that disagrees with the time column is said.
        const QString timed = write("timed.csv", "time [s],gyro_x\n0,1\n0.01,2\n0.02,3\n0.03,1\n");
        auto over = cli({"allan", timed, "--rate", "200"});
        QCOMPARE(over.status, 0);
        QVERIFY2(over.err.contains("warning: " + timed.toUtf8() +
                                   ": --rate 200 Hz overrides the time column, which gives 100 Hz"),
                 over.err.constData());
        QVERIFY(cli({"allan", timed, "--rate", "100"}).err.isEmpty());
    }

    // A time column without a unit whose interval is 1 or more: which unit? An error with the
    // fix, never a silent 1000x; --time-unit answers it.
    void unitlessTimeColumnNeedsTheUnit() {
        std::string text = "time,gyro_x\n";
        const auto y = gp::test::white_noise(200, 5);
        for (std::size_t i = 0; i < y.size(); ++i)
            text += std::to_string(i * 10) + "," + std::to_string(y[i]) + "\n";
        const QString in = write("t_ms.csv", text);
        auto run = cli({"allan", in});
        QCOMPARE(run.status, 1);
        QVERIFY2(
            run.err.startsWith(
                ("error: " + in +
                 ":1: the time column 1 (\"time\") has no unit and a median interval "
                 "of 10, which fits more than one unit: in seconds that is 0.1 Hz, in milliseconds "
                 "100 Hz; give --time-unit ms or --time-unit s, or write the unit in the header, "
                 "e.g. "
                 "\"time [ms]\" or \"time [s]\"\n")
                    .toUtf8()),
            run.err.constData());
        run = cli({"allan", in, "--time-unit", "ms", "--taus", "1"});
        QVERIFY2(run.status == 0, run.err.constData());
        QStringList header;
        QCOMPARE(parse_csv(run.out, &header).at(0).at(0).toDouble(), 0.01);
        run = cli({"allan", in, "--time-unit", "s", "--taus", "1"});
        QVERIFY2(run.status == 0, run.err.constData());
        QCOMPARE(parse_csv(run.out, &header).at(0).at(0).toDouble(), 10.0);
        QCOMPARE(cli({"allan", in, "--time-unit", "fortnights"}).status, 2);
    }

    void versionNamesVersionCommitAndLibraries() {
        auto run = cli({"--version"});
        QCOMPARE(run.status, 0);
        const QStringList lines = QString::fromUtf8(run.out).split('\n', Qt::SkipEmptyParts);
        QVERIFY2(lines.size() == 9, run.out.constData());   // header + 8 libraries
        QRegularExpression head(QString("^gyroprint-cli %1 \\(commit ([0-9a-f]{7,40}|unknown)\\)$")
                                    .arg(QRegularExpression::escape(
                                        QString::fromStdString(std::string(gp::version())))));
        QVERIFY2(head.match(lines[0]).hasMatch(), qPrintable(lines[0]));
        QVERIFY(QRegularExpression("^\\d+\\.\\d+\\.\\d+$")
                    .match(QString::fromUtf8(gp::version().data(), int(gp::version().size())))
                    .hasMatch());
        // Debian 12 ships these; a newer distribution may raise the minor versions, not the family.
        const std::pair<const char*, const char*> plausible[] = {
            {"Eigen", "^3\\.\\d+\\.\\d+$"},  {"HDF5", "^1\\.1\\d\\.\\d+$"},
            {"oneTBB", "^20\\d\\d\\.\\d+"},  {"nlohmann_json", "^3\\.\\d+\\.\\d+$"},
            {"SQLite", "^3\\.\\d+\\.\\d+$"}, {"zstd", "^1\\.\\d+\\.\\d+$"},
            {"lz4", "^1\\.\\d+\\.\\d+$"},    {"compiler", "^(GCC|Clang) \\d+\\.\\d+\\.\\d+$"}};
        const auto libs = gp::core_library_versions();
        QCOMPARE(int(libs.size()), 8);
        for (int i = 0; i < 8; ++i) {
            const QString name = plausible[i].first;
            QCOMPARE(QString::fromStdString(libs[i].name), name);
            const QString line = lines[i + 1];
            QVERIFY2(line.startsWith(name + " "), qPrintable(line));
            const QString ver = line.mid(name.size() + 1);
            QVERIFY2(QRegularExpression(plausible[i].second).match(ver).hasMatch(),
                     qPrintable(line));
            QCOMPARE(ver, QString::fromStdString(
                              libs[i].version));   // the CLI prints what the core reports
        }
    }

    void errorsHaveTheDocumentedStatus() {
        auto missing = cli({"allan", dir.filePath("nope.csv")});
        QCOMPARE(missing.status, 1);
        QVERIFY(missing.err.contains("nope.csv"));
        QString bad = write("bad.csv", "rate\n1\n2\nabc\n4\n");
        auto badData = cli({"allan", bad});
        QCOMPARE(badData.status, 1);
        QVERIFY2(badData.err.contains("bad.csv:4"), badData.err.constData());
        auto usage = cli({"allan", bad, "--estimator", "bogus"});
        QCOMPARE(usage.status, 2);
        auto noCommand = cli({});
        QCOMPARE(noCommand.status, 2);
        auto badUnits = cli({"noise", bad, "--units", "furlongs"});
        QCOMPARE(badUnits.status, 2);
        auto help = cli({"emdav", "--help"});
        QCOMPARE(help.status, 0);
        QVERIFY(help.out.contains("--max-sifts"));
    }
};

QTEST_APPLESS_MAIN(TestCli)
#include "tst_cli.moc"
