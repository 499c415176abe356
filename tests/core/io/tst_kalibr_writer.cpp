// The Kalibr imu.yaml writer (gyroprint/io/kalibr_writer.hpp) against hand-computed values:
// coefficients given in IEEE units (deg/sqrt(h), deg/h/sqrt(h)) turned into SI, the fields
// Kalibr reads, the "largest axis" rule, the explicit not-observable output, and the whole path
// from a deg/h recording of known angle random walk.
#include <QtTest>

#include <cmath>
#include <map>
#include <sstream>

#include "gyroprint/common/error.hpp"
#include "gyroprint/io/kalibr_writer.hpp"
#include "gyroprint/noise/series_noise.hpp"
#include "synthetic.hpp"

using namespace gp;

namespace {

constexpr double kPi = 3.14159265358979323846;
// IEEE units to SI by hand: 1 deg/sqrt(h) = (pi/180) rad / sqrt(3600 s) = pi/180/60 rad/sqrt(s);
// 1 deg/h/sqrt(h) = (pi/180)/3600 rad/s / sqrt(3600 s) = pi/180/3600/60 rad/s/sqrt(s).
double n_from_deg_per_sqrt_h(double v) { return v * kPi / 180.0 / 60.0; }
double k_from_deg_per_h_per_sqrt_h(double v) { return v * kPi / 180.0 / 3600.0 / 60.0; }

NoiseCoefficients coefficients(std::optional<double> n_si, std::optional<double> k_si) {
    NoiseCoefficients c;
    c.N.value = n_si;
    c.K.value = k_si;
    c.B.value = 1e-5;   // present but not a Kalibr field
    return c;
}

// key -> value for the non-comment lines; every other line must be a comment.
std::map<std::string, std::string> fields(const std::string& yaml,
                                          bool* only_comments_else = nullptr) {
    std::map<std::string, std::string> out;
    std::istringstream in(yaml);
    std::string line;
    bool ok = true;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        const auto colon = line.find(':');
        if (colon == std::string::npos) {
            ok = false;
            continue;
        }
        std::string value = line.substr(colon + 1, line.find('#') == std::string::npos
                                                       ? std::string::npos
                                                       : line.find('#') - colon - 1);
        value.erase(0, value.find_first_not_of(' '));
        value.erase(value.find_last_not_of(' ') + 1);
        out[line.substr(0, colon)] = value;
    }
    if (only_comments_else) *only_comments_else = ok;
    return out;
}

bool contains(const std::string& s, const std::string& part) {
    return s.find(part) != std::string::npos;
}

}   // namespace

class TestKalibrWriter : public QObject {
    Q_OBJECT
private slots:
    void handComputedFieldsFromIeeeUnits() {
        // gx: N 0.15 deg/sqrt(h), K 0.5 deg/h/sqrt(h); gy: N 0.3 deg/sqrt(h), K 0.02 deg/h/sqrt(h).
        const std::vector<KalibrAxis> axes{
            {"gx", coefficients(n_from_deg_per_sqrt_h(0.15), k_from_deg_per_h_per_sqrt_h(0.5))},
            {"gy", coefficients(n_from_deg_per_sqrt_h(0.3), k_from_deg_per_h_per_sqrt_h(0.02))},
            {"gz", std::nullopt}};
        const std::string yaml = kalibr_imu_yaml(axes, 200.0, {"from a test", "second line"});
        bool clean = false;
        const auto f = fields(yaml, &clean);
        QVERIFY2(clean, yaml.c_str());
        QCOMPARE(int(f.size()), 3);
        // 0.3 * pi/180/60 = 8.726646e-05 rad/s/sqrt(Hz): the larger N (gy).
        QCOMPARE(f.at("gyroscope_noise_density"), std::string("8.726646e-05"));
        // 0.5 * pi/180/3600/60 = 4.040114e-08 rad/s^2/sqrt(Hz): the larger K (gx). Each field
        // takes its own largest axis.
        QCOMPARE(f.at("gyroscope_random_walk"), std::string("4.040114e-08"));
        QCOMPARE(f.at("update_rate"), std::string("200"));
        // Every axis in a comment: 0.15 deg/sqrt(h) = 4.363323e-05, 0.02 deg/h/sqrt(h) = 1.616046e-09.
        QVERIFY2(contains(yaml, "#   gx: noise density 4.363323e-05, random walk 4.040114e-08\n"),
                 yaml.c_str());
        QVERIFY2(contains(yaml, "#   gy: noise density 8.726646e-05, random walk 1.616046e-09\n"),
                 yaml.c_str());
        QVERIFY(contains(yaml, "#   gz: not analysed\n"));
        QVERIFY(contains(yaml, "# from a test\n# second line\n"));
        QVERIFY(contains(yaml, "[ rad / s / sqrt(Hz) ]"));
        QVERIFY(contains(yaml, "[ rad / s^2 / sqrt(Hz) ]"));
        QVERIFY(!contains(yaml, "not observable"));
        QVERIFY(!contains(yaml, ".nan"));
        // The SI numbers go back to the IEEE inputs through the core's own conversion.
        QVERIFY(std::abs(IeeeUnits::N_deg_per_sqrt_h(8.726646e-05) / 0.3 - 1) < 1e-6);
        QVERIFY(std::abs(IeeeUnits::K_deg_per_h_per_sqrt_h(4.040114e-08) / 0.5 - 1) < 1e-6);
    }

