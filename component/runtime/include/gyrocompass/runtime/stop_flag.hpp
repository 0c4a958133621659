#pragma once

#include <atomic>

namespace gyrocompass::runtime {

/// A stop request that a SignalStopper can set and a loop can poll.
struct StopFlag {
  std::atomic<bool> requested{false};
  void stop() noexcept { requested.store(true, std::memory_order_relaxed); }
  [[nodiscard]] bool stop_requested() const noexcept {
    return requested.load(std::memory_order_relaxed);
  }
};

}  // namespace gyrocompass::runtime
