#pragma once

#include <gyrocompass.h>

#include <chrono>
#include <cstdint>
#include <string>

#include "gyrocompass/component/dds/participant.hpp"
#include "gyrocompass/component/dds/topic.hpp"
#include "gyrocompass/component/dds/writer.hpp"

namespace gyrocompass::component {

/// The Calibration writer of `gyrocompass run`: RELIABLE (never blocking), TRANSIENT_LOCAL,
/// KEEP_LAST 1 per instance (status_writer_qos), so that a reader joining late gets the biases
/// in use. Writing never throws; failures are counted.
class CalibrationWriter {
 public:
  /// @throws dds::Error when the topic or writer cannot be created.
  explicit CalibrationWriter(const dds::Participant& participant);

  /// Writes with source timestamp `msg.stamp`; true on success.
  bool publish(const gyrocompass_Calibration& msg) noexcept;
  /// Waits until matched readers acknowledged the latest sample; false on timeout.
  bool wait_for_acks(std::chrono::nanoseconds timeout) noexcept;

  [[nodiscard]] std::uint64_t published_count() const noexcept { return published_count_; }
  [[nodiscard]] std::uint64_t publish_errors() const noexcept { return publish_errors_; }
  /// Text of the most recent failed write (return code text), empty if none.
  [[nodiscard]] const std::string& last_error() const noexcept { return last_error_; }

 private:
  dds::Topic<gyrocompass_Calibration> topic_;
  dds::Writer<gyrocompass_Calibration> writer_;
  std::uint64_t published_count_ = 0;
  std::uint64_t publish_errors_ = 0;
  std::string last_error_;
};

}  // namespace gyrocompass::component
