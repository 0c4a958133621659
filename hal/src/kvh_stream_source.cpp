#include "gyrocompass/hal/kvh_stream_source.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "gyrocompass/common/units.hpp"
#include "text_util.hpp"

namespace gyrocompass::hal {
namespace {

constexpr double kMaxRate_hz = common::kMaxImuRate_hz;
constexpr double kMinTemperatureLimit_c = -100.0;
constexpr double kMaxTemperatureLimit_c = 200.0;
constexpr double kNanosecondsPerSecond = 1e9;
// The decoder follows the measured rate once it moved by more than this fraction.
constexpr double kRateUpdateFraction = 1e-7;
// A read that waited this many periods for its bytes saw a quiet line (a gap worth a counter
// wrap is at least half the 128-frame counter period long). The read that ends a quiet spell
// must bring at most this many frames: a live line that comes back delivers a frame or a USB
// transfer (16 ms) at a time; a bigger chunk is a backlog (the reader or the host fell behind),
// whose arrival time says nothing about how long the line was quiet.
constexpr double kQuietPeriods = 32.0;

std::chrono::milliseconds remaining(Pacer::Clock::time_point deadline) noexcept {
  const auto left = std::chrono::ceil<std::chrono::milliseconds>(deadline - Pacer::Clock::now());
  return std::max(left, std::chrono::milliseconds(0));
}

bool valid_rate(double rate_hz) noexcept { return rate_hz > 0.0 && rate_hz <= kMaxRate_hz; }

}  // namespace

KvhStreamSource::KvhStreamSource(std::unique_ptr<ByteChannel> channel, KvhDecoderConfig config,
                                 PlaybackSpeed speed)
    : KvhStreamSource(std::move(channel), config, KvhStreamOptions{speed}) {}

KvhStreamSource::KvhStreamSource(std::unique_ptr<ByteChannel> channel, KvhDecoderConfig config,
                                 const KvhStreamOptions& options)
    : channel_(std::move(channel)),
      decoder_(valid_rate(config.rate_hz) ? config : KvhDecoderConfig{}),
      pacer_(options.speed),
      rate_hz_(config.rate_hz),
      options_(options),
      temperature_c_(std::numeric_limits<double>::quiet_NaN()) {
  if (!channel_) throw SourceError("KvhStreamSource: no byte channel given");
  if (!valid_rate(config.rate_hz)) {
    throw SourceError("KvhStreamSource: data rate " + detail::format_number(config.rate_hz) +
                      " Hz outside (0, 10000] Hz");
  }
  if (!(options.over_temperature_limit_c >= kMinTemperatureLimit_c &&
        options.over_temperature_limit_c <= kMaxTemperatureLimit_c)) {
    throw SourceError("KvhStreamSource: over-temperature limit " +
                      detail::format_number(options.over_temperature_limit_c) +
                      " degC outside [-100, 200] degC");
  }
  options_.timing.nominal_rate_hz = config.rate_hz;
  rate_estimator_ = FrameRateEstimator(options_.timing);
  description_ = channel_->describe() + " @ " + detail::format_number(rate_hz_) + " Hz, " +
                 std::string(to_string(config.rotation)) + ", speed " + to_string(options.speed);
}

double KvhStreamSource::arrival_estimate_ns(std::size_t frames_behind) const noexcept {
  const double period_ns = kNanosecondsPerSecond / decoder_.config().rate_hz;
  return static_cast<double>(read_arrival_ns_) - static_cast<double>(frames_behind) * period_ns;
}

void KvhStreamSource::hint_next_frame() noexcept {
  const std::size_t frames_buffered = decoder_.buffered_bytes() / kFormatASize;
  if (frames_buffered == 0 || !have_last_frame_arrival_ || !chunk_after_quiet_) return;
  const double period_ns = kNanosecondsPerSecond / decoder_.config().rate_hz;
  decoder_.hint_frames_elapsed((arrival_estimate_ns(frames_buffered - 1) - last_frame_arrival_ns_) /
                               period_ns);
}

void KvhStreamSource::time_decoded_frame() noexcept {
  const double arrival_ns = arrival_estimate_ns(decoder_.buffered_bytes() / kFormatASize);
  last_frame_arrival_ns_ = arrival_ns;
  have_last_frame_arrival_ = true;
  chunk_after_quiet_ = false;
  rate_estimator_.add(decoder_.frame_index(), std::llround(arrival_ns));
  if (rate_estimator_.valid()) {
    const double measured = rate_estimator_.measured_rate_hz();
    if (valid_rate(measured) &&
        std::abs(measured / decoder_.config().rate_hz - 1.0) > kRateUpdateFraction) {
      decoder_.set_rate_hz(measured);
    }
  }
}

void KvhStreamSource::check_temperature(const ImuSample& sample) noexcept {
  temperature_c_ = sample.temperature_c;
  over_temperature_ = temperature_c_ > options_.over_temperature_limit_c;
  if (over_temperature_) ++over_temperature_frames_;
}

bool KvhStreamSource::decode_one(ImuSample& sample) noexcept {
  if (live_) hint_next_frame();
  if (!decoder_.next(sample)) return false;
  if (live_) time_decoded_frame();
  check_temperature(sample);
  return true;
}

bool KvhStreamSource::pull_bytes(Pacer::Clock::time_point deadline, ReadStatus& status) noexcept {
  const auto area = decoder_.write_area();
  const auto call_start = Pacer::Clock::now();
  const ChannelRead got = channel_->read_some(area, remaining(deadline));
  switch (got.status) {
    case ChannelStatus::kData: {
      const std::lock_guard lock(mutex_);
      const double waited_s =
          std::chrono::duration<double>(Pacer::Clock::now() - call_start).count();
      if (waited_s * decoder_.config().rate_hz >= kQuietPeriods) line_quiet_ = true;
      const bool backlog =
          static_cast<double>(got.bytes) > kQuietPeriods * static_cast<double>(kFormatASize);
      if (line_quiet_) {
        chunk_after_quiet_ = !backlog;  // holds until a frame decodes
      } else if (backlog) {
        chunk_after_quiet_ = false;
      }
      line_quiet_ = false;
      decoder_.commit(got.bytes);
      if (got.host_time_ns != 0 && options_.measure_rate) {
        live_ = true;
        read_arrival_ns_ = got.host_time_ns;
      }
      return true;
    }
    case ChannelStatus::kTimeout: {
      const std::lock_guard lock(mutex_);
      line_quiet_ = true;
      status = ReadStatus::kTimeout;
      return false;
    }
    case ChannelStatus::kEnd: {
      const std::lock_guard lock(mutex_);
      decoder_.finish();
      ended_ = true;
      status = ReadStatus::kEndOfStream;
      return false;
    }
    case ChannelStatus::kError: {
      std::string text;
      try {
        text = channel_->last_error();
      } catch (...) {
      }
      const std::lock_guard lock(mutex_);
      ++io_errors_;
      last_error_ = std::move(text);
      line_quiet_ = true;
      rate_estimator_.new_segment();
      status = ReadStatus::kError;
      return false;
    }
  }
  return false;
}

bool KvhStreamSource::fill_pending(Pacer::Clock::time_point deadline, ReadStatus& status) noexcept {
  for (;;) {
    {
      const std::lock_guard lock(mutex_);
      if (decode_one(pending_)) return true;
    }
    if (ended_) {
      status = ReadStatus::kEndOfStream;
      return false;
    }
    if (!pull_bytes(deadline, status)) return false;
  }
}

ReadStatus KvhStreamSource::read(ImuSample& sample, std::chrono::milliseconds timeout) noexcept {
  if (!have_pending_ && !pacer_.speed().paced) {
    // Played at max speed, a frame already buffered is returned at once: no deadline to compute
    // (a clock read) and no pending_ copy; the decode is the same as in fill_pending().
    const std::lock_guard lock(mutex_);
    if (decode_one(sample)) return ReadStatus::kSample;
  }
  const auto deadline = Pacer::deadline_after(timeout);
  if (!have_pending_) {
    ReadStatus status = ReadStatus::kTimeout;
    if (!fill_pending(deadline, status)) return status;
    have_pending_ = true;
  }
  if (!pacer_.wait(pending_.t_ns, deadline)) return ReadStatus::kTimeout;
  sample = pending_;
  have_pending_ = false;
  return ReadStatus::kSample;
}

BatchRead KvhStreamSource::read_batch(std::span<ImuSample> samples,
                                      std::chrono::milliseconds timeout) noexcept {
  if (pacer_.speed().paced) return ImuSource::read_batch(samples, timeout);
  BatchRead result;
  if (samples.empty()) return result;
  const auto deadline = Pacer::deadline_after(timeout);
  std::size_t count = 0;
  if (have_pending_) {  // only a paced read() leaves one behind; kept for completeness
    samples[count++] = pending_;
    have_pending_ = false;
  }
  ReadStatus status = ReadStatus::kSample;
  for (;;) {
    {
      const std::lock_guard lock(mutex_);
      while (count < samples.size() && decode_one(samples[count])) ++count;
    }
    if (count == samples.size()) break;
    if (ended_) {
      status = ReadStatus::kEndOfStream;
      break;
    }
    // Once a sample is in hand, a live line is not read again: a read that finds nothing would
    // mark the line quiet for the gap recovery. Files and the simulator are read on (a zero
    // timeout: only bytes that are already there).
    if (count > 0 && live_) {
      status = ReadStatus::kTimeout;  // nothing more ready
      break;
    }
    if (!pull_bytes(count > 0 ? Pacer::Clock::now() : deadline, status)) break;
  }
  result.count = count;
  result.status = status;
  return result;
}

SourceHealth KvhStreamSource::health() const {
  SourceHealth out;
  {
    const std::lock_guard lock(mutex_);
    out = decoder_.counters();
    out.io_errors = io_errors_;
    out.last_error = last_error_;
    out.rate_used_hz = decoder_.config().rate_hz;
    out.measured_rate_hz = rate_estimator_.measured_rate_hz();
    out.rate_implausible = rate_estimator_.implausible();
    out.arrival_jitter_s = rate_estimator_.residual_rms_s();
    out.timing_outliers = rate_estimator_.outliers();
    out.temperature_c = temperature_c_;
    out.over_temperature_limit_c = options_.over_temperature_limit_c;
    out.over_temperature_frames = over_temperature_frames_;
    out.over_temperature = over_temperature_;
  }
  channel_->report_health(out);
  return out;
}

std::string KvhStreamSource::describe() const { return description_; }

}  // namespace gyrocompass::hal
