#include <sstream>

#include "gyroprint/emdav/emdav.hpp"

namespace gp {

std::string describe_settings(const EmdavSettings& s) {
    std::ostringstream o;
    o.precision(6);
    o << estimator_name(s.estimator) << ", taus " << tau_grid_text(s.taus) << ", ";
    switch (s.method) {
        case EmdMethod::Emd:
            break;
        case EmdMethod::Eemd:
            o << "EEMD ";
            break;
        case EmdMethod::Ceemdan:
            o << "CEEMDAN ";
            break;
    }
    if (s.method != EmdMethod::Emd)
        o << s.ensemble.trials << " trials, noise " << s.ensemble.noise_amplitude << " sigma, seed "
          << s.ensemble.seed << ", ";
    o << s.emd.describe() << "; " << noise_method_name(s.noise_method) << " coefficients";
    if (s.tau_min_s > 0 || s.tau_max_s > 0) {
        o << " on tau ";
        if (s.tau_min_s > 0)
            o << s.tau_min_s << " s";
        else
            o << "auto";
        o << " to ";
        if (s.tau_max_s > 0)
            o << s.tau_max_s << " s";
        else
            o << "auto";
    }
    return o.str();
}

}   // namespace gp
