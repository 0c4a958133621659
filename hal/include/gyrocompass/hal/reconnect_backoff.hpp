#pragma once

#include <chrono>

namespace gyrocompass::hal {

/// Exponential backoff between reopen attempts: min, 2 min, 4 min, ... capped at max; reset()
/// after a success. Pure; not thread-safe.
class ReconnectBackoff {
 public:
  /// Delays [ms]: `min` in [1, 60000], `max` in [min, 600000] (clamped into those ranges).
  ReconnectBackoff(std::chrono::milliseconds min, std::chrono::milliseconds max) noexcept;

  /// The delay before the next attempt; doubles the following one (up to max).
  [[nodiscard]] std::chrono::milliseconds next() noexcept;
  /// Back to `min` (the link works again).
  void reset() noexcept { next_ = min_; }

  [[nodiscard]] std::chrono::milliseconds min() const noexcept { return min_; }
  [[nodiscard]] std::chrono::milliseconds max() const noexcept { return max_; }

 private:
  std::chrono::milliseconds min_;
  std::chrono::milliseconds max_;
  std::chrono::milliseconds next_;
};

}  // namespace gyrocompass::hal
