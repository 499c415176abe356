// Fault injection: batch results files whose names collide once made file-safe ("run 1.csv"
// and "run_1.csv", a column name given twice) are all kept, under names that are the same
// from run to run, each named in summary.csv; and each stores its settings as the settings
// JSON that emdav --results stores, so that the GUI reopens it with the settings used.
#include <QDir>
#include <QSet>
#include <QTemporaryDir>
#include <QtTest>

#include "fault_support.hpp"
#include "gyroprint/io/emdav_results_file.hpp"

using namespace gp::fault;

namespace {
// Rows of summary.csv as (file, axis, results_file); the files here need no CSV quoting.
QList<QStringList> summary_rows(const QString& path) {
    QList<QStringList> rows;
    const QList<QByteArray> lines = read_all(path).split('\n');
    const QStringList header = QString::fromUtf8(lines.value(0)).split(',');
    const int file = header.indexOf("file"), axis = header.indexOf("axis"),
              status = header.indexOf("status"), results = header.indexOf("results_file");
    if (file < 0 || axis < 0 || status < 0 || results < 0) return rows;
    for (int i = 1; i < lines.size(); ++i) {
        if (lines[i].isEmpty()) continue;
        const QStringList c = QString::fromUtf8(lines[i]).split(',');
        rows.append({c.value(file), c.value(axis), c.value(status), c.value(results)});
    }
    return rows;
}
}   // namespace

class FaultBatchNames : public QObject {
    Q_OBJECT
    QTemporaryDir tmp;

private slots:
    void collidingNamesAreKeptApart() {
        QVERIFY(tmp.isValid());
        const QString bench = tmp.filePath("bench");
        QDir().mkpath(bench);
        write_file(bench + "/run 1.csv", recording_text(3000, 1));
        write_file(bench + "/run_1.csv", recording_text(3000, 2));
        QByteArray twice = "gyro,gyro\n";
        const auto x = gp::test::white_noise(3000, 3), y = gp::test::white_noise(3000, 4);
        for (std::size_t i = 0; i < x.size(); ++i)
            twice += QByteArray::number(x[i]) + "," + QByteArray::number(y[i]) + "\n";
        write_file(bench + "/twice.csv", twice);

        QStringList names_first;
        for (int pass = 0; pass < 2; ++pass) {
            const QString out = tmp.filePath("out" + QString::number(pass));
            const Run r = cli({"batch", bench, "--output", out, "--rate", "100"});
            QVERIFY2(r.status == 0, r.err.constData());
            const auto rows = summary_rows(out + "/summary.csv");
            QCOMPARE(rows.size(), 4);
            QSet<QString> files;
            QStringList names;
            for (const auto& row : rows) {
                QCOMPARE(row[2], QString("ok"));
                QVERIFY2(!row[3].isEmpty(), qPrintable(row.join(',')));
                files.insert(row[3]);
                names << row[3];
                // Each results file holds the analysis of its own row.
                const gp::SavedResults saved =
                    gp::read_emdav_results((out + "/" + row[3]).toStdString());
                QCOMPARE(QString::fromStdString(saved.provenance.source), row[0]);
                QVERIFY2(saved.settings.has_value(), saved.settings_problem.c_str());
                QVERIFY(saved.settings->written_by.rfind("gyroprint-cli ", 0) == 0);
                QCOMPARE(saved.settings->description,
                         gp::describe_settings(saved.settings->analysis));
            }
            QCOMPARE(files.size(), 4);
            QCOMPARE(QDir(out).entryList({"*.gyroprint.h5"}, QDir::Files).size(), 4);
            if (pass == 0)
                names_first = names;
            else
                QCOMPARE(names, names_first);
        }
    }
};

QTEST_GUILESS_MAIN(FaultBatchNames)
#include "tst_fault_batch_names.moc"