    void notObservableIsNanWithAComment() {
        const double nan = std::numeric_limits<double>::quiet_NaN();
        // No K on any axis (one absent, one NaN): .nan and the explicit comment; N stays.
        const std::vector<KalibrAxis> noK{{"x", coefficients(2e-4, std::nullopt)},
                                          {"y", coefficients(1e-4, nan)}};
        const std::string a = kalibr_imu_yaml(noK, 100.0);
        QCOMPARE(fields(a).at("gyroscope_random_walk"), std::string(".nan"));
        QCOMPARE(fields(a).at("gyroscope_noise_density"), std::string("2.000000e-04"));
        QVERIFY(contains(a, "# gyroscope_random_walk is not observable in this recording"));
        QVERIFY(!contains(a, "# gyroscope_noise_density is not observable"));
        QVERIFY(contains(a, "#   y: noise density 1.000000e-04, random walk .nan\n"));
        // K on one axis only: that value, no comment.
        const std::vector<KalibrAxis> oneK{{"x", coefficients(2e-4, std::nullopt)},
                                           {"y", coefficients(1e-4, 3e-7)}};
        QCOMPARE(fields(kalibr_imu_yaml(oneK, 100.0)).at("gyroscope_random_walk"),
                 std::string("3.000000e-07"));
        // Neither N nor K.
        const std::string b =
            kalibr_imu_yaml({{"x", coefficients(std::nullopt, std::nullopt)}}, 100.0);
        QCOMPARE(fields(b).at("gyroscope_noise_density"), std::string(".nan"));
        QCOMPARE(fields(b).at("gyroscope_random_walk"), std::string(".nan"));
        QVERIFY(contains(b, "# gyroscope_noise_density is not observable in this recording"));
    }

    // Each field names the axis it comes from, and the axes without a value are listed.
    void namesTheSourceAndTheAxesWithoutValue() {
        const std::vector<KalibrAxis> axes{{"x", coefficients(2e-4, std::nullopt)},
                                           {"y", coefficients(1e-4, 3e-7)},
                                           {"z", coefficients(std::nullopt, 1e-7)}};
        const std::string yaml = kalibr_imu_yaml(axes, 100.0);
        QCOMPARE(fields(yaml).at("gyroscope_noise_density"), std::string("2.000000e-04"));
        QCOMPARE(fields(yaml).at("gyroscope_random_walk"), std::string("3.000000e-07"));
        QVERIFY2(
            contains(yaml, "# gyroscope_noise_density is the value of x (the largest of x, y)\n"),
            yaml.c_str());
        QVERIFY2(
            contains(yaml, "# gyroscope_random_walk is the value of y (the largest of y, z)\n"),
            yaml.c_str());
        QVERIFY2(contains(yaml, "# no noise density (N not observable) on: z\n"), yaml.c_str());
        QVERIFY2(contains(yaml, "# no random walk (K not observable) on: x\n"), yaml.c_str());
        QVERIFY(contains(yaml, "#   z: noise density .nan, random walk 1.000000e-07\n"));
        // Not observable anywhere: the comment names the axes.
        const std::string none = kalibr_imu_yaml(
            {{"x", coefficients(2e-4, std::nullopt)}, {"y", coefficients(1e-4, std::nullopt)}},
            100.0);
        QVERIFY2(contains(none,
                          "# gyroscope_random_walk is not observable in this recording (no +1/2 "
                          "slope region on x, y)"),
                 none.c_str());
        QVERIFY(!contains(none, "# no random walk"));
        const std::string oneK = kalibr_imu_yaml(
            {{"x", coefficients(2e-4, std::nullopt)}, {"y", coefficients(1e-4, 3e-7)}}, 100.0);
        QVERIFY2(
            contains(oneK,
                     "# gyroscope_random_walk is the value of y (the only axis with a value)\n"),
            oneK.c_str());
    }

