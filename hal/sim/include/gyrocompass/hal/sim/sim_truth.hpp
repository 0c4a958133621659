#pragma once

#include <Eigen/Core>

#include "gyrocompass/hal/sim/sim_config.hpp"

namespace gyrocompass::hal::sim {

/// The error-free quantities a SimConfig implies, for tests and estimator validation.
/// NED navigation frame n; body frame b = IMU case axes.
struct SimTruth {
  Eigen::Matrix3d R_nb;             ///< rotation body -> NED (v_n = R_nb v_b)
  double heading_rad = 0.0;         ///< heading (ZYX Euler angle of R_nb, as configured) [rad]
  double pitch_rad = 0.0;           ///< pitch [rad]
  double roll_rad = 0.0;            ///< roll [rad]
  double lat_rad = 0.0;             ///< geodetic latitude [rad]
  double earth_rate_rad_s = 0.0;    ///< WGS84 earth rotation rate Omega [rad/s]
  double gravity_m_s2 = 0.0;        ///< magnitude of WGS84 normal gravity at lat/height [m/s^2]
  Eigen::Vector3d omega_ie_n;       ///< earth rate in NED: Omega (cos lat, 0, -sin lat) [rad/s]
  Eigen::Vector3d g_n;              ///< normal gravity in NED (down is +z) [m/s^2]
  Eigen::Vector3d gyro_rad_s;       ///< error-free gyro output, body: R_nb^T omega_ie_n [rad/s]
  Eigen::Vector3d accel_m_s2;       ///< error-free specific force, body: -R_nb^T g_n [m/s^2]
  Eigen::Vector3d gyro_bias_rad_s;  ///< configured constant gyro bias, body [rad/s]
  Eigen::Vector3d accel_bias_m_s2;  ///< configured constant accel bias, body [m/s^2]
};

/// Computes the truth of `config` (earth rate from GeographicLib::Constants::WGS84_omega(),
/// gravity from GeographicLib::NormalGravity::WGS84()). Does not validate.
[[nodiscard]] SimTruth sim_truth(const SimConfig& config);

}  // namespace gyrocompass::hal::sim
