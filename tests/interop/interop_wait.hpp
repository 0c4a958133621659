#pragma once

// Waiting on conditions in the interop tests: poll until a condition holds, a generous timeout
// passes, or the gyrocompass child process ended (nothing more will come then).

#include <chrono>
#include <cstdint>

#include "support/child_process.hpp"

namespace gyrocompass::test {

/// Calls `poll` (which should block for at most ~100 ms, e.g. a reader's drain) until it
/// returns true or `timeout` passes; stops early, after one last poll, when `child` ended.
template <typename Poll>
bool poll_until(ChildProcess& child, std::chrono::milliseconds timeout, Poll&& poll) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < until) {
    const bool alive = child.running();
    if (poll()) return true;
    if (!alive) return false;
  }
  return false;
}

/// Seconds and nanoseconds of an IDL Time as one count of nanoseconds.
inline std::int64_t stamp_ns(std::int32_t sec, std::uint32_t nanosec) {
  return static_cast<std::int64_t>(sec) * 1'000'000'000 + nanosec;
}

}  // namespace gyrocompass::test
