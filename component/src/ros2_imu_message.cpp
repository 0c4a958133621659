#include "gyrocompass/component/ros2_imu_message.hpp"

#include <Eigen/Geometry>

#include "gyrocompass/component/ros2_types.hpp"
#include "gyrocompass/estimator/ros_frames.hpp"

namespace gyrocompass::component {

void PeriodMean::add(const Eigen::Vector3d& gyro_rad_s,
                     const Eigen::Vector3d& accel_m_s2) noexcept {
  gyro_sum_ += gyro_rad_s;
  accel_sum_ += accel_m_s2;
  ++count_;
}

void PeriodMean::close_period() noexcept {
  samples_ = count_;
  if (count_ > 0) {
    const double n = static_cast<double>(count_);
    gyro_mean_ = gyro_sum_ / n;
    accel_mean_ = accel_sum_ / n;
  }
  gyro_sum_.setZero();
  accel_sum_.setZero();
  count_ = 0;
}

namespace {

geometry_msgs_msg_dds__Vector3_ to_vector3(const Eigen::Vector3d& v) noexcept {
  return {.x = v.x(), .y = v.y(), .z = v.z()};
}

}  // namespace

sensor_msgs_msg_dds__Imu_ make_ros2_imu(const gyrocompass_Attitude& attitude,
                                        const Eigen::Vector3d& gyro_mean_frd_rad_s,
                                        const Eigen::Vector3d& accel_mean_frd_m_s2) noexcept {
  sensor_msgs_msg_dds__Imu_ msg{};
  msg.header.stamp.sec = attitude.stamp.sec;
  msg.header.stamp.nanosec = attitude.stamp.nanosec;
  // The generated C type has a non-const char*; the writer only reads it.
  msg.header.frame_id = const_cast<char*>(kRos2ImuFrameId);

  const Eigen::Quaterniond q_nb(attitude.q_nb_w, attitude.q_nb_x, attitude.q_nb_y, attitude.q_nb_z);
  const Eigen::Quaterniond q = estimator::q_enu_flu_from_R_nb(q_nb.normalized().toRotationMatrix());
  msg.orientation = {.x = q.x(), .y = q.y(), .z = q.z(), .w = q.w()};

  Eigen::Matrix3d covariance_ned_frd;
  for (int k = 0; k < 9; ++k) {
    covariance_ned_frd(k / 3, k % 3) = attitude.covariance_rpy_rad2[k];
  }
  const Eigen::Matrix3d covariance_enu_flu =
      estimator::rpy_covariance_enu_flu_from_ned_frd(covariance_ned_frd);
  for (int k = 0; k < 9; ++k) msg.orientation_covariance[k] = covariance_enu_flu(k / 3, k % 3);

  msg.angular_velocity = to_vector3(estimator::flu_from_frd(gyro_mean_frd_rad_s));
  msg.linear_acceleration = to_vector3(estimator::flu_from_frd(accel_mean_frd_m_s2));
  msg.angular_velocity_covariance[0] = -1.0;  // not provided
  msg.linear_acceleration_covariance[0] = -1.0;
  return msg;
}

std_msgs_msg_dds__Float64_ make_ros2_heading(const gyrocompass_Heading& heading) noexcept {
  return {.data = heading.heading_rad};
}

}  // namespace gyrocompass::component
