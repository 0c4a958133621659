#pragma once

// Waiting on conditions in the interop tests: poll until a condition holds, a generous timeout
// passes, or the gyrocompass child process ended (nothing more will come then); and the end of
// that child.

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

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

/// Drains `reader` (100 ms at a time) until a sample of sensor_id `id` satisfies `ok` (each
/// sample of `id` is kept in `last`), `child` ended or `timeout` passed: poll_until() on a reader.
template <typename Reader, typename Sample, typename Ok>
bool drain_until(ChildProcess& child, std::chrono::milliseconds timeout, Reader& reader,
                 const std::string& id, Sample& last, Ok&& ok) {
  return poll_until(child, timeout, [&] {
    std::vector<Sample> got;
    reader.drain(got, std::chrono::milliseconds(100));
    for (const Sample& s : got) {
      if (s.sensor_id() != id) continue;
      last = s;
      if (ok(s)) return true;
    }
    return false;
  });
}

/// Stops `child` (a `gyrocompass run`) with SIGINT: it must end within 30 s, with exit code 0.
inline void expect_stopped_cleanly(ChildProcess& child) {
  child.send_signal(SIGINT);
  const std::optional<int> code = child.wait_for(std::chrono::seconds(30));
  ASSERT_TRUE(code.has_value()) << "gyrocompass run did not stop on SIGINT";
  EXPECT_EQ(*code, 0) << child.stderr_text();
}

/// Seconds and nanoseconds of an IDL Time as one count of nanoseconds.
inline std::int64_t stamp_ns(std::int32_t sec, std::uint32_t nanosec) {
  return static_cast<std::int64_t>(sec) * 1'000'000'000 + nanosec;
}

}  // namespace gyrocompass::test
