#pragma once

// The names a ROS 2 rmw layer (rmw_fastrtps_cpp, rmw_cyclonedds_cpp) gives DDS entities, from
// the ROS names: a ROS topic "/a/b" is the DDS topic "rt/a/b"; a ROS message type "pkg/msg/Type"
// is the DDS type "pkg::msg::dds_::Type_".

#include <stdexcept>
#include <string>

namespace gyrocompass::test::ros2 {

/// DDS topic of a fully qualified ROS topic ("/auv1/imu/data" -> "rt/auv1/imu/data").
inline std::string dds_topic_name(const std::string& ros_topic) {
  if (ros_topic.empty() || ros_topic.front() != '/') {
    throw std::invalid_argument("not a fully qualified ROS topic: " + ros_topic);
  }
  return "rt" + ros_topic;
}

/// DDS type of a ROS message type ("sensor_msgs/msg/Imu" -> "sensor_msgs::msg::dds_::Imu_").
inline std::string dds_type_name(const std::string& ros_type) {
  const std::size_t first = ros_type.find('/');
  const std::size_t last = ros_type.rfind('/');
  if (first == std::string::npos || last == first ||
      ros_type.substr(first, last - first + 1) != "/msg/") {
    throw std::invalid_argument("not a ROS message type pkg/msg/Type: " + ros_type);
  }
  return ros_type.substr(0, first) + "::msg::dds_::" + ros_type.substr(last + 1) + "_";
}

}  // namespace gyrocompass::test::ros2
