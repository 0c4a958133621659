#pragma once

#include <Eigen/Core>
#include <cstdint>

namespace gyrocompass::estimator {

/// One static interval of a calibration recording: the means the calibration fits, with the
/// noise measured inside it. Body frame = IMU case axes. Means are raw (no bias removed).
struct StaticPose {
  std::int64_t t_start_ns = 0;  ///< device time of the first sample used [ns]
  std::int64_t t_end_ns = 0;    ///< device time of the last sample used [ns]
  double duration_s = 0.0;      ///< averaging time: samples x mean sample period [s], > 0
  std::uint64_t samples = 0;    ///< samples averaged
  Eigen::Vector3d gyro_mean_rad_s = Eigen::Vector3d::Zero();  ///< mean angular rate [rad/s]
  Eigen::Vector3d accel_mean_m_s2 = Eigen::Vector3d::Zero();  ///< mean specific force [m/s^2]
  /// White-noise densities measured from the scatter of the pose's block means, per axis:
  /// gyro [rad/sqrt(s)] (= rad/s/sqrt(Hz)), accelerometer [m/s/sqrt(s)] (= m/s^2/sqrt(Hz)).
  /// Meaningful when noise_dof > 0.
  Eigen::Vector3d gyro_density_rad_sqrt_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_density_m_s_sqrt_s = Eigen::Vector3d::Zero();
  std::uint32_t noise_dof = 0;  ///< degrees of freedom of those estimates (block means - 1)
};

}  // namespace gyrocompass::estimator
