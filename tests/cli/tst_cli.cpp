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

} // namespace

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
        struct Row { const char* est; int m; double dev; };
        const Row rows[] = {{"adev", 1, 2.922319e-01}, {"oadev", 10, 9.159953e-02},
                            {"mdev", 100, 2.170921e-02}, {"totdev", 1, 2.922319e-01}};
        for (const auto& r : rows) {
            auto run = cli({"allan", in, "--rate", "1", "--estimator", r.est, "--taus", QString::number(r.m)});
            QCOMPARE(run.status, 0);
            QStringList header;
            auto csv = parse_csv(run.out, &header);
            QCOMPARE(header, QStringList({"tau_s", "m", "n", "dev"}));
            QCOMPARE(int(csv.size()), 1);
            QCOMPARE(csv[0][1].toInt(), r.m);
            const double dev = csv[0][3].toDouble();
            QVERIFY2(std::abs(dev / r.dev - 1) < 1e-6, qPrintable(QString("%1 m=%2: %3").arg(r.est).arg(r.m).arg(dev)));
        }
    }

    void allanCiColumnsAndTermCounts() {
        auto y = gp::test::white_noise(4096, 7);
        std::string text = "time [s],rate [deg/s]\n";
        for (std::size_t i = 0; i < y.size(); ++i) text += std::to_string(i * 0.01) + "," + std::to_string(y[i]) + "\n";
        QString in = write("white.csv", text);
        auto run = cli({"allan", in, "--ci"});
        QCOMPARE(run.status, 0);
        QStringList header;
        auto csv = parse_csv(run.out, &header);
        QCOMPARE(header, QStringList({"tau_s", "m", "n", "dev", "dev_lo", "dev_hi", "edf", "alpha"}));
        QVERIFY(csv.size() >= 10);
        for (const auto& row : csv) {
            const int m = row[1].toInt();
            QCOMPARE(row[0].toDouble(), m * 0.01);               // rate from the time column
            QCOMPARE(row[2].toInt(), 4097 - 2 * m);              // oadev terms: N_phase - 2m
            QVERIFY(row[4].toDouble() < row[3].toDouble());
            QVERIFY(row[5].toDouble() > row[3].toDouble());
        }
    }

    void noiseRecoversAngleRandomWalk() {
        gp::test::SyntheticGyro g;
        g.rate_hz = 100;
        g.N = 1e-4;  // rad/sqrt(s)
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
            for (auto key : {"Q_arcsec", "N_deg_per_sqrt_h", "B_deg_per_h", "K_deg_per_h_per_sqrt_h", "R_deg_per_h2"})
                QVERIFY2(j.contains(key), key);
            QCOMPARE(j["method"].toString(), QString(method));
            const double expected = 1e-4 * 180 / M_PI * 60;  // deg/sqrt(h)
            QVERIFY2(std::abs(j["N_deg_per_sqrt_h"].toDouble() / expected - 1) < 0.05,
                     qPrintable(QString::fromUtf8(run.out)));
            // Pure white rate noise: no ramp can be observed.
            QVERIFY2(j["R_deg_per_h2"].isNull(), qPrintable(QString::fromUtf8(run.out)));
        }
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
        auto run = cli({"emd", in, "--rate", "100", "--sd", "0", "--max-sifts", "10", "--output", out});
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
        for (const auto& row : av) QVERIFY(std::abs(row[4].toDouble() - row[5].toDouble() * row[5].toDouble()) <= 1e-12 * row[4].toDouble());
        auto coeffs = parse_csv(read_file(out + "/coefficients.csv"), &header);
        QCOMPARE(header, QStringList({"level", "mean_freq_hz", "Q_arcsec", "N_deg_per_sqrt_h", "B_deg_per_h",
                                      "K_deg_per_h_per_sqrt_h", "R_deg_per_h2"}));
        QVERIFY(coeffs.size() >= 8);  // level 0 plus about log2(60000) IMFs
        for (std::size_t k = 0; k < coeffs.size(); ++k) QCOMPARE(coeffs[k][0].toInt(), int(k));
        // Mean frequencies fall with level.
        for (std::size_t k = 2; k < coeffs.size(); ++k) QVERIFY(coeffs[k][1].toDouble() < coeffs[k - 1][1].toDouble());
        auto summary = QJsonDocument::fromJson(read_file(out + "/summary.json")).object();
        QVERIFY(summary.contains("recommended_level"));
        QCOMPARE(summary["levels"].toArray().size(), int(coeffs.size()));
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
        std::string text = "#timestamp [ns],w_RS_S_x [rad s^-1],w_RS_S_y [rad s^-1],w_RS_S_z [rad s^-1]\n";
        for (std::size_t i = 0; i < axes[0].size(); ++i) {
            char buf[160];
            std::snprintf(buf, sizeof buf, "%llu,%.17g,%.17g,%.17g\n", 1403636579758555392ull + i * 10000000ull,
                          axes[0][i], axes[1][i], axes[2][i]);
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
        QRegularExpression density("^gyroscope_noise_density: ([^ ]+)", QRegularExpression::MultilineOption);
        auto m = density.match(yaml);
        QVERIFY2(m.hasMatch(), qPrintable(yaml));
        QVERIFY(std::abs(m.captured(1).toDouble() / 4e-4 - 1) < 0.05);  // rad/s/sqrt(Hz), largest axis
        QVERIFY(yaml.contains(QRegularExpression("^update_rate: 100", QRegularExpression::MultilineOption)));
        QVERIFY(yaml.contains(QRegularExpression("^gyroscope_random_walk: ", QRegularExpression::MultilineOption)));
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
            if (r[status] == "ok") ++ok;
            else QVERIFY(QStringList(r.begin(), r.end()).join(",").contains("broken.csv:3"));
        }
        QCOMPARE(ok, 3);
        QVERIFY(QFile::exists(out + "/gyro0.csv.rate.gyroprint.h5"));
    }

    void versionNamesVersionCommitAndLibraries() {
        auto run = cli({"--version"});
        QCOMPARE(run.status, 0);
        const QStringList lines = QString::fromUtf8(run.out).split('\n', Qt::SkipEmptyParts);
        QVERIFY2(lines.size() == 9, run.out.constData());  // header + 8 libraries
        QRegularExpression head(QString("^gyroprint-cli %1 \\(commit ([0-9a-f]{7,40}|unknown)\\)$")
                                    .arg(QRegularExpression::escape(QString::fromStdString(std::string(gp::version())))));
        QVERIFY2(head.match(lines[0]).hasMatch(), qPrintable(lines[0]));
        QVERIFY(QRegularExpression("^\\d+\\.\\d+\\.\\d+$").match(QString::fromUtf8(gp::version().data(), int(gp::version().size()))).hasMatch());
        // Debian 12 ships these; a newer distribution may raise the minor versions, not the family.
        const std::pair<const char*, const char*> plausible[] = {
            {"Eigen", "^3\\.\\d+\\.\\d+$"},        {"HDF5", "^1\\.1\\d\\.\\d+$"},
            {"oneTBB", "^20\\d\\d\\.\\d+"},          {"nlohmann_json", "^3\\.\\d+\\.\\d+$"},
            {"SQLite", "^3\\.\\d+\\.\\d+$"},         {"zstd", "^1\\.\\d+\\.\\d+$"},
            {"lz4", "^1\\.\\d+\\.\\d+$"},            {"compiler", "^(GCC|Clang) \\d+\\.\\d+\\.\\d+$"}};
        const auto libs = gp::core_library_versions();
        QCOMPARE(int(libs.size()), 8);
        for (int i = 0; i < 8; ++i) {
            const QString name = plausible[i].first;
            QCOMPARE(QString::fromStdString(libs[i].name), name);
            const QString line = lines[i + 1];
            QVERIFY2(line.startsWith(name + " "), qPrintable(line));
            const QString ver = line.mid(name.size() + 1);
            QVERIFY2(QRegularExpression(plausible[i].second).match(ver).hasMatch(), qPrintable(line));
            QCOMPARE(ver, QString::fromStdString(libs[i].version));  // the CLI prints what the core reports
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
