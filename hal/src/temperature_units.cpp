#include "gyrocompass/hal/temperature_units.hpp"

#include <array>
#include <string>

#include "gyrocompass/hal/source_error.hpp"
#include "text_util.hpp"

namespace gyrocompass::hal {
namespace {

constexpr std::array<TemperatureUnits, 4> kAll{
    TemperatureUnits::kCelsius, TemperatureUnits::kFahrenheit, TemperatureUnits::kCentiCelsius,
    TemperatureUnits::kCentiFahrenheit};
constexpr double kFahrenheitScale = 5.0 / 9.0;
constexpr double kFahrenheitZero = 32.0;
constexpr double kCenti = 0.01;

}  // namespace

std::string_view to_string(TemperatureUnits units) noexcept {
  switch (units) {
    case TemperatureUnits::kFahrenheit:
      return "F";
    case TemperatureUnits::kCentiCelsius:
      return "C_100";
    case TemperatureUnits::kCentiFahrenheit:
      return "F_100";
    case TemperatureUnits::kCelsius:
      break;
  }
  return "C";
}

TemperatureUnits parse_temperature_units(std::string_view value, std::string_view key) {
  for (const TemperatureUnits units : kAll) {
    if (detail::iequals(value, to_string(units))) return units;
  }
  throw SourceError("invalid value '" + std::string(value) + "' for option '" + std::string(key) +
                    "': expected c, f, c_100 or f_100 (the device =TEMPUNITS setting)");
}

TemperatureConversion temperature_conversion(TemperatureUnits units) noexcept {
  switch (units) {
    case TemperatureUnits::kFahrenheit:
      return {kFahrenheitScale, -kFahrenheitZero * kFahrenheitScale};
    case TemperatureUnits::kCentiCelsius:
      return {kCenti, 0.0};
    case TemperatureUnits::kCentiFahrenheit:
      return {kCenti * kFahrenheitScale, -kFahrenheitZero * kFahrenheitScale};
    case TemperatureUnits::kCelsius:
      break;
  }
  return {1.0, 0.0};
}

}  // namespace gyrocompass::hal
