// Fault injection: inputs and names that used to give misleading messages or none. Each is
// either read correctly or refused with a message that says what is wrong, where (file, line),
// and what was expected.
#include <QDir>
#include <QTemporaryDir>
#include <QtTest>

#include "fault_support.hpp"

using namespace gp::fault;

class FaultMessages : public QObject {
    Q_OBJECT
    QTemporaryDir tmp;
    QByteArray text;
    QString rec;

private slots:
    void initTestCase() {
        QVERIFY(tmp.isValid());
        text = recording_text(3000, 13);
        rec = write_file(tmp.filePath("rec.csv"), text);
    }

    // Upper-case extensions, as cameras, Windows tools and FAT volumes write them.
    void upperCaseExtensions() {
        for (const QString out : {"IMFS.CSV", "IMFS.H5"}) {
            const Run r = cli({"emd", rec, "--output", tmp.filePath(out)});
            QVERIFY2(r.status == 0, r.err.constData());
            QVERIFY(QFileInfo(tmp.filePath(out)).size() > 0);
        }
    }
};

QTEST_GUILESS_MAIN(FaultMessages)
#include "tst_fault_messages.moc"
