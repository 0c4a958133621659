#include "gyrocompass/component/ros2_odometry_message.hpp"

#include <Eigen/Geometry>

#include "gyrocompass/component/attitude_message.hpp"
#include "gyrocompass/component/ros2_types.hpp"
#include "gyrocompass/estimator/ros_frames.hpp"

namespace gyrocompass::component {

namespace {

Eigen::Matrix3d from_row_major(const double (&values)[9]) noexcept {
  Eigen::Matrix3d m;
  for (int k = 0; k < 9; ++k) m(k / 3, k % 3) = values[k];
  return m;
}

Eigen::Vector3d from_array(const double (&values)[3]) noexcept {
  return {values[0], values[1], values[2]};
}

// Writes `block` into the 6x6 row-major `covariance` at (offset, offset).
void put_block(const Eigen::Matrix3d& block, int offset, double (&covariance)[36]) noexcept {
  for (int row = 0; row < 3; ++row) {
    for (int col = 0; col < 3; ++col)
      covariance[6 * (offset + row) + offset + col] = block(row, col);
  }
}

}  // namespace

nav_msgs_msg_dds__Odometry_ make_ros2_odometry(const gyrocompass_Navigation& navigation,
                                               const gyrocompass_Attitude& attitude,
                                               const Eigen::Vector3d& gyro_mean_frd_rad_s,
                                               double gyro_rate_variance_rad2_s2) noexcept {
  nav_msgs_msg_dds__Odometry_ msg{};
  msg.header.stamp.sec = navigation.stamp.sec;
  msg.header.stamp.nanosec = navigation.stamp.nanosec;
  // The generated C type has non-const char*; the writer only reads them.
  msg.header.frame_id = const_cast<char*>(kRos2OdomFrameId);
  msg.child_frame_id = const_cast<char*>(kRos2ImuFrameId);

  const Eigen::Matrix3d C_enu_ned = estimator::C_enu_ned();
  const Eigen::Vector3d position_enu_m = C_enu_ned * from_array(navigation.position_ned_m);
  msg.pose.pose.position = {
      .x = position_enu_m.x(), .y = position_enu_m.y(), .z = position_enu_m.z()};
  const Eigen::Matrix3d R_nb = rotation_nb(attitude);
  const Eigen::Quaterniond q = estimator::q_enu_flu_from_R_nb(R_nb);
  msg.pose.pose.orientation = {.x = q.x(), .y = q.y(), .z = q.z(), .w = q.w()};
  put_block(C_enu_ned * from_row_major(navigation.position_covariance_m2) * C_enu_ned.transpose(),
            0, msg.pose.covariance);
  put_block(
      estimator::rpy_covariance_enu_flu_from_ned_frd(from_row_major(attitude.covariance_rpy_rad2)),
      3, msg.pose.covariance);

  const Eigen::Matrix3d M = estimator::C_flu_frd() * R_nb.transpose();
  const Eigen::Vector3d velocity_flu_m_s = M * from_array(navigation.velocity_ned_m_s);
  msg.twist.twist.linear = {
      .x = velocity_flu_m_s.x(), .y = velocity_flu_m_s.y(), .z = velocity_flu_m_s.z()};
  const Eigen::Vector3d rate_flu_rad_s = estimator::flu_from_frd(gyro_mean_frd_rad_s);
  msg.twist.twist.angular = {
      .x = rate_flu_rad_s.x(), .y = rate_flu_rad_s.y(), .z = rate_flu_rad_s.z()};
  put_block(M * from_row_major(navigation.velocity_covariance_m2_s2) * M.transpose(), 0,
            msg.twist.covariance);
  put_block(Eigen::Matrix3d::Identity() * gyro_rate_variance_rad2_s2, 3, msg.twist.covariance);
  return msg;
}

}  // namespace gyrocompass::component
