// Device setup over the serial port: config mode, each command's echo checked, BIT, and the
// two invalid messages after a change dropped.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "fake_kvh_device.hpp"
#include "gyrocompass/hal/serial_source.hpp"
#include "gyrocompass/hal/source_error.hpp"
#include "io_test_support.hpp"
#include "temp_dir.hpp"

namespace gyrocompass::hal {
namespace {

using std::chrono::milliseconds;

std::unique_ptr<ImuSource> open_serial(const std::string& uri) {
  return open_serial_source(serial_options_from_uri(parse_source_uri(uri)));
}

std::string error_of(const std::string& uri) {
  try {
    (void)open_serial(uri);
  } catch (const SourceError& e) {
    return e.what();
  }
  return "no error";
}

TEST(SerialSetup, ConfiguresTheDeviceChecksEchoesAndDropsTheInvalidMessages) {
  // GIVEN a streaming device
  test::TempDir dir;
  test::FakeKvhDevice device(dir / "tty", {});
  // WHEN opened with setup and BIT
  auto source = open_serial("serial://" + (dir / "tty").string() +
                            "?setup=1&rate=1000&rotfmt=delta&rotunits=rad&tempunits=c&bit=1");
  // THEN the commands went out in order, each answered
  EXPECT_EQ(device.commands(),
            (std::vector<std::string>{"=CONFIG,1", "=DR,1000", "=ROTFMT,DELTA", "=ROTUNITS,RAD",
                                      "=TEMPUNITS,C", "?BIT", "=CONFIG,0"}));
  EXPECT_EQ(device.setting("DR"), "1000");
  EXPECT_EQ(device.setting("TEMPUNITS"), "C");
  // AND the 2 invalid messages after the change never reach a sample
  const auto log = test::read_samples(*source, 300, milliseconds(5000));
  ASSERT_EQ(log.samples.size(), 300u);
  EXPECT_EQ(device.invalid_sent(), 2u);
  for (const auto& sample : log.samples) ASSERT_EQ(sample.status, 0x77);
  // AND the BIT result is in health and in the description
  const auto health = source->health();
  EXPECT_TRUE(health.bit.queried);
  EXPECT_TRUE(health.bit.passed());
  EXPECT_NE(source->describe().find("device configured, BIT pass"), std::string::npos)
      << source->describe();
}

TEST(SerialSetup, BitAloneChangesNothingAndDropsNothing) {
  test::TempDir dir;
  test::FakeKvhDevice::Options options;
  options.bit_status = {0x7F, 0x7F, 0x7F, 0x3F, 0x7F, 0x7F};  // byte 3 bit 6 failed
  test::FakeKvhDevice device(dir / "tty", options);
  auto source = open_serial("serial://" + (dir / "tty").string() + "?bit=1");
  EXPECT_EQ(device.commands(), (std::vector<std::string>{"=CONFIG,1", "?BIT", "=CONFIG,0"}));
  const auto log = test::read_samples(*source, 50, milliseconds(5000));
  EXPECT_EQ(log.samples.size(), 50u);
  EXPECT_EQ(device.invalid_sent(), 0u);
  const auto health = source->health();
  EXPECT_TRUE(health.bit.queried);
  EXPECT_FALSE(health.bit.passed());
  EXPECT_EQ(health.bit.summary(), "fail: byte 3 bit 6");
}

TEST(SerialSetup, ARejectedCommandIsNamed) {
  test::TempDir dir;
  test::FakeKvhDevice::Options options;
  options.reject = {"=ROTUNITS,DEG"};
  test::FakeKvhDevice device(dir / "tty", options);
  const std::string path = (dir / "tty").string();
  EXPECT_EQ(error_of("serial://" + path + "?setup=1&rotunits=deg"),
            "the KVH device on serial '" + path +
                "' 921600 baud 8N1, low latency unsupported (Inappropriate ioctl for device) "
                "rejected '=ROTUNITS,DEG': it replied 'INVALID,ROTUNITS,DEG'");
}

TEST(SerialSetup, ASilentDeviceTimesOutNamingTheCommand) {
  test::TempDir dir;
  test::FakeKvhDevice::Options options;
  options.ignore = {"=DR,500"};
  test::FakeKvhDevice device(dir / "tty", options);
  const std::string path = (dir / "tty").string();
  EXPECT_EQ(error_of("serial://" + path + "?setup=1&rate=500&reply_ms=200"),
            "no reply to '=DR,500' from serial '" + path +
                "' 921600 baud 8N1, low latency unsupported (Inappropriate ioctl for device) "
                "within 200 ms (expected 'DR,500'; is a KVH 1750 connected, at this baud rate?)");
}

TEST(SerialSetup, NoDeviceBehindThePortTimesOutOnConfigMode) {
  test::TempDir dir;
  test::FakeKvhDevice::Options options;
  options.ignore = {"=CONFIG,1"};
  test::FakeKvhDevice device(dir / "tty", options);
  const std::string message =
      error_of("serial://" + (dir / "tty").string() + "?bit=1&reply_ms=150");
  EXPECT_EQ(message.rfind("no reply to '=CONFIG,1' from serial '", 0), 0u) << message;
}

}  // namespace
}  // namespace gyrocompass::hal
