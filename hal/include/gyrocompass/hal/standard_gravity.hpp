#pragma once

namespace gyrocompass::hal {

/// Standard gravity g0 [m/s^2]: the conventional value (3rd CGPM, 1901) that DEFINES the unit
/// "g" in which the KVH 1750 reports specific force. It converts g <-> m/s^2 and mg/sqrt(Hz)
/// <-> m/s^2/sqrt(Hz) and nothing else: it is NOT the local gravity (take that from
/// GeographicLib::NormalGravity).
inline constexpr double kStandardGravity_m_s2 = 9.80665;

}  // namespace gyrocompass::hal
