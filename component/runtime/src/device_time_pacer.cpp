#include "gyrocompass/runtime/device_time_pacer.hpp"

#include <algorithm>
#include <cmath>

namespace gyrocompass::runtime {

DeviceTimePacer::DeviceTimePacer(double rate_hz) noexcept
    : period_ns_(std::max<std::int64_t>(1, std::llround(1e9 / rate_hz))) {}

bool DeviceTimePacer::due(std::int64_t t_ns) noexcept {
  if (started_ && t_ns < next_ns_) return false;
  started_ = true;
  // Next multiple of the period strictly after t_ns (floor division, t_ns may be negative).
  std::int64_t index = t_ns / period_ns_;
  if (t_ns % period_ns_ < 0) --index;
  next_ns_ = (index + 1) * period_ns_;
  return true;
}

}  // namespace gyrocompass::runtime
