#pragma once

// nav_msgs/Odometry of the ROS 2 mirror from the Navigation topic (docs/interop.md): REP 105
// frames, world ENU ("odom", fixed where the filter started), body FLU ("imu_link").

#include <gyrocompass.h>
#include <ros2_messages.h>

#include <Eigen/Core>

namespace gyrocompass::component {

/// nav_msgs/Odometry from a Navigation sample, the Attitude published last and the period mean
/// of the bias-corrected body (FRD) rate:
/// - header: the Navigation's stamp, frame_id "odom"; child_frame_id "imu_link" (static strings)
/// - pose.position: the NED position from the start in ENU (east, north, up) [m]
/// - pose.orientation: q of R_enu_flu from the Attitude (as the Imu mirror), w >= 0
/// - pose.covariance 6x6 row-major (x, y, z, roll, pitch, yaw): position C P_ned C^T [m^2],
///   the Attitude's (roll, pitch, yaw) covariance in the ENU/FLU angles [rad^2], cross terms 0
/// - twist.linear: the NED velocity in the body FLU axes, C_flu_frd R_nb^T v_ned [m/s]; its
///   covariance M P_v M^T (M = C_flu_frd R_nb^T; attitude error not included)
/// - twist.angular: the mean rate in FLU [rad/s] (w.r.t. inertial space: the earth rate, at most
///   7.3e-5 rad/s, is in it); its variance `gyro_rate_variance_rad2_s2` on the diagonal
[[nodiscard]] nav_msgs_msg_dds__Odometry_ make_ros2_odometry(
    const gyrocompass_Navigation& navigation, const gyrocompass_Attitude& attitude,
    const Eigen::Vector3d& gyro_mean_frd_rad_s, double gyro_rate_variance_rad2_s2) noexcept;

}  // namespace gyrocompass::component
