#pragma once

#include <gyrocompass.h>

#include "gyrocompass/estimator/alignment/static_aligner.hpp"

namespace gyrocompass::component {

/// estimator::AlignmentState -> the IDL enum (same order, same meaning).
[[nodiscard]] gyrocompass_AlignmentState to_idl_state(estimator::AlignmentState state) noexcept;

/// The IDL enumerator name: "WAITING", "COLLECTING", "ALIGNED", "MOTION_DETECTED", "FAULT",
/// "NAVIGATING".
[[nodiscard]] const char* state_name(gyrocompass_AlignmentState state) noexcept;

/// "SOURCE_OK", "SOURCE_STALLED", "SOURCE_ERROR", "SOURCE_ENDED".
[[nodiscard]] const char* source_state_name(gyrocompass_SourceState state) noexcept;
/// "DEVICE_CONNECTED", ... (the IDL enumerator name).
[[nodiscard]] const char* device_state_name(gyrocompass_DeviceState state) noexcept;

}  // namespace gyrocompass::component
