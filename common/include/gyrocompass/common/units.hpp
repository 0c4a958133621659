#pragma once

#include <cmath>
#include <numbers>

namespace gyrocompass::common {

/// Degrees -> radians and back.
inline constexpr double kRadPerDeg = std::numbers::pi / 180.0;
inline constexpr double kDegPerRad = 180.0 / std::numbers::pi;

/// Nanoseconds per second (device time is integer t_ns).
inline constexpr double kNsPerS = 1.0e9;

/// Standard gravity g0 [m/s^2]: the conventional value (3rd CGPM, 1901) that DEFINES the unit
/// "g" in which the KVH 1750 reports specific force. It converts g <-> m/s^2 and mg/sqrt(Hz)
/// <-> m/s^2/sqrt(Hz) and nothing else: it is NOT the local gravity (take that from
/// GeographicLib::NormalGravity).
inline constexpr double kStandardGravity_m_s2 = 9.80665;

/// The highest IMU output data rate any backend, the decoder or the simulator accepts [Hz]
/// (rates are in (0, kMaxImuRate_hz]).
inline constexpr double kMaxImuRate_hz = 10000.0;

/// An angle [rad] (any value) in [0, 2 pi): headings and azimuths.
[[nodiscard]] inline double wrap_two_pi(double angle_rad) noexcept {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  double wrapped = std::fmod(angle_rad, kTwoPi);
  if (wrapped < 0.0) wrapped += kTwoPi;
  return wrapped >= kTwoPi ? 0.0 : wrapped;  // -tiny + 2 pi rounds to 2 pi
}

/// An angle [rad] (any value) in (-pi, pi]: differences of headings.
[[nodiscard]] inline double wrap_pi(double angle_rad) noexcept {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  double wrapped = std::remainder(angle_rad, kTwoPi);
  if (wrapped <= -std::numbers::pi) wrapped += kTwoPi;
  return wrapped;
}

/// An angle [deg] (any value) in (-180, 180]: differences of headings in degrees.
[[nodiscard]] inline double wrap_180_deg(double angle_deg) noexcept {
  double wrapped = std::fmod(angle_deg, 360.0);
  if (wrapped > 180.0) wrapped -= 360.0;
  if (wrapped <= -180.0) wrapped += 360.0;
  return wrapped;
}

/// A heading [rad] (any value) as degrees in [0, 360): the one wrap from radians to the
/// published and printed heading.
[[nodiscard]] inline double heading_rad_to_deg(double heading_rad) noexcept {
  double deg = std::fmod(heading_rad * 180.0 / std::numbers::pi, 360.0);
  if (deg < 0.0) deg += 360.0;
  if (deg >= 360.0) deg = 0.0;  // -tiny + 360 rounds to 360
  return deg;
}

}  // namespace gyrocompass::common
