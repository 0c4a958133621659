#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>

#include "gyrocompass/hal/byte_channel.hpp"
#include "gyrocompass/hal/imu_source.hpp"
#include "gyrocompass/hal/kvh_decoder.hpp"
#include "gyrocompass/hal/pacer.hpp"
#include "gyrocompass/hal/playback_speed.hpp"

namespace gyrocompass::hal {

/// ImuSource = any ByteChannel carrying Format A + KvhDecoder + Pacer. The one source for every
/// KVH transport (file, simulator; serial/CAN later).
/// read() is called from one thread; health() and describe() may be called from another.
class KvhStreamSource final : public ImuSource {
 public:
  /// Takes ownership of `channel`. Throws SourceError if `channel` is null or
  /// `config.rate_hz` is outside (0, 10000] Hz.
  KvhStreamSource(std::unique_ptr<ByteChannel> channel, KvhDecoderConfig config,
                  PlaybackSpeed speed = PlaybackSpeed::max());

  /// kSample, kTimeout (no complete frame yet, or the paced sample is not due before the
  /// timeout), kEndOfStream (channel ended; the leftover bytes count as truncated_bytes), or
  /// kError (channel fault: io_errors++, last_error set).
  [[nodiscard]] ReadStatus read(ImuSample& sample,
                                std::chrono::milliseconds timeout) noexcept override;
  /// Decoder counters plus io_errors and the channel's last error.
  [[nodiscard]] SourceHealth health() const override;
  /// "<channel> @ 1000 Hz, delta, speed max".
  [[nodiscard]] std::string describe() const override;
  /// The configured device data rate [Hz].
  [[nodiscard]] double nominal_rate_hz() const noexcept override { return rate_hz_; }

 private:
  /// Pulls bytes until a frame decodes into pending_; false with `status` set otherwise.
  bool fill_pending(Pacer::Clock::time_point deadline, ReadStatus& status) noexcept;

  std::unique_ptr<ByteChannel> channel_;
  KvhDecoder decoder_;
  Pacer pacer_;
  double rate_hz_;
  std::string description_;
  ImuSample pending_{};
  bool have_pending_ = false;
  bool ended_ = false;
  mutable std::mutex mutex_;  // guards the decoder counters, io_errors_ and last_error_
  std::uint64_t io_errors_ = 0;
  std::string last_error_;
};

}  // namespace gyrocompass::hal
