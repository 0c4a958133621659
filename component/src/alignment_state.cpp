#include "gyrocompass/component/alignment_state.hpp"

namespace gyrocompass::component {

gyrocompass_AlignmentState to_idl_state(estimator::AlignmentState state) noexcept {
  switch (state) {
    case estimator::AlignmentState::kWaiting:
      return gyrocompass_WAITING;
    case estimator::AlignmentState::kCollecting:
      return gyrocompass_COLLECTING;
    case estimator::AlignmentState::kAligned:
      return gyrocompass_ALIGNED;
    case estimator::AlignmentState::kMotionDetected:
      return gyrocompass_MOTION_DETECTED;
    case estimator::AlignmentState::kFault:
      return gyrocompass_FAULT;
    case estimator::AlignmentState::kNavigating:
      return gyrocompass_NAVIGATING;
  }
  return gyrocompass_FAULT;
}

const char* state_name(gyrocompass_AlignmentState state) noexcept {
  switch (state) {
    case gyrocompass_WAITING:
      return "WAITING";
    case gyrocompass_COLLECTING:
      return "COLLECTING";
    case gyrocompass_ALIGNED:
      return "ALIGNED";
    case gyrocompass_MOTION_DETECTED:
      return "MOTION_DETECTED";
    case gyrocompass_FAULT:
      return "FAULT";
    case gyrocompass_NAVIGATING:
      return "NAVIGATING";
  }
  return "UNKNOWN";
}

const char* source_state_name(gyrocompass_SourceState state) noexcept {
  switch (state) {
    case gyrocompass_SOURCE_OK:
      return "SOURCE_OK";
    case gyrocompass_SOURCE_STALLED:
      return "SOURCE_STALLED";
    case gyrocompass_SOURCE_ERROR:
      return "SOURCE_ERROR";
    case gyrocompass_SOURCE_ENDED:
      return "SOURCE_ENDED";
  }
  return "UNKNOWN";
}

const char* device_state_name(gyrocompass_DeviceState state) noexcept {
  switch (state) {
    case gyrocompass_DEVICE_NOT_APPLICABLE:
      return "DEVICE_NOT_APPLICABLE";
    case gyrocompass_DEVICE_CONNECTED:
      return "DEVICE_CONNECTED";
    case gyrocompass_DEVICE_STALLED:
      return "DEVICE_STALLED";
    case gyrocompass_DEVICE_DISCONNECTED:
      return "DEVICE_DISCONNECTED";
    case gyrocompass_DEVICE_RECONNECTING:
      return "DEVICE_RECONNECTING";
  }
  return "UNKNOWN";
}

}  // namespace gyrocompass::component
