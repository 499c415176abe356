// Reliability (issue 6), CLI level: every file of the hostile-input corpus tests/data/bad/
// through `gyroprint-cli allan|noise|emd|emdav`, as listed in tests/data/bad/expectations.tsv:
//  - exit status as expected (1 = bad data, 0 = accepted), never a signal, never a hang;
//  - on exit 1: stderr starts with "error: ", names the file and contains every expected
//    fragment (line, dataset, what was expected), and no output file is left behind;
//  - on exit 0: no "nan"/"inf" anywhere in the outputs;
//  - each run of a small file finishes in under 1 s (times GYROPRINT_SLOW_FACTOR under sanitizers).
// Unusual-but-valid spellings of one recording (BOM, CRLF, tabs, comments, exponents, '+')
// must give byte-identical outputs to the canonical spelling.
// GYROPRINT_BIG_TESTS=1 adds a generated 2 GiB CSV (in $TMPDIR, deleted afterwards).
#include <QDir>
#include <QSet>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include <sys/resource.h>
#include <unistd.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>

namespace {

const QString kBad = QStringLiteral(GYROPRINT_TEST_DATA "/bad");
const QStringList kAllCommands = {"allan", "noise", "emd", "emdav"};

double slow_factor() {
    bool ok = false;
    const double f = qEnvironmentVariable("GYROPRINT_SLOW_FACTOR").toDouble(&ok);
    return ok && f > 0 ? f : 1.0;
}

struct Run {
    bool finished = false;   // false = hung (killed after the timeout)
    bool crashed = false;    // ended by a signal
    int status = -1;
    qint64 ms = 0;
    QByteArray out, err;
};

Run cli(const QStringList& args, int timeout_ms = 60000) {
    Run r;
    QProcess p;
    QElapsedTimer t;
    t.start();
    p.start(QStringLiteral(GYROPRINT_CLI), args);
    if (!p.waitForStarted(10000)) return r;
    if (!p.waitForFinished(timeout_ms)) {
        p.kill();
        p.waitForFinished(5000);
        r.err = p.readAllStandardError();
        return r;
    }
    r.ms = t.elapsed();
    r.finished = true;
    r.crashed = p.exitStatus() != QProcess::NormalExit;
    r.status = p.exitCode();
    r.out = p.readAllStandardOutput();
    r.err = p.readAllStandardError();
    return r;
}

QByteArray slurp(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

bool has_nonfinite(const QByteArray& text) {
    const QByteArray l = text.toLower();
    return l.contains("nan") || l.contains("inf");
}

// Output arguments of a command inside `dir`, and the paths they produce.
QStringList output_args(const QString& cmd, const QString& dir, QStringList* produced) {
    if (cmd == "allan") {
        *produced = {dir + "/allan.csv"};
        return {"--output", dir + "/allan.csv"};
    }
    if (cmd == "noise") {
        *produced = {dir + "/noise.json"};
        return {"--output", dir + "/noise.json"};
    }
    if (cmd == "emd") {
        *produced = {dir + "/imfs.csv"};
        return {"--output", dir + "/imfs.csv"};
    }
    *produced = {dir + "/emdav/av.csv", dir + "/emdav/coefficients.csv", dir + "/emdav/summary.json"};
    return {"--output", dir + "/emdav"};
}

struct Expectation {
    QString file, command;
    int status = 0;
    QStringList fragments;
    QStringList args;
};

QList<Expectation> expectations() {
    QList<Expectation> out;
    QFile f(kBad + "/expectations.tsv");
    if (!f.open(QIODevice::ReadOnly)) return out;
    const auto lines = QString::fromUtf8(f.readAll()).split('\n');
    for (const QString& line : lines) {
        if (line.trimmed().isEmpty() || line.startsWith('#')) continue;
        const auto cells = line.split('\t');
        if (cells.size() < 3) continue;
        const QStringList cmds =
            cells[1] == "*" ? kAllCommands : cells[1].split(',', Qt::SkipEmptyParts);
        for (const QString& c : cmds) {
            Expectation e;
            e.file = cells[0];
            e.command = c;
            e.status = cells[2].toInt();
            if (cells.size() > 3) e.fragments = cells[3].split('|', Qt::SkipEmptyParts);
            if (cells.size() > 4) e.args = cells[4].split(' ', Qt::SkipEmptyParts);
            out.push_back(e);
        }
    }
    return out;
}

} // namespace

class TestBadInputCli : public QObject {
    Q_OBJECT
    QTemporaryDir tmp;
    int runs = 0;
    qint64 startup_ms = 0;  // fastest `gyroprint-cli --version`: process start + dynamic linking

