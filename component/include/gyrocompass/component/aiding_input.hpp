#pragma once

#include "gyrocompass/component/aiding_validation.hpp"
#include "gyrocompass/estimator/aiding.hpp"
#include "gyrocompass/runtime/stamp_clock.hpp"

namespace gyrocompass::component {

// Validated aiding inputs as the estimator takes them. Time: the sample's stamp (wall clock,
// UTC) is mapped to IMU device time by the inverse of the mapping that stamps Heading:
// t_ns = stamp - (wall clock at the first IMU sample - device time of the first sample). A
// sender on a synchronised clock (NTP/PTP) therefore lands on the IMU's time line; `clock` must
// be anchored (the first IMU sample arrived).

[[nodiscard]] estimator::VelocityMeasurement to_velocity_measurement(
    const VelocityPing& ping, const runtime::StampClock& clock) noexcept;
[[nodiscard]] estimator::DepthMeasurement to_depth_measurement(
    const DepthReading& reading, const runtime::StampClock& clock) noexcept;

}  // namespace gyrocompass::component
