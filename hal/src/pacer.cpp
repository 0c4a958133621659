#include "gyrocompass/hal/pacer.hpp"

#include <algorithm>
#include <cmath>
#include <thread>

namespace gyrocompass::hal {

Pacer::Clock::time_point Pacer::due(std::int64_t t_ns, Clock::time_point now) noexcept {
  if (!speed_.paced) return now;
  if (!anchor_) anchor_ = Anchor{t_ns, now};
  const double wall_ns = static_cast<double>(t_ns - anchor_->t0_ns) / speed_.factor;
  return anchor_->wall0 + std::chrono::duration_cast<Clock::duration>(std::chrono::nanoseconds(
                              static_cast<std::int64_t>(std::llround(wall_ns))));
}

Pacer::Clock::time_point Pacer::deadline_after(std::chrono::milliseconds timeout) noexcept {
  constexpr std::chrono::milliseconds kLongest = std::chrono::hours(24 * 365);
  const auto bounded = std::clamp(timeout, std::chrono::milliseconds(0), kLongest);
  return Clock::now() + bounded;
}

bool Pacer::wait(std::int64_t t_ns, Clock::time_point deadline) noexcept {
  if (!speed_.paced) return true;
  const auto now = Clock::now();
  const auto due_at = due(t_ns, now);
  if (due_at <= now) return true;
  if (due_at > deadline) {
    if (deadline > now) std::this_thread::sleep_until(deadline);
    return false;
  }
  std::this_thread::sleep_until(due_at);
  return true;
}

}  // namespace gyrocompass::hal
