#include "gyrocompass/estimator/alignment/alignment_state.hpp"

namespace gyrocompass::estimator {

const char* to_string(AlignmentState state) noexcept {
  switch (state) {
    case AlignmentState::kWaiting:
      return "WAITING";
    case AlignmentState::kCollecting:
      return "COLLECTING";
    case AlignmentState::kAligned:
      return "ALIGNED";
    case AlignmentState::kMotionDetected:
      return "MOTION_DETECTED";
    case AlignmentState::kFault:
      return "FAULT";
    case AlignmentState::kNavigating:
      return "NAVIGATING";
  }
  return "UNKNOWN";
}

}  // namespace gyrocompass::estimator
