// Reliability: reopening a saved EMDAV results file never crashes the caller. The
// whole read_emdav_results (some 30 datasets and attributes) runs libhdf5 in the helper process
// gyroprint-hdf5-reader in one batch; here every file of tests/data/bad/results/ (a valid results
// file and copies of it truncated or corrupted past the first probe, see generate.py there) must
// give its specific InputError (file, dataset, what was expected), the same one as the
// in-process reader that the helper runs, and a helper that crashes while reading a dataset
// must give an error naming the file and that dataset. The CLI side: tst_bad_input_cli.
#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <sys/wait.h>

#include "gyroprint/common/error.hpp"
#include "gyroprint/emdav/emdav.hpp"
#include "gyroprint/io/emdav_results_file.hpp"
#include "gyroprint/io/hdf5_writer.hpp"
#include "gyroprint/io/results_writer.hpp"
#include "io/hdf5_internal.hpp"
#include "io_test_util.hpp"

using namespace gp;

namespace {

const QString kResults = QStringLiteral(GYROPRINT_TEST_DATA "/bad/results");

struct Row {
    QString file, api;   // api: the expected fragment of read_emdav_results' message ("" = reads)
};

// The first row of each file in results/expectations.tsv, its last column.
QList<Row> rows() {
    QList<Row> out;
    QFile f(kResults + "/expectations.tsv");
    if (!f.open(QIODevice::ReadOnly)) return out;
    QStringList seen;
    for (const QString& line : QString::fromUtf8(f.readAll()).split('\n')) {
        if (line.trimmed().isEmpty() || line.startsWith('#')) continue;
        const auto cells = line.split('\t');
        if (cells.size() < 6 || seen.contains(cells[0])) continue;
        seen << cells[0];
        out.push_back({cells[0], cells[5]});
    }
    return out;
}

std::string message_of(const std::function<void()>& f) {
    try {
        f();
    } catch (const InputError& e) { return e.what(); }
    return {};
}

bool no_children() { return ::waitpid(-1, nullptr, WNOHANG) == -1 && errno == ECHILD; }

struct HelperOverride {
    explicit HelperOverride(const std::string& helper) {
        ::setenv("GYROPRINT_HDF5_HELPER", helper.c_str(), 1);
    }
    ~HelperOverride() { ::unsetenv("GYROPRINT_HDF5_HELPER"); }
};

}   // namespace

class TestResultsCorrupt : public QObject {
    Q_OBJECT
    QTemporaryDir dir;

    std::string path(const char* name) const { return dir.filePath(name).toStdString(); }
    std::string fake_helper(const char* name, const std::string& body) const {
        const auto p = path(name);
        std::ofstream(p) << "#!/bin/sh\n" << body << "\n";
        QFile::setPermissions(QString::fromStdString(p),
                              QFile::ReadOwner | QFile::WriteOwner | QFile::ExeOwner);
        return p;
    }

private slots:
    void everyFileIsListed() {
        QStringList listed;
        for (const auto& r : rows()) listed << r.file;
        const auto files = QDir(kResults).entryList({"*.h5"}, QDir::Files, QDir::Name);
        QVERIFY(files.size() >= 10);
        for (const QString& f : files)
            QVERIFY2(listed.contains(f), qPrintable(f + " is not in results/expectations.tsv"));
    }

    void corpus_data() {
        QTest::addColumn<QString>("file");
        QTest::addColumn<QString>("expected");
        for (const auto& r : rows()) QTest::newRow(qPrintable(r.file)) << r.file << r.api;
    }
    void corpus() {
        QFETCH(QString, file);
        QFETCH(QString, expected);
        const std::string p = (kResults + "/" + file).toStdString();
        // "!": libhdf5 itself crashes or hangs on the file (fuzz findings): only through the helper.
        const bool helper_only = expected.startsWith('!');
        if (helper_only) expected.remove(0, 1);
        ::setenv("GYROPRINT_HDF5_TIMEOUT_S", "5", 1);   // results_libhdf5_hang_fuzz.h5: 5 s, not 30
        const std::string sandboxed = message_of([&] { (void)read_emdav_results(p); });
        ::unsetenv("GYROPRINT_HDF5_TIMEOUT_S");
        if (expected.isEmpty()) {
            QVERIFY2(sandboxed.empty(), sandboxed.c_str());
        } else {
            const QString got = QString::fromStdString(sandboxed);
            QVERIFY2(got.startsWith(QString::fromStdString(p) + ": "), sandboxed.c_str());
            bool any = false;
            for (const QString& alt : expected.split('|')) any = any || got.contains(alt);
            QVERIFY2(any, qPrintable(got + "\n   wanted: " + expected));
        }
        if (!helper_only) {
            // The batch through the helper throws exactly what the in-process reader throws.
            const std::string in_process =
                message_of([&] { (void)h5sandbox::read_emdav_results_in_process(p); });
            QCOMPARE(QString::fromStdString(sandboxed), QString::fromStdString(in_process));
        }
        QVERIFY(no_children());
    }

    // The valid file reads back the same through the helper and in this process.
    void validFileSameBothWays() {
        const std::string p = (kResults + "/results_valid.h5").toStdString();
        const SavedResults a = read_emdav_results(p);
        const SavedResults b = h5sandbox::read_emdav_results_in_process(p);
        QCOMPARE(a.result.levels.size(), std::size_t(6));
        QCOMPARE(QString::fromStdString(av_matrix_csv(a.result)),
                 QString::fromStdString(av_matrix_csv(b.result)));
        QCOMPARE(QString::fromStdString(level_coefficients_csv(a.result)),
                 QString::fromStdString(level_coefficients_csv(b.result)));
        QVERIFY(a.result.decomposition.imfs == b.result.decomposition.imfs);
        QVERIFY(a.result.decomposition.residue == b.result.decomposition.residue);
        QCOMPARE(a.result.decomposition.imfs.size(), std::size_t(5));
        QCOMPARE(a.provenance.source, std::string("valid_canonical.csv"));
        QVERIFY(a.settings.has_value());
    }

