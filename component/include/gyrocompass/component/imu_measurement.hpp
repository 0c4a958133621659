#pragma once

#include <gyrocompass.h>

#include <string>

#include "gyrocompass/hal/imu_sample.hpp"

namespace gyrocompass::component {

/// HAL sample -> raw ImuSample topic sample; it points into `sensor_id` (keep it alive).
/// @param stamp mapped device time of sample.t_ns (see StampClock)
[[nodiscard]] gyrocompass_ImuSample make_imu_sample(const hal::ImuSample& sample,
                                                    const std::string& sensor_id,
                                                    const gyrocompass_Time& stamp) noexcept;

}  // namespace gyrocompass::component
