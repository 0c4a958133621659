#include "gyrocompass/hal/kvh_decoder.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstring>

#include "gyrocompass/hal/standard_gravity.hpp"

namespace gyrocompass::hal {
namespace {

constexpr int kSequenceModulus = 128;
constexpr double kNanosecondsPerSecond = 1e9;

}  // namespace

KvhDecoder::KvhDecoder(KvhDecoderConfig config) noexcept : config_(config) {
  assert(config_.rate_hz > 0.0 && config_.rate_hz <= 10000.0 && "KvhDecoder: rate_hz out of range");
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
    const int missing =
        ((int{frame.sequence} - int{last_sequence_} - 1) % kSequenceModulus + kSequenceModulus) %
        kSequenceModulus;
    counters_.sequence_gaps += static_cast<std::uint64_t>(missing);
    frame_index_ += missing + 1;
  } else {
    frame_index_ = 0;
    have_sequence_ = true;
  }
  last_sequence_ = frame.sequence;
  ++counters_.frames_ok;

  sample.t_ns =
      std::llround(static_cast<double>(frame_index_) * kNanosecondsPerSecond / config_.rate_hz);
  const double gyro_scale = config_.rotation == RotationFormat::kDelta ? config_.rate_hz : 1.0;
  for (std::size_t axis = 0; axis < 3; ++axis) {
    sample.gyro_rad_s[axis] = static_cast<double>(frame.gyro[axis]) * gyro_scale;
    sample.accel_m_s2[axis] = static_cast<double>(frame.accel_g[axis]) * kStandardGravity_m_s2;
    if ((frame.status & (1u << axis)) == 0) ++counters_.axis_invalid[axis];
    if ((frame.status & (1u << (axis + 4))) == 0) ++counters_.axis_invalid[axis + 3];
  }
  sample.temperature_c = static_cast<double>(frame.temperature);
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
