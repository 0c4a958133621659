#include "gyrocompass/component/ros2_mirror.hpp"

#include <algorithm>

#include "gyrocompass/component/idl_time.hpp"
#include "gyrocompass/component/ros2_odometry_message.hpp"
#include "gyrocompass/config/config.hpp"

namespace gyrocompass::component {

std::string ros2_imu_topic(const std::string& ros_namespace) {
  return "rt/" + ros_namespace + "/imu/data";
}

std::string ros2_heading_topic(const std::string& ros_namespace) {
  return "rt/" + ros_namespace + "/heading";
}

std::string ros2_odometry_topic(const std::string& ros_namespace) {
  return "rt/" + ros_namespace + "/odom";
}

namespace {

// Matches ROS 2 subscriptions with the default (RELIABLE, KEEP_LAST 10) and the sensor-data
// (BEST_EFFORT, KEEP_LAST 5) profiles; never blocks the sample loop.
dds::Qos ros2_writer_qos() {
  dds::Qos qos;
  qos.reliable(std::chrono::nanoseconds{0}).keep_last(1).volatile_durability();
  return qos;
}

// ros2.namespace: the schema allows [A-Za-z0-9_/]; here the slashes are checked.
const std::string& checked_namespace(const std::string& ros_namespace) {
  if (ros_namespace.empty() || ros_namespace.front() == '/' || ros_namespace.back() == '/' ||
      ros_namespace.find("//") != std::string::npos) {
    throw config::ConfigError("ros2.namespace = \"" + ros_namespace +
                              "\": not allowed, allowed ROS namespace tokens [A-Za-z0-9_] "
                              "separated by single '/', no leading or trailing '/'");
  }
  return ros_namespace;
}

}  // namespace

Ros2Mirror::Ros2Mirror(const dds::Participant& participant, const std::string& ros_namespace,
                       const Eigen::Vector3d& gyro_bias_rad_s,
                       const Eigen::Vector3d& accel_bias_m_s2, double gyro_rate_variance_rad2_s2)
    : gyro_bias_rad_s_(gyro_bias_rad_s),
      accel_bias_m_s2_(accel_bias_m_s2),
      gyro_rate_variance_rad2_s2_(gyro_rate_variance_rad2_s2),
      imu_topic_(participant, ros2_imu_topic(checked_namespace(ros_namespace))),
      heading_topic_(participant, ros2_heading_topic(ros_namespace)),
      imu_writer_(participant, imu_topic_, ros2_writer_qos()),
      heading_writer_(participant, heading_topic_, ros2_writer_qos()),
      odometry_topic_(participant, ros2_odometry_topic(ros_namespace)),
      odometry_writer_(participant, odometry_topic_, ros2_writer_qos()) {}

void Ros2Mirror::add(const estimator::ImuMeasurement& measurement) noexcept {
  if (!measurement.valid) return;
  period_mean_.add(measurement.gyro_rad_s - gyro_bias_rad_s_,
                   measurement.accel_m_s2 - accel_bias_m_s2_);
}

void Ros2Mirror::count(dds_return_t result) noexcept {
  if (result >= 0) {
    ++published_count_;
  } else {
    ++publish_errors_;
  }
}

void Ros2Mirror::publish(const gyrocompass_Heading& heading,
                         const gyrocompass_Attitude& attitude) noexcept {
  period_mean_.close_period();
  const dds_time_t stamp_ns = from_idl_time(attitude.stamp);
  const sensor_msgs_msg_dds__Imu_ imu =
      make_ros2_imu(attitude, period_mean_.gyro_mean_rad_s(), period_mean_.accel_mean_m_s2());
  count(imu_writer_.write(imu, stamp_ns));
  const std_msgs_msg_dds__Float64_ ros_heading = make_ros2_heading(heading);
  count(heading_writer_.write(ros_heading, stamp_ns));
  last_attitude_ = attitude;
  last_attitude_.sensor_id = nullptr;  // points into the caller's string: not kept
  have_attitude_ = true;
}

void Ros2Mirror::publish(const gyrocompass_Navigation& navigation) noexcept {
  if (!have_attitude_) return;
  const nav_msgs_msg_dds__Odometry_ odometry = make_ros2_odometry(
      navigation, last_attitude_, period_mean_.gyro_mean_rad_s(), gyro_rate_variance_rad2_s2_);
  count(odometry_writer_.write(odometry, from_idl_time(navigation.stamp)));
}

bool Ros2Mirror::wait_for_acks(std::chrono::nanoseconds timeout) noexcept {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  const bool imu_acked = imu_writer_.wait_for_acks(timeout) == DDS_RETCODE_OK;
  const auto left = [&deadline] {
    return std::max(std::chrono::nanoseconds{0},
                    std::chrono::duration_cast<std::chrono::nanoseconds>(
                        deadline - std::chrono::steady_clock::now()));
  };
  const bool heading_acked = heading_writer_.wait_for_acks(left()) == DDS_RETCODE_OK;
  return odometry_writer_.wait_for_acks(left()) == DDS_RETCODE_OK && heading_acked && imu_acked;
}

}  // namespace gyrocompass::component
