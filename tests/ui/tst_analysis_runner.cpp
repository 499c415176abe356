// AnalysisRunner without a window: a job runs on a worker and stores its result in the dataset
// (the same numbers as run_emdav on this thread), a multi-axis job stores each axis, and a
// cancel is immediate (cancelled and idle before cancelAll returns, not busy) while the worker
// ends in the background and its late result is discarded.
#include <QSignalSpy>
#include <QtTest>

#include <random>

#include "session/analysis_runner.hpp"

using namespace gp;
using namespace gp::ui;

namespace {

DatasetPtr whiteNoise(std::size_t n, int axes, unsigned seed) {
    auto d = std::make_shared<Dataset>();
    d->id = 7;
    d->name = QStringLiteral("noise.csv");
    d->recording.sample_rate_hz = 100;
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> g(0, 1);
    for (int a = 0; a < axes; ++a) {
        Channel c{std::string(1, char('x' + a)), RateUnit::DegPerSec, {}};
        c.samples.resize(n);
        for (double& v : c.samples) v = g(rng);
        d->recording.channels.push_back(std::move(c));
    }
    return d;
}

}   // namespace

class TestAnalysisRunner : public QObject {
    Q_OBJECT
private slots:
    void storesTheEngineResult() {
        auto d = whiteNoise(4096, 1, 1);
        AnalysisSettings s;
        AnalysisRunner runner;
        QSignalSpy finished(&runner, &AnalysisRunner::finished);
        QSignalSpy idle(&runner, &AnalysisRunner::idle);
        runner.enqueue(d, s);
        QVERIFY(runner.busy());
        QVERIFY(finished.wait(60000));
        QCOMPARE(finished.at(0).at(0).toInt(), d->id);
        QTRY_VERIFY(!runner.busy());
        QVERIFY(idle.count() >= 1);
        QVERIFY(d->result);
        QVERIFY(d->analysed_with == s);
        const auto& ch = d->recording.channels[0];
        const EmdavResult direct =
            run_emdav(ch.samples, d->recording.sample_rate_hz, ch.unit, s.emdav);
        QCOMPARE(d->result->levels.size(), direct.levels.size());
        for (std::size_t l = 0; l < direct.levels.size(); ++l)
            for (std::size_t t = 0; t < direct.taus.size(); ++t) {
                const double a = d->result->avar(l, t), b = direct.avar(l, t);
                QVERIFY(a == b || (std::isnan(a) && std::isnan(b)));
            }
    }

    void storesEveryAxis() {
        auto d = whiteNoise(2048, 3, 2);
        AnalysisRunner runner;
        QSignalSpy axisDone(&runner, &AnalysisRunner::axisFinished);
        QSignalSpy finished(&runner, &AnalysisRunner::finished);
        runner.enqueueAxes(d, AnalysisSettings{}, {0, 1, 2});
        QVERIFY(finished.wait(60000));
        QCOMPARE(d->analysedAxes(), 3);
        QVERIFY(axisDone.count() >= 2);   // the axes before the last one, as they finish
    }

    void cancelIsImmediate() {
        auto d = whiteNoise(1 << 20, 1, 3);
        AnalysisRunner runner;
        QSignalSpy started(&runner, &AnalysisRunner::started);
        QSignalSpy cancelled(&runner, &AnalysisRunner::cancelled);
        QSignalSpy idle(&runner, &AnalysisRunner::idle);
        QSignalSpy finished(&runner, &AnalysisRunner::finished);
        runner.enqueue(d, AnalysisSettings{});
        QCOMPARE(started.count(), 1);
        runner.cancelAll();
        QCOMPARE(cancelled.count(), 1);   // before cancelAll returned
        QVERIFY(idle.count() >= 1);
        QVERIFY(!runner.busy());
        QTRY_COMPARE_WITH_TIMEOUT(runner.backgroundWorkers(), 0, 60000);
        QCoreApplication::processEvents();
        QCOMPARE(finished.count(), 0);   // the late result is discarded
        QVERIFY(!d->result);
    }
};

QTEST_GUILESS_MAIN(TestAnalysisRunner)
#include "tst_analysis_runner.moc"