    void check_run(const Expectation& e, const QString& input) {
        QTemporaryDir outdir(tmp.filePath("run-XXXXXX"));
        QVERIFY(outdir.isValid());
        QStringList produced;
        QStringList args{e.command, input};
        args += e.args;
        args += output_args(e.command, outdir.path(), &produced);
        const Run r = cli(args, 30000);
        ++runs;
        const QByteArray tail = "\nstderr: " + r.err.left(600);
        QVERIFY2(r.finished, qPrintable("hung (killed after 30 s): " + args.join(' ') + tail));
        QVERIFY2(!r.crashed, qPrintable("crashed (signal): " + args.join(' ') + tail));
        QVERIFY2(r.status == e.status,
                 qPrintable(QStringLiteral("exit status %1, expected %2: ").arg(r.status).arg(e.status) +
                            args.join(' ') + tail));
        // Under a second of work: the wall time minus the bare start-up of the executable
        // (which on a loaded CI machine alone can take a few hundred ms).
        const qint64 limit = qint64(1000 * slow_factor());
        QVERIFY2(r.ms - startup_ms < limit,
                 qPrintable(QStringLiteral("took %1 ms (start-up %2 ms, limit %3 ms beyond it): ")
                                .arg(r.ms).arg(startup_ms).arg(limit) + args.join(' ')));
        const QString err = QString::fromUtf8(r.err);
        if (e.status != 0) {
            QVERIFY2(err.startsWith("error: "), qPrintable(err));
            QVERIFY2(err.contains(QFileInfo(input).fileName()), qPrintable("message does not name the file: " + err));
            for (const QString& frag : e.fragments)
                QVERIFY2(err.contains(frag), qPrintable("message lacks \"" + frag + "\": " + err));
            QVERIFY2(!err.contains('\0'), "NUL byte in the message");
            QCOMPARE(err.count('\n'), 1);  // one line, nothing else
            for (const QString& p : produced) QVERIFY2(!QFile::exists(p), qPrintable("left an output: " + p));
            // Nothing but the (absent) outputs in the folder: no temporary files either.
            const auto left = QDir(outdir.path()).entryList(QDir::Files | QDir::Hidden | QDir::NoDotAndDotDot);
            QVERIFY2(left.isEmpty(), qPrintable("files left behind: " + left.join(", ")));
        } else {
            for (const QString& p : produced) {
                QVERIFY2(QFile::exists(p), qPrintable("missing output " + p));
                const QByteArray content = slurp(p);
                QVERIFY2(!has_nonfinite(content), qPrintable("nan/inf in " + p + ":\n" + content.left(800)));
            }
        }
    }

