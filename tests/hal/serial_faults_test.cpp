// Serial faults: unplug and replug, a device that stops sending, garbage on the line.
#include <gtest/gtest.h>

#include <string>
#include <thread>

#include "fake_kvh_device.hpp"
#include "gyrocompass/hal/serial_source.hpp"
#include "io_test_support.hpp"
#include "temp_dir.hpp"

namespace gyrocompass::hal {
namespace {

using std::chrono::milliseconds;

std::unique_ptr<ImuSource> open_serial(const std::string& uri) {
  return open_serial_source(serial_options_from_uri(parse_source_uri(uri)));
}

TEST(SerialFaults, UnplugAndReplugResumeWithoutARestart) {
  // GIVEN a 1 kHz device read through its symlink, fast backoff
  test::TempDir dir;
  test::FakeKvhDevice device(dir / "ttyUSB0", {});
  auto source = open_serial("serial://" + (dir / "ttyUSB0").string() +
                            "?backoff_min_ms=20&backoff_max_ms=160");
  ASSERT_EQ(test::read_samples(*source, 200, milliseconds(5000)).samples.size(), 200u);

  // WHEN the adapter is unplugged (pty closed, device node gone) for 400 ms
  device.unplug();
  const auto down = test::read_until(
      *source, [](const test::ReadLog&) { return false; }, milliseconds(400));
  // THEN the loss is an error, reads keep their timeout, no busy loop; only frames that had
  // arrived before the hang-up still come out
  EXPECT_GE(down.errors, 2);  // the hang-up, then failed reopen attempts
  EXPECT_LT(down.samples.size(), 50u);
  EXPECT_LT(down.longest_read, milliseconds(300));
  EXPECT_LT(down.errors + down.timeouts, 40);
  auto health = source->health();
  EXPECT_EQ(health.device_state, DeviceState::kReconnecting);
  EXPECT_EQ(health.disconnects, 1u);
  EXPECT_GE(health.reconnect_failures, 1u);
  EXPECT_NE(health.last_error.find("No such file or directory"), std::string::npos)
      << health.last_error;

  // WHEN it is plugged in again
  device.replug();
  const auto back = test::read_samples(*source, 200, milliseconds(5000));
  // THEN samples flow again from the same source object
  ASSERT_EQ(back.samples.size(), 200u);
  health = source->health();
  EXPECT_EQ(health.device_state, DeviceState::kConnected);
  EXPECT_EQ(health.reconnects, 1u);
  EXPECT_EQ(health.io_errors, health.disconnects + health.reconnect_failures);
}

TEST(SerialFaults, ADeviceThatStopsSendingIsStalledThenReopened) {
  test::TempDir dir;
  test::FakeKvhDevice::Options options;
  options.frame_limit = 100;
  test::FakeKvhDevice device(dir / "tty", options);
  auto source = open_serial("serial://" + (dir / "tty").string() +
                            "?stall_ms=100&reopen_ms=400&backoff_min_ms=10");
  ASSERT_GE(test::read_samples(*source, 50, milliseconds(5000)).samples.size(), 50u);
  // the device goes quiet: stalled after 100 ms
  (void)test::read_until(
      *source, [](const test::ReadLog&) { return false; }, milliseconds(250));
  auto health = source->health();
  EXPECT_EQ(health.device_state, DeviceState::kStalled);
  EXPECT_EQ(health.stalls, 1u);
  // after 400 ms the port is reopened (the device is still there)
  const auto log = test::read_until(
      *source, [&source](const test::ReadLog&) { return source->health().reconnects >= 1; },
      milliseconds(2000));
  EXPECT_EQ(log.errors, 1);
  health = source->health();
  EXPECT_EQ(health.disconnects, 1u);
  EXPECT_EQ(health.reconnects, 1u);
  EXPECT_NE(health.last_error.find("no data for"), std::string::npos) << health.last_error;
  // and when it talks again the samples come
  device.allow_frames(400);
  EXPECT_GE(test::read_samples(*source, 100, milliseconds(5000)).samples.size(), 100u);
}

TEST(SerialFaults, GarbageIsCountedAndSkipped) {
  // GIVEN 301 frames as fast as the pty takes them, every 10th corrupted (30 in all)
  test::TempDir dir;
  test::FakeKvhDevice::Options options;
  options.rate_hz = 0.0;
  options.corrupt_every = 10;
  options.hold = true;  // the port flushes its input at open: stream only once it is open
  test::FakeKvhDevice device(dir / "tty", options);
  auto source = open_serial("serial://" + (dir / "tty").string() + "?clock=nominal");
  device.allow_frames(301);
  const auto log = test::read_samples(*source, 271, milliseconds(5000));
  // THEN every good frame is decoded, every bad one counted
  EXPECT_EQ(log.samples.size(), 271u);
  ASSERT_TRUE(device.wait_for_frames(301, milliseconds(2000)));
  const auto health = source->health();
  EXPECT_EQ(device.corrupted_sent(), 30u);
  EXPECT_EQ(health.frames_ok, 271u);
  EXPECT_EQ(health.crc_errors, 30u);
  EXPECT_EQ(health.sequence_gaps, 30u);
  EXPECT_EQ(health.sequence_gap_events, 30u);
  EXPECT_EQ(health.resyncs, 30u);
}

}  // namespace
}  // namespace gyrocompass::hal
