#pragma once
// How the messages about spec limits write a number, the same in the verdict
// (noise_spec.cpp) and in the errors of the spec file (io/noise_spec_file.cpp).
#include <string>

namespace gp::noise_detail {

// "%.6g"
std::string spec_number(double v);

}   // namespace gp::noise_detail
