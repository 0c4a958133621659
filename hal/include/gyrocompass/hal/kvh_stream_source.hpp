#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>

#include "gyrocompass/hal/byte_channel.hpp"
#include "gyrocompass/hal/frame_rate_estimator.hpp"
#include "gyrocompass/hal/imu_source.hpp"
#include "gyrocompass/hal/kvh_decoder.hpp"
#include "gyrocompass/hal/pacer.hpp"
#include "gyrocompass/hal/playback_speed.hpp"

namespace gyrocompass::hal {

/// How a KvhStreamSource times and checks its stream.
struct KvhStreamOptions {
  PlaybackSpeed speed = PlaybackSpeed::max();  ///< pacing by device time (recordings)
  /// Live channels (reads stamped with host_time_ns): measure the true output rate from arrival
  /// times and use it for t_ns and delta -> rate; false keeps the declared rate (clock=nominal).
  bool measure_rate = true;
  /// Fit settings; nominal_rate_hz is taken from the decoder configuration.
  FrameRateEstimatorConfig timing{};
  double over_temperature_limit_c = 75.0;  ///< frames above it are counted [degC], [-100, 200]
};

/// ImuSource = any ByteChannel carrying Format A + KvhDecoder + Pacer. The one source for every
/// KVH transport (file, simulator, serial, CAN).
///
/// Device time: t_ns advances by the sequence counter. With a live channel and measure_rate,
/// every frame's arrival is estimated as (arrival of its read) - (frames still buffered behind
/// it) x period, which undoes USB-buffered bursts; a FrameRateEstimator fits those arrivals and,
/// once valid, its rate replaces the declared one in the decoder (KvhDecoder::set_rate_hz), so
/// t_ns and delta -> rate follow the device's real clock while host jitter never reaches t_ns.
/// Arrival estimates also resolve gaps longer than the 7-bit counter period (after a reconnect
/// or a stall) through KvhDecoder::hint_frames_elapsed(). A channel kError starts a new timing
/// segment (bytes already buffered are kept: a partial frame is discarded by the decoder's hunt
/// if the stream does not continue it).
/// read() is called from one thread; health() and describe() may be called from another.
class KvhStreamSource final : public ImuSource {
 public:
  /// Takes ownership of `channel`. Throws SourceError if `channel` is null or
  /// `config.rate_hz` is outside (0, 10000] Hz.
  KvhStreamSource(std::unique_ptr<ByteChannel> channel, KvhDecoderConfig config,
                  PlaybackSpeed speed = PlaybackSpeed::max());
  /// Same with timing and temperature options; also throws SourceError for an
  /// over_temperature_limit_c outside [-100, 200] degC.
  KvhStreamSource(std::unique_ptr<ByteChannel> channel, KvhDecoderConfig config,
                  const KvhStreamOptions& options);

  /// kSample, kTimeout (no complete frame yet, or the paced sample is not due before the
  /// timeout), kEndOfStream (channel ended; the leftover bytes count as truncated_bytes), or
  /// kError (channel fault: io_errors++, last_error set).
  [[nodiscard]] ReadStatus read(ImuSample& sample,
                                std::chrono::milliseconds timeout) noexcept override;
  /// Unpaced (speed max): decodes every frame already buffered into `samples` under one lock,
  /// refilling from the channel (without waiting once a sample is in hand; a live channel is
  /// not read again once a sample is in hand) until the span is full. Paced: one read() per sample
  /// (each sample waits for its due time).
  [[nodiscard]] BatchRead read_batch(std::span<ImuSample> samples,
                                     std::chrono::milliseconds timeout) noexcept override;
  /// Decoder counters, io_errors and the channel's last error, timing (rate used, measured rate,
  /// jitter, host time offset), temperature, and what the channel reports (link state, ...).
  [[nodiscard]] SourceHealth health() const override;
  /// "<channel> @ 1000 Hz, delta, speed max".
  [[nodiscard]] std::string describe() const override;
  /// The declared device data rate [Hz] (health().rate_used_hz has the one in use).
  [[nodiscard]] double nominal_rate_hz() const noexcept override { return rate_hz_; }

 private:
  /// Pulls bytes until a frame decodes into pending_; false with `status` set otherwise.
  bool fill_pending(Pacer::Clock::time_point deadline, ReadStatus& status) noexcept;
  /// Under mutex_: decodes the next buffered frame into `sample` with its live timing and
  /// temperature check; false when more bytes are needed.
  bool decode_one(ImuSample& sample) noexcept;
  /// One channel read into the decoder (not under mutex_); true when bytes were committed,
  /// false with `status` set (timeout, end, error).
  bool pull_bytes(Pacer::Clock::time_point deadline, ReadStatus& status) noexcept;
  /// Live timing, under mutex_: before a decode attempt / after a decoded frame.
  void hint_next_frame() noexcept;
  void time_decoded_frame() noexcept;
  /// Arrival estimate [ns] of the frame at the head of the buffer (or just decoded) with
  /// `frames_behind` complete frames buffered after it.
  [[nodiscard]] double arrival_estimate_ns(std::size_t frames_behind) const noexcept;
  void check_temperature(const ImuSample& sample) noexcept;

  std::unique_ptr<ByteChannel> channel_;
  KvhDecoder decoder_;
  Pacer pacer_;
  double rate_hz_;
  KvhStreamOptions options_;
  std::string description_;
  ImuSample pending_{};
  bool have_pending_ = false;
  bool ended_ = false;
  mutable std::mutex mutex_;  // guards the decoder, the timing and the counters below
  std::uint64_t io_errors_ = 0;
  std::string last_error_;
  // live timing
  FrameRateEstimator rate_estimator_;
  bool live_ = false;
  std::int64_t read_arrival_ns_ = 0;    // host time of the last channel read with data
  double last_frame_arrival_ns_ = 0.0;  // estimate for the last decoded frame
  bool have_last_frame_arrival_ = false;
  // Whole counter periods are recovered from arrival times only across a quiet line: a read
  // that timed out or failed, or one that waited a while for its bytes, since the last data.
  // Bytes that were already waiting (a reader that fell behind) say nothing about lost frames.
  bool line_quiet_ = false;         // seen since the last chunk
  bool chunk_after_quiet_ = false;  // the next decoded frame is the first after a quiet line
  // temperature
  double temperature_c_;
  std::uint64_t over_temperature_frames_ = 0;
  bool over_temperature_ = false;
};

}  // namespace gyrocompass::hal
