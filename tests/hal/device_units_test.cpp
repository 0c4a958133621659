// Device unit settings (=ROTUNITS, =TEMPUNITS), flags and the link state names.
#include <gtest/gtest.h>

#include <string>

#include "gyrocompass/hal/device_state.hpp"
#include "gyrocompass/hal/option_values.hpp"
#include "gyrocompass/hal/rotation_units.hpp"
#include "gyrocompass/hal/source_error.hpp"
#include "gyrocompass/hal/temperature_units.hpp"
#include "source_error_text.hpp"

namespace gyrocompass::hal {
namespace {

using test::error_of;  // source_error_text.hpp: the SourceError text f() throws

TEST(RotationUnits, ParseAndName) {
  EXPECT_EQ(parse_rotation_units("RAD"), RotationUnits::kRad);
  EXPECT_EQ(parse_rotation_units("deg"), RotationUnits::kDeg);
  EXPECT_EQ(to_string(RotationUnits::kDeg), "deg");
  EXPECT_EQ(error_of([] { (void)parse_rotation_units("grad"); }),
            "invalid value 'grad' for option 'rotunits': expected rad or deg (the device "
            "=ROTUNITS setting)");
}

TEST(TemperatureUnits, ParseNameAndConvert) {
  EXPECT_EQ(parse_temperature_units("c_100"), TemperatureUnits::kCentiCelsius);
  EXPECT_EQ(parse_temperature_units("F"), TemperatureUnits::kFahrenheit);
  EXPECT_EQ(to_string(TemperatureUnits::kCentiFahrenheit), "F_100");
  EXPECT_EQ(error_of([] { (void)parse_temperature_units("k"); }),
            "invalid value 'k' for option 'tempunits': expected c, f, c_100 or f_100 (the device "
            "=TEMPUNITS setting)");
  const auto convert = [](TemperatureUnits units, double raw) {
    const auto c = temperature_conversion(units);
    return raw * c.scale + c.offset;
  };
  EXPECT_DOUBLE_EQ(convert(TemperatureUnits::kCelsius, 40.0), 40.0);
  EXPECT_NEAR(convert(TemperatureUnits::kFahrenheit, 212.0), 100.0, 1e-12);
  EXPECT_NEAR(convert(TemperatureUnits::kCentiCelsius, 4012.0), 40.12, 1e-12);
  EXPECT_NEAR(convert(TemperatureUnits::kCentiFahrenheit, 3200.0), 0.0, 1e-12);
}

TEST(FlagOption, AcceptsZeroOneAndWords) {
  EXPECT_TRUE(parse_flag_option("setup", "1"));
  EXPECT_TRUE(parse_flag_option("setup", "True"));
  EXPECT_FALSE(parse_flag_option("setup", "0"));
  EXPECT_FALSE(parse_flag_option("setup", "off"));
  EXPECT_EQ(error_of([] { (void)parse_flag_option("setup", "2"); }),
            "invalid value '2' for option 'setup': expected 0 or 1");
}

TEST(DeviceState, Names) {
  EXPECT_EQ(to_string(DeviceState::kNotApplicable), "n/a");
  EXPECT_EQ(to_string(DeviceState::kConnected), "connected");
  EXPECT_EQ(to_string(DeviceState::kStalled), "stalled");
  EXPECT_EQ(to_string(DeviceState::kDisconnected), "disconnected");
  EXPECT_EQ(to_string(DeviceState::kReconnecting), "reconnecting");
}

}  // namespace
}  // namespace gyrocompass::hal
