#pragma once

#include <string>

#include "gyrocompass/hal/sim/depth_simulator.hpp"
#include "gyrocompass/hal/sim/dvl_simulator.hpp"

namespace gyrocompass::hal::sim {

/// The aiding sensors of a trajectory file (defaults where absent).
struct AidingSensors {
  DvlModel dvl;
  DepthSensorModel depth_sensor;
};

/// Reads the `dvl` and `depth_sensor` sections of a trajectory YAML file (see
/// docs/simulator.md):
///   dvl: {rate_hz, noise_m_s, scale_error, mount_rpy_deg: [r, p, y],
///         misalignment_deg: [x, y, z], lever_arm_m: [x, y, z],
///         dropouts: [{start_s, duration_s}, ...], dropout_probability, outlier_fraction,
///         outlier_size_m_s}
///   depth_sensor: {rate_hz, noise_m, bias_m, lever_arm_m: [x, y, z]}
/// Throws SourceError naming the file and the key for an unknown key, a value that is not a
/// number, or one out of range (with the allowed range).
[[nodiscard]] AidingSensors load_aiding_yaml(const std::string& path);

}  // namespace gyrocompass::hal::sim
