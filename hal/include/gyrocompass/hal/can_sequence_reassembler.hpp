#pragma once

#include <array>
#include <cstdint>

#include "gyrocompass/hal/can_frame.hpp"
#include "gyrocompass/hal/kvh_format_a.hpp"

namespace gyrocompass::hal {

/// Receiver of the sequence mapping (docs/can.md): six classic frames per Format A message,
/// byte 0 = counter << 3 | index (index 0..5, counter 0..31), then 7 message bytes (frame 5:
/// 1 byte; a sender may pad it to 8). Frames must arrive in order with one counter; index 0
/// always starts a new message. A frame that does not continue the message in progress (wrong
/// index or counter, a lost frame) drops it; a classic frame of the wrong length, an FD frame or
/// an index above 5 is malformed and drops the message too. The completed bytes still go through
/// the Format A CRC check in the decoder. Pure: no I/O, no allocation, nothing throws.
class CanSequenceReassembler {
 public:
  /// Feeds a frame of the mapping's identifier; returns the 36 message bytes when it completes a
  /// message (valid until the next push), else nullptr.
  [[nodiscard]] const std::array<std::uint8_t, kFormatASize>* push(const CanFrame& frame) noexcept;

  [[nodiscard]] std::uint64_t messages() const noexcept { return messages_; }    ///< completed
  [[nodiscard]] std::uint64_t dropped() const noexcept { return dropped_; }      ///< abandoned
  [[nodiscard]] std::uint64_t malformed() const noexcept { return malformed_; }  ///< bad frames

 private:
  void abandon() noexcept;

  std::array<std::uint8_t, kFormatASize> bytes_{};
  bool in_progress_ = false;
  std::uint8_t counter_ = 0;
  std::uint8_t next_index_ = 0;
  std::uint64_t messages_ = 0;
  std::uint64_t dropped_ = 0;
  std::uint64_t malformed_ = 0;
};

}  // namespace gyrocompass::hal
