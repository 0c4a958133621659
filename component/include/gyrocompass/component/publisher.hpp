#pragma once

#include <gyrocompass.h>

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>

#include "gyrocompass/component/dds/participant.hpp"
#include "gyrocompass/component/dds/topic.hpp"
#include "gyrocompass/component/dds/writer.hpp"
#include "gyrocompass/component/topic_qos.hpp"
#include "gyrocompass/component/topic_types.hpp"
#include "gyrocompass/component/writer_status.hpp"

namespace gyrocompass::component {

/// What the publisher's entities are made from (config dds.*, publish.*).
struct PublisherSettings {
  std::uint32_t domain_id = 0;         ///< DDS domain, [0, 232]
  NavigationQosSettings navigation{};  ///< Heading/Attitude rate and ownership
  bool imu_samples = false;            ///< create the ImuSample writer (publish.imu_rate_hz > 0)
  /// Navigation rate [Hz] (publish.navigation_rate_hz); 0: no Navigation writer.
  double navigation_rate_hz = 10.0;
};

/// The participant and the writers (Heading, Attitude, Health, optionally ImuSample and
/// Navigation) with their
/// QoS (topic_qos.hpp, docs/qos.md) and status listeners. Writing never throws and never blocks: a
/// failed write is counted and its text kept for the next Health report.
class Publisher {
 public:
  /// @throws dds::Error when an entity cannot be created.
  explicit Publisher(std::uint32_t domain_id);
  explicit Publisher(const PublisherSettings& settings);

  /// Each writes with source timestamp `stamp` and returns true on success.
  bool publish(const gyrocompass_Heading& msg) noexcept;
  bool publish(const gyrocompass_Attitude& msg) noexcept;
  bool publish(const gyrocompass_Health& msg) noexcept;
  /// False (and not counted as an error) when the ImuSample writer is off.
  bool publish(const gyrocompass_ImuSample& msg) noexcept;
  /// False (and not counted as an error) when the Navigation writer is off.
  bool publish(const gyrocompass_Navigation& msg) noexcept;

  /// Waits until matched readers acknowledged everything, at most `timeout` in total.
  /// Returns false on timeout.
  bool wait_for_acks(std::chrono::nanoseconds timeout) noexcept;

  [[nodiscard]] std::uint64_t published_count() const noexcept { return published_count_; }
  [[nodiscard]] std::uint64_t publish_errors() const noexcept { return publish_errors_; }
  /// Text of the most recent failed write, empty if none.
  [[nodiscard]] const std::string& last_error() const noexcept { return last_error_; }
  /// The participant, for further entities on it (the Calibration writer, the input readers,
  /// the ROS 2 mirror).
  [[nodiscard]] const dds::Participant& participant() const noexcept { return participant_; }
  /// Listener counts of every writer; never blocks (atomic loads).
  [[nodiscard]] PublisherStatus status() const noexcept;

 private:
  bool count(dds_return_t result, const char* topic) noexcept;

  dds::Participant participant_;
  dds::Topic<gyrocompass_Heading> heading_topic_;
  dds::Topic<gyrocompass_Attitude> attitude_topic_;
  dds::Topic<gyrocompass_Health> health_topic_;
  // Listener arguments: declared before the writers so that they outlive them.
  WriterStatus heading_status_;
  WriterStatus attitude_status_;
  WriterStatus health_status_;
  WriterStatus imu_sample_status_;
  dds::Writer<gyrocompass_Heading> heading_writer_;
  dds::Writer<gyrocompass_Attitude> attitude_writer_;
  dds::Writer<gyrocompass_Health> health_writer_;
  std::optional<dds::Topic<gyrocompass_ImuSample>> imu_sample_topic_;
  std::optional<dds::Writer<gyrocompass_ImuSample>> imu_sample_writer_;
  std::optional<dds::Topic<gyrocompass_Navigation>> navigation_topic_;
  std::optional<dds::Writer<gyrocompass_Navigation>> navigation_writer_;
  std::uint64_t published_count_ = 0;
  std::uint64_t publish_errors_ = 0;
  std::string last_error_;
};

}  // namespace gyrocompass::component