    QByteArray output_of(const QString& cmd, const QString& input, const QStringList& extra = {}) {
        QTemporaryDir outdir(tmp.filePath("cmp-XXXXXX"));
        QStringList produced;
        QStringList args{cmd, input};
        args += extra;
        args += output_args(cmd, outdir.path(), &produced);
        const Run r = cli(args);
        if (!r.finished || r.crashed || r.status != 0) {
            qWarning("%s failed (%d): %s", qPrintable(args.join(' ')), r.status, r.err.constData());
            return {};
        }
        QByteArray all;
        for (const QString& p : produced) {
            QByteArray c = slurp(p);
            if (p.endsWith("summary.json")) {
                // The summary names the source file and the elapsed time: compare the rest.
                QByteArrayList keep;
                for (const QByteArray& l : c.split('\n'))
                    if (!l.contains("\"source\"") && !l.contains("elapsed")) keep << l;
                c = keep.join('\n');
            }
            all += "== " + QFileInfo(p).fileName().toUtf8() + "\n" + c;
        }
        return all;
    }

private slots:
    void initTestCase() {
        QVERIFY(tmp.isValid());
        QVERIFY2(QFile::exists(kBad + "/expectations.tsv"), "tests/data/bad/expectations.tsv missing");
        startup_ms = 1 << 30;
        for (int i = 0; i < 3; ++i) {
            const Run r = cli({"--version"});
            QVERIFY(r.finished && !r.crashed && r.status == 0);
            startup_ms = std::min(startup_ms, r.ms);
        }
        qInfo("gyroprint-cli start-up: %lld ms", static_cast<long long>(startup_ms));
    }

    // Every corpus file is covered by the expectations (a new file must say what it should do).
    void everyCorpusFileHasAnExpectation() {
        QSet<QString> listed;
        for (const auto& e : expectations()) listed.insert(e.file);
        const auto files = QDir(kBad).entryList(QDir::Files, QDir::Name);
        for (const QString& f : files) {
            if (f == "expectations.tsv" || f.endsWith(".py") || f.endsWith(".c") || f.endsWith(".md")) continue;
            QVERIFY2(listed.contains(f), qPrintable(f + " has no line in expectations.tsv"));
        }
        for (const QString& f : listed) QVERIFY2(files.contains(f), qPrintable(f + " listed but missing"));
    }

    void badFile_data() {
        QTest::addColumn<int>("index");
        const auto all = expectations();
        for (int i = 0; i < all.size(); ++i)
            QTest::newRow(qPrintable(all[i].file + " " + all[i].command + (all[i].args.isEmpty() ? "" : " " + all[i].args.join(' '))))
                << i;
    }
    void badFile() {
        QFETCH(int, index);
        const Expectation e = expectations().at(index);
        check_run(e, kBad + "/" + e.file);
    }

    // A path that does not exist, a directory, an unreadable file.
    void notAFile() {
        for (const QString& cmd : kAllCommands) {
            check_run({"", cmd, 1, {"cannot open file"}, {}}, tmp.filePath("does-not-exist.csv"));
            check_run({"", cmd, 1, {"directory"}, {}}, tmp.path());
        }
        if (::geteuid() != 0) {
            const QString p = tmp.filePath("unreadable.csv");
            QFile f(p);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write("1\n2\n3\n");
            f.close();
            QFile::setPermissions(p, QFileDevice::WriteOwner);
            check_run({"", "allan", 1, {"cannot open file"}, {}}, p);
        }
    }

    void unusualButValidGiveIdenticalResults_data() {
        QTest::addColumn<QString>("file");
        for (const char* f : {"valid_bom.csv", "valid_crlf.csv", "valid_trailing_blank_lines.csv", "valid_tabs.tsv",
                              "valid_comments.csv", "valid_exponents.csv", "valid_leading_plus.csv",
                              "valid_spaces_around.csv"})
            QTest::newRow(f) << QString::fromLatin1(f);
    }
    void unusualButValidGiveIdenticalResults() {
        QFETCH(QString, file);
        for (const QString& cmd : kAllCommands) {
            const QByteArray want = output_of(cmd, kBad + "/valid_canonical.csv");
            QVERIFY(!want.isEmpty());
            const QByteArray got = output_of(cmd, kBad + "/" + file);
            QVERIFY2(got == want, qPrintable(cmd + ": outputs differ from valid_canonical.csv\n" + got.left(400) +
                                             "\n---- want\n" + want.left(400)));
        }
    }

