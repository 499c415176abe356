#pragma once
// Accelerometer coefficients: the IEEE-952 machinery run on an m/s^2 series gives the same five
// terms with acceleration in place of angular rate (IEEE Std 1293 names): Q velocity
// quantization [m/s], N velocity random walk [m/s/sqrt(s) = m/s^2/sqrt(Hz)], B bias instability
// [m/s^2], K acceleration random walk [m/s^2/sqrt(s) = m/s^3/sqrt(Hz)], R ramp [m/s^3].
// These convert those SI values to the units datasheets quote.
#include "gyroprint/recording/units.hpp"

namespace gp::AccelUnits {

inline double N_m_per_s_per_sqrt_h(double n_si) { return n_si * 60.0; }   // sqrt(3600 s/h)
inline double B_ug(double b_si) { return b_si / kStandardGravity * 1e6; }
inline double B_mg(double b_si) { return b_si / kStandardGravity * 1e3; }

}   // namespace gp::AccelUnits
