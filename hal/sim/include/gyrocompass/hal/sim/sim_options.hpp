#pragma once

#include <map>
#include <span>
#include <string>
#include <string_view>

#include "gyrocompass/hal/sim/sim_config.hpp"
#include "gyrocompass/hal/source_uri.hpp"

namespace gyrocompass::hal::sim {

/// sim:// query keys -> SimConfig fields (defaults as in SimConfig):
/// heading, pitch, roll [deg]; lat [deg]; height [m]; arw [deg/sqrt(h)];
/// accel_noise [mg/sqrt(Hz)]; gyro_bias [deg/h] and accel_bias [mg] (one number for all axes
/// or x,y,z); seed (integer); duration [s] (0 = unlimited); rate [Hz];
/// rotfmt (delta|rate); speed (max|realtime|factor); gyro_quantum [rad] and accel_quantum
/// [m/s] (increment counts, 0 = off); coloured noise gyro_rrw [deg/h/sqrt(h)],
/// gyro_bias_instability [deg/h], accel_bias_instability [mg] (0 = off, each [0, 100]) and
/// bias_tau [s] ([1, 1e6], default 300); the moving-base keys of trajectory_option_keys()
/// (sway_roll, sway_pitch, sway_yaw, heave, surge, lever_arm, turn, tilt) and trajectory=FILE
/// (a YAML trajectory, see load_trajectory_yaml(); its base attitude is the default of
/// heading/pitch/roll, and the other keys modify it).
[[nodiscard]] std::span<const std::string_view> sim_option_keys() noexcept;

/// Builds and validates a SimConfig from sim:// options. Throws SourceError naming the key, the
/// value and the allowed range; an unknown key gets the list of allowed keys.
[[nodiscard]] SimConfig sim_config_from_options(const std::map<std::string, std::string>& options);

/// Same, from a parsed URI; throws SourceError unless the scheme is "sim" and the path empty.
[[nodiscard]] SimConfig sim_config_from_uri(const SourceUri& uri);

}  // namespace gyrocompass::hal::sim
