#pragma once

#include <cstdint>

#include "gyrocompass/hal/can_encoding.hpp"
#include "gyrocompass/hal/can_frame.hpp"
#include "gyrocompass/hal/can_mapping.hpp"

namespace gyrocompass::hal {

/// Receiver of the float dialect (docs/can.md, encode_can_float): the four frames of a sample
/// must arrive in order gyro XY, gyro Z + status, accel XY, accel Z + temperature, each classic
/// with 8 bytes, and the sequence byte of frames 1 and 3 must agree. The gyro XY frame always
/// starts a new sample; anything else out of order drops the sample in progress. Pure: no I/O,
/// no allocation, nothing throws.
class CanFloatAssembler {
 public:
  explicit CanFloatAssembler(const CanMappingConfig& config) noexcept : config_(config) {}

  /// Feeds the frame of dialect position `which` (the caller matched its identifier); returns
  /// the sample when the set completes (valid until the next push), else nullptr.
  [[nodiscard]] const CanFloatSample* push(CanFloatFrame which, const CanFrame& frame) noexcept;

  [[nodiscard]] std::uint64_t messages() const noexcept { return messages_; }    ///< completed
  [[nodiscard]] std::uint64_t dropped() const noexcept { return dropped_; }      ///< abandoned
  [[nodiscard]] std::uint64_t malformed() const noexcept { return malformed_; }  ///< bad frames

 private:
  void abandon() noexcept;

  CanMappingConfig config_;
  CanFloatSample sample_{};
  bool in_progress_ = false;
  std::uint8_t next_ = 0;
  std::uint64_t messages_ = 0;
  std::uint64_t dropped_ = 0;
  std::uint64_t malformed_ = 0;
};

}  // namespace gyrocompass::hal
