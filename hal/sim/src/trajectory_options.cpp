#include "gyrocompass/hal/sim/trajectory_options.hpp"

#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include "gyrocompass/common/units.hpp"
#include "gyrocompass/hal/option_values.hpp"
#include "gyrocompass/hal/source_error.hpp"

namespace gyrocompass::hal::sim {
namespace {

constexpr std::array<std::string_view, 12> kKeys{
    "sway_roll", "sway_pitch", "sway_yaw",   "heave",       "surge", "lever_arm",
    "turn",      "tilt",       "trajectory", "surge_speed", "dive",  "current"};

std::vector<std::string_view> split(std::string_view text, char separator) {
  std::vector<std::string_view> parts;
  std::size_t begin = 0;
  while (true) {
    const std::size_t end = text.find(separator, begin);
    parts.push_back(text.substr(begin, end == std::string_view::npos ? end : end - begin));
    if (end == std::string_view::npos) break;
    begin = end + 1;
  }
  return parts;
}

[[noreturn]] void bad_shape(std::string_view key, std::string_view value, const char* expected) {
  throw SourceError("invalid value '" + std::string(value) + "' for option '" + std::string(key) +
                    "': expected " + expected);
}

/// amplitude,period[,phase] with the amplitude in `amplitude_range`.
std::array<double, 3> sinusoid(std::string_view key, std::string_view value,
                               const NumberRange& amplitude_range, const char* expected) {
  const std::vector<std::string_view> f = split(value, ',');
  if (f.size() != 2 && f.size() != 3) bad_shape(key, value, expected);
  const std::string k(key);
  std::array<double, 3> out{};
  out[0] = parse_number_option(k + " amplitude", f[0], amplitude_range);
  out[1] = parse_number_option(k + " period", f[1], kPeriodRange);
  if (f.size() == 3) out[2] = parse_number_option(k + " phase", f[2], kPhaseRange);
  return out;
}

SwayAxis sway(std::string_view key, std::string_view value) {
  const auto v =
      sinusoid(key, value, kSwayAmplitudeRange, "amplitude,period[,phase] [deg, s, deg]");
  return {v[0], v[1], v[2]};
}

Oscillation oscillation(std::string_view key, std::string_view value) {
  const auto v =
      sinusoid(key, value, kOscillationAmplitudeRange, "amplitude,period[,phase] [m, s, deg]");
  return {v[0], v[1], v[2]};
}

}  // namespace

std::span<const std::string_view> trajectory_option_keys() noexcept { return kKeys; }

void apply_trajectory_options(const std::map<std::string, std::string>& options, double heading_deg,
                              Trajectory& trajectory) {
  const auto find = [&](const char* key) -> const std::string* {
    const auto it = options.find(key);
    return it == options.end() ? nullptr : &it->second;
  };
  if (const auto* v = find("sway_roll")) trajectory.roll = sway("sway_roll", *v);
  if (const auto* v = find("sway_pitch")) trajectory.pitch = sway("sway_pitch", *v);
  if (const auto* v = find("sway_yaw")) trajectory.yaw = sway("sway_yaw", *v);
  if (const auto* v = find("heave")) trajectory.down = oscillation("heave", *v);
  if (const auto* v = find("surge")) {
    // x(t) along the base heading: north = x cos(h), east = x sin(h); a negative projection
    // is the same sinusoid half a period later.
    const Oscillation surge = oscillation("surge", *v);
    const double h = heading_deg * common::kRadPerDeg;
    const auto project = [&](double c) {
      Oscillation o = surge;
      o.amplitude_m = surge.amplitude_m * std::abs(c);
      if (c < 0.0) o.phase_deg = surge.phase_deg + (surge.phase_deg > 0.0 ? -180.0 : 180.0);
      if (o.amplitude_m < 1e-12 * surge.amplitude_m) o = Oscillation{};
      return o;
    };
    trajectory.north = project(std::cos(h));
    trajectory.east = project(std::sin(h));
  }
  if (const auto* v = find("lever_arm")) {
    if (split(*v, ',').size() != 3) bad_shape("lever_arm", *v, "x,y,z [m]");
    const auto arm = parse_vector3_option("lever_arm", *v, kLeverArmRange);
    trajectory.lever_arm_b_m = Eigen::Vector3d(arm[0], arm[1], arm[2]);
  }
  if (const auto* v = find("turn")) {
    for (const std::string_view item : split(*v, ';')) {
      const std::vector<std::string_view> f = split(item, ',');
      if (f.size() != 3) bad_shape("turn", item, "start,duration,angle[;...] [s, s, deg]");
      Maneuver m;
      m.start_s = parse_number_option("turn start", f[0], kManeuverStartRange);
      m.duration_s = parse_number_option("turn duration", f[1], kManeuverDurationRange);
      m.heading_deg = parse_number_option("turn angle", f[2], kTurnAngleRange);
      trajectory.maneuvers.push_back(m);
    }
  }
  if (const auto* v = find("surge_speed")) {
    for (const std::string_view item : split(*v, ';')) {
      const std::vector<std::string_view> f = split(item, ',');
      if (f.size() != 3) bad_shape("surge_speed", item, "start,duration,delta[;...] [s, s, m/s]");
      SpeedChange c;
      c.start_s = parse_number_option("surge_speed start", f[0], kManeuverStartRange);
      c.duration_s = parse_number_option("surge_speed duration", f[1], kManeuverDurationRange);
      c.delta_m_s = parse_number_option("surge_speed delta", f[2], kSpeedRange);
      trajectory.speed_changes.push_back(c);
    }
  }
  if (const auto* v = find("dive")) {
    for (const std::string_view item : split(*v, ';')) {
      const std::vector<std::string_view> f = split(item, ',');
      if (f.size() != 3) bad_shape("dive", item, "start,duration,delta[;...] [s, s, m]");
      DepthChange c;
      c.start_s = parse_number_option("dive start", f[0], kManeuverStartRange);
      c.duration_s = parse_number_option("dive duration", f[1], kManeuverDurationRange);
      c.delta_m = parse_number_option("dive delta", f[2], kDepthChangeRange);
      trajectory.depth_changes.push_back(c);
    }
  }
  if (const auto* v = find("current")) {
    if (split(*v, ',').size() != 3) bad_shape("current", *v, "north,east,down [m/s]");
    const auto c = parse_vector3_option("current", *v, kCurrentRange);
    trajectory.current_n_m_s = Eigen::Vector3d(c[0], c[1], c[2]);
  }
  if (const auto* v = find("tilt")) {
    for (const std::string_view item : split(*v, ';')) {
      const std::vector<std::string_view> f = split(item, ',');
      if (f.size() != 4) {
        bad_shape("tilt", item, "start,duration,dpitch,droll[;...] [s, s, deg, deg]");
      }
      Maneuver m;
      m.start_s = parse_number_option("tilt start", f[0], kManeuverStartRange);
      m.duration_s = parse_number_option("tilt duration", f[1], kManeuverDurationRange);
      m.pitch_deg = parse_number_option("tilt dpitch", f[2], kTiltChangeRange);
      m.roll_deg = parse_number_option("tilt droll", f[3], kTiltChangeRange);
      trajectory.maneuvers.push_back(m);
    }
  }
}

}  // namespace gyrocompass::hal::sim
