#pragma once

#include <gyrocompass.h>

#include <chrono>
#include <cstdint>
#include <string>

#include "gyrocompass/component/dds/participant.hpp"
#include "gyrocompass/component/dds/topic.hpp"
#include "gyrocompass/component/dds/writer.hpp"
#include "gyrocompass/component/topic_types.hpp"

namespace gyrocompass::component {

/// The participant and the writers of this slice (Heading, Attitude, Health) with their QoS
/// (topic_qos.hpp). Writing never throws and never blocks: a failed write is counted and its
/// text kept for the next Health report.
class Publisher {
 public:
  /// @throws dds::Error when an entity cannot be created.
  explicit Publisher(std::uint32_t domain_id);

  /// Each writes with source timestamp `stamp` and returns true on success.
  bool publish(const gyrocompass_Heading& msg) noexcept;
  bool publish(const gyrocompass_Attitude& msg) noexcept;
  bool publish(const gyrocompass_Health& msg) noexcept;

  /// Waits until matched readers acknowledged everything, at most `timeout` in total.
  /// Returns false on timeout.
  bool wait_for_acks(std::chrono::nanoseconds timeout) noexcept;

  [[nodiscard]] std::uint64_t published_count() const noexcept { return published_count_; }
  [[nodiscard]] std::uint64_t publish_errors() const noexcept { return publish_errors_; }
  /// Text of the most recent failed write, empty if none.
  [[nodiscard]] const std::string& last_error() const noexcept { return last_error_; }
  /// The participant, for further entities on it (the Calibration writer, the input readers).
  [[nodiscard]] const dds::Participant& participant() const noexcept { return participant_; }

 private:
  bool count(dds_return_t result, const char* topic) noexcept;

  dds::Participant participant_;
  dds::Topic<gyrocompass_Heading> heading_topic_;
  dds::Topic<gyrocompass_Attitude> attitude_topic_;
  dds::Topic<gyrocompass_Health> health_topic_;
  dds::Writer<gyrocompass_Heading> heading_writer_;
  dds::Writer<gyrocompass_Attitude> attitude_writer_;
  dds::Writer<gyrocompass_Health> health_writer_;
  std::uint64_t published_count_ = 0;
  std::uint64_t publish_errors_ = 0;
  std::string last_error_;
};

}  // namespace gyrocompass::component
