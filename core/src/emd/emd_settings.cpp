#include "gyroprint/emd/emd_settings.hpp"

#include <sstream>

namespace gp {

std::string EmdSettings::describe() const {
    std::ostringstream o;
    o.precision(6);
    switch (rule) {
    case StopRule::SdWithImfCondition:
        o << "SD<" << sd_threshold << " + IMF condition (|extrema - zero crossings| <= 1), cap "
          << max_sifts << " sifts/IMF";
        break;
    case StopRule::Sd:
        o << "SD<" << sd_threshold << " (ratio of sums, Huang 1998 summed form), cap " << max_sifts
          << " sifts/IMF";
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
          << ", alpha=" << rilling_alpha << "] + IMF condition, cap " << max_sifts << " sifts/IMF";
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

} // namespace gp
