#pragma once

#include <cstdint>

namespace gyrocompass::runtime {

/// Measured sample rate over the host wall clock between two reports: (samples since the last
/// call) / (host seconds since the last call). With file playback faster than real time this
/// reads speed * nominal rate; on a live device it shows the real output rate (a KVH unit on its
/// internal clock was measured at 962 Hz instead of 1000 Hz).
class RateMeter {
 public:
  /// @param samples_total samples so far (monotonic)
  /// @param host_ns       a monotonic host clock [ns]
  /// @returns the rate since the previous call [Hz]; 0 on the first call or when no time passed.
  double update(std::uint64_t samples_total, std::int64_t host_ns) noexcept;

 private:
  bool started_ = false;
  std::uint64_t last_samples_ = 0;
  std::int64_t last_ns_ = 0;
};

}  // namespace gyrocompass::runtime
