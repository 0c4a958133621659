#pragma once

#include "gyrocompass/estimator/alignment/static_aligner.hpp"
#include "gyrocompass/hal/imu_sample.hpp"

namespace gyrocompass::runtime {

/// HAL sample -> estimator input (same body frame, same device time; valid = all status bits).
/// The one place the HAL's arrays become the estimator's Eigen vectors: the estimator does not
/// know the HAL, so the conversion lives here, where the live loop, the offline tools and the
/// tests all reach it.
[[nodiscard]] estimator::ImuMeasurement to_measurement(const hal::ImuSample& sample) noexcept;

}  // namespace gyrocompass::runtime
