#pragma once

#include <Eigen/Core>
#include <chrono>
#include <cstdint>
#include <string>

#include "gyrocompass/component/dds/participant.hpp"
#include "gyrocompass/component/dds/topic.hpp"
#include "gyrocompass/component/dds/writer.hpp"
#include "gyrocompass/component/ros2_imu_message.hpp"
#include "gyrocompass/component/ros2_types.hpp"
#include "gyrocompass/estimator/alignment/static_aligner.hpp"

namespace gyrocompass::component {

/// The optional ROS 2 mirror (config ros2.*, docs/interop.md): on the component's participant,
/// sensor_msgs/Imu on rt/<ns>/imu/data and std_msgs/Float64 (true heading [rad]) on
/// rt/<ns>/heading, written together with every Attitude/Heading, and nav_msgs/Odometry on
/// rt/<ns>/odom with every Navigation. Rates and specific force
/// are averaged over the publish period (bias-corrected with the configured biases). QoS is
/// what a ROS 2 subscription with the default or the sensor-data profile matches: RELIABLE
/// (never blocking), KEEP_LAST 1, VOLATILE, SHARED ownership, default partition.
/// Writing never throws: failures are counted.
class Ros2Mirror {
 public:
  /// @param ros_namespace ROS namespace without leading slash (config ros2.namespace)
  /// @param gyro_bias_rad_s, accel_bias_m_s2 subtracted from every measurement (body frame)
  /// @param gyro_rate_variance_rad2_s2 variance of one period's mean rate (Odometry twist)
  /// @throws config::ConfigError for a namespace with a leading, trailing or double '/';
  ///         dds::Error when a topic or writer cannot be created.
  Ros2Mirror(const dds::Participant& participant, const std::string& ros_namespace,
             const Eigen::Vector3d& gyro_bias_rad_s, const Eigen::Vector3d& accel_bias_m_s2,
             double gyro_rate_variance_rad2_s2 = 0.0);

  /// Adds one measurement to the period means (body FRD).
  void add(const estimator::ImuMeasurement& measurement) noexcept;
  /// Closes the period and writes Imu (from `attitude` and the period means) and the heading.
  void publish(const gyrocompass_Heading& heading, const gyrocompass_Attitude& attitude) noexcept;
  /// Writes Odometry from `navigation` and the Attitude and rate of the last publish() (nothing
  /// before the first one).
  void publish(const gyrocompass_Navigation& navigation) noexcept;
  /// Waits until matched readers acknowledged everything, at most `timeout`.
  bool wait_for_acks(std::chrono::nanoseconds timeout) noexcept;

  [[nodiscard]] std::uint64_t published_count() const noexcept { return published_count_; }
  [[nodiscard]] std::uint64_t publish_errors() const noexcept { return publish_errors_; }

 private:
  void count(dds_return_t result) noexcept;

  Eigen::Vector3d gyro_bias_rad_s_;
  Eigen::Vector3d accel_bias_m_s2_;
  double gyro_rate_variance_rad2_s2_;
  PeriodMean period_mean_;
  bool have_attitude_ = false;
  gyrocompass_Attitude last_attitude_{};  // its strings are not used (sensor_id cleared)
  dds::Topic<sensor_msgs_msg_dds__Imu_> imu_topic_;
  dds::Topic<std_msgs_msg_dds__Float64_> heading_topic_;
  dds::Writer<sensor_msgs_msg_dds__Imu_> imu_writer_;
  dds::Writer<std_msgs_msg_dds__Float64_> heading_writer_;
  dds::Topic<nav_msgs_msg_dds__Odometry_> odometry_topic_;
  dds::Writer<nav_msgs_msg_dds__Odometry_> odometry_writer_;
  std::uint64_t published_count_ = 0;
  std::uint64_t publish_errors_ = 0;
};

}  // namespace gyrocompass::component
