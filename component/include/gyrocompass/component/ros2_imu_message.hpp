#pragma once

// Conversions of gyrocompass's topics to the ROS 2 mirror messages (docs/interop.md):
// NED/FRD -> ENU/FLU (REP 103, estimator/ros_frames.hpp), units as in REP 145.

#include <gyrocompass.h>
#include <ros2_messages.h>

#include <Eigen/Core>
#include <cstdint>

namespace gyrocompass::component {

/// Running mean of body-frame IMU measurements over one publish period.
class PeriodMean {
 public:
  void add(const Eigen::Vector3d& gyro_rad_s, const Eigen::Vector3d& accel_m_s2) noexcept;
  /// Ends the period: the means of the samples added since the last call become mean_*();
  /// with no sample in the period the previous means are kept.
  void close_period() noexcept;
  [[nodiscard]] const Eigen::Vector3d& gyro_mean_rad_s() const noexcept { return gyro_mean_; }
  [[nodiscard]] const Eigen::Vector3d& accel_mean_m_s2() const noexcept { return accel_mean_; }
  /// Samples in the last closed period.
  [[nodiscard]] std::uint64_t samples() const noexcept { return samples_; }

 private:
  Eigen::Vector3d gyro_sum_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_sum_ = Eigen::Vector3d::Zero();
  std::uint64_t count_ = 0;
  Eigen::Vector3d gyro_mean_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_mean_ = Eigen::Vector3d::Zero();
  std::uint64_t samples_ = 0;
};

/// sensor_msgs/Imu from an Attitude sample and the period means of the body (FRD) rate and
/// specific force:
/// - header: the Attitude's stamp, frame_id "imu_link" (points to a static string)
/// - orientation: q of R_enu_flu (body FLU -> world ENU), w >= 0
/// - orientation_covariance: the Attitude's (roll, pitch, yaw) covariance converted to the
///   ENU/FLU angles (rpy_covariance_enu_flu_from_ned_frd), row-major [rad^2]
/// - angular_velocity [rad/s], linear_acceleration [m/s^2]: the means in FLU (at rest the up
///   axis reads +g); their covariances are "not provided" (element 0 = -1).
[[nodiscard]] sensor_msgs_msg_dds__Imu_ make_ros2_imu(
    const gyrocompass_Attitude& attitude, const Eigen::Vector3d& gyro_mean_frd_rad_s,
    const Eigen::Vector3d& accel_mean_frd_m_s2) noexcept;

/// std_msgs/Float64 with the true heading of a Heading sample [rad], [0, 2 pi), clockwise from
/// true north (the compass convention, not ROS's ENU yaw; docs/interop.md).
[[nodiscard]] std_msgs_msg_dds__Float64_ make_ros2_heading(
    const gyrocompass_Heading& heading) noexcept;

}  // namespace gyrocompass::component
