#pragma once

#include <string>

#include "gyrocompass/hal/sim/trajectory_model.hpp"

namespace gyrocompass::hal::sim {

/// Writes the truth of a trajectory as CSV: header `t_s,heading_deg,pitch_deg,roll_deg,
/// north_m,east_m,down_m`, then one line per 1/rate_hz from t = 0 to duration_s inclusive.
/// heading_deg is wrapped to [0, 360); the position is the IMU point's in NED [m] relative to
/// the mean position of the centre of rotation. Throws SourceError if the file cannot be
/// written or rate_hz is not in (0, 10000] Hz.
void write_truth_csv(const std::string& path, const TrajectoryModel& model, double duration_s,
                     double rate_hz = 10.0);

}  // namespace gyrocompass::hal::sim
