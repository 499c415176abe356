#pragma once
// IEEE Std 952 gyro noise coefficients from an Allan variance curve of a rate signal.
// Internally SI: Q [rad], N [rad/sqrt(s)], B [rad/s], K [rad/s/sqrt(s)], R [rad/s^2].
// Model: sigma^2(tau) = 3Q^2/tau^2 + N^2/tau + (2 ln2/pi) B^2 + K^2 tau/3 + R^2 tau^2/2.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gyroprint/allan/estimators.hpp"
#include "gyroprint/recording/units.hpp"

namespace gp {

enum class NoiseMethod { Slope, Fit };
std::optional<NoiseMethod> parse_noise_method(std::string_view s);

struct Coefficient {
    std::optional<double> value;   // SI; nullopt = not observable in this data
    std::optional<double> sigma;   // 1-sigma uncertainty, SI (when the method gives one)
    double tau_s = 0;              // tau of the read-off point (slope method), 0 if none
};

struct NoiseCoefficients {
    Coefficient Q, N, B, K, R;
    NoiseMethod method = NoiseMethod::Fit;
};

// `curve` holds deviations of a rate signal in rad/s (use to_rad_per_s to convert).
NoiseCoefficients estimate_noise(const std::vector<DeviationPoint>& curve, NoiseMethod method);

// Unit conversion of each coefficient from SI.
struct IeeeUnits {
    static double Q_arcsec(double q_rad);
    static double N_deg_per_sqrt_h(double n_si);
    static double B_deg_per_h(double b_si);
    static double K_deg_per_h_per_sqrt_h(double k_si);
    static double R_deg_per_h2(double r_si);
};

// Allan variance of the model at tau for the given SI coefficients (absent terms = 0).
double model_avar(const NoiseCoefficients& c, double tau);

} // namespace gp
