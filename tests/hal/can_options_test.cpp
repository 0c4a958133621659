// can:// URI options: mapping, identifiers, CAN FD, decoder settings, live options.
#include <gtest/gtest.h>

#include <string>

#include "gyrocompass/hal/can_source.hpp"
#include "gyrocompass/hal/source_error.hpp"

namespace gyrocompass::hal {
namespace {

std::string error_of(const std::string& uri) {
  try {
    (void)can_options_from_uri(parse_source_uri(uri));
  } catch (const SourceError& e) {
    return e.what();
  }
  return "no error";
}

TEST(CanOptions, DefaultsAreFdMappingAt1000Hz) {
  const auto options = can_options_from_uri(parse_source_uri("can://can0"));
  EXPECT_EQ(options.channel.interface, "can0");
  EXPECT_EQ(options.channel.mapping.mapping, CanMapping::kFd);
  EXPECT_EQ(options.channel.mapping.id, kCanDefaultFdId);
  EXPECT_TRUE(options.channel.fd);
  EXPECT_FALSE(options.channel.mapping.extended);
  EXPECT_EQ(options.decoder.rate_hz, 1000.0);
  EXPECT_EQ(options.decoder.rotation, RotationFormat::kDelta);
  EXPECT_TRUE(options.live.stream.measure_rate);
  EXPECT_EQ(options.live.reconnect.stall.count(), 200);
  EXPECT_EQ(options.live.reconnect.stall_reopen.count(), 2000);
  EXPECT_EQ(options.live.reconnect.backoff_min.count(), 100);
  EXPECT_EQ(options.live.reconnect.backoff_max.count(), 5000);
}

TEST(CanOptions, SequenceAndFloatMappings) {
  auto seq = can_options_from_uri(parse_source_uri("can://can1?mapping=seq&id=0x1F0&rate=500"));
  EXPECT_EQ(seq.channel.mapping.mapping, CanMapping::kSequence);
  EXPECT_EQ(seq.channel.mapping.id, 0x1F0u);
  EXPECT_FALSE(seq.channel.fd);
  EXPECT_EQ(seq.decoder.rate_hz, 500.0);
  auto seq_default = can_options_from_uri(parse_source_uri("can://can1?mapping=seq"));
  EXPECT_EQ(seq_default.channel.mapping.id, kCanDefaultSequenceId);

  auto fl = can_options_from_uri(
      parse_source_uri("can://vcan0?mapping=float&ids=0x18FF0001,0x18FF0002,0x18FF0003,"
                       "0x18FF0004&ext=1&endian=big&fd=1"));
  EXPECT_EQ(fl.channel.mapping.mapping, CanMapping::kFloat);
  EXPECT_TRUE(fl.channel.mapping.extended);
  EXPECT_EQ(fl.channel.mapping.float_ids[3], 0x18FF0004u);
  EXPECT_EQ(fl.channel.mapping.byte_order, CanByteOrder::kBig);
  EXPECT_TRUE(fl.channel.fd);
  EXPECT_EQ(fl.decoder.rotation, RotationFormat::kRate);
  EXPECT_EQ(fl.decoder.temperature_units, TemperatureUnits::kCentiCelsius);
}

TEST(CanOptions, BadValuesNameTheKeyAndWhatIsAllowed) {
  EXPECT_EQ(error_of("can://can0?id=0x800"),
            "invalid value '0x800' for option 'id': expected a CAN identifier (decimal or 0x-hex) "
            "in [0, 0x7FF] (11-bit; ext=1 for 29-bit)");
  EXPECT_EQ(error_of("can://can0?mapping=j1939"),
            "invalid value 'j1939' for option 'mapping': expected fd (Format A in one CAN FD "
            "frame), seq (Format A in 6 classic frames) or float (float32 dialect in 4 classic "
            "frames)");
  EXPECT_EQ(error_of("can://can0?mapping=float&ids=1,2,3"),
            "invalid value '1,2,3' for option 'ids': expected four comma-separated CAN "
            "identifiers (gyro XY, gyro Z + status, accel XY, accel Z + temperature)");
  EXPECT_EQ(error_of("can://can0?mapping=float&ids=1,2,3,3"),
            "invalid value '1,2,3,3' for option 'ids': the four identifiers must differ");
  EXPECT_EQ(error_of("can://can0?fd=0"),
            "mapping=fd needs CAN FD frames; remove fd=0 or choose mapping=seq|float");
  EXPECT_EQ(error_of("can://can0?mapping=float&rotfmt=rate"),
            "option 'rotfmt' does not apply to mapping=float (the dialect carries rad/s and "
            "0.01 degC)");
  EXPECT_EQ(error_of("can://can0?endian=big"), "option 'endian' applies to mapping=float only");
  EXPECT_EQ(error_of("can://can0?mapping=float&id=5"),
            "option 'id' does not apply to mapping=float; set its four identifiers with "
            "ids=<gyro XY>,<gyro Z>,<accel XY>,<accel Z>");
  EXPECT_EQ(error_of("can://?mapping=seq"),
            "can:// source needs an interface name of 1 to 15 characters without '/', e.g. "
            "can://can0; got ''");
  EXPECT_EQ(error_of("can://can0?speed=max"),
            "unknown option 'speed' for can:// sources; allowed options: mapping, id, ids, ext, "
            "endian, fd, rate, rotfmt, rotunits, tempunits, clock, overtemp, stall_ms, reopen_ms, "
            "backoff_min_ms, backoff_max_ms");
  EXPECT_EQ(error_of("can://can0?clock=gps"),
            "invalid value 'gps' for option 'clock': expected measured (rate from arrival "
            "times) or nominal (the declared rate)");
  EXPECT_EQ(error_of("can://can0?backoff_min_ms=500&backoff_max_ms=100"),
            "invalid value '100' for option 'backoff_max_ms': expected a number in [500, 600000] "
            "ms (>= backoff_min_ms)");
  EXPECT_EQ(error_of("can://can0?stall_ms=1.5"),
            "invalid value '1.5' for option 'stall_ms': expected a whole number of milliseconds "
            "in [0, 600000] ms");
}

TEST(CanOptions, OpeningAMissingInterfaceNamesIt) {
  try {
    (void)open_can_source(can_options_from_uri(parse_source_uri("can://nosuchcan9")));
    FAIL() << "no error";
  } catch (const SourceError& e) {
    const std::string text = e.what();
    EXPECT_EQ(text.rfind("cannot open CAN interface 'nosuchcan9': ", 0), 0u) << text;
  }
}

}  // namespace
}  // namespace gyrocompass::hal
