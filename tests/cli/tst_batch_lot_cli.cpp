// gyroprint-cli batch for labs: a lot of units against a --spec (pass/fail columns, exit 3)
// and the fan-out of --shard K/N + --merge, which must equal one unsharded run byte for byte.
#include <QDir>
#include <QFile>
#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

#include <fstream>

#include "cli_process.hpp"
#include "gyroprint/io/emdav_results_file.hpp"
#include "synthetic.hpp"

namespace {

using Run = gp::test::CliRun;
Run cli(const QStringList& args) { return gp::test::run_cli(args); }

QByteArray slurp(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll()
                                       : QByteArray("<missing " + path.toUtf8() + ">");
}

// White rate noise of angle random walk N [rad/sqrt(s)] at 50 Hz, one rad/s column.
void write_unit(const QString& path, double N, std::uint64_t seed, std::size_t n = 20000) {
    gp::test::SyntheticGyro g;
    g.rate_hz = 50;
    g.N = N;
    std::string text = "rate [rad/s]\n";
    for (double v : gp::test::synthesize_rate(g, n, seed)) text += std::to_string(v) + "\n";
    std::ofstream(path.toStdString()) << text;
}

QStringList rows(const QByteArray& csv) {
    return QString::fromUtf8(csv).split('\n', Qt::SkipEmptyParts);
}

// Every file of the folder with its bytes.
QMap<QString, QByteArray> folder(const QString& dir) {
    QMap<QString, QByteArray> files;
    for (const auto& name : QDir(dir).entryList(QDir::Files)) files[name] = slurp(dir + "/" + name);
    return files;
}

// A results file's content: provenance (source, label, channel, the settings JSON) and every
// level's curve and coefficients. Its elapsed time and HDF5's object times differ from run to run.
QString results_content(const QString& path) {
    const gp::SavedResults r = gp::read_emdav_results(path.toStdString());
    QString s = QString::fromStdString(r.provenance.source + "|" + r.provenance.label + "|" +
                                       r.provenance.channel + "|" + r.provenance.settings_json +
                                       "|" + r.result.recommendation_criterion);
    s += QString("|%1|%2|%3")
             .arg(r.result.recommended_level)
             .arg(r.result.levels.size())
             .arg(r.result.taus.size());
    for (std::size_t l = 0; l < r.result.levels.size(); ++l)
        for (std::size_t t = 0; t < r.result.taus.size(); ++t)
            s += "," + QString::number(r.result.avar(l, t), 'g', 17);
    return s;
}

}   // namespace

class TestBatchLotCli : public QObject {
    Q_OBJECT
    QTemporaryDir dir;

    QString write_spec(const QString& name, const QByteArray& json) {
        const QString path = dir.filePath(name);
        QFile f(path);
        f.open(QIODevice::WriteOnly);
        f.write(json);
        return path;
    }

private slots:
    void initTestCase() {
        QVERIFY(dir.isValid());
        // A lot of five units, N = 0.34 deg/sqrt(h) except unit3 at 1.03.
        QDir(dir.path()).mkpath("lot");
        for (int k = 0; k < 5; ++k)
            write_unit(dir.filePath(QString("lot/unit%1.csv").arg(k)), k == 3 ? 3e-4 : 1e-4, 70 + k,
                       12000);
    }

    void specFailsExactlyTheOutOfSpecUnit() {
        const QString spec = write_spec(
            "spec.json", R"({"N_deg_per_sqrt_h": {"max": 0.5}, "B_deg_per_h": {"max": 20}})");
        const QString out = dir.filePath("lot-out");
        const auto run = cli({"batch", dir.filePath("lot"), "--spec", spec, "--output", out,
                              "--rate", "50", "--no-results"});
        QVERIFY2(run.status == 3, run.err.constData());
        const auto lines = rows(slurp(out + "/summary.csv"));
        QVERIFY(lines.first().endsWith(",results_file,pass,failed_terms"));
        QCOMPARE(lines.size(), 6);
        for (int k = 0; k < 5; ++k) {
            const QString& r = lines[k + 1];
            QVERIFY2(r.contains(QString("unit%1.csv").arg(k)), qPrintable(r));
            if (k == 3) {
                QVERIFY2(r.endsWith(",false,N_deg_per_sqrt_h"), qPrintable(r));
                QVERIFY2(r.contains("N_deg_per_sqrt_h 1.0") && r.contains("> max 0.5"),
                         qPrintable(r));
            } else {
                // B is not observable in white noise: its upper bound (about 12) passes the max.
                QVERIFY2(r.endsWith(",ok,,,true,"), qPrintable(r));
            }
        }
        QVERIFY2(run.err.contains("1 of 5 recordings fail the spec"), run.err.constData());
    }

