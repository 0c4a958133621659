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

/// frame_id of the mirrored Imu samples (REP 145).
inline constexpr const char* kRos2ImuFrameId = "imu_link";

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

}  // namespace gyrocompass::component::dds
