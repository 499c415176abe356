// BackgroundTasks without a window: busy while any task is, one cancel gives up every busy task
// (and only those), idle() follows when none is busy; WorkerFutures counts the workers that
// still run after a cancel until they end.
#include <QSignalSpy>
#include <QtConcurrent/QtConcurrentRun>
#include <QtTest>
#include <atomic>
#include <chrono>
#include <thread>

#include "tasks/background_tasks.hpp"

using namespace gp::ui;

class FakeTask : public BackgroundTask {
public:
    bool running = false;
    int cancels = 0;
    int waits = 0;
    int workers = 0;
    bool busy() const override { return running; }
    void cancelAll() override {
        ++cancels;
        running = false;
    }
    int backgroundWorkers() const override { return workers; }
    void waitForWorkers() override { ++waits; }
};

class TestBackgroundTasks : public QObject {
    Q_OBJECT
private slots:
    void busyIfAnyIs() {
        BackgroundTasks tasks;
        FakeTask a, b;
        tasks.add(&a);
        tasks.add(&b);
        QVERIFY(!tasks.busy());
        b.running = true;
        QVERIFY(tasks.busy());
        a.workers = 2;
        b.workers = 1;
        QCOMPARE(tasks.backgroundWorkers(), 3);
    }

    void cancelGivesUpTheBusyOnes() {
        BackgroundTasks tasks;
        FakeTask a, b;
        tasks.add(&a);
        tasks.add(&b);
        QVERIFY(!tasks.cancelAll());   // nothing was running
        QCOMPARE(a.cancels + b.cancels, 0);
        a.running = true;
        QVERIFY(tasks.cancelAll());
        QCOMPARE(a.cancels, 1);
        QCOMPARE(b.cancels, 0);
        QVERIFY(!tasks.busy());
        tasks.waitForWorkers();
        QCOMPARE(a.waits, 1);
        QCOMPARE(b.waits, 1);
    }

    void idleOnlyWhenNoneIsBusy() {
        BackgroundTasks tasks;
        FakeTask a, b;
        tasks.add(&a);
        tasks.add(&b);
        QSignalSpy idle(&tasks, &BackgroundTasks::idle);
        QSignalSpy busy(&tasks, &BackgroundTasks::busyChanged);
        a.running = b.running = true;
        tasks.changed();
        QCOMPARE(idle.count(), 0);
        QCOMPARE(busy.last().at(0).toBool(), true);
        a.running = false;
        tasks.changed();
        QCOMPARE(idle.count(), 0);
        b.running = false;
        tasks.changed();
        QCOMPARE(idle.count(), 1);
        QCOMPARE(busy.last().at(0).toBool(), false);
    }

    void workerFuturesCountUntilTheyEnd() {
        WorkerFutures w;
        std::atomic<bool> release{false};
        for (int i = 0; i < 2; ++i)
            w.add(QtConcurrent::run([&release] {
                while (!release.load()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
            }));
        QCOMPARE(w.running(), 2);
        release = true;
        w.waitAll();
        QCOMPARE(w.running(), 0);
        w.add(QtConcurrent::run([] {}));
        QTRY_COMPARE(w.running(), 0);
        w.prune();
        QCOMPARE(w.running(), 0);
    }
};

QTEST_GUILESS_MAIN(TestBackgroundTasks)
#include "tst_background_tasks.moc"
