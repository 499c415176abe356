#pragma once
// The options of an EMDAV analysis (emdav; batch shares the EMD part) and the one function
// that turns them into the core's settings model, whose defaults are the defaults here.
#include <CLI/CLI.hpp>
#include <string>

#include "cli_common.hpp"
#include "gyroprint/emdav/emdav.hpp"

namespace gp::cli {

struct AnalysisOptions {
    EmdOptions emd;
    std::string estimator = "oadev";
    std::string taus = "octave";
    std::string coefficients = "fit";
    double tau_min = 0, tau_max = 0;
};

// --estimator --taus --coefficients --tau-min --tau-max and the EMD options.
void add_analysis_options(CLI::App& cmd, AnalysisOptions& o);
// UsageError naming the option when a value is inconsistent.
EmdavSettings make_emdav_settings(const AnalysisOptions& o);

}   // namespace gp::cli
