// The serial backend on a pseudo-terminal: termios, poll, low latency, the stream.
#include <gtest/gtest.h>

#include <string>

#include "fake_kvh_device.hpp"
#include "frame_builder.hpp"
#include "gyrocompass/hal/serial_port.hpp"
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

// A pty to open the port on: a fake device behind a symlink that sends one frame.
struct OneFrameTty {
  static test::FakeKvhDevice::Options one_frame() {
    test::FakeKvhDevice::Options options;
    options.frame_limit = 1;
    return options;
  }
  [[nodiscard]] std::string path() const { return (dir / "tty").string(); }

  test::TempDir dir;
  test::FakeKvhDevice device{dir / "tty", one_frame()};
};

TEST(SerialChannel, A1kHzStreamArrivesThroughAPty) {
  // GIVEN a fake KVH 1750 streaming at 1 kHz on a pty behind a symlink
  test::TempDir dir;
  test::FakeKvhDevice device(dir / "ttyKVH", {});
  auto source = open_serial("serial://" + (dir / "ttyKVH").string());
  // WHEN read for 400 samples
  const auto log = test::read_samples(*source, 400, milliseconds(5000));
  // THEN consecutive frames arrive (the first ones may fall before the port opened)
  ASSERT_EQ(log.samples.size(), 400u);
  for (std::size_t i = 1; i < log.samples.size(); ++i) {
    ASSERT_EQ(log.samples[i].sequence, (log.samples[i - 1].sequence + 1) % 128);
    ASSERT_EQ(log.samples[i].t_ns > log.samples[i - 1].t_ns, true);
  }
  const auto& first = log.samples.front();
  const auto expected = test::make_frame(first.sequence);
  EXPECT_NEAR(first.gyro_rad_s[0], static_cast<double>(expected.gyro[0]) * 1000.0, 1e-9);
  EXPECT_NEAR(first.accel_m_s2[2], -9.80665, 1e-9);
  EXPECT_EQ(first.temperature_c, 40.0);
  const auto health = source->health();
  EXPECT_EQ(health.frames_ok, 400u);
  EXPECT_EQ(health.crc_errors, 0u);
  EXPECT_EQ(health.sequence_gaps, 0u);
  EXPECT_EQ(health.device_state, DeviceState::kConnected);
  EXPECT_EQ(health.io_errors, 0u);
  EXPECT_EQ(health.temperature_c, 40.0);
  // AND the description says what the port is and that a pty has no low-latency mode
  EXPECT_EQ(source->describe(), "serial '" + (dir / "ttyKVH").string() +
                                    "' 921600 baud 8N1, low latency unsupported (Inappropriate "
                                    "ioctl for device), reconnecting (backoff 100..5000 ms) @ "
                                    "1000 Hz, delta, speed max");
}

TEST(SerialPort, OpenFailuresNameThePortAndTheReason) {
  test::TempDir dir;
  try {
    SerialPort port((dir / "no-such-tty").string(), kDefaultBaud);
    FAIL();
  } catch (const SourceError& e) {
    EXPECT_EQ(std::string(e.what()), "cannot open serial port '" + (dir / "no-such-tty").string() +
                                         "': No such file or directory");
  }
  test::write_text(dir / "plain-file", "not a tty");
  try {
    SerialPort port((dir / "plain-file").string(), kDefaultBaud);
    FAIL();
  } catch (const SourceError& e) {
    EXPECT_EQ(std::string(e.what()), "cannot open serial port '" + (dir / "plain-file").string() +
                                         "': not a terminal device");
  }
}

TEST(SerialPort, BaudRatesTermiosCannotSetAreRejected) {
  try {
    SerialPort port("/dev/null", 1234);
    FAIL();
  } catch (const SourceError& e) {
    EXPECT_STREQ(e.what(),
                 "baud rate 1234 for serial port '/dev/null' is not one termios can set; allowed: "
                 "50, 75, 110, 134, 150, 200, 300, 600, 1200, 1800, 2400, 4800, 9600, 19200, "
                 "38400, 57600, 115200, 230400, 460800, 500000, 576000, 921600, 1000000, "
                 "1152000, 1500000, 2000000, 2500000, 3000000, 3500000, 4000000");
  }
}

TEST(SerialPort, OpensRatesOutsideTheKvhListForOtherDevices) {
  // 4800 baud (NMEA 0183) is no KVH 1750 rate; the port itself takes any termios rate.
  const OneFrameTty tty;
  SerialPort port(tty.path(), 4800);
  EXPECT_EQ(port.baud(), 4800u);
  EXPECT_EQ(port.describe(), "serial '" + tty.path() +
                                 "' 4800 baud 8N1, low latency unsupported (Inappropriate ioctl "
                                 "for device)");
}

TEST(SerialSource, BaudRatesOutsideTheDeviceListAreRejected) {
  // The KVH 1750's list is checked where the KVH source opens its port, before the open.
  for (const std::uint32_t baud : {4800u, 1000000u}) {
    SerialSourceOptions options;
    options.path = "/dev/null";
    options.baud = baud;
    try {
      (void)open_serial_source(options);
      FAIL() << baud;
    } catch (const SourceError& e) {
      EXPECT_EQ(std::string(e.what()),
                "baud rate " + std::to_string(baud) +
                    " for serial port '/dev/null' is not one the KVH 1750 supports; allowed: "
                    "9600, 19200, 38400, 57600, 115200, 230400, 460800, 921600");
    }
  }
}

TEST(SerialPort, EveryDeviceBaudRateConfigures) {
  const OneFrameTty tty;
  for (const auto baud : kKvhBaudRates) {
    SerialPort port(tty.path(), baud);
    EXPECT_EQ(port.baud(), baud);
    EXPECT_FALSE(port.low_latency());
    EXPECT_EQ(port.low_latency_text(), "low latency unsupported (Inappropriate ioctl for device)");
  }
}

}  // namespace
}  // namespace gyrocompass::hal
