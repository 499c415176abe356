#pragma once
// Local extrema and zero crossings of a sampled signal.
#include <cstddef>
#include <span>
#include <vector>

namespace gp {

// Indices of strict local maxima/minima; a flat top (plateau) counts once, at its middle.
void find_extrema(std::span<const double> x, std::vector<double>& max_pos,
                  std::vector<double>& max_val, std::vector<double>& min_pos,
                  std::vector<double>& min_val);

std::size_t count_extrema(std::span<const double> x);
std::size_t count_zero_crossings(std::span<const double> x);

}   // namespace gp
