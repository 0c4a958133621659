#pragma once

// The topic types of idl/gyrocompass.idl bound to their descriptors, and their topic names.

#include <gyrocompass.h>

#include "gyrocompass/component/dds/type_support.hpp"

namespace gyrocompass::component {

/// Topic names. One topic per type; the sensor_id key separates IMUs on the same topic.
inline constexpr const char* kHeadingTopic = "gyrocompass/Heading";
inline constexpr const char* kAttitudeTopic = "gyrocompass/Attitude";
inline constexpr const char* kImuSampleTopic = "gyrocompass/ImuSample";
inline constexpr const char* kCalibrationTopic = "gyrocompass/Calibration";
inline constexpr const char* kHealthTopic = "gyrocompass/Health";
/// Velocity and dead-reckoned position of the alignment filter (alignment.method filter).
inline constexpr const char* kNavigationTopic = "gyrocompass/Navigation";
/// Inputs, subscribed by `gyrocompass run`.
inline constexpr const char* kCommandTopic = "gyrocompass/Command";
inline constexpr const char* kPositionTopic = "gyrocompass/Position";
/// Aiding inputs of the alignment filter: DVL bottom-track velocity, pressure depth.
inline constexpr const char* kVelocityTopic = "gyrocompass/Velocity";
inline constexpr const char* kDepthTopic = "gyrocompass/Depth";

}  // namespace gyrocompass::component

namespace gyrocompass::component::dds {

template <>
struct TypeSupport<gyrocompass_Heading> {
  static const dds_topic_descriptor_t& descriptor() noexcept { return gyrocompass_Heading_desc; }
};
template <>
struct TypeSupport<gyrocompass_Attitude> {
  static const dds_topic_descriptor_t& descriptor() noexcept { return gyrocompass_Attitude_desc; }
};
template <>
struct TypeSupport<gyrocompass_ImuSample> {
  static const dds_topic_descriptor_t& descriptor() noexcept { return gyrocompass_ImuSample_desc; }
};
template <>
struct TypeSupport<gyrocompass_Calibration> {
  static const dds_topic_descriptor_t& descriptor() noexcept {
    return gyrocompass_Calibration_desc;
  }
};
template <>
struct TypeSupport<gyrocompass_Health> {
  static const dds_topic_descriptor_t& descriptor() noexcept { return gyrocompass_Health_desc; }
};
template <>
struct TypeSupport<gyrocompass_Command> {
  static const dds_topic_descriptor_t& descriptor() noexcept { return gyrocompass_Command_desc; }
};
template <>
struct TypeSupport<gyrocompass_Position> {
  static const dds_topic_descriptor_t& descriptor() noexcept { return gyrocompass_Position_desc; }
};

template <>
struct TypeSupport<gyrocompass_Velocity> {
  static const dds_topic_descriptor_t& descriptor() noexcept { return gyrocompass_Velocity_desc; }
};
template <>
struct TypeSupport<gyrocompass_Depth> {
  static const dds_topic_descriptor_t& descriptor() noexcept { return gyrocompass_Depth_desc; }
};
template <>
struct TypeSupport<gyrocompass_Navigation> {
  static const dds_topic_descriptor_t& descriptor() noexcept { return gyrocompass_Navigation_desc; }
};

}  // namespace gyrocompass::component::dds
