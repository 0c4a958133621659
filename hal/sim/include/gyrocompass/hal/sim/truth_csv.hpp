#pragma once

#include <string>

#include "gyrocompass/hal/sim/trajectory_model.hpp"

namespace gyrocompass::hal::sim {

/// Writes the truth of a trajectory as CSV: header `t_s,heading_deg,pitch_deg,roll_deg,
/// north_m,east_m,down_m,v_north_m_s,v_east_m_s,v_down_m_s,north_from_start_m,
/// east_from_start_m,down_from_start_m`, then one line per 1/rate_hz from t = 0 to duration_s
/// inclusive. heading_deg is wrapped to [0, 360); north_m..down_m is the IMU point's position
/// in NED [m] relative to the trajectory origin (the mean position of the centre of rotation
/// at t = 0), v_* its NED velocity over ground [m/s], *_from_start_m its position relative to
/// its own position at t = 0 [m] (with travel: the integral of the NED velocity, see
/// TrajectoryModel). Columns are only ever added at the end. Throws SourceError if the file
/// cannot be written or rate_hz is not in (0, 10000] Hz.
void write_truth_csv(const std::string& path, const TrajectoryModel& model, double duration_s,
                     double rate_hz = 10.0);

}  // namespace gyrocompass::hal::sim
