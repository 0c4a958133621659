#pragma once

#include <array>
#include <cstdint>
#include <span>

#include "gyrocompass/hal/can_frame.hpp"
#include "gyrocompass/hal/can_mapping.hpp"
#include "gyrocompass/hal/kvh_format_a.hpp"

namespace gyrocompass::hal {

/// One sample of the classic-CAN float32 dialect (docs/can.md), SI units.
struct CanFloatSample {
  std::array<float, 3> gyro_rad_s{};     ///< angular rate, body X/Y/Z [rad/s]
  std::array<float, 3> accel_m_s2{};     ///< specific force, body X/Y/Z [m/s^2]
  std::uint8_t status = 0x77;            ///< KVH status bits (see kStatusAllValid)
  std::uint8_t sequence = 0;             ///< 0..127, wraps like the KVH counter
  std::int16_t temperature_centi_c = 0;  ///< temperature [0.01 degC]
};

/// Sender side of the mappings (a CAN bridge, tests, fuzz seeds). Receivers: CanFormatADecoder.

/// FD mapping: one CAN FD frame, id = config.id, len 48, bytes 0-35 = Format A, 36-47 = 0.
[[nodiscard]] CanFrame encode_can_fd(std::span<const std::uint8_t, kFormatASize> format_a,
                                     const CanMappingConfig& config) noexcept;

/// Sequence mapping: six classic frames with id = config.id; frame i carries byte 0 =
/// (counter % 32) << 3 | i and Format A bytes 7i .. 7i+6 (frame 5: byte 35 only, len 2;
/// frames 0-4: len 8).
[[nodiscard]] std::array<CanFrame, kCanSequenceFrames> encode_can_sequence(
    std::span<const std::uint8_t, kFormatASize> format_a, std::uint8_t counter,
    const CanMappingConfig& config) noexcept;

/// Float dialect: four classic frames of 8 bytes, ids = config.float_ids, byte order
/// config.byte_order:
///   [0] gyro XY:           float32 gyro X [rad/s] @0, gyro Y @4
///   [1] gyro Z + status:   float32 gyro Z @0, status u8 @4, sequence u8 @5, 0 @6-7
///   [2] accel XY:          float32 accel X [m/s^2] @0, accel Y @4
///   [3] accel Z + temp:    float32 accel Z @0, int16 temperature [0.01 degC] @4, sequence u8 @6,
///                          0 @7
[[nodiscard]] std::array<CanFrame, 4> encode_can_float(const CanFloatSample& sample,
                                                       const CanMappingConfig& config) noexcept;

/// The Format A frame a float sample becomes on the receiving side: gyro as rate [rad/s],
/// accel in g (/ kStandardGravity_m_s2), temperature in 0.01 degC (decode with
/// RotationFormat::kRate and TemperatureUnits::kCentiCelsius).
[[nodiscard]] KvhFrame format_a_from_float(const CanFloatSample& sample) noexcept;

}  // namespace gyrocompass::hal
