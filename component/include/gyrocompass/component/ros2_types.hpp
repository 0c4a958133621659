#pragma once

// The ROS 2 message types of idl/ros2/ros2_messages.idl bound to their descriptors, and the
// ROS 2 topic names of the mirror (rmw convention: ROS topic /<ns>/<name> is DDS topic
// rt/<ns>/<name>; type pkg/msg/Type is pkg::msg::dds_::Type_).

#include <ros2_messages.h>

#include <string>

#include "gyrocompass/component/dds/type_support.hpp"

namespace gyrocompass::component {

/// "rt/<ros_namespace>/imu/data" (sensor_msgs/msg/Imu).
[[nodiscard]] std::string ros2_imu_topic(const std::string& ros_namespace);
/// "rt/<ros_namespace>/heading" (std_msgs/msg/Float64, true heading [rad], see docs/interop.md).
[[nodiscard]] std::string ros2_heading_topic(const std::string& ros_namespace);

/// "rt/<ros_namespace>/odom" (nav_msgs/msg/Odometry, from the Navigation topic).
[[nodiscard]] std::string ros2_odometry_topic(const std::string& ros_namespace);

/// frame_id of the mirrored Imu samples (REP 145), and the child_frame_id of Odometry.
inline constexpr const char* kRos2ImuFrameId = "imu_link";
/// frame_id of Odometry (REP 105): ENU, fixed to the earth at where the filter started.
inline constexpr const char* kRos2OdomFrameId = "odom";

}  // namespace gyrocompass::component

namespace gyrocompass::component::dds {

template <>
struct TypeSupport<sensor_msgs_msg_dds__Imu_> {
  static const dds_topic_descriptor_t& descriptor() noexcept {
    return sensor_msgs_msg_dds__Imu__desc;
  }
};
template <>
struct TypeSupport<std_msgs_msg_dds__Float64_> {
  static const dds_topic_descriptor_t& descriptor() noexcept {
    return std_msgs_msg_dds__Float64__desc;
  }
};

template <>
struct TypeSupport<nav_msgs_msg_dds__Odometry_> {
  static const dds_topic_descriptor_t& descriptor() noexcept {
    return nav_msgs_msg_dds__Odometry__desc;
  }
};

}  // namespace gyrocompass::component::dds
