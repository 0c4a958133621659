#include "gyrocompass/runtime/stamp_clock.hpp"

#include <cassert>
#include <chrono>

namespace gyrocompass::runtime {

std::int64_t wall_clock_ns() noexcept {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

void StampClock::anchor(std::int64_t first_t_ns, std::int64_t host_now_ns) noexcept {
  offset_ns_ = host_now_ns - first_t_ns;
  anchored_ = true;
}

std::int64_t StampClock::host_ns(std::int64_t t_ns) const noexcept {
  assert(anchored_);
  return offset_ns_ + t_ns;
}

std::int64_t StampClock::device_ns(std::int64_t host_ns) const noexcept {
  assert(anchored_);
  return host_ns - offset_ns_;
}

}  // namespace gyrocompass::runtime
