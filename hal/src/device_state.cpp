#include "gyrocompass/hal/device_state.hpp"

namespace gyrocompass::hal {

std::string_view to_string(DeviceState state) noexcept {
  switch (state) {
    case DeviceState::kConnected:
      return "connected";
    case DeviceState::kStalled:
      return "stalled";
    case DeviceState::kDisconnected:
      return "disconnected";
    case DeviceState::kReconnecting:
      return "reconnecting";
    case DeviceState::kNotApplicable:
      break;
  }
  return "n/a";
}

}  // namespace gyrocompass::hal
