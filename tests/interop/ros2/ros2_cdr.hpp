#pragma once

// CDR (XCDR1, as rmw sends ROS 2 messages) encoding of the ROS 2 messages of ros2_messages.hpp,
// member by member in .msg order with Fast CDR 1.0. Nested messages are inlined, as a final
// struct's members are; fixed arrays have no length prefix; strings are a uint32 length that
// counts the terminating NUL, then the characters and the NUL.

#include <fastcdr/Cdr.h>

#include <cstdint>

#include "ros2/ros2_messages.hpp"

namespace gyrocompass::test::ros2 {

inline void serialize(eprosima::fastcdr::Cdr& cdr, const Time& m) { cdr << m.sec << m.nanosec; }
inline void deserialize(eprosima::fastcdr::Cdr& cdr, Time& m) { cdr >> m.sec >> m.nanosec; }

inline void serialize(eprosima::fastcdr::Cdr& cdr, const Header& m) {
  serialize(cdr, m.stamp);
  cdr << m.frame_id;
}
inline void deserialize(eprosima::fastcdr::Cdr& cdr, Header& m) {
  deserialize(cdr, m.stamp);
  cdr >> m.frame_id;
}

inline void serialize(eprosima::fastcdr::Cdr& cdr, const Quaternion& m) {
  cdr << m.x << m.y << m.z << m.w;
}
inline void deserialize(eprosima::fastcdr::Cdr& cdr, Quaternion& m) {
  cdr >> m.x >> m.y >> m.z >> m.w;
}

inline void serialize(eprosima::fastcdr::Cdr& cdr, const Vector3& m) { cdr << m.x << m.y << m.z; }
inline void deserialize(eprosima::fastcdr::Cdr& cdr, Vector3& m) { cdr >> m.x >> m.y >> m.z; }

inline void serialize(eprosima::fastcdr::Cdr& cdr, const Imu& m) {
  serialize(cdr, m.header);
  serialize(cdr, m.orientation);
  cdr.serializeArray(m.orientation_covariance.data(), m.orientation_covariance.size());
  serialize(cdr, m.angular_velocity);
  cdr.serializeArray(m.angular_velocity_covariance.data(), m.angular_velocity_covariance.size());
  serialize(cdr, m.linear_acceleration);
  cdr.serializeArray(m.linear_acceleration_covariance.data(),
                     m.linear_acceleration_covariance.size());
}
inline void deserialize(eprosima::fastcdr::Cdr& cdr, Imu& m) {
  deserialize(cdr, m.header);
  deserialize(cdr, m.orientation);
  cdr.deserializeArray(m.orientation_covariance.data(), m.orientation_covariance.size());
  deserialize(cdr, m.angular_velocity);
  cdr.deserializeArray(m.angular_velocity_covariance.data(), m.angular_velocity_covariance.size());
  deserialize(cdr, m.linear_acceleration);
  cdr.deserializeArray(m.linear_acceleration_covariance.data(),
                       m.linear_acceleration_covariance.size());
}

inline void serialize(eprosima::fastcdr::Cdr& cdr, const Float64& m) { cdr << m.data; }
inline void deserialize(eprosima::fastcdr::Cdr& cdr, Float64& m) { cdr >> m.data; }

/// An upper bound of the encoded size after the 4-byte encapsulation header [bytes]: every
/// member at its size, strings with length and NUL, plus 7 bytes of alignment per member.
inline std::uint32_t max_cdr_size(const Imu& m) {
  constexpr std::uint32_t kDoubles = 4 + 9 + 3 + 9 + 3 + 9;
  return 4 + 4 + 4 + static_cast<std::uint32_t>(m.header.frame_id.size()) + 1 + 8 * kDoubles +
         7 * 8;
}
inline std::uint32_t max_cdr_size(const Float64&) { return 8 + 7; }

}  // namespace gyrocompass::test::ros2
