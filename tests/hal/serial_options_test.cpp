// serial:// URI options: baud, data format, setup, live options; errors name value and range.
#include <gtest/gtest.h>

#include <string>

#include "gyrocompass/hal/serial_source.hpp"
#include "gyrocompass/hal/source_error.hpp"

namespace gyrocompass::hal {
namespace {

std::string error_of(const std::string& uri) {
  try {
    (void)serial_options_from_uri(parse_source_uri(uri));
  } catch (const SourceError& e) {
    return e.what();
  }
  return "no error";
}

TEST(SerialOptions, Defaults) {
  const auto options = serial_options_from_uri(parse_source_uri("serial:///dev/ttyUSB0"));
  EXPECT_EQ(options.path, "/dev/ttyUSB0");
  EXPECT_EQ(options.baud, 921600u);
  EXPECT_EQ(options.decoder.rate_hz, 1000.0);
  EXPECT_EQ(options.decoder.rotation, RotationFormat::kDelta);
  EXPECT_EQ(options.decoder.rotation_units, RotationUnits::kRad);
  EXPECT_EQ(options.decoder.temperature_units, TemperatureUnits::kCelsius);
  EXPECT_FALSE(options.setup);
  EXPECT_FALSE(options.query_bit);
  EXPECT_EQ(options.reply_timeout.count(), 1000);
  EXPECT_TRUE(options.live.stream.measure_rate);
  EXPECT_EQ(options.live.stream.over_temperature_limit_c, 75.0);
}

TEST(SerialOptions, EveryOptionIsRead) {
  const auto options = serial_options_from_uri(parse_source_uri(
      "serial:///dev/ttyS3?baud=460800&rate=500&rotfmt=rate&rotunits=deg&tempunits=c_100&"
      "setup=1&bit=1&reply_ms=250&clock=nominal&overtemp=70&stall_ms=100&reopen_ms=0&"
      "backoff_min_ms=50&backoff_max_ms=1000"));
  EXPECT_EQ(options.baud, 460800u);
  EXPECT_EQ(options.decoder.rate_hz, 500.0);
  EXPECT_EQ(options.decoder.rotation, RotationFormat::kRate);
  EXPECT_EQ(options.decoder.rotation_units, RotationUnits::kDeg);
  EXPECT_EQ(options.decoder.temperature_units, TemperatureUnits::kCentiCelsius);
  EXPECT_TRUE(options.setup);
  EXPECT_TRUE(options.query_bit);
  EXPECT_EQ(options.reply_timeout.count(), 250);
  EXPECT_FALSE(options.live.stream.measure_rate);
  EXPECT_EQ(options.live.stream.over_temperature_limit_c, 70.0);
  EXPECT_EQ(options.live.reconnect.stall.count(), 100);
  EXPECT_EQ(options.live.reconnect.stall_reopen.count(), 0);
  EXPECT_EQ(options.live.reconnect.backoff_min.count(), 50);
  EXPECT_EQ(options.live.reconnect.backoff_max.count(), 1000);
}

TEST(SerialOptions, SlowRatesGetLongerStallLimits) {
  const auto options = serial_options_from_uri(parse_source_uri("serial:///dev/ttyS0?rate=10"));
  EXPECT_EQ(options.live.reconnect.stall.count(), 1000);          // 10 periods
  EXPECT_EQ(options.live.reconnect.stall_reopen.count(), 10000);  // 10 stalls
}

TEST(SerialOptions, BadValuesNameTheKeyAndWhatIsAllowed) {
  EXPECT_EQ(error_of("serial:///dev/ttyUSB0?baud=1000000"),
            "invalid value '1000000' for option 'baud': expected one of the KVH 1750 rates 9600, "
            "19200, 38400, 57600, 115200, 230400, 460800, 921600");
  EXPECT_EQ(error_of("serial:///dev/ttyUSB0?baud=115200"),
            "baud 115200 cannot carry Format A at 1000 Hz (36 bytes x 10 bits x 1000 Hz = 360000 "
            "baud); choose a higher baud or a lower rate");
  EXPECT_EQ(error_of("serial:///dev/ttyUSB0?setup=1&rate=200"),
            "invalid value '200' for option 'rate' with setup=1: =DR accepts 1, 5, 10, 25, 50, "
            "100, 250, 500, 750, 1000 Hz");
  EXPECT_EQ(error_of("serial:///dev/ttyUSB0?setup=yes please"),
            "invalid value 'yes please' for option 'setup': expected 0 or 1");
  EXPECT_EQ(error_of("serial:///dev/ttyUSB0?overtemp=300"),
            "invalid value '300' for option 'overtemp': expected a number in [-40, 150] degC");
  EXPECT_EQ(error_of("serial://"),
            "serial:// source needs a device path, e.g. "
            "serial:///dev/ttyUSB0");
  EXPECT_EQ(error_of("serial:///dev/ttyUSB0?parity=even"),
            "unknown option 'parity' for serial:// sources; allowed options: baud, rate, rotfmt, "
            "rotunits, tempunits, setup, bit, reply_ms, clock, overtemp, stall_ms, reopen_ms, "
            "backoff_min_ms, backoff_max_ms");
}

TEST(SerialOptions, ALowerRateFitsASlowerBaud) {
  const auto options =
      serial_options_from_uri(parse_source_uri("serial:///dev/ttyUSB0?baud=115200&rate=250"));
  EXPECT_EQ(options.baud, 115200u);
}

}  // namespace
}  // namespace gyrocompass::hal
