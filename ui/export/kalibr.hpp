#pragma once
// "Export for Kalibr / VINS": the gyroscope fragment of a Kalibr imu.yaml (also read by
// VINS-Mono/Fusion and OpenVINS configs). Values are the level-0 (plain Allan variance)
// coefficients of every analysed axis of the dataset, in SI:
//   gyroscope_noise_density = N [rad/s/sqrt(Hz)], gyroscope_random_walk = K [rad/s^2/sqrt(Hz)].
// Kalibr takes one value per field: the largest (most pessimistic) axis is written, each axis
// in a comment; ".nan" plus a comment when no analysed axis shows the term. The text is the
// core's kalibr_imu_yaml (gyroprint/io/kalibr_writer.hpp), as for `gyroprint-cli noise
// --format kalibr`. Empty when no axis of `d` is analysed.
#include <QByteArray>

#include "session/dataset.hpp"

namespace gp::ui {

QByteArray kalibrYaml(const Dataset& d);

}   // namespace gp::ui
