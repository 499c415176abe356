// Tau grids and their parser.
#include <QtTest>

#include <vector>

#include "gyroprint/allan/estimators.hpp"
#include "gyroprint/allan/tau_grid.hpp"
#include "gyroprint/common/error.hpp"

using namespace gp;
using V = std::vector<std::size_t>;

class TstTauGrid : public QObject {
    Q_OBJECT
private slots:
    void octave() {
        QCOMPARE(make_tau_grid(parse_tau_grid("octave"), 100), (V{1, 2, 4, 8, 16, 32, 64}));
        QCOMPARE(make_tau_grid(parse_tau_grid("octave"), 64), (V{1, 2, 4, 8, 16, 32, 64}));
        QCOMPARE(make_tau_grid(parse_tau_grid(" Octave "), 1), (V{1}));
        QCOMPARE(make_tau_grid(parse_tau_grid("octave"), 0), V{});
    }
    void decade() {
        QCOMPARE(make_tau_grid(parse_tau_grid("decade"), 499),
                 (V{1, 2, 4, 10, 20, 40, 100, 200, 400}));
        QCOMPARE(make_tau_grid(parse_tau_grid("decade"), 1000),
                 (V{1, 2, 4, 10, 20, 40, 100, 200, 400, 1000}));
        QCOMPARE(make_tau_grid(parse_tau_grid("DECADE"), 3), (V{1, 2}));
    }
    void all() {
        QCOMPARE(make_tau_grid(parse_tau_grid("all"), 5), (V{1, 2, 3, 4, 5}));
        // with the estimator limit: 10 phase points, oadev m_max = 4
        QCOMPARE(make_tau_grid(parse_tau_grid("all"), max_averaging_factor(Estimator::Oadev, 10)),
                 (V{1, 2, 3, 4}));
    }
    void explicit_list() {
        const auto s = parse_tau_grid("10, 1,2 ,4,4");
        QCOMPARE(s.kind, TauGridKind::Explicit);
        QCOMPARE(s.explicit_m, (V{10, 1, 2, 4, 4}));
        QCOMPARE(make_tau_grid(s, 8), (V{1, 2, 4}));   // sorted, unique, within max
        QCOMPARE(make_tau_grid(parse_tau_grid("7"), 100), (V{7}));
    }
    void per_decade() {
        const auto s = parse_tau_grid("per-decade:5");
        QCOMPARE(s.per_decade, 5);
        // round(10^(k/5)) = 1, 2 (1.58), 3 (2.51), 4 (3.98), 6 (6.31), 10, 16, 25, 40, 63, 100
        QCOMPARE(make_tau_grid(s, 100), (V{1, 2, 3, 4, 6, 10, 16, 25, 40, 63, 100}));
        TauGridSpec t;
        t.per_decade = 20;   // rounding collisions removed
        const auto g = make_tau_grid(t, 1000);
        QCOMPARE(g.front(), std::size_t{1});
        QCOMPARE(g.back(), std::size_t{1000});
        for (std::size_t i = 1; i < g.size(); ++i) QVERIFY(g[i] > g[i - 1]);
    }
    void bad_text_data() {
        QTest::addColumn<QString>("text");
        for (const char* t :
             {"", "   ", "octaves", "1,,2", "1,2,", ",1", "0", "1,0", "-1", "1.5", "abc", "2 4",
              "per-decade:", "per-decade:0", "per-decade:x", "99999999999999999999"})
            QTest::newRow(t[0] ? t : "(empty)") << QString(t);
    }
    void bad_text() {
        QFETCH(QString, text);
        bool thrown = false;
        try {
            parse_tau_grid(text.toStdString());
        } catch (const SettingsError& e) {
            thrown = true;
            const QString msg = e.what();
            QVERIFY2(msg.contains("tau grid") && msg.contains("octave"), qPrintable(msg));
        }
        QVERIFY(thrown);
    }
};

QTEST_APPLESS_MAIN(TstTauGrid)
#include "tst_tau_grid.moc"
