#include "gyrocompass/hal/can_sequence_reassembler.hpp"

#include <algorithm>

#include "gyrocompass/hal/can_mapping.hpp"

namespace gyrocompass::hal {
namespace {

constexpr std::uint8_t kIndexMask = 0x07;
constexpr std::size_t kLastIndex = kCanSequenceFrames - 1;
constexpr std::size_t kLastFrameBytes = kFormatASize - kLastIndex * kCanSequenceBytesPerFrame;

}  // namespace

void CanSequenceReassembler::abandon() noexcept {
  if (in_progress_) ++dropped_;
  in_progress_ = false;
}

const std::array<std::uint8_t, kFormatASize>* CanSequenceReassembler::push(
    const CanFrame& frame) noexcept {
  if (frame.fd || frame.len < 1) {
    ++malformed_;
    abandon();
    return nullptr;
  }
  const auto index = static_cast<std::uint8_t>(frame.data[0] & kIndexMask);
  const auto counter = static_cast<std::uint8_t>(frame.data[0] >> 3);
  const bool length_ok = index < kLastIndex
                             ? frame.len == 1 + kCanSequenceBytesPerFrame
                             : frame.len >= 1 + kLastFrameBytes && frame.len <= kCanClassicMaxData;
  if (index > kLastIndex || !length_ok) {
    ++malformed_;
    abandon();
    return nullptr;
  }
  if (index == 0) {
    abandon();
    in_progress_ = true;
    counter_ = counter;
  } else if (!in_progress_ || index != next_index_ || counter != counter_) {
    abandon();
    return nullptr;
  }
  const std::size_t offset = index * kCanSequenceBytesPerFrame;
  const std::size_t count = index < kLastIndex ? kCanSequenceBytesPerFrame : kLastFrameBytes;
  std::copy_n(frame.data.begin() + 1, count, bytes_.begin() + static_cast<std::ptrdiff_t>(offset));
  next_index_ = static_cast<std::uint8_t>(index + 1);
  if (index < kLastIndex) return nullptr;
  in_progress_ = false;
  ++messages_;
  return &bytes_;
}

}  // namespace gyrocompass::hal
