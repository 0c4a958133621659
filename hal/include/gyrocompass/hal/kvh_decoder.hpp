#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "gyrocompass/hal/imu_sample.hpp"
#include "gyrocompass/hal/kvh_format_a.hpp"
#include "gyrocompass/hal/source_health.hpp"

namespace gyrocompass::hal {

/// What the gyro fields of the stream hold (device =ROTFMT).
enum class RotationFormat { kDelta, kRate };

struct KvhDecoderConfig {
  double rate_hz = 1000.0;                         ///< output data rate [Hz], (0, 10000]
  RotationFormat rotation = RotationFormat::kDelta;
};

/// Streaming Format A decoder: bytes in, ImuSamples out.
/// - hunts for the header, checks the CRC; after garbage or a bad CRC it resumes one byte past
///   the failed header, so the next good frame is never lost;
/// - counts 7-bit sequence gaps and advances t_ns by the missing frames;
/// - converts delta angles to rates (delta * rate_hz), g to m/s^2;
/// - counts per-axis invalid status bits.
/// No allocation after construction; nothing throws.
class KvhDecoder {
 public:
  explicit KvhDecoder(KvhDecoderConfig config = {}) noexcept;

  /// Free space to read into (compacts the buffer first). Fill it, then commit(n).
  [[nodiscard]] std::span<std::uint8_t> write_area() noexcept;
  void commit(std::size_t bytes) noexcept;
  /// Copies as many bytes as fit; returns how many were taken.
  std::size_t feed(std::span<const std::uint8_t> bytes) noexcept;

  /// Decodes the next sample from buffered bytes; false when more bytes are needed.
  [[nodiscard]] bool next(ImuSample& sample) noexcept;
  /// End of stream: bytes left over are counted as truncated.
  void finish() noexcept;

  /// Counters (frames_ok, crc_errors, resyncs, bytes_discarded, sequence_gaps, ...).
  [[nodiscard]] const SourceHealth& counters() const noexcept { return counters_; }
  [[nodiscard]] const KvhDecoderConfig& config() const noexcept { return config_; }

 private:
  static constexpr std::size_t kBufferSize = 64 * 1024;
  KvhDecoderConfig config_;
  SourceHealth counters_;
  std::array<std::uint8_t, kBufferSize> buffer_{};
  std::size_t begin_ = 0;  // first unread byte
  std::size_t end_ = 0;    // one past the last valid byte
  bool hunting_ = false;   // inside a resync
  bool have_sequence_ = false;
  std::uint8_t last_sequence_ = 0;
  std::int64_t frame_index_ = -1;  // device frames elapsed since the first one
};

}  // namespace gyrocompass::hal
