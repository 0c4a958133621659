#pragma once

#include <gyrocompass.h>

#include <string>

#include "gyrocompass/estimator/aiding.hpp"
#include "gyrocompass/estimator/alignment/static_aligner.hpp"

namespace gyrocompass::component {

/// Builds a Navigation sample from the filter's navigation output: NED velocity and position
/// from the start with their 3x3 covariances copied row-major, the aiding flags, the distance.
/// @param state     the alignment state published with it (as Heading)
/// @param sensor_id key; the returned sample points into this string (keep it alive)
/// @param stamp     mapped device time of navigation.t_ns (see StampClock)
[[nodiscard]] gyrocompass_Navigation make_navigation(
    const estimator::NavigationSolution& navigation, estimator::AlignmentState state,
    const std::string& sensor_id, const gyrocompass_Time& stamp) noexcept;

}  // namespace gyrocompass::component
