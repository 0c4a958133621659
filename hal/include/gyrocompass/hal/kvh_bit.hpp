#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>

namespace gyrocompass::hal {

/// KVH 1750 built-in-test reply to `?BIT`: header FE 81 00 AA, 6 status bytes, then a 1-byte
/// checksum = sum of bytes 0-9 mod 256 (11 bytes). Each status byte uses bits 0-6 (1 = pass);
/// bit 7 is always 0, so an all-pass reply reads 7F 7F 7F 7F 7F 7F.
inline constexpr std::array<std::uint8_t, 4> kBitHeader{0xFE, 0x81, 0x00, 0xAA};
inline constexpr std::size_t kBitMessageSize = 11;
inline constexpr std::size_t kBitStatusBytes = 6;
inline constexpr std::uint8_t kBitStatusAllPass = 0x7F;

/// Result of a BIT query, as carried in SourceHealth.
struct KvhBitReport {
  bool queried = false;                                ///< a BIT reply was received and decoded
  std::array<std::uint8_t, kBitStatusBytes> status{};  ///< raw status bytes (0x7F = all pass)

  /// True when queried and every status bit 0-6 is set.
  [[nodiscard]] bool passed() const noexcept;
  /// "not queried", "pass" or the failed bits, e.g. "fail: byte 2 bit 3, byte 5 bit 0".
  [[nodiscard]] std::string summary() const;
};

/// Decodes an 11-byte BIT message; nullopt if the header or the checksum is wrong.
[[nodiscard]] std::optional<KvhBitReport> parse_kvh_bit(
    std::span<const std::uint8_t, kBitMessageSize> bytes) noexcept;

/// Builds a BIT message (header, `status`, checksum), e.g. for a device simulator.
[[nodiscard]] std::array<std::uint8_t, kBitMessageSize> encode_kvh_bit(
    const std::array<std::uint8_t, kBitStatusBytes>& status) noexcept;

}  // namespace gyrocompass::hal
