#include "gyrocompass/hal/option_values.hpp"

#include <algorithm>
#include <charconv>

#include "gyrocompass/hal/source_error.hpp"
#include "text_util.hpp"

namespace gyrocompass::hal {
namespace {

[[noreturn]] void throw_bad_value(std::string_view key, std::string_view value,
                                  const std::string& expected) {
  throw SourceError("invalid value '" + std::string(value) + "' for option '" + std::string(key) +
                    "': expected " + expected);
}

}  // namespace

bool NumberRange::contains(double value) const noexcept {
  const bool above_min = min_open ? value > min : value >= min;
  const bool below_max = max_open ? value < max : value <= max;
  return above_min && below_max;
}

std::string to_string(const NumberRange& range) {
  std::string text = range.min_open ? "(" : "[";
  text += detail::format_number(range.min) + ", " + detail::format_number(range.max);
  text += range.max_open ? ")" : "]";
  if (!range.unit.empty()) text += " " + std::string(range.unit);
  return text;
}

double parse_number_option(std::string_view key, std::string_view value, const NumberRange& range) {
  const auto number = detail::parse_double(value);
  if (!number || !range.contains(*number)) {
    throw_bad_value(key, value, "a number in " + to_string(range));
  }
  return *number;
}

std::array<double, 3> parse_vector3_option(std::string_view key, std::string_view value,
                                           const NumberRange& range) {
  const std::string expected =
      "one number (all axes) or three comma-separated numbers x,y,z, each in " + to_string(range);
  std::array<double, 3> out{};
  const auto commas = std::count(value.begin(), value.end(), ',');
  if (commas != 0 && commas != 2) throw_bad_value(key, value, expected);
  std::size_t axis = 0;
  std::string_view rest = value;
  while (true) {
    const auto comma = rest.find(',');
    const auto number = detail::parse_double(rest.substr(0, comma));
    if (!number || !range.contains(*number)) throw_bad_value(key, value, expected);
    out[axis++] = *number;
    if (comma == std::string_view::npos) break;
    rest.remove_prefix(comma + 1);
  }
  if (axis == 1) out = {out[0], out[0], out[0]};
  return out;
}

std::uint64_t parse_unsigned_option(std::string_view key, std::string_view value) {
  std::uint64_t number = 0;
  const auto [end, error] = std::from_chars(value.data(), value.data() + value.size(), number);
  if (value.empty() || error != std::errc() || end != value.data() + value.size()) {
    throw_bad_value(key, value, "an integer in [0, 18446744073709551615]");
  }
  return number;
}

bool parse_flag_option(std::string_view key, std::string_view value) {
  for (const char* yes : {"1", "true", "on", "yes"}) {
    if (detail::iequals(value, yes)) return true;
  }
  for (const char* no : {"0", "false", "off", "no"}) {
    if (detail::iequals(value, no)) return false;
  }
  throw_bad_value(key, value, "0 or 1");
}

void check_option_keys(std::string_view scheme, const std::map<std::string, std::string>& options,
                       std::span<const std::string_view> allowed) {
  for (const auto& [key, value] : options) {
    if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
    std::string message = "unknown option '" + key + "' for ";
    message.append(scheme).append(":// sources; allowed options: ");
    for (std::size_t i = 0; i < allowed.size(); ++i) {
      if (i > 0) message += ", ";
      message += allowed[i];
    }
    throw SourceError(message);
  }
}

}  // namespace gyrocompass::hal
