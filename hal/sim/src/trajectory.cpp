#include "gyrocompass/hal/sim/trajectory.hpp"

#include <string>

#include "gyrocompass/hal/sim/sim_config.hpp"
#include "setting_check.hpp"

namespace gyrocompass::hal::sim {
namespace {

void check(const std::string& field, double value, const NumberRange& range) {
  check_setting("trajectory", field, value, range);
}

void check_sway(const std::string& name, const SwayAxis& sway) {
  check(name + ".amplitude_deg", sway.amplitude_deg, kSwayAmplitudeRange);
  if (sway.amplitude_deg > 0.0) check(name + ".period_s", sway.period_s, kPeriodRange);
  check(name + ".phase_deg", sway.phase_deg, kPhaseRange);
}

void check_oscillation(const std::string& name, const Oscillation& oscillation) {
  check(name + ".amplitude_m", oscillation.amplitude_m, kOscillationAmplitudeRange);
  if (oscillation.amplitude_m > 0.0) check(name + ".period_s", oscillation.period_s, kPeriodRange);
  check(name + ".phase_deg", oscillation.phase_deg, kPhaseRange);
}

}  // namespace

bool Trajectory::is_static() const noexcept {
  if (roll.amplitude_deg != 0.0 || pitch.amplitude_deg != 0.0 || yaw.amplitude_deg != 0.0) {
    return false;
  }
  if (north.amplitude_m != 0.0 || east.amplitude_m != 0.0 || down.amplitude_m != 0.0) {
    return false;
  }
  for (const Maneuver& m : maneuvers) {
    if (m.heading_deg != 0.0 || m.pitch_deg != 0.0 || m.roll_deg != 0.0) return false;
  }
  return !travels();
}

bool Trajectory::travels() const noexcept {
  if (speed_m_s != 0.0 || !current_n_m_s.isZero(0.0)) return true;
  for (const SpeedChange& c : speed_changes) {
    if (c.delta_m_s != 0.0) return true;
  }
  for (const DepthChange& c : depth_changes) {
    if (c.delta_m != 0.0) return true;
  }
  return false;
}

void validate(const Trajectory& trajectory) {
  check("heading_deg", trajectory.heading_deg, kHeadingRange);
  check("pitch_deg", trajectory.pitch_deg, kPitchRange);
  check("roll_deg", trajectory.roll_deg, kRollRange);
  check_sway("sway.roll", trajectory.roll);
  check_sway("sway.pitch", trajectory.pitch);
  check_sway("sway.yaw", trajectory.yaw);
  for (std::size_t i = 0; i < trajectory.maneuvers.size(); ++i) {
    const Maneuver& m = trajectory.maneuvers[i];
    const std::string at = "maneuvers[" + std::to_string(i) + "].";
    check(at + "start_s", m.start_s, kManeuverStartRange);
    check(at + "duration_s", m.duration_s, kManeuverDurationRange);
    check(at + "heading_deg", m.heading_deg, kTurnAngleRange);
    check(at + "pitch_deg", m.pitch_deg, kTiltChangeRange);
    check(at + "roll_deg", m.roll_deg, kTiltChangeRange);
  }
  check_oscillation("translation.north", trajectory.north);
  check_oscillation("translation.east", trajectory.east);
  check_oscillation("translation.down", trajectory.down);
  const char* axes[] = {"lever_arm_m[0]", "lever_arm_m[1]", "lever_arm_m[2]"};
  for (int i = 0; i < 3; ++i) check(axes[i], trajectory.lever_arm_b_m[i], kLeverArmRange);
  check("speed_m_s", trajectory.speed_m_s, kSpeedRange);
  for (std::size_t i = 0; i < trajectory.speed_changes.size(); ++i) {
    const SpeedChange& c = trajectory.speed_changes[i];
    const std::string at = "speed_changes[" + std::to_string(i) + "].";
    check(at + "start_s", c.start_s, kManeuverStartRange);
    check(at + "duration_s", c.duration_s, kManeuverDurationRange);
    check(at + "delta_m_s", c.delta_m_s, kSpeedRange);
  }
  for (std::size_t i = 0; i < trajectory.depth_changes.size(); ++i) {
    const DepthChange& c = trajectory.depth_changes[i];
    const std::string at = "depth_changes[" + std::to_string(i) + "].";
    check(at + "start_s", c.start_s, kManeuverStartRange);
    check(at + "duration_s", c.duration_s, kManeuverDurationRange);
    check(at + "delta_m", c.delta_m, kDepthChangeRange);
  }
  const char* current[] = {"current_m_s[0]", "current_m_s[1]", "current_m_s[2]"};
  for (int i = 0; i < 3; ++i) check(current[i], trajectory.current_n_m_s[i], kCurrentRange);
}

}  // namespace gyrocompass::hal::sim
