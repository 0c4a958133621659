#pragma once
// Helpers for the device I/O tests: reading a source for a while, counting what came out.

#include <chrono>
#include <cstdint>
#include <functional>
#include <vector>

#include "gyrocompass/hal/imu_source.hpp"

namespace gyrocompass::hal::test {

/// What reading a source produced.
struct ReadLog {
  std::vector<ImuSample> samples;
  int errors = 0;
  int timeouts = 0;
  std::chrono::milliseconds longest_read{0};  ///< longest single read() call
};

/// Reads until `done(log)` or `limit` elapses, each read with `timeout`.
inline ReadLog read_until(ImuSource& source, const std::function<bool(const ReadLog&)>& done,
                          std::chrono::milliseconds limit,
                          std::chrono::milliseconds timeout = std::chrono::milliseconds(100)) {
  using Clock = std::chrono::steady_clock;
  ReadLog log;
  const auto start = Clock::now();
  ImuSample sample;
  while (!done(log) && Clock::now() - start < limit) {
    const auto before = Clock::now();
    const ReadStatus status = source.read(sample, timeout);
    const auto took = std::chrono::duration_cast<std::chrono::milliseconds>(Clock::now() - before);
    if (took > log.longest_read) log.longest_read = took;
    if (status == ReadStatus::kSample) log.samples.push_back(sample);
    if (status == ReadStatus::kError) ++log.errors;
    if (status == ReadStatus::kTimeout) ++log.timeouts;
    if (status == ReadStatus::kEndOfStream) break;
  }
  return log;
}

/// Reads until `count` samples arrived (or `limit`).
inline ReadLog read_samples(ImuSource& source, std::size_t count, std::chrono::milliseconds limit) {
  return read_until(
      source, [count](const ReadLog& log) { return log.samples.size() >= count; }, limit);
}

}  // namespace gyrocompass::hal::test
