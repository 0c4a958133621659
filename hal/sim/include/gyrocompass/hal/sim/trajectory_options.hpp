#pragma once

#include <map>
#include <span>
#include <string>
#include <string_view>

#include "gyrocompass/hal/sim/trajectory.hpp"

namespace gyrocompass::hal::sim {

/// The common moving-base cases as key=value options (sim:// query keys, and the values of the
/// matching `simulate` flags):
///   sway_roll, sway_pitch, sway_yaw = amplitude,period[,phase]   [deg, s, deg]
///   heave = amplitude,period[,phase]   down translation of the centre [m, s, deg]
///   surge = amplitude,period[,phase]   horizontal translation along the base heading [m, s, deg]
///   lever_arm = x,y,z                  centre of rotation -> IMU, body axes [m]
///   turn = start,duration,angle[;...]  heading changes [s, s, deg], clockwise positive
///   tilt = start,duration,dpitch,droll[;...]  tilt changes [s, s, deg, deg]
///   surge_speed = start,duration,delta[;...]  forward speed changes [s, s, m/s] (surge schedule)
///   dive = start,duration,delta[;...]   depth changes [s, s, m], positive = deeper
///   current = north,east,down           constant water current, NED [m/s]
[[nodiscard]] std::span<const std::string_view> trajectory_option_keys() noexcept;

/// Applies the keys of trajectory_option_keys() found in `options` to `trajectory` (sway,
/// heave, surge, lever_arm and current replace, turn, tilt, surge_speed and dive append).
/// `heading_deg` is the base heading that surge follows. Throws SourceError naming the key, the
/// value and the allowed range.
void apply_trajectory_options(const std::map<std::string, std::string>& options, double heading_deg,
                              Trajectory& trajectory);

/// Reads a trajectory from a YAML file whose keys mirror Trajectory:
///   heading_deg, pitch_deg, roll_deg,
///   sway: {roll|pitch|yaw: {amplitude_deg, period_s, phase_deg}},
///   maneuvers: [{start_s, duration_s, heading_deg, pitch_deg, roll_deg}, ...],
///   translation: {north|east|down: {amplitude_m, period_s, phase_deg}},
///   lever_arm_m: [x, y, z], speed_m_s,
///   speed_changes: [{start_s, duration_s, delta_m_s}, ...],
///   depth_changes: [{start_s, duration_s, delta_m}, ...], current_m_s: [n, e, d];
/// its `dvl` and `depth_sensor` sections are read by load_aiding_yaml().
/// Every key is optional (default 0). Throws SourceError naming the file and the key for an
/// unknown key, a value that is not a number, or one out of range.
[[nodiscard]] Trajectory load_trajectory_yaml(const std::string& path);

}  // namespace gyrocompass::hal::sim
