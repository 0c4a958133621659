#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>

namespace gyrocompass::hal {

/// KVH 1750 "Format A" binary message (36 bytes, big-endian), see docs/conventions.md:
/// header, gyro X/Y/Z float32, accel X/Y/Z float32 [g], status, sequence, int16 temperature,
/// CRC-32/MPEG-2 over bytes 0-31.
inline constexpr std::size_t kFormatASize = 36;
inline constexpr std::array<std::uint8_t, 4> kFormatAHeader{0xFE, 0x81, 0xFF, 0x55};

/// Raw frame fields exactly as the device sends them.
struct KvhFrame {
  std::array<float, 3> gyro{};     ///< delta angle [rad] (default) or rate [rad/s] (=ROTFMT,RATE)
  std::array<float, 3> accel_g{};  ///< specific force [g]
  std::uint8_t status = 0x77;      ///< validity bits (see kStatusAllValid)
  std::uint8_t sequence = 0;       ///< 0..127
  std::int16_t temperature = 0;    ///< [degC] with the device default =TEMPUNITS,C
};

/// CRC-32/MPEG-2 (poly 0x04C11DB7, init 0xFFFFFFFF, no reflection, xorout 0).
/// Uses carry-less multiplication (PCLMULQDQ) where the CPU has it (checked once at run time),
/// else the portable slicing-by-16 tables; both give the same value.
[[nodiscard]] std::uint32_t crc32_mpeg2(std::span<const std::uint8_t> bytes) noexcept;
/// The portable (table) implementation alone, on every CPU: for tests and benchmarks.
[[nodiscard]] std::uint32_t crc32_mpeg2_portable(std::span<const std::uint8_t> bytes) noexcept;
/// Whether this build and CPU have the carry-less multiply path.
[[nodiscard]] bool crc32_mpeg2_clmul_available() noexcept;
/// The carry-less multiply path (the portable one where it is not available).
[[nodiscard]] std::uint32_t crc32_mpeg2_clmul(std::span<const std::uint8_t> bytes) noexcept;

/// Serialises a frame, CRC included.
[[nodiscard]] std::array<std::uint8_t, kFormatASize> encode_format_a(
    const KvhFrame& frame) noexcept;

/// Parses one 36-byte message; nullopt if the header or the CRC is wrong.
[[nodiscard]] std::optional<KvhFrame> parse_format_a(
    std::span<const std::uint8_t, kFormatASize> bytes) noexcept;

}  // namespace gyrocompass::hal
