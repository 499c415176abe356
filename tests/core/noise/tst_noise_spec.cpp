// Spec limits (gyroprint/noise/noise_spec.hpp) against hand-made coefficients: bounds are
// inclusive, axis limits replace the global ones, and a term without a value passes a max only
// through its upper bound and never passes a min. Also the accelerometer unit conversions.
#include <QtTest>

#include "gyroprint/common/error.hpp"
#include "gyroprint/noise/noise_spec.hpp"
#include "gyroprint/recording/sensor_columns.hpp"

using namespace gp;

namespace {

// N = 0.5 deg/sqrt(h) exactly as the summary prints it; B not observable, bounded at 2 deg/h.
NoiseCoefficients unit(double n_deg_per_sqrt_h, std::optional<double> b_bound_deg_per_h) {
    NoiseCoefficients c;
    c.N.value = n_deg_per_sqrt_h / IeeeUnits::N_deg_per_sqrt_h(1.0);
    if (b_bound_deg_per_h) c.B.upper_95 = *b_bound_deg_per_h / IeeeUnits::B_deg_per_h(1.0);
    return c;
}

}   // namespace

class TestNoiseSpec : public QObject {
    Q_OBJECT
private slots:
    void limitsAreInclusiveAndPerAxis() {
        const NoiseSpec s = parse_noise_spec(R"({"N_deg_per_sqrt_h": {"min": 0.1, "max": 0.5},
            "axes": {"Gyro_Z": {"N_deg_per_sqrt_h": {"max": 0.3}}}})",
                                             "spec.json");
        QVERIFY(check_against_spec(unit(0.5, {}), "Gyro_X", s).pass);
        QVERIFY(check_against_spec(unit(0.1, {}), "Gyro_X", s).pass);
        const SpecVerdict hi = check_against_spec(unit(0.51, {}), "Gyro_X", s);
        QVERIFY(!hi.pass);
        QCOMPARE(hi.failed_terms, std::vector<std::string>{"N_deg_per_sqrt_h"});
        QCOMPARE(hi.reasons.front(), std::string("N_deg_per_sqrt_h 0.51 > max 0.5"));
        QVERIFY(!check_against_spec(unit(0.05, {}), "Gyro_X", s).pass);
        // Gyro_Z's own limit replaces min and max: 0.05 passes there, 0.4 does not.
        QVERIFY(check_against_spec(unit(0.05, {}), "Gyro_Z", s).pass);
        QVERIFY(!check_against_spec(unit(0.4, {}), "Gyro_Z", s).pass);
    }

    void unobservableTerms() {
        const NoiseSpec max = parse_noise_spec(R"({"B_deg_per_h": {"max": 3}})", "s");
        QVERIFY(check_against_spec(unit(0.2, 2.0), "x", max).pass);
        QVERIFY(check_against_spec(unit(0.2, 3.0), "x", max).pass);
        const SpecVerdict over = check_against_spec(unit(0.2, 4.0), "x", max);
        QVERIFY(!over.pass);
        QCOMPARE(over.reasons.front(),
                 std::string("B_deg_per_h not observable, upper bound 4 > max 3"));
        QVERIFY(!check_against_spec(unit(0.2, {}), "x", max).pass);   // no bound: cannot be shown
        const NoiseSpec min = parse_noise_spec(R"({"B_deg_per_h": {"min": 0.001}})", "s");
        QVERIFY(!check_against_spec(unit(0.2, 2.0), "x", min).pass);
    }

    void badSpecs() {
        for (const char* text :
             {R"([])", R"({"B_deg_per_h": 3})", R"({"B_deg_per_h": {}})", R"({"axes": []})",
              R"({"B_deg_per_h": {"max": null}})", R"({"axes": {"x": {"axes": {}}}})"})
            QVERIFY_THROWS_EXCEPTION(InputError, parse_noise_spec(text, "spec.json"));
        try {
            parse_noise_spec(R"({"K": {"max": 1}})", "lot/spec.json");
            QFAIL("accepted an unknown key");
        } catch (const InputError& e) {
            QCOMPARE(e.where(), std::string("lot/spec.json"));
            QVERIFY(std::string(e.what()).find("unknown key \"K\"") != std::string::npos);
        }
    }

    void accelerometerUnits() {
        QCOMPARE(parse_accel_unit("g"), std::optional(AccelUnit::G));
        QCOMPARE(parse_accel_unit("mg"), std::optional(AccelUnit::MilliG));
        QCOMPARE(parse_accel_unit("\xC2\xB5g"), std::optional(AccelUnit::MicroG));
        QCOMPARE(parse_accel_unit("m s^-2"), std::optional(AccelUnit::MetrePerSec2));
        QCOMPARE(parse_accel_unit("m/s\xC2\xB2"), std::optional(AccelUnit::MetrePerSec2));
        QVERIFY(!parse_accel_unit("rad/s"));
        QCOMPARE(to_m_per_s2(AccelUnit::G), 9.80665);
        QCOMPARE(to_m_per_s2(AccelUnit::MilliG), 9.80665e-3);
    }
};

QTEST_GUILESS_MAIN(TestNoiseSpec)
#include "tst_noise_spec.moc"
