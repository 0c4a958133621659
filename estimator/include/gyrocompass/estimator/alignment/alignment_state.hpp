#pragma once

#include <cstdint>

namespace gyrocompass::estimator {

/// Alignment state, as published on the Heading topic.
enum class AlignmentState : std::uint8_t {
  kWaiting = 0,         ///< no data yet
  kCollecting = 1,      ///< averaging; the solution is a running estimate
  kAligned = 2,         ///< the averaging window is full; heading is valid
  kMotionDetected = 3,  ///< the IMU moved; the window restarted
  kFault = 4,           ///< data unusable (see fault_reason)
};

/// "WAITING", "COLLECTING", "ALIGNED", "MOTION_DETECTED", "FAULT" (the IDL enumerator names).
[[nodiscard]] const char* to_string(AlignmentState state) noexcept;

}  // namespace gyrocompass::estimator
