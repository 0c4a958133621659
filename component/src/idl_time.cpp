#include "gyrocompass/component/idl_time.hpp"

namespace gyrocompass::component {

namespace {
constexpr std::int64_t kNsPerS = 1'000'000'000;
}

gyrocompass_Time to_idl_time(std::int64_t ns_since_epoch) noexcept {
  std::int64_t sec = ns_since_epoch / kNsPerS;
  std::int64_t nanosec = ns_since_epoch % kNsPerS;
  if (nanosec < 0) {
    nanosec += kNsPerS;
    sec -= 1;
  }
  return gyrocompass_Time{static_cast<std::int32_t>(sec), static_cast<std::uint32_t>(nanosec)};
}

std::int64_t from_idl_time(const gyrocompass_Time& time) noexcept {
  return static_cast<std::int64_t>(time.sec) * kNsPerS + static_cast<std::int64_t>(time.nanosec);
}

}  // namespace gyrocompass::component
