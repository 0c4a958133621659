#pragma once
// The Format A stream decoder as it was before the decode-path rewrite (commit d0ce420), kept
// verbatim apart from the class name, inline definitions and a bit-at-a-time CRC: the reference
// of the differential test (kvh_decoder_differential_test.cpp). Not used by the library.

#include <algorithm>
#include <array>
#include <bit>
#include <cassert>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <numbers>
#include <optional>
#include <span>

#include "gyrocompass/hal/imu_sample.hpp"
#include "gyrocompass/hal/kvh_decoder.hpp"
#include "gyrocompass/hal/kvh_format_a.hpp"
#include "gyrocompass/hal/source_health.hpp"
#include "gyrocompass/hal/standard_gravity.hpp"
#include "gyrocompass/hal/temperature_units.hpp"

namespace gyrocompass::hal::test {

namespace legacy_detail {

constexpr int kSequenceModulus = 128;
constexpr double kNanosecondsPerSecond = 1e9;
constexpr double kMaxRate_hz = 10000.0;
// A hint never adds more than this many counter periods (about 3 years at 10 kHz): keeps the
// arithmetic far from overflow whatever the caller passes.
constexpr double kMaxHintPeriods = 1e10;

inline std::uint32_t bitwise_crc32_mpeg2(const std::uint8_t* data, std::size_t size) {
  std::uint32_t crc = 0xFFFFFFFFu;
  for (std::size_t i = 0; i < size; ++i) {
    crc ^= std::uint32_t{data[i]} << 24;
    for (int bit = 0; bit < 8; ++bit)
      crc = (crc & 0x80000000u) ? (crc << 1) ^ 0x04C11DB7u : crc << 1;
  }
  return crc;
}

inline std::uint32_t get_u32(const std::uint8_t* in) {
  return (std::uint32_t{in[0]} << 24) | (std::uint32_t{in[1]} << 16) | (std::uint32_t{in[2]} << 8) |
         std::uint32_t{in[3]};
}

// parse_format_a of d0ce420 with the bit-at-a-time CRC.
inline std::optional<KvhFrame> legacy_parse_format_a(
    std::span<const std::uint8_t, kFormatASize> bytes) {
  if (!std::equal(kFormatAHeader.begin(), kFormatAHeader.end(), bytes.begin())) return std::nullopt;
  if (bitwise_crc32_mpeg2(bytes.data(), 32) != get_u32(&bytes[32])) return std::nullopt;
  KvhFrame frame;
  for (std::size_t axis = 0; axis < 3; ++axis) {
    frame.gyro[axis] = std::bit_cast<float>(get_u32(&bytes[4 + 4 * axis]));
    frame.accel_g[axis] = std::bit_cast<float>(get_u32(&bytes[16 + 4 * axis]));
  }
  frame.status = bytes[28];
  frame.sequence = bytes[29];
  frame.temperature = std::bit_cast<std::int16_t>(
      static_cast<std::uint16_t>((std::uint16_t{bytes[30]} << 8) | bytes[31]));
  return frame;
}

}  // namespace legacy_detail

class LegacyKvhDecoder {
 public:
  explicit LegacyKvhDecoder(KvhDecoderConfig config = {}) noexcept;

  [[nodiscard]] std::span<std::uint8_t> write_area() noexcept;
  void commit(std::size_t bytes) noexcept;
  std::size_t feed(std::span<const std::uint8_t> bytes) noexcept;

  [[nodiscard]] bool next(ImuSample& sample) noexcept;
  void finish() noexcept;

  void set_rate_hz(double rate_hz) noexcept;
  void hint_frames_elapsed(double frames) noexcept;

  [[nodiscard]] std::size_t buffered_bytes() const noexcept { return end_ - begin_; }
  [[nodiscard]] std::int64_t frame_index() const noexcept { return frame_index_; }