    // The canonical file is 256 samples at 100 Hz: the first tau is 0.01 s with 255 terms
    // (oadev on rate: N+1 = 257 phase points, n = N - 2m + 1 = 255 at m = 1).
    void canonicalNumbersAreRight() {
        const QByteArray csv = output_of("allan", kBad + "/valid_canonical.csv");
        const auto lines = csv.split('\n');
        QVERIFY(lines.size() > 3);
        QCOMPARE(lines[1], QByteArray("tau_s,m,n,dev"));
        const auto cells = lines[2].split(',');
        QCOMPARE(cells.size(), 4);
        QCOMPARE(cells[0].toDouble(), 0.01);
        QCOMPARE(cells[1].toInt(), 1);
        QCOMPARE(cells[2].toInt(), 255);
        QVERIFY(cells[3].toDouble() > 0);
    }

    // HDF5 with --rate / --dataset given: the faults that an option can repair are repaired.
    void hdf5OptionsRepair() {
        Expectation e{"", "allan", 0, {}, {"--rate", "100"}};
        check_run(e, kBad + "/h5_no_rate.h5");
        e.args = {"--dataset", "/a"};
        check_run(e, kBad + "/h5_ambiguous.h5");
    }

    // F4: epoch nanoseconds in a column whose header says seconds used to give a 1e-7 Hz
    // "recording" without a word. Now exit 1 naming the column and the likely unit (also a
    // row of expectations.tsv); an explicit --rate is the user's word and is accepted.
    void wrongTimeUnitIsNotSilent() {
        QTemporaryDir outdir(tmp.filePath("unit-XXXXXX"));
        Run r = cli({"allan", kBad + "/time_ns_labelled_s.csv", "--output", outdir.filePath("a.csv")});
        QVERIFY(r.finished && !r.crashed);
        QCOMPARE(r.status, 1);
        QVERIFY2(QString::fromUtf8(r.err).contains("unit", Qt::CaseInsensitive), r.err.constData());
        QVERIFY2(QString::fromUtf8(r.err).contains("look like nanoseconds (that would be 100 Hz)"), r.err.constData());
        r = cli({"allan", kBad + "/time_ns_labelled_s.csv", "--rate", "100", "--output", outdir.filePath("b.csv")});
        QVERIFY(r.finished && !r.crashed);
        QVERIFY2(r.status == 0, r.err.constData());
        QVERIFY(slurp(outdir.filePath("b.csv")).contains("\n0.01,1,"));
    }

    void bigFile() {
        if (qEnvironmentVariable("GYROPRINT_BIG_TESTS") != "1") QSKIP("set GYROPRINT_BIG_TESTS=1 for the 2 GiB file");
        const QString dir = tmp.path();
        QProcess gen;
        gen.start("python3", {kBad + "/generate.py", "--big", dir});
        QVERIFY(gen.waitForFinished(-1));
        QCOMPARE(gen.exitCode(), 0);
        const QString big = dir + "/big_2gb.csv";
        QVERIFY(QFileInfo(big).size() >= (qint64(2) << 30));
        QElapsedTimer t;
        t.start();
        const Run r = cli({"allan", big, "--output", dir + "/big.csv"}, 3600 * 1000);
        QFile::remove(big);
        QVERIFY(r.finished && !r.crashed);
        QCOMPARE(r.status, 0);
        struct rusage ru {};
        ::getrusage(RUSAGE_CHILDREN, &ru);
        qInfo("2 GiB CSV: allan in %lld ms, peak RSS of children %ld MiB", static_cast<long long>(t.elapsed()),
              ru.ru_maxrss / 1024);
        // 3 gyro columns, ~66 M rows: the channel vectors are 3 x 530 MB plus the time column;
        // the mapped file pages may count too. Bounded = well under data size x 4.
        QVERIFY(ru.ru_maxrss / 1024 < 8 * 1024);
    }

    void cleanupTestCase() { qInfo("%d CLI runs", runs); }
};

QTEST_GUILESS_MAIN(TestBadInputCli)
#include "tst_bad_input_cli.moc"
