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

/// A scripted motion at a fixed geographic position. Euler angles (ZYX: heading, pitch, roll)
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

  /// True when nothing moves: no sway, no maneuver with a non-zero angle, no translation.
  [[nodiscard]] bool is_static() const noexcept;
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

/// Throws SourceError naming the first field out of range, e.g. "invalid trajectory setting
/// sway.roll.period_s = 0: expected (0, 1e+06] s".
void validate(const Trajectory& trajectory);

}  // namespace gyrocompass::hal::sim
