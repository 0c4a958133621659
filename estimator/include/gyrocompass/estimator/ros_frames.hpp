#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace gyrocompass::estimator {

// Frame conversions between gyrocompass's frames and the ROS ones (REP 103 / REP 145):
//   gyrocompass: navigation frame NED (x north, y east, z down), body FRD (x forward, y right,
//                z down; the IMU case axes, see docs/conventions.md)
//   ROS:         world frame ENU (x east, y north, z up), body FLU (x forward, y left, z up)
// Both changes are fixed, proper rotations (det +1), and each is its own inverse:
//   v_enu = C_enu_ned * v_ned,   v_flu = C_flu_frd * v_frd.
// All functions are pure; angles in rad.

/// NED -> ENU change of coordinates: swaps x and y and negates z.
[[nodiscard]] Eigen::Matrix3d C_enu_ned() noexcept;
/// FRD -> FLU change of coordinates: diag(1, -1, -1) (a half turn about x).
[[nodiscard]] Eigen::Matrix3d C_flu_frd() noexcept;

/// Body->world rotation in ROS frames, R_enu_flu = C_enu_ned * R_nb * C_flu_frd^T, from the
/// body(FRD)->NED rotation R_nb. Maps FLU body vectors to ENU: v_enu = R_enu_flu * v_flu.
[[nodiscard]] Eigen::Matrix3d R_enu_flu_from_R_nb(const Eigen::Matrix3d& R_nb) noexcept;
/// The inverse: R_nb = C_enu_ned^T * R_enu_flu * C_flu_frd.
[[nodiscard]] Eigen::Matrix3d R_nb_from_R_enu_flu(const Eigen::Matrix3d& R_enu_flu) noexcept;

/// The same as a unit Hamilton quaternion (w >= 0), the ROS sensor_msgs/Imu orientation.
[[nodiscard]] Eigen::Quaterniond q_enu_flu_from_R_nb(const Eigen::Matrix3d& R_nb) noexcept;

/// A body vector (angular rate [rad/s], specific force [m/s^2]) from FRD to FLU coordinates:
/// (x, -y, -z). At rest a level IMU reads f_frd = (0, 0, -g), i.e. f_flu = (0, 0, +g) (REP 145).
[[nodiscard]] Eigen::Vector3d flu_from_frd(const Eigen::Vector3d& v_frd) noexcept;
/// The inverse, (x, -y, -z) again.
[[nodiscard]] Eigen::Vector3d frd_from_flu(const Eigen::Vector3d& v_flu) noexcept;

/// ROS yaw (ZYX yaw of R_enu_flu: the angle of body x from east, counter-clockwise seen from
/// above) from the true heading (clockwise from north): yaw = pi/2 - heading, wrapped to
/// (-pi, pi].
[[nodiscard]] double enu_yaw_from_heading_rad(double heading_rad) noexcept;

/// Covariance of small (roll, pitch, yaw) errors, 3x3, from the NED/FRD ZYX angles to the
/// ENU/FLU ZYX angles. With roll_flu = roll_frd, pitch_flu = -pitch_frd and
/// yaw_enu = pi/2 - heading, the Jacobian is J = diag(1, -1, -1) and cov_flu = J * cov_frd * J^T:
/// the variances are unchanged, cov(roll, pitch) and cov(roll, yaw) change sign.
[[nodiscard]] Eigen::Matrix3d rpy_covariance_enu_flu_from_ned_frd(
    const Eigen::Matrix3d& covariance_rpy_ned_frd_rad2) noexcept;

}  // namespace gyrocompass::estimator
