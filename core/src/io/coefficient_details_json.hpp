#pragma once
// What a results file keeps of each level's coefficients beyond value, sigma and tau: the
// 95 % bounds, tau ranges, sources, notes, curve minimum, taus used, warnings and (level 0)
// the sensor features, as one JSON string attribute (/results@coefficient_details, SI
// coefficients, features in the file's unit). Files without it read as before.
#include <string>

#include "gyroprint/emdav/emdav.hpp"

namespace gp::results_detail {

std::string coefficient_details_json(const EmdavResult& r);

// Fills the levels of `r` (already read) from the attribute's text. Returns false, changing
// nothing, when the text is not such JSON or disagrees on the number of levels.
bool apply_coefficient_details(const std::string& text, EmdavResult& r);

}   // namespace gp::results_detail
