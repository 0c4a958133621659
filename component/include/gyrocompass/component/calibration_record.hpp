#pragma once

#include <gyrocompass.h>

#include <Eigen/Core>
#include <cstdint>
#include <string>

#include "gyrocompass/config/config.hpp"

namespace gyrocompass::component {

/// The sensor biases `gyrocompass run` subtracts from every sample, with where they came from;
/// what the Calibration topic carries. Body frame = IMU case axes, SI units.
struct CalibrationRecord {
  Eigen::Vector3d gyro_bias_rad_s = Eigen::Vector3d::Zero();      ///< [rad/s]
  Eigen::Vector3d gyro_bias_std_rad_s = Eigen::Vector3d::Zero();  ///< 1-sigma [rad/s], 0 = unknown
  Eigen::Vector3d accel_bias_m_s2 = Eigen::Vector3d::Zero();      ///< [m/s^2]
  Eigen::Vector3d accel_bias_std_m_s2 = Eigen::Vector3d::Zero();  ///< 1-sigma [m/s^2], 0 = unknown
  std::string method = "config";  ///< "config", the file's method, "campaign joint", ...
  std::uint32_t poses = 0;        ///< static poses used (0 when set from config)
  /// When it was computed: host wall clock [ns since the POSIX epoch]; 0 = not known (the
  /// component then stamps it with the time it starts using it).
  std::int64_t computed_wall_ns = 0;
};

/// The biases of `config.alignment` (bias.gyro_rad_s, bias.accel_m_s2), method "config".
[[nodiscard]] CalibrationRecord calibration_from_config(const config::Config& config);

/// Builds a Calibration sample; it points into `sensor_id` and `record.method` (keep them alive).
[[nodiscard]] gyrocompass_Calibration make_calibration(const CalibrationRecord& record,
                                                       const std::string& sensor_id,
                                                       gyrocompass_Time stamp) noexcept;

/// Exact comparison of the biases, sigmas, method and poses (not the time).
[[nodiscard]] bool same_calibration(const CalibrationRecord& a,
                                    const CalibrationRecord& b) noexcept;

}  // namespace gyrocompass::component
