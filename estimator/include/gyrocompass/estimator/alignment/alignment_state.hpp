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
  kNavigating = 5,      ///< aligned, and the vehicle maneuvers: heading propagated by the gyros,
                        ///< sigma growing; back to kAligned when it holds still or sways again
};

/// True for the states in which the heading is the result of a completed alignment (ALIGNED,
/// NAVIGATING).
[[nodiscard]] constexpr bool is_aligned(AlignmentState state) noexcept {
  return state == AlignmentState::kAligned || state == AlignmentState::kNavigating;
}

/// "WAITING", "COLLECTING", "ALIGNED", "MOTION_DETECTED", "FAULT", "NAVIGATING" (the IDL
/// enumerator names).
[[nodiscard]] const char* to_string(AlignmentState state) noexcept;

}  // namespace gyrocompass::estimator
