#include "gyrocompass/hal/reconnect_backoff.hpp"

#include <algorithm>

namespace gyrocompass::hal {
namespace {

constexpr std::chrono::milliseconds kMinFloor{1};
constexpr std::chrono::milliseconds kMinCeiling{60000};
constexpr std::chrono::milliseconds kMaxCeiling{600000};

}  // namespace

ReconnectBackoff::ReconnectBackoff(std::chrono::milliseconds min,
                                   std::chrono::milliseconds max) noexcept
    : min_(std::clamp(min, kMinFloor, kMinCeiling)),
      max_(std::clamp(max, min_, kMaxCeiling)),
      next_(min_) {}

std::chrono::milliseconds ReconnectBackoff::next() noexcept {
  const auto delay = next_;
  next_ = std::min(next_ * 2, max_);
  return delay;
}

}  // namespace gyrocompass::hal
