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

/// A heading [rad] (any value) as degrees in [0, 360): the one wrap from radians to the
/// published and printed heading.
[[nodiscard]] inline double heading_rad_to_deg(double heading_rad) noexcept {
  double deg = std::fmod(heading_rad * 180.0 / std::numbers::pi, 360.0);
  if (deg < 0.0) deg += 360.0;
  if (deg >= 360.0) deg = 0.0;  // -tiny + 360 rounds to 360
  return deg;
}

}  // namespace gyrocompass::common
