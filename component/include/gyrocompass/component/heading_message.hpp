#pragma once

#include <gyrocompass.h>

#include <string>

#include "gyrocompass/common/units.hpp"
#include "gyrocompass/estimator/alignment/static_aligner.hpp"

namespace gyrocompass::component {

/// Builds a Heading from the aligner's solution.
/// Without an estimate (attitude_valid false) heading is 0 and heading_std_rad is pi (no
/// information); the state says why.
/// @param sensor_id    key; the returned sample points into this string (keep it alive)
/// @param stamp        mapped device time of solution.t_ns (see StampClock)
/// @param window_s     averaging time needed for ALIGNED [s] (AlignerConfig::window_s)
/// @param latitude_deg latitude of the earth model [deg]
[[nodiscard]] gyrocompass_Heading make_heading(const estimator::AlignmentSolution& solution,
                                               const std::string& sensor_id,
                                               const gyrocompass_Time& stamp, double window_s,
                                               double latitude_deg) noexcept;

/// Radians -> degrees, wrapped to [0, 360) (common/units.hpp).
using common::heading_rad_to_deg;

}  // namespace gyrocompass::component
