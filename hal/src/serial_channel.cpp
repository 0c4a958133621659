#include "gyrocompass/hal/serial_channel.hpp"

#include <algorithm>
#include <utility>

namespace gyrocompass::hal {

SerialChannel::SerialChannel(std::string path, std::uint32_t baud, const KvhSetupRequest& setup)
    : port_(std::move(path), baud) {
  KvhSetupResult result = run_kvh_setup(port_, setup);
  bit_ = result.bit;
  frames_discarded_ = result.frames_discarded;
  leftover_ = std::move(result.leftover);
  leftover_arrival_ns_ = std::chrono::duration_cast<std::chrono::nanoseconds>(
                             std::chrono::steady_clock::now().time_since_epoch())
                             .count();
  description_ = port_.describe();
  if (setup.configure) description_ += ", device configured";
  if (bit_.queried) description_ += ", BIT " + bit_.summary();
}

ChannelRead SerialChannel::read_some(std::span<std::uint8_t> buffer,
                                     std::chrono::milliseconds timeout) noexcept {
  if (leftover_offset_ < leftover_.size() && !buffer.empty()) {
    const std::size_t n = std::min(buffer.size(), leftover_.size() - leftover_offset_);
    std::copy_n(leftover_.begin() + static_cast<std::ptrdiff_t>(leftover_offset_), n,
                buffer.begin());
    leftover_offset_ += n;
    return {ChannelStatus::kData, n, leftover_arrival_ns_};
  }
  return port_.read_some(buffer, timeout);
}

void SerialChannel::report_health(SourceHealth& health) const {
  if (bit_.queried) health.bit = bit_;
}

}  // namespace gyrocompass::hal
