#pragma once

#include <array>
#include <cstdint>

#include "gyrocompass/hal/can_float_assembler.hpp"
#include "gyrocompass/hal/can_frame.hpp"
#include "gyrocompass/hal/can_mapping.hpp"
#include "gyrocompass/hal/can_sequence_reassembler.hpp"
#include "gyrocompass/hal/kvh_format_a.hpp"

namespace gyrocompass::hal {

/// CAN frames in, Format A messages out, for any mapping: fd (one FD frame of >= 48 bytes; the
/// first 36 are the message), seq (CanSequenceReassembler), float (CanFloatAssembler, then
/// format_a_from_float + encode_format_a). Frames whose identifier or kind (standard/extended)
/// is not the mapping's are ignored and counted. The messages still go through KvhDecoder, which
/// checks the CRC. Pure: no I/O, no allocation, nothing throws.
class CanFormatADecoder {
 public:
  explicit CanFormatADecoder(const CanMappingConfig& config) noexcept;

  /// Returns the Format A bytes `frame` completes (valid until the next push), else nullptr.
  [[nodiscard]] const std::array<std::uint8_t, kFormatASize>* push(const CanFrame& frame) noexcept;

  /// Messages produced.
  [[nodiscard]] std::uint64_t messages() const noexcept { return messages_; }
  /// Messages abandoned incomplete (seq/float).
  [[nodiscard]] std::uint64_t dropped() const noexcept;
  /// Frames not part of the mapping: other identifiers, wrong kind or length.
  [[nodiscard]] std::uint64_t ignored() const noexcept;
  [[nodiscard]] const CanMappingConfig& config() const noexcept { return config_; }

 private:
  CanMappingConfig config_;
  CanSequenceReassembler sequence_;
  CanFloatAssembler float_;
  std::array<std::uint8_t, kFormatASize> bytes_{};
  std::uint64_t messages_ = 0;
  std::uint64_t ignored_ = 0;
};

}  // namespace gyrocompass::hal
