// Coefficients on what real sensors do that textbook signals do not: an internal averaging or
// low-pass filter, tones, an output LSB, a warm-up transient, and two real ADIS16405
// recordings. Everything goes through analyse_series_noise, the path `gyroprint-cli noise`,
// EMDAV level 0 and the GUI's table share. Known-truth signals are checked against their
// coefficients; the real recordings against the conventional read-off this test computes
// from the curve itself and against the datasheet's typical figures.
#include <QtTest>

#include <cmath>
#include <numbers>
#include <vector>

#include "gyroprint/io/recording_reader.hpp"
#include "gyroprint/noise/series_noise.hpp"
#include "gyroprint/spectrum/welch_psd.hpp"
#include "gzip_file.hpp"
#include "synthetic.hpp"

using namespace gp;

namespace {

constexpr double kRate = 100.0;
constexpr double kN = 2e-3;   // rad/sqrt(s), ~6.9 deg/sqrt(h)

std::vector<double> white(std::size_t n, std::uint64_t seed, double N = kN) {
    auto w = gp::test::white_noise(n, seed);
    for (double& v : w) v *= N * std::sqrt(kRate);   // white rate of PSD N^2 (two-sided)
    return w;
}

std::vector<double> moving_average(const std::vector<double>& x, int taps) {
    std::vector<double> y(x.size());
    double s = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        s += x[i];
        if (i >= std::size_t(taps)) s -= x[i - std::size_t(taps)];
        y[i] = s / taps;   // unit DC gain: the white PSD at low frequency, so N, is kept
    }
    return y;
}

// First-order low-pass (unit DC gain) at fc.
std::vector<double> low_pass(const std::vector<double>& x, double fc) {
    const double a = std::exp(-2 * std::numbers::pi * fc / kRate);
    std::vector<double> y(x.size());
    double s = 0;
    for (std::size_t i = 0; i < x.size(); ++i) y[i] = s = a * s + (1 - a) * x[i];
    return y;
}

double rel(double got, double truth) { return std::abs(got / truth - 1.0); }

void expectN(const SeriesNoise& s, double truth, double tol, const char* what) {
    const auto& n = s.coefficients.N;
    QVERIFY2(n.value.has_value(), what);
    if (!(rel(*n.value, truth) <= tol))
        QFAIL(qPrintable(QString("%1: N %2, truth %3 (%4 %)")
                             .arg(what)
                             .arg(*n.value)
                             .arg(truth)
                             .arg(100 * (*n.value / truth - 1))));
}

QString gunzip(const QString& gz, const QTemporaryDir& dir) {
    const QString out = dir.filePath(QFileInfo(gz).completeBaseName());
    return gyroprint::test::gunzip_file(gz.toStdString(), out.toStdString()) ? out : QString();
}

}   // namespace

