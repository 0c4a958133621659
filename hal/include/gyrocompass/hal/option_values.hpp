#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <string_view>

namespace gyrocompass::hal {

/// Allowed interval of a numeric option, with its unit, for validation and error messages.
struct NumberRange {
  double min = 0.0;            ///< lower bound
  double max = 0.0;            ///< upper bound
  bool min_open = false;       ///< true: min itself is excluded
  bool max_open = false;       ///< true: max itself is excluded
  std::string_view unit = "";  ///< e.g. "Hz", "deg"; empty when unitless

  /// True if `value` lies inside the interval (false for NaN).
  [[nodiscard]] bool contains(double value) const noexcept;
};

/// "[-90, 90] deg", "(0, 10000] Hz".
[[nodiscard]] std::string to_string(const NumberRange& range);

/// Parses a finite decimal number (optional sign, fraction, exponent) inside `range`.
/// Throws SourceError: "invalid value 'abc' for option 'rate': expected a number in
/// (0, 10000] Hz".
[[nodiscard]] double parse_number_option(std::string_view key, std::string_view value,
                                         const NumberRange& range);

/// One number (applied to all three axes) or three comma-separated numbers, each in `range`.
/// Throws SourceError naming the key, the value and the range.
[[nodiscard]] std::array<double, 3> parse_vector3_option(std::string_view key,
                                                         std::string_view value,
                                                         const NumberRange& range);

/// A decimal integer in [0, 2^64 - 1]. Throws SourceError naming the key and the value.
[[nodiscard]] std::uint64_t parse_unsigned_option(std::string_view key, std::string_view value);

/// 0/1 (also false/true, off/on, no/yes; case-insensitive). Throws SourceError naming the key
/// and the value.
[[nodiscard]] bool parse_flag_option(std::string_view key, std::string_view value);

/// Throws SourceError for the first key not in `allowed`: "unknown option 'foo' for file://
/// sources; allowed options: format, rate, rotfmt, speed".
void check_option_keys(std::string_view scheme, const std::map<std::string, std::string>& options,
                       std::span<const std::string_view> allowed);

}  // namespace gyrocompass::hal
