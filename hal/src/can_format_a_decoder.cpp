#include "gyrocompass/hal/can_format_a_decoder.hpp"

#include <algorithm>

#include "gyrocompass/hal/can_encoding.hpp"

namespace gyrocompass::hal {

CanFormatADecoder::CanFormatADecoder(const CanMappingConfig& config) noexcept
    : config_(config), float_(config) {}

std::uint64_t CanFormatADecoder::dropped() const noexcept {
  return sequence_.dropped() + float_.dropped();
}

std::uint64_t CanFormatADecoder::ignored() const noexcept {
  return ignored_ + sequence_.malformed() + float_.malformed();
}

const std::array<std::uint8_t, kFormatASize>* CanFormatADecoder::push(
    const CanFrame& frame) noexcept {
  if (frame.extended != config_.extended) {
    ++ignored_;
    return nullptr;
  }
  const std::array<std::uint8_t, kFormatASize>* out = nullptr;
  switch (config_.mapping) {
    case CanMapping::kFd:
      if (frame.id != config_.id) break;
      if (!frame.fd || frame.len < kCanFdFormatALength) {
        ++ignored_;
        return nullptr;
      }
      std::copy_n(frame.data.begin(), kFormatASize, bytes_.begin());
      out = &bytes_;
      break;
    case CanMapping::kSequence:
      if (frame.id != config_.id) break;
      out = sequence_.push(frame);
      if (out == nullptr) return nullptr;
      break;
    case CanMapping::kFloat: {
      const auto it = std::find(config_.float_ids.begin(), config_.float_ids.end(), frame.id);
      if (it == config_.float_ids.end()) break;
      const auto which = static_cast<CanFloatFrame>(it - config_.float_ids.begin());
      const CanFloatSample* sample = float_.push(which, frame);
      if (sample == nullptr) return nullptr;
      bytes_ = encode_format_a(format_a_from_float(*sample));
      out = &bytes_;
      break;
    }
  }
  if (out == nullptr) {
    ++ignored_;
    return nullptr;
  }
  ++messages_;
  return out;
}

}  // namespace gyrocompass::hal
