#pragma once
// The ridge of the fingerprint: per level, the point where the log-log Allan curve has zero
// slope. An IMF is band-limited, so its curve rises (slope ~ +2 in AV) below its period and
// falls (~ -2) above it: the zero-slope point is its maximum. For the original signal it is
// the minimum (the bias-instability floor).
#include <optional>
#include <vector>

#include "gyroprint/allan/estimators.hpp"

namespace gp {

enum class RidgeKind { Minimum, Maximum };

// tau [s] of the zero-slope point, refined by a parabola through the extremum and its two
// neighbours in log-log; nullopt when the extremum lies at either end of the curve.
std::optional<double> find_ridge_tau(const std::vector<DeviationPoint>& curve, RidgeKind kind);

}   // namespace gp
