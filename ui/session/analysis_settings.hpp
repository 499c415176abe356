#pragma once
// The analysis settings a user picks in the settings panel, persisted with QSettings, and the
// ones a results file was analysed with (session_file.hpp: the core's JSON schema).
#include <QString>
#include <cstdint>

#include "gyroprint/emdav/emdav.hpp"

class QSettings;

namespace gp::ui {

enum class DisplayUnits { Ieee, Si };

struct AnalysisSettings {
    Estimator estimator = Estimator::Oadev;
    // "octave", "decade", "10/decade", "20/decade", "all"
    QString tau_grid = QStringLiteral("octave");
    EmdMethod method = EmdMethod::Emd;
    StopRule rule = StopRule::Sd;   // the paper's criterion
    double sd_threshold = 0.2;
    int max_imfs = 0;               // 0 = automatic
    int ensemble_trials = 50;
    NoiseMethod noise = NoiseMethod::Fit;
    // Taus level 0's coefficients may use (s); 0 = automatic (gyroprint-cli --tau-min/--tau-max).
    double tau_min_s = 0, tau_max_s = 0;
    DisplayUnits display = DisplayUnits::Ieee;
    // Not in the settings panel: the core's defaults, unless a reopened results file says
    // otherwise (e.g. one written by gyroprint-cli --max-sifts 50 --spline not-a-knot).
    int max_sifts = EmdSettings{}.max_sifts;
    int fixed_sifts = EmdSettings{}.fixed_sifts;
    int s_number = EmdSettings{}.s_number;
    double rilling_theta1 = EmdSettings{}.rilling_theta1;
    double rilling_theta2 = EmdSettings{}.rilling_theta2;
    double rilling_alpha = EmdSettings{}.rilling_alpha;
    SplineKind spline = EmdSettings{}.spline;
    bool local_refinement = EmdSettings{}.local_refinement;
    double ensemble_noise = EnsembleSettings{}.noise_amplitude;
    std::uint64_t ensemble_seed = EnsembleSettings{}.seed;

    EmdavSettings toEmdav() const;
    // The inverse of toEmdav (display stays the default): tau grids map to "octave", "decade",
    // "all", "N/decade" or an explicit list "1,2,4" (parse_tau_grid's syntax).
    static AnalysisSettings fromEmdav(const EmdavSettings& s);
    QString describe() const;
    void load(const QSettings& s);
    void save(QSettings& s) const;
    bool operator==(const AnalysisSettings&) const = default;
};

QString estimatorLabel(Estimator e);
QString stopRuleLabel(StopRule r);
QString methodLabel(EmdMethod m);

} // namespace gp::ui
