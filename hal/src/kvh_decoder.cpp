#include "gyrocompass/hal/kvh_decoder.hpp"

#include <algorithm>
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

}  // namespace

KvhDecoder::KvhDecoder(KvhDecoderConfig config) noexcept
    : config_(config), temperature_(temperature_conversion(config.temperature_units)) {
  assert(config_.rate_hz > 0.0 && config_.rate_hz <= kMaxRate_hz &&
         "KvhDecoder: rate_hz out of range");
  update_scales();
}

void KvhDecoder::update_scales() noexcept {
  const double units =
      config_.rotation_units == RotationUnits::kDeg ? std::numbers::pi / 180.0 : 1.0;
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
    const std::size_t skip = find_header_candidate();
    if (skip > 0) {
      discard(skip);
      continue;
    }
    if (end_ - begin_ < kFormatASize) return false;  // header (or its prefix) waits for the rest
    const auto frame = parse_format_a(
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

void KvhDecoder::decode(const KvhFrame& frame, ImuSample& sample) noexcept {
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

void KvhDecoder::finish() noexcept {
  counters_.truncated_bytes += end_ - begin_;
  begin_ = 0;
  end_ = 0;
  hunting_ = false;
}

}  // namespace gyrocompass::hal
