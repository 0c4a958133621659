#pragma once

#include <string_view>

namespace gyrocompass::hal {

/// Unit of the int16 temperature field of a Format A stream (device =TEMPUNITS).
enum class TemperatureUnits {
  kCelsius,          ///< 1 degC per LSB (device default)
  kFahrenheit,       ///< 1 degF per LSB
  kCentiCelsius,     ///< 0.01 degC per LSB (C_100)
  kCentiFahrenheit,  ///< 0.01 degF per LSB (F_100)
};

/// The device spelling: "C", "F", "C_100" or "F_100".
[[nodiscard]] std::string_view to_string(TemperatureUnits units) noexcept;

/// Parses c, f, c_100, f_100 (case-insensitive). Throws SourceError naming the value and the
/// allowed forms; `key` is the option name quoted in the message.
[[nodiscard]] TemperatureUnits parse_temperature_units(std::string_view value,
                                                       std::string_view key = "tempunits");

/// Converts a raw temperature field to degC: t_c = raw * scale + offset.
struct TemperatureConversion {
  double scale = 1.0;   ///< degC per LSB
  double offset = 0.0;  ///< [degC]
};
[[nodiscard]] TemperatureConversion temperature_conversion(TemperatureUnits units) noexcept;

}  // namespace gyrocompass::hal
