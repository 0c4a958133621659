#include "gyrocompass/hal/kvh_decoder.hpp"

#include <algorithm>
#include <bit>
#include <cassert>
#include <cmath>
#include <cstring>
#include <numbers>

#include "gyrocompass/common/units.hpp"
#include "gyrocompass/hal/standard_gravity.hpp"

namespace gyrocompass::hal {
namespace {

constexpr int kSequenceModulus = 128;
constexpr double kNanosecondsPerSecond = 1e9;
constexpr double kMaxRate_hz = common::kMaxImuRate_hz;
// A hint never adds more than this many counter periods (about 3 years at 10 kHz): keeps the
// arithmetic far from overflow whatever the caller passes.
constexpr double kMaxHintPeriods = 1e10;

// Format A field offsets (see kvh_format_a.hpp).
constexpr std::size_t kGyroOffset = 4;
constexpr std::size_t kAccelOffset = 16;
constexpr std::size_t kStatusOffset = 28;
constexpr std::size_t kSequenceOffset = 29;
constexpr std::size_t kTemperatureOffset = 30;
constexpr std::size_t kCrcOffset = 32;

std::uint32_t load_be32(const std::uint8_t* p) noexcept {
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) |
         std::uint32_t{p[3]};
}

// std::llround (half away from zero) without the libm call for |x| < 2^52, the range of every
// time stamp: i = trunc(x) by the truncating conversion, and x - i is exact there (both are
// doubles with the same exponent range), so the comparison with 0.5 decides exactly as llround.
std::int64_t round_half_away(double x) noexcept {
  constexpr double kExactBelow = 4503599627370496.0;  // 2^52
  if (!(std::abs(x) < kExactBelow)) return std::llround(x);
  auto i = static_cast<std::int64_t>(x);
  const double fraction = x - static_cast<double>(i);
  if (fraction >= 0.5) {
    ++i;
  } else if (fraction <= -0.5) {
    --i;
  }
  return i;
}

bool has_header(const std::uint8_t* p) noexcept {
  constexpr std::uint32_t kHeader =
      (std::uint32_t{kFormatAHeader[0]} << 24) | (std::uint32_t{kFormatAHeader[1]} << 16) |
      (std::uint32_t{kFormatAHeader[2]} << 8) | std::uint32_t{kFormatAHeader[3]};
  return load_be32(p) == kHeader;
}

bool crc_matches(const std::uint8_t* frame) noexcept {
  return crc32_mpeg2(std::span<const std::uint8_t>(frame, kCrcOffset)) ==
         load_be32(frame + kCrcOffset);
}

}  // namespace

KvhDecoder::KvhDecoder(KvhDecoderConfig config) noexcept
    : config_(config), temperature_(temperature_conversion(config.temperature_units)) {
  assert(config_.rate_hz > 0.0 && config_.rate_hz <= kMaxRate_hz &&
         "KvhDecoder: rate_hz out of range");
  update_scales();
}

void KvhDecoder::update_scales() noexcept {
  const double units = config_.rotation_units == RotationUnits::kDeg ? common::kRadPerDeg : 1.0;
  gyro_scale_ = (config_.rotation == RotationFormat::kDelta ? config_.rate_hz : 1.0) * units;
}

