#include "gyrocompass/hal/can_encoding.hpp"

#include <algorithm>
#include <bit>
#include <cstring>

#include "can_bytes.hpp"
#include "gyrocompass/hal/standard_gravity.hpp"

namespace gyrocompass::hal {

CanFrame encode_can_fd(std::span<const std::uint8_t, kFormatASize> format_a,
                       const CanMappingConfig& config) noexcept {
  CanFrame frame;
  frame.id = config.id;
  frame.extended = config.extended;
  frame.fd = true;
  frame.len = kCanFdFormatALength;
  std::copy(format_a.begin(), format_a.end(), frame.data.begin());
  return frame;
}

std::array<CanFrame, kCanSequenceFrames> encode_can_sequence(
    std::span<const std::uint8_t, kFormatASize> format_a, std::uint8_t counter,
    const CanMappingConfig& config) noexcept {
  std::array<CanFrame, kCanSequenceFrames> frames{};
  const auto tag = static_cast<std::uint8_t>((counter % kCanSequenceCounterModulus) << 3);
  for (std::size_t i = 0; i < kCanSequenceFrames; ++i) {
    CanFrame& frame = frames[i];
    frame.id = config.id;
    frame.extended = config.extended;
    const std::size_t offset = i * kCanSequenceBytesPerFrame;
    const std::size_t count = std::min(kCanSequenceBytesPerFrame, kFormatASize - offset);
    frame.len = static_cast<std::uint8_t>(1 + count);
    frame.data[0] = static_cast<std::uint8_t>(tag | i);
    std::copy_n(format_a.begin() + static_cast<std::ptrdiff_t>(offset), count,
                frame.data.begin() + 1);
  }
  return frames;
}

std::array<CanFrame, 4> encode_can_float(const CanFloatSample& sample,
                                         const CanMappingConfig& config) noexcept {
  std::array<CanFrame, 4> frames{};
  const bool big = config.byte_order == CanByteOrder::kBig;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    frames[i].id = config.float_ids[i];
    frames[i].extended = config.extended;
    frames[i].len = kCanClassicMaxData;
  }
  auto& d0 = frames[0].data;
  detail::put_float(d0.data(), sample.gyro_rad_s[0], big);
  detail::put_float(d0.data() + 4, sample.gyro_rad_s[1], big);
  auto& d1 = frames[1].data;
  detail::put_float(d1.data(), sample.gyro_rad_s[2], big);
  d1[4] = sample.status;
  d1[5] = sample.sequence;
  auto& d2 = frames[2].data;
  detail::put_float(d2.data(), sample.accel_m_s2[0], big);
  detail::put_float(d2.data() + 4, sample.accel_m_s2[1], big);
  auto& d3 = frames[3].data;
  detail::put_float(d3.data(), sample.accel_m_s2[2], big);
  detail::put_u16(d3.data() + 4, static_cast<std::uint16_t>(sample.temperature_centi_c), big);
  d3[6] = sample.sequence;
  return frames;
}

KvhFrame format_a_from_float(const CanFloatSample& sample) noexcept {
  KvhFrame frame;
  frame.gyro = sample.gyro_rad_s;
  for (std::size_t axis = 0; axis < 3; ++axis) {
    frame.accel_g[axis] =
        static_cast<float>(static_cast<double>(sample.accel_m_s2[axis]) / kStandardGravity_m_s2);
  }
  frame.status = sample.status;
  frame.sequence = sample.sequence;
  frame.temperature = sample.temperature_centi_c;
  return frame;
}

}  // namespace gyrocompass::hal
