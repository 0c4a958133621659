#pragma once
// A ByteChannel for source tests that plays a fixed script of reads.

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "gyrocompass/hal/byte_channel.hpp"

namespace gyrocompass::hal::test {

/// A channel that hands out a scripted list of reads (data, timeouts, errors), then ends.
class ScriptedChannel final : public ByteChannel {
 public:
  struct Step {
    ChannelStatus status;
    std::vector<std::uint8_t> bytes;
  };
  explicit ScriptedChannel(std::vector<Step> steps) : steps_(std::move(steps)) {}
  ChannelRead read_some(std::span<std::uint8_t> buffer,
                        std::chrono::milliseconds) noexcept override {
    if (next_ >= steps_.size()) return {ChannelStatus::kEnd, 0};
    const Step& step = steps_[next_++];
    std::copy(step.bytes.begin(), step.bytes.end(), buffer.begin());
    return {step.status, step.bytes.size()};
  }
  std::string last_error() const override { return "scripted failure"; }
  std::string describe() const override { return "scripted"; }

 private:
  std::vector<Step> steps_;
  std::size_t next_ = 0;
};

}  // namespace gyrocompass::hal::test
