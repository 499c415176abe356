// NBS14 published values (NIST SP 1065 pp. 107-108): every row, for phase and for
// frequency input, to a relative 1e-6 (the published values have 7 significant digits).
#include <QtTest>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "gyroprint/allan/estimators.hpp"
#include "synthetic.hpp"

using namespace gp;

namespace {

std::vector<double> nbs14_10pt_freq() { return {892, 809, 823, 798, 671, 644, 883, 903, 677}; }
std::vector<double> nbs14_10pt_phase() {
    return {0,        103.11111, 123.22222, 157.33333, 166.44444,
            48.55555, -96.33333, -2.22222,  111.88889, 0};
}
using gp::test::nbs14_1000pt_freq;
std::vector<double> diff(const std::vector<double>& x) {
    std::vector<double> y(x.size() - 1);
    for (std::size_t i = 0; i + 1 < x.size(); ++i) y[i] = x[i + 1] - x[i];
    return y;
}

}   // namespace

class TstNbs14 : public QObject {
    Q_OBJECT
private slots:
    void lehmer_sequence() {
        const auto y = nbs14_1000pt_freq();
        QCOMPARE(y[0], 0.5748904731939036);
        QCOMPARE(y[1], 0.18418296993904884);
        QCOMPARE(y[2], 1209410747.0 / 2147483647.0);
        QCOMPARE(y[3], 633705974.0 / 2147483647.0);
    }

    void published_data() {
        QTest::addColumn<QString>("dataset");
        QTest::addColumn<QString>("estimator");
        QTest::addColumn<int>("m");
        QTest::addColumn<double>("expected");
        QTest::addColumn<bool>("as_phase");
        std::ifstream in(GYROPRINT_REFERENCE_DIR "/nbs14-published.csv");
        QVERIFY2(in.good(), "cannot open nbs14-published.csv");
        std::string line;
        std::getline(in, line);   // header
        int rows = 0;
        while (std::getline(in, line)) {
            if (line.empty()) continue;
            std::stringstream ss(line);
            std::string ds, type, tau0, est, m, dev;
            std::getline(ss, ds, ',');
            std::getline(ss, type, ',');
            std::getline(ss, tau0, ',');
            std::getline(ss, est, ',');
            std::getline(ss, m, ',');
            std::getline(ss, dev, ',');
            for (bool as_phase : {true, false}) {
                const std::string name =
                    ds + "/" + est + "/m=" + m + (as_phase ? "/phase-in" : "/freq-in");
                QTest::newRow(name.c_str())
                    << QString::fromStdString(ds) << QString::fromStdString(est) << std::stoi(m)
                    << std::stod(dev) << as_phase;
            }
            ++rows;
        }
        QCOMPARE(rows, 49);
    }
    void published() {
        QFETCH(QString, dataset);
        QFETCH(QString, estimator);
        QFETCH(int, m);
        QFETCH(double, expected);
        QFETCH(bool, as_phase);
        std::vector<double> phase, freq;
        if (dataset == "nbs14_10pt_phase") {
            phase = nbs14_10pt_phase();
            freq = diff(phase);
        } else {
            freq = dataset == "nbs14_10pt_freq" ? nbs14_10pt_freq() : nbs14_1000pt_freq();
            phase = rate_to_phase(freq, 1.0);
        }
        const auto e = parse_estimator(estimator.toStdString());
        QVERIFY(e.has_value());
        DeviationOptions o;
        o.estimator = *e;
        o.kind = as_phase ? DataKind::Angle : DataKind::Rate;
        o.tau0 = 1.0;
        const auto pts =
            compute_deviation(as_phase ? phase : freq, {static_cast<std::size_t>(m)}, o);
        QCOMPARE(pts.size(), std::size_t{1});
        QCOMPARE(pts[0].m, static_cast<std::size_t>(m));
        QCOMPARE(pts[0].tau, static_cast<double>(m));
        QCOMPARE(pts[0].n, number_of_terms(*e, m, phase.size()));
        const double rel = std::fabs(pts[0].dev / expected - 1);
        QVERIFY2(rel < 1e-6, qPrintable(QString("got %1 expected %2 rel %3")
                                            .arg(pts[0].dev, 0, 'g', 12)
                                            .arg(expected, 0, 'g', 12)
                                            .arg(rel)));
    }