void KvhDecoder::set_rate_hz(double rate_hz) noexcept {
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

void KvhDecoder::hint_frames_elapsed(double frames) noexcept {
  elapsed_hint_frames_ = (std::isfinite(frames) && frames > 0.0) ? frames : 0.0;
}

std::span<std::uint8_t> KvhDecoder::write_area() noexcept {
  if (begin_ > 0) {
    std::memmove(buffer_.data(), buffer_.data() + begin_, end_ - begin_);
    end_ -= begin_;
    begin_ = 0;
  }
  return {buffer_.data() + end_, kBufferSize - end_};
}

void KvhDecoder::commit(std::size_t bytes) noexcept {
  assert(bytes <= kBufferSize - end_);
  end_ += std::min(bytes, kBufferSize - end_);
}

std::size_t KvhDecoder::feed(std::span<const std::uint8_t> bytes) noexcept {
  const auto area = write_area();
  const std::size_t taken = std::min(area.size(), bytes.size());
  if (taken > 0) std::memcpy(area.data(), bytes.data(), taken);
  commit(taken);
  return taken;
}

std::size_t KvhDecoder::find_header_candidate() const noexcept {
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

void KvhDecoder::discard(std::size_t bytes) noexcept {
  if (!hunting_) {
    hunting_ = true;
    ++counters_.resyncs;
  }
  counters_.bytes_discarded += bytes;
  begin_ += bytes;
}

bool KvhDecoder::next(ImuSample& sample) noexcept {
  while (end_ > begin_) {
    const std::uint8_t* const head = buffer_.data() + begin_;
    // In sync, the buffer starts with a whole frame: one 4-byte compare and the CRC, without the
    // header search (which would stop at offset 0 and end in the same place).
    if (end_ - begin_ >= kFormatASize && has_header(head)) {
      if (!crc_matches(head)) {
        ++counters_.crc_errors;
        discard(1);  // resume one byte past the header start: a good frame inside is kept
        continue;
      }
      begin_ += kFormatASize;
      hunting_ = false;
      decode(head, sample);  // the bytes stay in place until the next write_area()
      return true;
    }
    const std::size_t skip = find_header_candidate();
    if (skip > 0) {
      discard(skip);
      continue;
    }
    // A whole header at offset 0 with a whole frame behind it was taken above: what is left is a
    // header (or its prefix) waiting for the rest of the frame.
    return false;
  }
  return false;
}

std::size_t KvhDecoder::next_batch(std::span<ImuSample> samples) noexcept {
  std::size_t count = 0;
  while (count < samples.size() && next(samples[count])) ++count;
  return count;
}

void KvhDecoder::decode(const std::uint8_t* bytes, ImuSample& sample) noexcept {
  const std::uint8_t sequence = bytes[kSequenceOffset];
  const std::uint8_t status = bytes[kStatusOffset];
  if (have_sequence_) {
    // (seq - last - 1) mod 128 in [0, 127]: the low 7 bits of the two's complement difference.
    std::int64_t missing = (int{sequence} - int{last_sequence_} - 1) & (kSequenceModulus - 1);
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
  last_sequence_ = sequence;
  ++counters_.frames_ok;

  sample.t_ns = round_half_away(anchor_t_ns_ + static_cast<double>(frame_index_ - anchor_index_) *
                                                   kNanosecondsPerSecond / config_.rate_hz);
  for (std::size_t axis = 0; axis < 3; ++axis) {
    const auto gyro = std::bit_cast<float>(load_be32(bytes + kGyroOffset + 4 * axis));
    const auto accel = std::bit_cast<float>(load_be32(bytes + kAccelOffset + 4 * axis));
    sample.gyro_rad_s[axis] = static_cast<double>(gyro) * gyro_scale_;
    sample.accel_m_s2[axis] = static_cast<double>(accel) * kStandardGravity_m_s2;
    // A clear status bit counts one invalid frame for its axis (branch-free: 1 - bit).
    counters_.axis_invalid[axis] += ((status >> axis) & 1u) ^ 1u;
    counters_.axis_invalid[axis + 3] += ((status >> (axis + 4)) & 1u) ^ 1u;
  }
  const auto temperature = std::bit_cast<std::int16_t>(static_cast<std::uint16_t>(
      (std::uint16_t{bytes[kTemperatureOffset]} << 8) | bytes[kTemperatureOffset + 1]));
  sample.temperature_c =
      static_cast<double>(temperature) * temperature_.scale + temperature_.offset;
  sample.status = status;
  sample.sequence = sequence;
}

void KvhDecoder::finish() noexcept {
  counters_.truncated_bytes += end_ - begin_;
  begin_ = 0;
  end_ = 0;
  hunting_ = false;
}

}  // namespace gyrocompass::hal
