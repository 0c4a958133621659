#pragma once

// ROS 2 messages as plain C++ structs, written from the ROS 2 message definitions (the .msg
// files of builtin_interfaces, std_msgs, geometry_msgs and sensor_msgs as documented for ROS 2
// Humble), not from gyrocompass's IDL: fields in .msg order, ROS 2 primitive types mapped as
// the ROS 2 IDL mapping says (int32 -> int32_t, uint32 -> uint32_t, float64 -> double, string
// -> std::string, float64[9] -> std::array<double, 9>), defaults as the .msg gives them.
// Each message names its ROS type ("pkg/msg/Type"); rmw_names.hpp makes the DDS names of it.

#include <array>
#include <cstdint>
#include <string>

namespace gyrocompass::test::ros2 {

/// builtin_interfaces/msg/Time: int32 sec, uint32 nanosec.
struct Time {
  std::int32_t sec = 0;
  std::uint32_t nanosec = 0;
};

/// std_msgs/msg/Header: builtin_interfaces/Time stamp, string frame_id.
struct Header {
  Time stamp;
  std::string frame_id;
};

/// geometry_msgs/msg/Quaternion: float64 x = 0, y = 0, z = 0, w = 1.
struct Quaternion {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
  double w = 1.0;
};

/// geometry_msgs/msg/Vector3: float64 x, y, z.
struct Vector3 {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
};

/// sensor_msgs/msg/Imu.
struct Imu {
  static constexpr const char* kRosType = "sensor_msgs/msg/Imu";
  Header header;
  Quaternion orientation;
  std::array<double, 9> orientation_covariance{};  // row-major about x, y, z
  Vector3 angular_velocity;
  std::array<double, 9> angular_velocity_covariance{};
  Vector3 linear_acceleration;
  std::array<double, 9> linear_acceleration_covariance{};
};

/// std_msgs/msg/Float64: float64 data.
struct Float64 {
  static constexpr const char* kRosType = "std_msgs/msg/Float64";
  double data = 0.0;
};

}  // namespace gyrocompass::test::ros2
