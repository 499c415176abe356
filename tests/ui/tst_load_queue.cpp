// LoadQueue without a window: outcomes arrive in the order the files were queued (errors
// included), drained follows the last; cancel drops the queue and the load in flight at once
// and nothing of them is reported afterwards.
#include <QFile>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

#include "main/load_queue.hpp"

using namespace gp::ui;

class TestLoadQueue : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;

    QString writeRecording(const QString& name, int samples) {
        const QString path = dir_.filePath(name);
        QFile f(path);
        if (!f.open(QIODevice::WriteOnly)) return {};
        f.write("time,gx\n");
        for (int i = 0; i < samples; ++i)
            f.write(QByteArray::number(i * 0.01) + ',' +
                    QByteArray::number((i * 7919 % 101) * 1e-3) + '\n');
        return path;
    }

private slots:
    void initTestCase() { QVERIFY(dir_.isValid()); }

    void outcomesInQueueOrder() {
        const QString a = writeRecording(QStringLiteral("a.csv"), 200),
                      b = writeRecording(QStringLiteral("b.csv"), 300);
        const QString missing = dir_.filePath(QStringLiteral("missing.csv"));
        LoadQueue q;
        QStringList order, errors;
        std::vector<std::size_t> samples;
        connect(&q, &LoadQueue::loaded, this, [&](const LoadRequest& req, LoadOutcome& out) {
            QVERIFY(q.busy());   // still counted while its handlers run
            order << QFileInfo(req.path).fileName();
            errors << out.error;
            samples.push_back(out.rec.samples());
        });
        QSignalSpy started(&q, &LoadQueue::started), drained(&q, &LoadQueue::drained),
            behind(&q, &LoadQueue::queuedBehind);
        q.enqueue({a, {}, LoadRequest::Kind::Recording, {}});
        q.enqueue({missing, {}, LoadRequest::Kind::Recording, {}});
        q.enqueue({b, {}, LoadRequest::Kind::Recording, {}});
        QVERIFY(q.busy());
        QCOMPARE(q.queued(), 2);
        QCOMPARE(behind.count(), 2);
        QVERIFY(drained.wait(30000));
        QCOMPARE(order, (QStringList{QStringLiteral("a.csv"), QStringLiteral("missing.csv"),
                                     QStringLiteral("b.csv")}));
        QVERIFY(errors[0].isEmpty());
        QVERIFY(!errors[1].isEmpty());
        QVERIFY(errors[2].isEmpty());
        QCOMPARE(samples[0], std::size_t(200));
        QCOMPARE(samples[2], std::size_t(300));
        QCOMPARE(started.count(), 3);
        // How many waited behind each when it started: none yet, then b, then none.
        QCOMPARE(started.at(0).at(1).toInt(), 0);
        QCOMPARE(started.at(1).at(1).toInt(), 1);
        QCOMPARE(started.at(2).at(1).toInt(), 0);
        QCOMPARE(drained.count(), 1);
        QVERIFY(!q.busy());
    }

    void cancelDropsEverything() {
        const QString big = writeRecording(QStringLiteral("big.csv"), 200000);
        const QString small = writeRecording(QStringLiteral("small.csv"), 100);
        LoadQueue q;
        int loaded = 0;
        connect(&q, &LoadQueue::loaded, this, [&](const LoadRequest&, LoadOutcome&) { ++loaded; });
        QSignalSpy drained(&q, &LoadQueue::drained);
        QSignalSpy cancelled(&q, &LoadQueue::cancelled);
        q.enqueue({big, {}, LoadRequest::Kind::Recording, {}});
        q.enqueue({small, {}, LoadRequest::Kind::Recording, {}});
        q.cancelAll();
        QCOMPARE(cancelled.count(), 1);
        QCOMPARE(cancelled.at(0).at(0).toString(), big);   // the one in flight
        QVERIFY(!q.busy());
        QCOMPARE(q.queued(), 0);
        q.cancelAll();
        QCOMPARE(cancelled.count(), 1);   // nothing left to give up
        QTRY_COMPARE_WITH_TIMEOUT(q.backgroundWorkers(), 0, 30000);
        QTest::qWait(50);
        QCOMPARE(loaded, 0);
        QCOMPARE(drained.count(), 0);
        // The queue is usable again.
        q.enqueue({small, {}, LoadRequest::Kind::Recording, {}});
        QVERIFY(drained.wait(30000));
        QCOMPARE(loaded, 1);
    }

    void readLoadNamesTheProblem() {
        const LoadOutcome out = readLoad(
            {dir_.filePath(QStringLiteral("nope.csv")), {}, LoadRequest::Kind::Recording, {}},
            nullptr);
        QVERIFY(!out.error.isEmpty());
        QVERIFY(!out.cancelled);
    }
};

QTEST_GUILESS_MAIN(TestLoadQueue)
#include "tst_load_queue.moc"