  [[nodiscard]] const SourceHealth& counters() const noexcept { return counters_; }
  [[nodiscard]] const KvhDecoderConfig& config() const noexcept { return config_; }

 private:
  static constexpr std::size_t kBufferSize = std::size_t{64} * 1024;

  [[nodiscard]] std::size_t find_header_candidate() const noexcept;
  void discard(std::size_t bytes) noexcept;
  void decode(const KvhFrame& frame, ImuSample& sample) noexcept;
  void update_scales() noexcept;

  KvhDecoderConfig config_;
  SourceHealth counters_;
  std::array<std::uint8_t, kBufferSize> buffer_{};
  std::size_t begin_ = 0;  // first unread byte
  std::size_t end_ = 0;    // one past the last valid byte
  bool hunting_ = false;   // inside a resync
  bool have_sequence_ = false;
  std::uint8_t last_sequence_ = 0;
  std::int64_t frame_index_ = -1;  // device frames elapsed since the first one
  // t_ns = anchor_t_ns_ + (frame_index_ - anchor_index_) * 1e9 / rate_hz (re-anchored by
  // set_rate_hz so that the time line stays continuous).
  std::int64_t anchor_index_ = 0;
  double anchor_t_ns_ = 0.0;
  double gyro_scale_ = 1.0;  // output unit -> rad/s
  TemperatureConversion temperature_{};
  double elapsed_hint_frames_ = 0.0;  // 0 = none
};

using namespace legacy_detail;  // NOLINT: the verbatim bodies below use the names unqualified

inline LegacyKvhDecoder::LegacyKvhDecoder(KvhDecoderConfig config) noexcept
    : config_(config), temperature_(temperature_conversion(config.temperature_units)) {
  assert(config_.rate_hz > 0.0 && config_.rate_hz <= kMaxRate_hz &&
         "KvhDecoder: rate_hz out of range");
  update_scales();
}

inline void LegacyKvhDecoder::update_scales() noexcept {
  const double units =
      config_.rotation_units == RotationUnits::kDeg ? std::numbers::pi / 180.0 : 1.0;
  gyro_scale_ = (config_.rotation == RotationFormat::kDelta ? config_.rate_hz : 1.0) * units;
}

inline void LegacyKvhDecoder::set_rate_hz(double rate_hz) noexcept {
  assert(rate_hz > 0.0 && rate_hz <= kMaxRate_hz && "KvhDecoder: rate_hz out of range");
  if (!(rate_hz > 0.0 && rate_hz <= kMaxRate_hz)) return;
  if (frame_index_ >= 0) {
    anchor_t_ns_ +=
        static_cast<double>(frame_index_ - anchor_index_) * kNanosecondsPerSecond / config_.rate_hz;
    anchor_index_ = frame_index_;
  }
  config_.rate_hz = rate_hz;
  update_scales();
}

inline void LegacyKvhDecoder::hint_frames_elapsed(double frames) noexcept {
  elapsed_hint_frames_ = (std::isfinite(frames) && frames > 0.0) ? frames : 0.0;
}

inline std::span<std::uint8_t> LegacyKvhDecoder::write_area() noexcept {
  if (begin_ > 0) {
    std::memmove(buffer_.data(), buffer_.data() + begin_, end_ - begin_);
    end_ -= begin_;
    begin_ = 0;
  }
  return {buffer_.data() + end_, kBufferSize - end_};
}

inline void LegacyKvhDecoder::commit(std::size_t bytes) noexcept {
  assert(bytes <= kBufferSize - end_);
  end_ += std::min(bytes, kBufferSize - end_);
}

inline std::size_t LegacyKvhDecoder::feed(std::span<const std::uint8_t> bytes) noexcept {
  const auto area = write_area();
  const std::size_t taken = std::min(area.size(), bytes.size());
  if (taken > 0) std::memcpy(area.data(), bytes.data(), taken);
  commit(taken);
  return taken;
}

inline std::size_t LegacyKvhDecoder::find_header_candidate() const noexcept {
  const std::uint8_t* const first = buffer_.data() + begin_;
  const std::size_t size = end_ - begin_;
  std::size_t pos = 0;
  while (pos < size) {
    const void* hit = std::memchr(first + pos, kFormatAHeader[0], size - pos);
    if (hit == nullptr) return size;
    pos = static_cast<std::size_t>(static_cast<const std::uint8_t*>(hit) - first);
    const std::size_t compare = std::min(kFormatAHeader.size(), size - pos);
    if (std::memcmp(first + pos, kFormatAHeader.data(), compare) == 0) return pos;
    ++pos;
  }
  return size;
}

inline void LegacyKvhDecoder::discard(std::size_t bytes) noexcept {
  if (!hunting_) {
    hunting_ = true;
    ++counters_.resyncs;
  }
  counters_.bytes_discarded += bytes;
  begin_ += bytes;
}

inline bool LegacyKvhDecoder::next(ImuSample& sample) noexcept {
  while (end_ > begin_) {
    const std::size_t skip = find_header_candidate();
    if (skip > 0) {
      discard(skip);
      continue;
    }
    if (end_ - begin_ < kFormatASize) return false;  // header (or its prefix) waits for the rest
    const auto frame = legacy_parse_format_a(
        std::span<const std::uint8_t, kFormatASize>(buffer_.data() + begin_, kFormatASize));
    if (!frame) {
      ++counters_.crc_errors;
      discard(1);  // resume one byte past the header start: a good frame inside is kept
      continue;
    }
    begin_ += kFormatASize;
    hunting_ = false;
    decode(*frame, sample);
    return true;
  }
  return false;
}

inline void LegacyKvhDecoder::decode(const KvhFrame& frame, ImuSample& sample) noexcept {
  if (have_sequence_) {
    std::int64_t missing =
        ((int{frame.sequence} - int{last_sequence_} - 1) % kSequenceModulus + kSequenceModulus) %
        kSequenceModulus;
    if (elapsed_hint_frames_ > 0.0) {
      const double periods =
          std::min((elapsed_hint_frames_ - 1.0 - static_cast<double>(missing)) / kSequenceModulus,
                   kMaxHintPeriods);
      if (periods >= 0.5) missing += kSequenceModulus * std::llround(periods);
    }
    if (missing > 0) ++counters_.sequence_gap_events;
    counters_.sequence_gaps += static_cast<std::uint64_t>(missing);
    frame_index_ += missing + 1;
  } else {
    frame_index_ = 0;
    have_sequence_ = true;
  }
  elapsed_hint_frames_ = 0.0;
  last_sequence_ = frame.sequence;
  ++counters_.frames_ok;

  sample.t_ns = std::llround(anchor_t_ns_ + static_cast<double>(frame_index_ - anchor_index_) *
                                                kNanosecondsPerSecond / config_.rate_hz);
  for (std::size_t axis = 0; axis < 3; ++axis) {
    sample.gyro_rad_s[axis] = static_cast<double>(frame.gyro[axis]) * gyro_scale_;
    sample.accel_m_s2[axis] = static_cast<double>(frame.accel_g[axis]) * kStandardGravity_m_s2;
    if ((frame.status & (1u << axis)) == 0) ++counters_.axis_invalid[axis];
    if ((frame.status & (1u << (axis + 4))) == 0) ++counters_.axis_invalid[axis + 3];
  }
  sample.temperature_c =
      static_cast<double>(frame.temperature) * temperature_.scale + temperature_.offset;
  sample.status = frame.status;
  sample.sequence = frame.sequence;
}

inline void LegacyKvhDecoder::finish() noexcept {
  counters_.truncated_bytes += end_ - begin_;
  begin_ = 0;
  end_ = 0;
  hunting_ = false;
}

}  // namespace gyrocompass::hal::test
