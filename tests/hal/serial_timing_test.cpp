// Device timing through a real pty in real time: a 962.4 Hz device declared as 1000 Hz.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "fake_kvh_device.hpp"
#include "frame_builder.hpp"
#include "gyrocompass/hal/serial_source.hpp"
#include "io_test_support.hpp"
#include "temp_dir.hpp"

namespace gyrocompass::hal {
namespace {

using std::chrono::milliseconds;

constexpr double kTrueRateHz = 962.4;
constexpr double kOmega_rad_s = 0.05;  // known rotation about z

TEST(SerialTiming, A962HzDeviceDeclaredAs1000IsMeasuredAndUsed) {
  // GIVEN a device whose clock runs at 962.4 Hz, sending delta angles of a 0.05 rad/s rotation
  test::TempDir dir;
  test::FakeKvhDevice::Options options;
  options.rate_hz = kTrueRateHz;
  options.frame_source = [](std::uint64_t n) {
    KvhFrame frame = test::make_frame(static_cast<std::uint8_t>(n % 128));
    frame.gyro = {0.0f, 0.0f, static_cast<float>(kOmega_rad_s / kTrueRateHz)};
    return frame;
  };
  test::FakeKvhDevice device(dir / "tty", options);
  // WHEN read for 3.5 s as serial://...?rate=1000 (the declared rate)
  auto source = open_serial_source(serial_options_from_uri(
      parse_source_uri("serial://" + (dir / "tty").string() + "?rate=1000")));
  const auto log =
      test::read_samples(*source, static_cast<std::size_t>(3.5 * kTrueRateHz), milliseconds(10000));
  ASSERT_FALSE(log.samples.empty());
  const auto health = source->health();
  std::printf(
      "measured %.4f Hz (true %.1f, declared 1000), rate out %.6f rad/s (true %.2f), "
      "arrival jitter %.3g s, outliers %llu\n",
      health.measured_rate_hz, kTrueRateHz, log.samples.back().gyro_rad_s[2], kOmega_rad_s,
      health.arrival_jitter_s, static_cast<unsigned long long>(health.timing_outliers));
  // THEN the measured rate is reported within 0.1 %
  EXPECT_NEAR(health.measured_rate_hz, kTrueRateHz, kTrueRateHz * 1e-3)
      << "jitter " << health.arrival_jitter_s << " s, outliers " << health.timing_outliers;
  EXPECT_NEAR(health.rate_used_hz, kTrueRateHz, kTrueRateHz * 1e-3);
  // AND delta -> rate uses it: the 0.05 rad/s come out within 0.1 % (nominal: +3.9 %)
  EXPECT_NEAR(log.samples.back().gyro_rad_s[2], kOmega_rad_s, kOmega_rad_s * 1e-3);
  // AND the last samples are spaced by the measured period, not by host arrival
  const auto& s = log.samples;
  const auto n = s.size();
  EXPECT_NEAR(static_cast<double>(s[n - 1].t_ns - s[n - 2].t_ns),
              static_cast<double>(s[n - 2].t_ns - s[n - 3].t_ns), 1.0);
  EXPECT_NEAR(static_cast<double>(s[n - 1].t_ns - s[n - 2].t_ns), 1e9 / kTrueRateHz,
              1e9 / kTrueRateHz * 1e-3);
  EXPECT_LT(health.arrival_jitter_s, 0.02);
}

}  // namespace
}  // namespace gyrocompass::hal
