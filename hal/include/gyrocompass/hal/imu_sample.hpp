#pragma once

#include <array>
#include <cstdint>

namespace gyrocompass::hal {

/// Status bits of a KVH 1750 Format A frame: bit0-2 gyro X/Y/Z valid, bit4-6 accel X/Y/Z valid.
inline constexpr std::uint8_t kStatusAllValid = 0x77;

/// One IMU measurement, in the body frame (= the IMU case axes as marked on the housing).
struct ImuSample {
  /// Sample time on the device timeline [ns], counted from the first sample of the stream (0),
  /// advanced by the sequence counter (gaps included), so host jitter never reaches it.
  std::int64_t t_ns = 0;
  /// Angular rate of the body with respect to inertial space, body axes [rad/s].
  std::array<double, 3> gyro_rad_s{};
  /// Specific force, body axes [m/s^2]; at rest an axis pointing up reads +g.
  std::array<double, 3> accel_m_s2{};
  /// IMU temperature [degC].
  double temperature_c = 0.0;
  /// Raw device status bits (see kStatusAllValid).
  std::uint8_t status = kStatusAllValid;
  /// Device sequence counter, 0..127 (wraps).
  std::uint8_t sequence = 0;

  [[nodiscard]] bool all_valid() const noexcept {
    return (status & kStatusAllValid) == kStatusAllValid;
  }
};

}  // namespace gyrocompass::hal