    void specAllPassExitsZero() {
        const QString spec =
            write_spec("loose.json", R"({"N_deg_per_sqrt_h": {"min": 0.1, "max": 2},
            "axes": {"rate": {"N_deg_per_sqrt_h": {"max": 1.5}}}})");
        const auto run = cli({"batch", dir.filePath("lot"), "--spec", spec, "--output",
                              dir.filePath("loose-out"), "--rate", "50", "--no-results"});
        QVERIFY2(run.status == 0, run.err.constData());
        for (const auto& r : rows(slurp(dir.filePath("loose-out/summary.csv"))).mid(1))
            QVERIFY2(r.endsWith(",true,"), qPrintable(r));
        // The axis limit replaces the global one for that axis: 1.03 > 0.9 fails unit3 only.
        const QString tight = write_spec(
            "axis.json",
            R"({"N_deg_per_sqrt_h": {"max": 2}, "axes": {"rate": {"N_deg_per_sqrt_h": {"max": 0.9}}}})");
        const auto axis = cli({"batch", dir.filePath("lot"), "--spec", tight, "--output",
                               dir.filePath("axis-out"), "--rate", "50", "--no-results"});
        QCOMPARE(axis.status, 3);
        QCOMPARE(QString::fromUtf8(slurp(dir.filePath("axis-out/summary.csv"))).count(",false,"),
                 1);
    }

    // Not observable: a min can never be shown, so it fails with a reason.
    void unobservableTermAgainstMinFails() {
        const QString spec =
            write_spec("min.json", R"({"K_deg_per_h_per_sqrt_h": {"min": 0.001}})");
        const auto run = cli({"batch", dir.filePath("lot"), "--spec", spec, "--output",
                              dir.filePath("min-out"), "--rate", "50", "--no-results"});
        QCOMPARE(run.status, 3);
        const auto lines = rows(slurp(dir.filePath("min-out/summary.csv")));
        QVERIFY2(lines[1].contains("not observable") &&
                     lines[1].endsWith(",false,K_deg_per_h_per_sqrt_h"),
                 qPrintable(lines[1]));
    }

    void badSpecNamesFileAndKey() {
        const struct {
            const char* json;
            const char* want;
        } cases[] = {
            {R"({"N_deg_per_h": {"max": 1}})", "unknown key \"N_deg_per_h\""},
            {R"({"N_deg_per_sqrt_h": {"max": "1"}})",
             "key \"N_deg_per_sqrt_h.max\": expected a finite number"},
            {R"({"N_deg_per_sqrt_h": {"maximum": 1}})", "unknown key \"N_deg_per_sqrt_h.maximum\""},
            {R"({"B_deg_per_h": {"min": 5, "max": 1}})",
             "key \"B_deg_per_h\": min 5 is larger than max 1"},
            {R"({"axes": {"Gyro_Z": {"Q": {"max": 1}}}})", "unknown key \"axes.Gyro_Z.Q\""},
            {R"({"N_deg_per_sqrt_h": )", "not valid JSON"},
            {R"({})", "no limits"},
        };
        int i = 0;
        for (const auto& c : cases) {
            const QString spec = write_spec(QString("bad%1.json").arg(i++), c.json);
            const auto run = cli({"batch", dir.filePath("lot"), "--spec", spec, "--output",
                                  dir.filePath("bad-out"), "--rate", "50"});
            QVERIFY2(run.status == 1, qPrintable(QString(c.json) + ": " + run.err));
            QVERIFY2(run.err.contains((spec + ": ").toUtf8()) && run.err.contains(c.want),
                     qPrintable(QString(c.json) + ": " + run.err));
        }
        QVERIFY(
            !QFile::exists(dir.filePath("bad-out/summary.csv")));   // rejected before any analysis
    }

    void withoutSpecTheSummaryHasNoVerdict() {
        const auto run = cli({"batch", dir.filePath("lot"), "--output", dir.filePath("plain-out"),
                              "--rate", "50", "--no-results"});
        QCOMPARE(run.status, 0);
        QVERIFY(rows(slurp(dir.filePath("plain-out/summary.csv")))
                    .first()
                    .endsWith(",message,results_file"));
    }

    void shardedAndMergedEqualsUnsharded_data() {
        QTest::addColumn<int>("shards");
        for (int n : {1, 2, 3, 9}) QTest::newRow(qPrintable(QString("N=%1").arg(n))) << n;
    }
    void shardedAndMergedEqualsUnsharded() {
        QFETCH(int, shards);
        // Names that collide ("run 1" and "run_1") and a broken file, across shard borders.
        const QString bench = dir.filePath("fan");
        if (!QDir(bench).exists()) {
            QDir(dir.path()).mkpath("fan");
            write_unit(bench + "/run 1.csv", 1e-4, 1, 6000);
            write_unit(bench + "/run_1.csv", 2e-4, 2, 6000);
            write_unit(bench + "/a.csv", 1e-4, 3, 6000);
            write_unit(bench + "/z.csv", 3e-4, 4, 6000);
            std::ofstream((bench + "/broken.csv").toStdString()) << "rate\n1\nfoo\n";
        }
        const QString spec = write_spec("fan.json", R"({"N_deg_per_sqrt_h": {"max": 0.8}})");
        const QString whole = dir.filePath("fan-whole");
        if (!QDir(whole).exists()) {
            const auto run =
                cli({"batch", bench, "--output", whole, "--rate", "50", "--spec", spec});
            QVERIFY2(run.status == 3, run.err.constData());
        }
        QStringList merge{"batch", "--output", dir.filePath(QString("fan-merged-%1").arg(shards)),
                          "--merge"};
        for (int k = 1; k <= shards; ++k) {
            const QString out = dir.filePath(QString("fan-%1-of-%2").arg(k).arg(shards));
            const auto run = cli({"batch", bench, "--output", out, "--rate", "50", "--spec", spec,
                                  "--shard", QString("%1/%2").arg(k).arg(shards)});
            QVERIFY2(run.status == 0 || run.status == 3, run.err.constData());
            merge << out;
        }
        const auto merged = cli(merge);
        QVERIFY2(merged.status == 3, merged.err.constData());
        const auto want = folder(whole),
                   got = folder(dir.filePath(QString("fan-merged-%1").arg(shards)));
        QCOMPARE(got.keys(), want.keys());
        QVERIFY2(got["summary.csv"] == want["summary.csv"], got["summary.csv"].constData());
        for (const auto& name : want.keys())
            if (name.endsWith(".gyroprint.h5"))
                QVERIFY2(results_content(dir.filePath(QString("fan-merged-%1/").arg(shards)) +
                                         name) == results_content(whole + "/" + name),
                         qPrintable(name + " differs"));
        QVERIFY(want.contains("run_1.csv.rate-2.gyroprint.h5"));
    }

    void shardAndMergeErrors() {
        for (const QString bad : {"0/3", "4/3", "1/0", "a/b", "2"}) {
            const auto run =
                cli({"batch", dir.filePath("lot"), "--output", dir.filePath("x"), "--shard", bad});
            QVERIFY2(run.status == 2, qPrintable(bad + ": " + run.err));
            QVERIFY2(run.err.contains(("--shard " + bad + ":").toUtf8()), run.err.constData());
        }
        const QString s1 = dir.filePath("m-1"), s3 = dir.filePath("m-3");
        QCOMPARE(cli({"batch", dir.filePath("lot"), "--output", s1, "--rate", "50", "--no-results",
                      "--shard", "1/3"})
                     .status,
                 0);
        QCOMPARE(cli({"batch", dir.filePath("lot"), "--output", s3, "--rate", "50", "--no-results",
                      "--shard", "3/3"})
                     .status,
                 0);
        const auto missing = cli({"batch", "--merge", s1, s3, "--output", dir.filePath("m-out")});
        QCOMPARE(missing.status, 2);
        QVERIFY2(missing.err.contains("2 of 3 shards given; missing shard 2"),
                 missing.err.constData());
        const auto notShard =
            cli({"batch", "--merge", dir.filePath("plain-out"), "--output", dir.filePath("m-out")});
        QCOMPARE(notShard.status, 1);
        QVERIFY2(notShard.err.contains("shard.json"), notShard.err.constData());
        const auto into = cli({"batch", "--merge", s1, s3, "--output", s1});
        QCOMPARE(into.status, 2);
        const auto other = cli({"batch", dir.filePath("lot"), "--output", dir.filePath("m-2"),
                                "--rate", "50", "--no-results", "--shard", "2/3", "--sd", "0.3"});
        QCOMPARE(other.status, 0);
        const auto mixed = cli(
            {"batch", "--merge", s1, dir.filePath("m-2"), s3, "--output", dir.filePath("m-out")});
        QCOMPARE(mixed.status, 1);
        QVERIFY2(mixed.err.contains("other settings"), mixed.err.constData());
    }

    // The shipped Slurm array script, run as three array tasks 0..2 would run it.
    void slurmArrayScript() {
        const QString script =
            QString(GYROPRINT_REFERENCE_DIR) + "/../../packaging/slurm/gyroprint-batch.sbatch";
        QVERIFY2(QFile::exists(script), qPrintable(script));
        const QString base = dir.filePath("slurm");
        QStringList shards;
        for (int task = 0; task < 3; ++task) {
            QProcess p;
            auto env = QProcessEnvironment::systemEnvironment();
            env.insert("SLURM_ARRAY_TASK_ID", QString::number(task + 4));   // an array of 4..6
            env.insert("SLURM_ARRAY_TASK_MIN", "4");
            env.insert("SLURM_ARRAY_TASK_COUNT", "3");
            env.insert("RECORDINGS", dir.filePath("lot"));
            env.insert("OUT", base);
            env.insert("GYROPRINT_CLI", QString(GYROPRINT_CLI));
            env.insert("BATCH_OPTIONS", "--rate 50 --no-results");
            p.setProcessEnvironment(env);
            p.start("bash", {script});
            QVERIFY(p.waitForFinished(300000));
            QVERIFY2(p.exitCode() == 0, p.readAllStandardError().constData());
            shards << base + QString(".shard-%1").arg(task + 1);
        }
        const auto merged =
            cli(QStringList{"batch", "--merge"} + shards + QStringList{"--output", base});
        QVERIFY2(merged.status == 0, merged.err.constData());
        QCOMPARE(slurp(base + "/summary.csv"), slurp(dir.filePath("plain-out/summary.csv")));
    }

    // GNU parallel with several local job slots, as a lab would run it without a scheduler.
    void gnuParallelFanOut() {
        const QString parallel = QStandardPaths::findExecutable("parallel");
        if (parallel.isEmpty()) QSKIP("GNU parallel is not installed (Debian package parallel)");
        const QString base = dir.filePath("par");
        QProcess p;
        p.start(parallel, {"--will-cite", "-j", "3", QString(GYROPRINT_CLI), "batch",
                           dir.filePath("lot"), "--rate", "50", "--no-results", "--shard", "{}/4",
                           "--output", base + "-{}", ":::", "1", "2", "3", "4"});
        QVERIFY(p.waitForFinished(300000));
        QVERIFY2(p.exitCode() == 0, p.readAllStandardError().constData());
        const auto merged = cli({"batch", "--merge", base + "-1", base + "-2", base + "-3",
                                 base + "-4", "--output", base});
        QCOMPARE(merged.status, 0);
        QCOMPARE(slurp(base + "/summary.csv"), slurp(dir.filePath("plain-out/summary.csv")));
    }
};

QTEST_GUILESS_MAIN(TestBatchLotCli)
#include "tst_batch_lot_cli.moc"
