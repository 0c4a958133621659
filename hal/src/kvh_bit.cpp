#include "gyrocompass/hal/kvh_bit.hpp"

#include <algorithm>
#include <numeric>

namespace gyrocompass::hal {
namespace {

std::uint8_t checksum(std::span<const std::uint8_t> bytes) noexcept {
  return static_cast<std::uint8_t>(std::accumulate(bytes.begin(), bytes.end(), 0U) & 0xFFU);
}

}  // namespace

bool KvhBitReport::passed() const noexcept {
  return queried && std::all_of(status.begin(), status.end(), [](std::uint8_t byte) {
           return (byte & kBitStatusAllPass) == kBitStatusAllPass;
         });
}

std::string KvhBitReport::summary() const {
  if (!queried) return "not queried";
  if (passed()) return "pass";
  std::string text = "fail:";
  const char* separator = " ";
  for (std::size_t byte = 0; byte < status.size(); ++byte) {
    for (unsigned bit = 0; bit < 7; ++bit) {
      if ((status[byte] & (1U << bit)) != 0) continue;
      text += separator;
      text += "byte " + std::to_string(byte) + " bit " + std::to_string(bit);
      separator = ", ";
    }
  }
  return text;
}

std::optional<KvhBitReport> parse_kvh_bit(
    std::span<const std::uint8_t, kBitMessageSize> bytes) noexcept {
  if (!std::equal(kBitHeader.begin(), kBitHeader.end(), bytes.begin())) return std::nullopt;
  if (checksum(bytes.first(kBitMessageSize - 1)) != bytes[kBitMessageSize - 1]) {
    return std::nullopt;
  }
  KvhBitReport report;
  report.queried = true;
  std::copy_n(bytes.begin() + kBitHeader.size(), kBitStatusBytes, report.status.begin());
  return report;
}

std::array<std::uint8_t, kBitMessageSize> encode_kvh_bit(
    const std::array<std::uint8_t, kBitStatusBytes>& status) noexcept {
  std::array<std::uint8_t, kBitMessageSize> out{};
  std::copy(kBitHeader.begin(), kBitHeader.end(), out.begin());
  std::copy(status.begin(), status.end(), out.begin() + kBitHeader.size());
  out[kBitMessageSize - 1] = checksum(std::span(out).first(kBitMessageSize - 1));
  return out;
}

}  // namespace gyrocompass::hal