    // libhdf5 crashing in the middle of a results file (past the first probe): an InputError
    // naming the file and the dataset being read, not a crash of this process.
    void helperCrashWhileReadingADataset() {
        const std::string p = (kResults + "/results_valid.h5").toStdString();
        // A step frame ('S', 8-byte length 29, text), then SIGSEGV.
        HelperOverride h(fake_helper(
            "segv.sh",
            "printf 'S\\035\\0\\0\\0\\0\\0\\0\\0reading dataset /results/adev'; kill -SEGV $$"));
        EXPECT_INPUT_ERROR(read_emdav_results(p), "results_valid.h5",
                           "the HDF5 library crashed (SIGSEGV) while reading dataset "
                           "/results/adev; the file is corrupt");
        // The generic readers go through the helper as well.
        EXPECT_INPUT_ERROR(read_hdf5_vector(p, "/results/taus"), "results_valid.h5",
                           "crashed (SIGSEGV)");
        EXPECT_INPUT_ERROR(read_hdf5_matrix(p, "/results/adev"), "results_valid.h5",
                           "crashed (SIGSEGV)");
        EXPECT_INPUT_ERROR(read_hdf5_number_attribute(p, "/results", "sample_rate_hz"),
                           "results_valid.h5", "crashed (SIGSEGV)");
        QVERIFY(no_children());
    }

    // A helper answering garbage or too few answers: "sent a malformed answer", never trusted.
    void malformedAnswers() {
        const std::string p = (kResults + "/results_valid.h5").toStdString();
        {
            // An answer with index 5 first.
            HelperOverride h(fake_helper(
                "idx.sh",
                "printf "
                "'Q\\020\\0\\0\\0\\0\\0\\0\\0\\005\\0\\0\\0\\0\\0\\0\\0\\0\\0\\0\\0\\0\\0\\0\\0'"));
            EXPECT_INPUT_ERROR(read_hdf5_vector(p, "/results/taus"), "results_valid.h5",
                               "sent a malformed answer");
        }
        {
            // A vector answer of 2 x 1 values followed by 8 bytes of samples instead of 16.
            HelperOverride h(fake_helper(
                "short.sh",
                "printf "
                "'Q\\040\\0\\0\\0\\0\\0\\0\\0\\0\\0\\0\\0\\0\\0\\0\\0\\001\\0\\0\\0\\0\\0\\0\\0"
                "\\002\\0\\0\\0\\0\\0\\0\\0\\001\\0\\0\\0\\0\\0\\0\\0D\\010\\0\\0\\0\\0\\0\\0\\0abc"
                "defgh'"));
            EXPECT_INPUT_ERROR(read_hdf5_vector(p, "/results/taus"), "results_valid.h5",
                               "sent a malformed answer");
        }
        {
            // The end frame before any answer.
            HelperOverride h(fake_helper("end.sh", "printf 'Z\\0\\0\\0\\0\\0\\0\\0\\0'"));
            EXPECT_INPUT_ERROR(read_emdav_results(p), "results_valid.h5",
                               "sent a malformed answer");
        }
        QVERIFY(no_children());
    }

    // When libhdf5 loops on the file: a cancel (the GUI's Cancel) ends the read at once, no
    // 30 s wait; the helper is killed and reaped.
    void cancelWhileLibhdf5Loops() {
        const std::string p = (kResults + "/results_libhdf5_hang_fuzz.h5").toStdString();
        const double ms = iotest::cancel_latency_ms(
            500, [&](const Progress* pr) { (void)read_emdav_results(p, pr); });
        QVERIFY(ms >= 0);
        qInfo("results read cancelled %.1f ms after the request", ms);
        QVERIFY(ms < 1000);
        QVERIFY(no_children());
    }

    // The known libhdf5 crash through the results reader: the first probe already fails.
    void libhdf5CrashFile() {
        const std::string f = GYROPRINT_TEST_DATA "/bad/h5_libhdf5_segv_fuzz.h5";
        EXPECT_INPUT_ERROR(read_emdav_results(f), "h5_libhdf5_segv_fuzz.h5",
                           "the HDF5 library crashed (SIG");
        QVERIFY(no_children());
    }

    // Results written without IMFs (keep_imfs off) still read: a missing IMF dataset is optional,
    // only a corrupt one is an error (results_imfs_header_zeroed.h5 above).
    void withoutImfsStillReads() {
        std::vector<double> x(512);
        for (std::size_t i = 0; i < x.size(); ++i)
            x[i] = std::sin(0.05 * double(i)) + 1e-3 * double(i % 7);
        EmdavSettings s;
        s.keep_imfs = false;
        const EmdavResult r = run_emdav(x, 100, RateUnit::DegPerSec, s);
        const auto p = path("no_imfs.h5");
        write_emdav_results(p, r, {"x.csv", "x", "gyro", "{}"});
        const SavedResults back = read_emdav_results(p);
        QCOMPARE(back.result.levels.size(), r.levels.size());
        QCOMPARE(QString::fromStdString(av_matrix_csv(back.result)),
                 QString::fromStdString(av_matrix_csv(r)));
    }
};

QTEST_APPLESS_MAIN(TestResultsCorrupt)
#include "tst_results_corrupt.moc"
