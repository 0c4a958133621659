#pragma once

#include <Eigen/Core>
#include <vector>

#include "gyrocompass/hal/option_values.hpp"

namespace gyrocompass::hal::sim {

/// Sinusoidal sway of one Euler angle: angle(t) = amplitude_deg * sin(2 pi t / period_s +
/// phase_deg). Off when amplitude_deg is 0 (period_s is then ignored).
struct SwayAxis {
  double amplitude_deg = 0.0;  ///< [deg], [0, 90]
  double period_s = 0.0;       ///< [s], (0, 1e6] when amplitude_deg > 0
  double phase_deg = 0.0;      ///< [deg], [-360, 360]
};

/// Sinusoidal translation of the centre of rotation along one NED axis:
/// x(t) = amplitude_m * sin(2 pi t / period_s + phase_deg).
struct Oscillation {
  double amplitude_m = 0.0;  ///< [m], [0, 1000]
  double period_s = 0.0;     ///< [s], (0, 1e6] when amplitude_m > 0
  double phase_deg = 0.0;    ///< [deg], [-360, 360]
};

/// A scheduled change of the base Euler angles with the smooth profile
/// s(u) = (1 - cos(pi u)) / 2, u = (t - start_s) / duration_s in [0, 1]: rates are zero at
/// both ends. A yaw turn has heading_deg != 0, a tilt change pitch_deg / roll_deg != 0.
struct Maneuver {
  double start_s = 0.0;      ///< [s], [0, 1e7]
  double duration_s = 0.0;   ///< [s], (0, 1e5]
  double heading_deg = 0.0;  ///< heading change [deg], [-3600, 3600], positive = clockwise
  double pitch_deg = 0.0;    ///< pitch change [deg], [-180, 180]
  double roll_deg = 0.0;     ///< roll change [deg], [-180, 180]
};

/// A scheduled change of the forward speed u(t) (surge over the water, along the heading) with
/// the profile s(u) of Maneuver: u(t) = Trajectory::speed_m_s + sum of delta_m_s * s(t).
struct SpeedChange {
  double start_s = 0.0;     ///< [s], [0, 1e7]
  double duration_s = 0.0;  ///< [s], (0, 1e5]
  double delta_m_s = 0.0;   ///< speed change [m/s], [-20, 20], positive = faster ahead
};

/// A scheduled change of the depth of the centre with the profile s(u) of Maneuver (a dive or
/// a climb): down(t) += delta_m * s(t).
struct DepthChange {
  double start_s = 0.0;     ///< [s], [0, 1e7]
  double duration_s = 0.0;  ///< [s], (0, 1e5]
  double delta_m = 0.0;     ///< depth change [m], [-10000, 10000], positive = deeper (a dive)
};

/// A scripted motion. Without translation (no speed, current or depth change) it stays at the
/// fixed geographic position; with them the centre travels over the WGS84 earth (see
/// TrajectoryModel). Euler angles (ZYX: heading, pitch, roll)
/// at time t are base + sway(t) + the sum of the maneuver profiles; R_nb = Rz(heading)
/// Ry(pitch) Rx(roll) maps body (= IMU case) vectors to NED. The body rotates about a centre
/// that translates by the NED oscillations; the IMU sits at lever_arm_b_m from that centre.
struct Trajectory {
  double heading_deg = 0.0;         ///< base heading at t = 0 [deg], [-360, 360]
  double pitch_deg = 0.0;           ///< base pitch [deg], [-90, 90]
  double roll_deg = 0.0;            ///< base roll [deg], [-180, 180]
  SwayAxis roll;                    ///< roll sway
  SwayAxis pitch;                   ///< pitch sway
  SwayAxis yaw;                     ///< heading sway
  std::vector<Maneuver> maneuvers;  ///< turns and tilt changes, any order, may overlap
  Oscillation north;                ///< translation of the centre, north [m]
  Oscillation east;                 ///< east [m]
  Oscillation down;                 ///< down (heave) [m]
  /// Centre of rotation -> IMU, body axes [m], each in [-1000, 1000].
  Eigen::Vector3d lever_arm_b_m = Eigen::Vector3d::Zero();
  /// Forward speed at t = 0 [m/s], [-20, 20]: the centre moves at u(t) along the horizontal
  /// heading direction (cos psi, sin psi, 0) in NED, psi = the full heading with sway and turns.
  double speed_m_s = 0.0;
  std::vector<SpeedChange> speed_changes;  ///< surge profile, any order, may overlap
  std::vector<DepthChange> depth_changes;  ///< dives and climbs, any order, may overlap
  /// Constant water current: NED velocity over ground added to the centre [m/s], each in
  /// [-10, 10] (drift; the vehicle keeps its heading, so it crabs).
  Eigen::Vector3d current_n_m_s = Eigen::Vector3d::Zero();

  /// True when nothing moves: no sway, no maneuver with a non-zero angle, no translation.
  [[nodiscard]] bool is_static() const noexcept;
  /// True when the centre travels (a speed, a speed change, a depth change or a current):
  /// the earth terms then follow the position (transport rate, latitude, height).
  [[nodiscard]] bool travels() const noexcept;
};

/// Allowed ranges, shared by validate() and the option / YAML parsers.
inline constexpr NumberRange kSwayAmplitudeRange{0.0, 90.0, false, false, "deg"};
inline constexpr NumberRange kOscillationAmplitudeRange{0.0, 1000.0, false, false, "m"};
inline constexpr NumberRange kPeriodRange{0.0, 1e6, true, false, "s"};
inline constexpr NumberRange kPhaseRange{-360.0, 360.0, false, false, "deg"};
inline constexpr NumberRange kManeuverStartRange{0.0, 1e7, false, false, "s"};
inline constexpr NumberRange kManeuverDurationRange{0.0, 1e5, true, false, "s"};
inline constexpr NumberRange kTurnAngleRange{-3600.0, 3600.0, false, false, "deg"};
inline constexpr NumberRange kTiltChangeRange{-180.0, 180.0, false, false, "deg"};
inline constexpr NumberRange kLeverArmRange{-1000.0, 1000.0, false, false, "m"};
inline constexpr NumberRange kSpeedRange{-20.0, 20.0, false, false, "m/s"};
inline constexpr NumberRange kDepthChangeRange{-10000.0, 10000.0, false, false, "m"};
inline constexpr NumberRange kCurrentRange{-10.0, 10.0, false, false, "m/s"};

/// Throws SourceError naming the first field out of range, e.g. "invalid trajectory setting
/// sway.roll.period_s = 0: expected (0, 1e+06] s".
void validate(const Trajectory& trajectory);

}  // namespace gyrocompass::hal::sim