    void number_of_terms_n10() {
        // 10 phase points, m = 2 (allantools' ns)
        QCOMPARE(number_of_terms(Estimator::Adev, 2, 10), std::size_t{3});
        QCOMPARE(number_of_terms(Estimator::Oadev, 2, 10), std::size_t{6});
        QCOMPARE(number_of_terms(Estimator::Mdev, 2, 10), std::size_t{5});
        QCOMPARE(number_of_terms(Estimator::Tdev, 2, 10), std::size_t{5});
        QCOMPARE(number_of_terms(Estimator::Hdev, 2, 10), std::size_t{2});
        QCOMPARE(number_of_terms(Estimator::Ohdev, 2, 10), std::size_t{4});
        QCOMPARE(number_of_terms(Estimator::Totdev, 2, 10), std::size_t{8});
        QCOMPARE(max_averaging_factor(Estimator::Oadev, 10), std::size_t{4});
        QCOMPARE(max_averaging_factor(Estimator::Adev, 10), std::size_t{4});
        QCOMPARE(max_averaging_factor(Estimator::Mdev, 10), std::size_t{3});
        QCOMPARE(max_averaging_factor(Estimator::Hdev, 10), std::size_t{3});
        QCOMPARE(max_averaging_factor(Estimator::Ohdev, 10), std::size_t{3});
        QCOMPARE(max_averaging_factor(Estimator::Totdev, 10), std::size_t{9});
        QCOMPARE(max_averaging_factor(Estimator::Oadev, 2), std::size_t{0});
        // every m up to the maximum has at least one term, the next has none
        for (Estimator e : {Estimator::Adev, Estimator::Oadev, Estimator::Mdev, Estimator::Tdev,
                            Estimator::Hdev, Estimator::Ohdev, Estimator::Totdev}) {
            for (std::size_t N : {4u, 5u, 9u, 10u, 11u, 12u, 100u, 1001u}) {
                const std::size_t mx = max_averaging_factor(e, N);
                QVERIFY(mx >= 1);
                QVERIFY(number_of_terms(e, mx, N) >= 1);
                QCOMPARE(number_of_terms(e, mx + 1, N), std::size_t{0});
            }
        }
    }

    void drops_unevaluable_m() {
        const auto y = nbs14_10pt_freq();   // 10 phase points
        DeviationOptions o;
        o.estimator = Estimator::Oadev;
        const auto pts = compute_deviation(y, {0, 1, 2, 4, 5, 100, 2}, o);
        QCOMPARE(pts.size(), std::size_t{3});
        QCOMPARE(pts[0].m, std::size_t{1});
        QCOMPARE(pts[1].m, std::size_t{2});
        QCOMPARE(pts[2].m, std::size_t{4});
        QCOMPARE(pts[2].n, std::size_t{2});
        QVERIFY(compute_deviation(std::vector<double>{1.0}, {1}, o).empty());
        QVERIFY(compute_deviation(std::vector<double>{}, {1}, o).empty());
        o.tau0 = 0;
        QVERIFY_THROWS_EXCEPTION(gp::SettingsError, compute_deviation(y, {1}, o));
    }

    void tdev_is_scaled_mdev_and_tau0() {
        const auto y = nbs14_1000pt_freq();
        DeviationOptions o;
        o.tau0 = 0.01;
        o.estimator = Estimator::Mdev;
        const auto md = compute_deviation(y, {1, 3, 10, 33, 100, 333}, o);
        o.estimator = Estimator::Tdev;
        const auto td = compute_deviation(y, {1, 3, 10, 33, 100, 333}, o);
        QCOMPARE(md.size(), td.size());
        for (std::size_t i = 0; i < md.size(); ++i) {
            QCOMPARE(td[i].tau, md[i].m * 0.01);
            QVERIFY(std::fabs(td[i].dev / (md[i].dev * md[i].tau / std::sqrt(3.0)) - 1) < 1e-13);
        }
    }
};

QTEST_APPLESS_MAIN(TstNbs14)
#include "tst_nbs14.moc"