    // An accelerometer axis is listed as skipped and never written as gyroscope noise, even
    // when it is the noisiest; only accelerometer axes is an error.
    void accelerometerAxesAreNeverGyroscopeNoise() {
        const std::vector<KalibrAxis> axes{{"Gyro_X", coefficients(1e-4, 1e-7)},
                                           {"Accel_X", coefficients(5e-3, 1e-5)},
                                           {"Gyro_Y", coefficients(2e-4, 2e-7)},
                                           {"a_RS_S_z", coefficients(9e-3, 9e-5)}};
        const std::string yaml = kalibr_imu_yaml(axes, 100.0);
        QCOMPARE(fields(yaml).at("gyroscope_noise_density"), std::string("2.000000e-04"));
        QCOMPARE(fields(yaml).at("gyroscope_random_walk"), std::string("2.000000e-07"));
        QVERIFY2(contains(yaml, "#   Accel_X: skipped, an accelerometer axis (not a gyroscope)\n"),
                 yaml.c_str());
        QVERIFY(contains(yaml, "#   a_RS_S_z: skipped, an accelerometer axis (not a gyroscope)\n"));
        QVERIFY(contains(yaml, "(the largest of Gyro_X, Gyro_Y)"));
        QVERIFY(!contains(yaml, "5.000000e-03"));
        try {
            kalibr_imu_yaml({{"Accel_X", coefficients(5e-3, 1e-5)}}, 100.0);
            QFAIL("an accelerometer axis was written");
        } catch (const SettingsError& e) {
            QVERIFY2(contains(e.what(), "no analysed gyro axis (Accel_X: accelerometer"), e.what());
        }
    }

    void updateRateAndBadInput() {
        const std::vector<KalibrAxis> one{{"x", coefficients(1e-4, 1e-6)}};
        QCOMPARE(fields(kalibr_imu_yaml(one, 99.5)).at("update_rate"), std::string("99.5"));
        QCOMPARE(fields(kalibr_imu_yaml(one, 1000.0 / 3.0)).at("update_rate"),
                 std::string("333.3333333"));
        QVERIFY_THROWS_EXCEPTION(SettingsError, kalibr_imu_yaml(one, 0.0));
        QVERIFY_THROWS_EXCEPTION(SettingsError,
                                 kalibr_imu_yaml(one, std::numeric_limits<double>::quiet_NaN()));
        QVERIFY_THROWS_EXCEPTION(SettingsError, kalibr_imu_yaml({{"x", std::nullopt}}, 100.0));
        QVERIFY_THROWS_EXCEPTION(SettingsError, kalibr_imu_yaml({}, 100.0));
    }

    void degPerHourRecordingOfKnownArw() {
        // White rate noise of N = 1e-4 rad/sqrt(s) at 100 Hz, stored in deg/h: the density must
        // come out in rad/s/sqrt(Hz), the same as from the rad/s series.
        test::SyntheticGyro g;
        g.rate_hz = 100;
        g.N = 1e-4;
        const auto rad = test::synthesize_rate(g, 200000, 7);
        std::vector<double> degh(rad.size());
        for (std::size_t i = 0; i < rad.size(); ++i) degh[i] = rad[i] * 180.0 / kPi * 3600.0;
        const auto a =
            analyse_series_noise(degh, 100, RateUnit::DegPerHour, NoiseMethod::Fit).coefficients;
        const auto b =
            analyse_series_noise(rad, 100, RateUnit::RadPerSec, NoiseMethod::Fit).coefficients;
        const double n_degh =
            std::stod(fields(kalibr_imu_yaml({{"z", a}}, 100)).at("gyroscope_noise_density"));
        const double n_rad =
            std::stod(fields(kalibr_imu_yaml({{"z", b}}, 100)).at("gyroscope_noise_density"));
        QVERIFY2(std::abs(n_degh / 1e-4 - 1) < 0.05, qPrintable(QString::number(n_degh)));
        QVERIFY2(std::abs(n_degh / n_rad - 1) < 1e-5,
                 qPrintable(QStringLiteral("%1 vs %2").arg(n_degh).arg(n_rad)));
    }
};

QTEST_APPLESS_MAIN(TestKalibrWriter)
#include "tst_kalibr_writer.moc"