class TstNoiseRealSensors : public QObject {
    Q_OBJECT
private slots:
    // White rate noise through 2..8-tap moving averages: the concave start is left out and N
    // read within 3 % by both methods (before: the fit returned nothing at 4 taps).
    void movingAverageFilter() {
        for (int taps : {2, 4, 8}) {
            const auto x = moving_average(white(400'000, 10 + taps), taps);
            for (auto m : {NoiseMethod::Fit, NoiseMethod::Slope}) {
                const auto s = analyse_series_noise(x, kRate, RateUnit::RadPerSec, m);
                const QByteArray what = QByteArray("MA ") + QByteArray::number(taps) + " " +
                                        noise_method_name(m).data();
                expectN(s, kN, 0.03, what.constData());
                QVERIFY2(!s.coefficients.Q.value, what.constData());
                QVERIFY(s.coefficients.Q.upper_95.has_value());
                if (m == NoiseMethod::Fit && taps >= 4)
                    QVERIFY2(!s.coefficients.warnings.empty(), what.constData());
            }
        }
    }

    // First-order low-pass at 0.05 .. 0.4 fs.
    void lowPassFilter() {
        for (double f : {0.05, 0.1, 0.4}) {
            const auto x = low_pass(white(400'000, 77), f * kRate);
            const auto s = analyse_series_noise(x, kRate, RateUnit::RadPerSec, NoiseMethod::Fit);
            expectN(s, kN, 0.03, qPrintable(QString("low-pass %1 fs").arg(f)));
            QVERIFY(!s.coefficients.Q.value);
        }
    }

    // A 20 Hz tone 14x the PSD background: found (frequency, amplitude), its taus left out,
    // N unbiased and no spurious Q from the tone's tau^-1 tail.
    void toneIsFoundAndKeptOut() {
        auto x = white(600'000, 5);
        const double amp = 0.02;   // rad/s
        for (std::size_t i = 0; i < x.size(); ++i)
            x[i] += amp * std::sin(2 * std::numbers::pi * 20.0 * double(i) / kRate + 0.3);
        const auto s = analyse_series_noise(x, kRate, RateUnit::RadPerSec, NoiseMethod::Fit);
        QCOMPARE(s.features.tones.size(), std::size_t(1));
        QVERIFY(rel(s.features.tones[0].freq_hz, 20.0) < 0.005);
        QVERIFY2(rel(s.features.tones[0].amplitude, amp) < 0.1,
                 qPrintable(QString::number(s.features.tones[0].amplitude)));
        expectN(s, kN, 0.03, "tone");
        QVERIFY(!s.coefficients.Q.value);
        QVERIFY(s.coefficients.tau_lo > 0.1);
        // Pure white noise: no tone.
        QVERIFY(
            analyse_series_noise(white(600'000, 6), kRate, RateUnit::RadPerSec, NoiseMethod::Fit)
                .features.tones.empty());
    }

    // A tone 4x the noise's sample sd dominates the curve up to ~40 s: on a 60 s record it cannot
    // be cut away; its Allan variance is taken off instead, so its tau^-2 tail is no Q and N
    // is not lost.
    void dominantToneOnAShortRecord() {
        auto x = white(6000, 3, 0.05 / std::sqrt(kRate));
        for (std::size_t i = 0; i < x.size(); ++i)
            x[i] += 0.2 * std::sin(2 * std::numbers::pi * 7.0 * double(i) / kRate);
        const auto s = analyse_series_noise(x, kRate, RateUnit::RadPerSec, NoiseMethod::Fit);
        QCOMPARE(s.features.tones.size(), std::size_t(1));
        QVERIFY(!s.coefficients.Q.value);
        QVERIFY(s.coefficients.N.value.has_value());
        QVERIFY2(rel(*s.coefficients.N.value, 0.05 / std::sqrt(kRate)) < 0.3,
                 qPrintable(QString::number(*s.coefficients.N.value)));
        QVERIFY(!s.coefficients.warnings.empty());
    }

    // An output LSB is found exactly and the Q it implies is LSB * tau0 / sqrt(12); samples
    // printed to many digits are not "quantised".
    void lsbDetection() {
        auto x = white(200'000, 9, 0.05);   // rad/s noise far above the LSB below
        const double lsb = 0.01;
        for (double& v : x) v = lsb * std::round(v / lsb) + 0.3;
        auto f = detect_sensor_features(x, kRate);
        QVERIFY(f.lsb.has_value());
        QVERIFY(std::abs(*f.lsb / lsb - 1) < 1e-9);
        QCOMPARE(quantization_from_lsb(0.05, 0.01), 0.05 * 0.01 / std::sqrt(12.0));
        f = detect_sensor_features(white(200'000, 9), kRate);
        QVERIFY(!f.lsb.has_value());
    }

    // A warm-up transient (exponential settling over the first 5 % of the record) is reported.
    void warmupDetection() {
        auto x = white(360'000, 11);
        const double settle = 60;   // s
        for (std::size_t i = 0; i < x.size(); ++i)
            x[i] += 0.05 * std::exp(-double(i) / kRate / settle);
        const auto f = detect_sensor_features(x, kRate);
        QVERIFY(f.warmup_s.has_value());
        QVERIFY2(*f.warmup_s > 60 && *f.warmup_s < 900, qPrintable(QString::number(*f.warmup_s)));
        QVERIFY(!detect_sensor_features(white(360'000, 12), kRate).warmup_s.has_value());
    }

    // Absent terms carry a 95 % bound that holds (truth below it), and the term's tau range.
    void boundsCoverTruth() {
        gp::test::SyntheticGyro g;
        g.rate_hz = kRate;
        g.N = kN;
        g.K = 2e-6;   // hidden in 1e5 samples
        int covered = 0;
        for (std::uint64_t seed = 1; seed <= 10; ++seed) {
            const auto x = gp::test::synthesize_rate(g, 100'000, seed);
            const auto s = analyse_series_noise(x, kRate, RateUnit::RadPerSec, NoiseMethod::Fit);
            const auto& k = s.coefficients.K;
            if (k.value) continue;
            QVERIFY(k.upper_95.has_value());
            QVERIFY(k.tau_hi > 0);
            QVERIFY(!k.note.empty());
            if (*k.upper_95 >= g.K) ++covered;
        }
        QVERIFY2(covered >= 9, qPrintable(QString::number(covered)));
    }

    // The user's tau limits are applied and impossible ones are errors.
    void tauLimits() {
        const auto x = white(100'000, 3);
        SeriesNoiseSettings st;
        st.tau_min_s = 0.5;
        st.tau_max_s = 20;
        const auto s = analyse_series_noise(x, kRate, RateUnit::RadPerSec, st);
        QVERIFY(s.coefficients.tau_lo >= 0.5 - 1e-12);
        QVERIFY(s.coefficients.tau_hi <= 20 + 1e-12);
        expectN(s, kN, 0.05, "tau limits");
        st.tau_min_s = 30;
        st.tau_max_s = 10;
        QVERIFY_THROWS_EXCEPTION(SettingsError,
                                 analyse_series_noise(x, kRate, RateUnit::RadPerSec, st));
    }

    // Welch PSD of white noise: flat at 2 N^2 (one-sided), Parseval within 2 %.
    void welchOfWhiteNoise() {
        const auto x = white(1 << 18, 21);
        const auto p = welch_psd(x, kRate, 1024);
        double mean = 0;
        for (double v : p.psd) mean += v;
        mean /= double(p.psd.size());
        QVERIFY2(rel(mean, 2 * kN * kN) < 0.02, qPrintable(QString::number(mean / (2 * kN * kN))));
        QCOMPARE(p.freq_hz.front(), kRate / 1024);
        QCOMPARE(p.freq_hz.back(), kRate / 2);
    }

    // Two real ADIS16405 units, three gyro axes each (100 Hz, 2.8 h, 0.05 deg/s LSB).
    void adis16405() {
        QTemporaryDir tmp;
        for (const char* unit : {"adis16405_unit3", "adis16405_unit4"}) {
            const QString csv =
                gunzip(QString(GYROPRINT_TEST_DATA) + "/real/" + unit + ".csv.gz", tmp);
            QVERIFY2(!csv.isEmpty(), "cannot decompress the fixture");
            ReadOptions ro;
            ro.rate_hz = 100;
            ro.columns = {"Gyro_X", "Gyro_Y", "Gyro_Z"};
            const Recording rec = read_recording(csv.toStdString(), ro);
            QCOMPARE(rec.channels.size(), std::size_t(3));
            for (const auto& ch : rec.channels) {
                const QString what = QString("%1 %2").arg(unit).arg(ch.name.c_str());
                const auto s = analyse_series_noise(ch.samples, 100, ch.unit, NoiseMethod::Fit);
                const auto& c = s.coefficients;
                // Conventional read-off from the curve: N = sigma(1 s) (the -1/2 line there),
                // B = min sigma / 0.664 over the taus of >= 10 averages.
                double at1 = 0, low = 1e9;
                for (const auto& p : s.curve) {
                    if (std::abs(p.tau - 1.0) < 1e-9) at1 = p.dev;
                    if (p.tau <= 1000 && p.dev < low) low = p.dev;
                }
                const double n_read = at1 * 60;   // deg/s * sqrt(s) -> deg/sqrt(h)
                const double b_read = low / kBiasInstabilityFactor * 3600;
                QVERIFY2(c.N.value, qPrintable(what));
                const double n = IeeeUnits::N_deg_per_sqrt_h(*c.N.value);
                QVERIFY2(rel(n, n_read) < 0.05,
                         qPrintable(what + QString(": N %1 read %2").arg(n).arg(n_read)));
                QVERIFY2(n > 1.5 && n < 3.5, qPrintable(what));   // datasheet typical 2 deg/sqrt(h)
                QVERIFY2(c.B.value, qPrintable(what + " B"));
                const double b = IeeeUnits::B_deg_per_h(*c.B.value);
                // min/0.664 is the datasheet read-off; the fit's flat level over the floor stays near it.
                QVERIFY2(b <= 1.2 * b_read && b >= 0.7 * b_read,
                         qPrintable(what + QString(": B %1 read %2").arg(b).arg(b_read)));
                QVERIFY(c.adev_min.has_value());
                const double min_dps = c.adev_min->dev * 180 / std::numbers::pi;
                QVERIFY2(min_dps > 0.0035 && min_dps < 0.014,
                         qPrintable(what));   // datasheet 0.007 deg/s
                QVERIFY2(!c.Q.value, qPrintable(what + " Q"));
                QVERIFY(s.features.lsb.has_value());
                QVERIFY(std::abs(*s.features.lsb - 0.05) < 1e-9);
                if (ch.name == "Gyro_Z") {
                    QVERIFY2(!s.features.tones.empty(), qPrintable(what));
                    QVERIFY(std::abs(s.features.tones[0].freq_hz - 20) < 1.0);
                }
            }
        }
    }
};

QTEST_APPLESS_MAIN(TstNoiseRealSensors)
#include "tst_noise_real_sensors.moc"
