#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "gyrocompass/hal/imu_sample.hpp"
#include "gyrocompass/hal/kvh_format_a.hpp"
#include "gyrocompass/hal/rotation_format.hpp"
#include "gyrocompass/hal/rotation_units.hpp"
#include "gyrocompass/hal/source_health.hpp"
#include "gyrocompass/hal/temperature_units.hpp"

namespace gyrocompass::hal {

/// How to interpret a Format A stream.
struct KvhDecoderConfig {
  double rate_hz = 1000.0;  ///< output data rate [Hz], (0, 10000]; the device =DR setting
  RotationFormat rotation = RotationFormat::kDelta;                 ///< device =ROTFMT setting
  RotationUnits rotation_units = RotationUnits::kRad;               ///< device =ROTUNITS setting
  TemperatureUnits temperature_units = TemperatureUnits::kCelsius;  ///< device =TEMPUNITS
};

/// Streaming Format A decoder: bytes in, ImuSamples out. Transport-agnostic: file, simulator,
/// and later serial/CAN channels all feed bytes here.
/// - hunts for the header FE 81 FF 55 and checks the CRC; after garbage or a bad CRC it resumes
///   one byte past the failed header start, so a good frame inside/after a broken one is kept;
/// - counts 7-bit sequence gaps and advances t_ns by the missing frames;
/// - converts delta angles to rates (delta * rate_hz), degrees to radians if so configured, g to
///   m/s^2 (x kStandardGravity_m_s2) and the temperature field to degC;
/// - counts per-axis invalid status bits.
/// Live sources refine the time line: set_rate_hz() switches to a measured rate (t_ns stays
/// continuous), hint_frames_elapsed() resolves gaps longer than the 128-frame counter period.
///
/// Counter semantics (counters()):
/// - frames_ok: frames decoded; crc_errors: header found, CRC wrong;
/// - resyncs: number of hunts, i.e. runs of skipped bytes between two decoded frames (a hunt
///   that meets several broken frames counts once);
/// - bytes_discarded: bytes skipped while hunting (a broken frame costs its header start byte
///   plus the bytes after it that do not start a header);
/// - sequence_gaps: sum of (seq - last_seq - 1) mod 128 over consecutive decoded frames (plus
///   the whole 128-frame periods a hint_frames_elapsed() adds); sequence_gap_events: how many
///   such gaps (> 0 frames) there were;
/// - truncated_bytes: bytes left in the buffer at finish();
/// - axis_invalid[i]: frames with status bit i clear (gyro X,Y,Z = bits 0-2, accel = bits 4-6).
/// Every byte fed ends up in exactly one of 36 * frames_ok, bytes_discarded, truncated_bytes
/// (after finish()). The decoder never touches last_error.
/// No allocation after construction; nothing throws. Not thread-safe.
class KvhDecoder {
 public:
  /// `config.rate_hz` must be in (0, 10000] (asserted; callers validate user input first).
  explicit KvhDecoder(KvhDecoderConfig config = {}) noexcept;

  /// Free space to read into (compacts the buffer first). Fill it, then commit(n).
  /// Empty only if 64 KiB are buffered without next() being called.
  [[nodiscard]] std::span<std::uint8_t> write_area() noexcept;
  /// Marks `bytes` (<= the last write_area().size()) of the write area as filled.
  void commit(std::size_t bytes) noexcept;
  /// Copies as many bytes as fit; returns how many were taken.
  std::size_t feed(std::span<const std::uint8_t> bytes) noexcept;

  /// Decodes the next sample from buffered bytes; false when more bytes are needed.
  [[nodiscard]] bool next(ImuSample& sample) noexcept;
  /// next() into `samples` until it is full or more bytes are needed; returns how many were
  /// written. The same samples and counters as that many next() calls.
  [[nodiscard]] std::size_t next_batch(std::span<ImuSample> samples) noexcept;
  /// End of stream: bytes left over are counted as truncated and dropped. Feeding may resume
  /// afterwards (the sequence/time line continues).
  void finish() noexcept;

  /// Device output rate [Hz] for t_ns and delta -> rate from the next frame on, (0, 10000]
  /// (asserted). The time line stays continuous: frames after the last decoded one are spaced
  /// 1 / rate_hz. Used by live sources with the rate measured from arrival times.
  void set_rate_hz(double rate_hz) noexcept;
  /// Host evidence for the next decoded frame: device frames elapsed since the previous decoded
  /// one, estimated from arrival times (1 = the very next frame). The 7-bit counter gives the
  /// gap modulo 128; the hint only adds the whole 128-frame periods it implies
  /// (round((frames - 1 - gap) / 128) when >= 1). Ignored unless finite and > 0; consumed by the
  /// next decoded frame.
  void hint_frames_elapsed(double frames) noexcept;

  /// Bytes buffered and not yet decoded.
  [[nodiscard]] std::size_t buffered_bytes() const noexcept { return end_ - begin_; }
  /// Device frames elapsed from the first decoded frame to the last one (gaps included); -1
  /// before the first.
  [[nodiscard]] std::int64_t frame_index() const noexcept { return frame_index_; }

  /// Counters (see the class comment).
  [[nodiscard]] const SourceHealth& counters() const noexcept { return counters_; }
  /// The configuration given at construction, with the rate of the last set_rate_hz().
  [[nodiscard]] const KvhDecoderConfig& config() const noexcept { return config_; }

 private:
  static constexpr std::size_t kBufferSize = std::size_t{64} * 1024;

  /// Offset (from begin_) of the first byte that starts the header or, at the end of the
  /// buffer, a prefix of it; the buffered size if there is none.
  [[nodiscard]] std::size_t find_header_candidate() const noexcept;
  void discard(std::size_t bytes) noexcept;
  /// Sequence, time line and unit conversion of the CRC-checked frame at `bytes`.
  void decode(const std::uint8_t* bytes, ImuSample& sample) noexcept;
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

}  // namespace gyrocompass::hal
