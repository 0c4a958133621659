#pragma once

#include <Eigen/Core>
#include <cstdint>

namespace gyrocompass::estimator {

/// One Doppler velocity log ping (bottom track): the DVL's velocity over the sea bed in its own
/// frame d. The mount rotation and lever arm come from AidingConfig.
struct VelocityMeasurement {
  std::int64_t t_ns = 0;                                     ///< IMU device time base [ns]
  Eigen::Vector3d velocity_d_m_s = Eigen::Vector3d::Zero();  ///< DVL frame [m/s]
  Eigen::Vector3d sigma_m_s = Eigen::Vector3d::Zero();       ///< 1-sigma per axis [m/s], > 0
  bool valid = true;  ///< false: no bottom lock (counted, not used)
};

/// One pressure-depth reading, positive down.
struct DepthMeasurement {
  std::int64_t t_ns = 0;  ///< IMU device time base [ns]
  double depth_m = 0.0;   ///< [m], positive down
  double sigma_m = 0.0;   ///< 1-sigma [m], > 0
  bool valid = true;
};

/// Where the aiding sensors sit and how far their data is trusted (FilterConfig::aiding).
struct AidingConfig {
  /// DVL frame -> body (v_b = R_bd v_d); a rotation matrix.
  Eigen::Matrix3d dvl_R_bd = Eigen::Matrix3d::Identity();
  Eigen::Vector3d dvl_lever_arm_b_m = Eigen::Vector3d::Zero();  ///< IMU -> DVL, body [m]
  /// 1-sigma DVL scale uncertainty [1], [0, 0.1]: grows the reported position sigma with the
  /// distance travelled (a scale error is not white noise).
  double dvl_scale_sigma = 0.002;
  /// A ping older than this when the next filter block closes is not used [s], (0, 5].
  double max_age_s = 0.5;
  /// No ping used for this long: the filter is unaided again [s], (0, 600].
  double dvl_timeout_s = 5.0;
  Eigen::Vector3d depth_lever_arm_b_m = Eigen::Vector3d::Zero();  ///< IMU -> depth sensor [m]
  /// A ping below this speed (and 3 sigma) lets a still-looking block hold zero velocity [m/s].
  double still_speed_m_s = 0.02;
};

/// Counters of one aiding input.
struct AidingCounters {
  std::uint64_t received = 0;  ///< handed to add_velocity / add_depth
  std::uint64_t used = 0;      ///< updated the filter
  std::uint64_t rejected = 0;  ///< refused by the chi-square innovation gate (outliers)
  std::uint64_t invalid = 0;   ///< flagged invalid, not finite, or sigma <= 0
  std::uint64_t stale = 0;     ///< replaced or aged out before a block could use it
};

/// The filter's navigation output (the Navigation topic): velocity and the dead-reckoned
/// position relative to where the fine filter started, NED.
struct NavigationSolution {
  std::int64_t t_ns = 0;        ///< time of the last closed block [ns]
  bool valid = false;           ///< the fine filter runs
  bool velocity_aided = false;  ///< a DVL ping was used within dvl_timeout_s
  bool depth_aided = false;     ///< a depth reading was used within dvl_timeout_s
  Eigen::Vector3d velocity_n_m_s = Eigen::Vector3d::Zero();
  Eigen::Matrix3d velocity_cov_m2_s2 = Eigen::Matrix3d::Zero();
  Eigen::Vector3d position_n_m = Eigen::Vector3d::Zero();  ///< from the start [m]
  Eigen::Matrix3d position_cov_m2 = Eigen::Matrix3d::Zero();
  double distance_m = 0.0;  ///< horizontal distance travelled since the start [m]
  AidingCounters velocity;
  AidingCounters depth;
  /// Times the velocity restarted from a ping after the gate refused a run of them.
  std::uint32_t velocity_restarts = 0;
};

}  // namespace gyrocompass::estimator
