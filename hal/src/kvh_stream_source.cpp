#include "gyrocompass/hal/kvh_stream_source.hpp"

#include <algorithm>
#include <utility>

#include "text_util.hpp"

namespace gyrocompass::hal {
namespace {

constexpr double kMaxRate_hz = 10000.0;

std::chrono::milliseconds remaining(Pacer::Clock::time_point deadline) noexcept {
  const auto left = std::chrono::ceil<std::chrono::milliseconds>(deadline - Pacer::Clock::now());
  return std::max(left, std::chrono::milliseconds(0));
}

}  // namespace

KvhStreamSource::KvhStreamSource(std::unique_ptr<ByteChannel> channel, KvhDecoderConfig config,
                                 PlaybackSpeed speed)
    : channel_(std::move(channel)),
      decoder_((config.rate_hz > 0.0 && config.rate_hz <= kMaxRate_hz) ? config
                                                                       : KvhDecoderConfig{}),
      pacer_(speed),
      rate_hz_(config.rate_hz) {
  if (!channel_) throw SourceError("KvhStreamSource: no byte channel given");
  if (!(config.rate_hz > 0.0 && config.rate_hz <= kMaxRate_hz)) {
    throw SourceError("KvhStreamSource: data rate " + detail::format_number(config.rate_hz) +
                      " Hz outside (0, 10000] Hz");
  }
  description_ = channel_->describe() + " @ " + detail::format_number(rate_hz_) + " Hz, " +
                 std::string(to_string(config.rotation)) + ", speed " + to_string(speed);
}

bool KvhStreamSource::fill_pending(Pacer::Clock::time_point deadline, ReadStatus& status) noexcept {
  for (;;) {
    {
      const std::lock_guard lock(mutex_);
      if (decoder_.next(pending_)) return true;
    }
    if (ended_) {
      status = ReadStatus::kEndOfStream;
      return false;
    }
    const auto area = decoder_.write_area();
    const ChannelRead got = channel_->read_some(area, remaining(deadline));
    switch (got.status) {
      case ChannelStatus::kData: {
        const std::lock_guard lock(mutex_);
        decoder_.commit(got.bytes);
        break;
      }
      case ChannelStatus::kTimeout:
        status = ReadStatus::kTimeout;
        return false;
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
        status = ReadStatus::kError;
        return false;
      }
    }
  }
}

ReadStatus KvhStreamSource::read(ImuSample& sample, std::chrono::milliseconds timeout) noexcept {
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

SourceHealth KvhStreamSource::health() const {
  const std::lock_guard lock(mutex_);
  SourceHealth out = decoder_.counters();
  out.io_errors = io_errors_;
  out.last_error = last_error_;
  return out;
}

std::string KvhStreamSource::describe() const { return description_; }

}  // namespace gyrocompass::hal
