#include "gyroprint/emd/emd_settings.hpp"

#include <algorithm>
#include <sstream>

namespace gp {

std::string EmdSettings::describe() const {
    std::ostringstream o;
    o.precision(6);
    switch (rule) {
        case StopRule::SdWithImfCondition:
            o << "SD<" << sd_threshold << " + IMF condition (|extrema - zero crossings| <= 1)"
              << (local_refinement ? ", local sifts once SD holds" : "") << ", cap " << max_sifts
              << " sifts/IMF";
            break;
        case StopRule::Sd:
            o << "SD<" << sd_threshold
              << " only (the paper's criterion, ratio-of-sums form of Huang 1998; typically ~2 "
                 "sifts, IMFs not guaranteed), cap "
              << max_sifts << " sifts/IMF";
            break;
        case StopRule::SNumber:
            o << "S-number " << s_number
              << " (extrema and zero-crossing counts unchanged and differing by <= 1), cap "
              << max_sifts << " sifts/IMF";
            break;
        case StopRule::FixedSifts:
            o << "fixed " << fixed_sifts << " sifts/IMF";
            break;
        case StopRule::Rilling:
            o << "Rilling [theta1=" << rilling_theta1 << ", theta2=" << rilling_theta2
              << ", alpha=" << rilling_alpha << "] + IMF condition, cap " << max_sifts
              << " sifts/IMF";
            break;
        case StopRule::FixedThenImf:
            o << fixed_sifts << " sifts, then "
              << (local_refinement ? "local sifts around the offending extrema" : "further sifts")
              << " until the IMF condition holds (|extrema - zero crossings| <= 1, no maximum <= "
                 "0, "
                 "no minimum >= 0), cap "
              << std::max(fixed_sifts, max_sifts) << " sifts/IMF";
            break;
    }
    o << "; " << (spline == SplineKind::Natural ? "natural" : "not-a-knot")
      << " cubic spline envelopes, mirrored extrema at the ends; IMF cap ";
    if (max_imfs > 0)
        o << max_imfs;
    else
        o << "floor(log2 N)";
    return o.str();
}

}   // namespace gp
