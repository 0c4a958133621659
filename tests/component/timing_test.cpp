// Time stamps and device-time pacing.

#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <thread>
#include <vector>

#include "gyrocompass/component/idl_time.hpp"
#include "gyrocompass/runtime/device_time_pacer.hpp"
#include "gyrocompass/runtime/rate_meter.hpp"
#include "gyrocompass/runtime/stamp_clock.hpp"

namespace gyrocompass::component {
namespace {

using runtime::DeviceTimePacer;
using runtime::RateMeter;
using runtime::StampClock;
using runtime::wall_clock_ns;

constexpr std::int64_t kMs = 1'000'000;
constexpr std::int64_t kS = 1'000'000'000;

TEST(IdlTime, SplitsIntoSecondsAndNanoseconds) {
  const gyrocompass_Time t = to_idl_time(1'700'000'000 * kS + 123'456'789);
  EXPECT_EQ(t.sec, 1'700'000'000);
  EXPECT_EQ(t.nanosec, 123'456'789U);
  EXPECT_EQ(from_idl_time(t), 1'700'000'000 * kS + 123'456'789);
}

TEST(IdlTime, NegativeTimesFloor) {
  const gyrocompass_Time t = to_idl_time(-1);
  EXPECT_EQ(t.sec, -1);
  EXPECT_EQ(t.nanosec, 999'999'999U);
  EXPECT_EQ(from_idl_time(t), -1);
}

TEST(StampClock, MapsDeviceTimeOntoTheHostTimeOfTheFirstSample) {
  StampClock clock;
  EXPECT_FALSE(clock.anchored());
  const std::int64_t host_first_ns = 1'700'000'000 * kS;
  clock.anchor(0, host_first_ns);
  EXPECT_TRUE(clock.anchored());
  EXPECT_EQ(clock.host_ns(0), host_first_ns);
  EXPECT_EQ(clock.host_ns(30 * kS), host_first_ns + 30 * kS);
  // A stream whose first sample is not at t = 0 maps the same way.
  StampClock late;
  late.anchor(5 * kS, host_first_ns);
  EXPECT_EQ(late.host_ns(6 * kS), host_first_ns + kS);
}

TEST(StampClock, WallClockIsPlausible) {
  EXPECT_GT(wall_clock_ns(), 1'600'000'000 * kS);  // after 2020
}

std::vector<std::int64_t> due_times(double rate_hz, const std::vector<std::int64_t>& samples_ns) {
  DeviceTimePacer pacer(rate_hz);
  std::vector<std::int64_t> due;
  for (std::int64_t t : samples_ns) {
    if (pacer.due(t)) due.push_back(t);
  }
  return due;
}

TEST(DeviceTimePacer, TenHertzFromOneKilohertzIsEveryHundredthSample) {
  std::vector<std::int64_t> samples;
  for (std::int64_t i = 0; i < 3000; ++i) samples.push_back(i * kMs);
  const auto due = due_times(10.0, samples);
  ASSERT_EQ(due.size(), 30U);
  for (std::size_t i = 0; i < due.size(); ++i) {
    EXPECT_EQ(due[i], static_cast<std::int64_t>(i) * 100 * kMs);
  }
}

TEST(DeviceTimePacer, FirstSampleIsDueAndGridStaysOnMultiplesOfThePeriod) {
  const auto due = due_times(10.0, {37 * kMs, 50 * kMs, 99 * kMs, 100 * kMs, 150 * kMs, 201 * kMs});
  EXPECT_EQ(due, (std::vector<std::int64_t>{37 * kMs, 100 * kMs, 201 * kMs}));
}

TEST(DeviceTimePacer, AGapSkipsMissedInstantsInsteadOfBursting) {
  const auto due = due_times(10.0, {0, 100 * kMs, 5 * kS, 5 * kS + kMs, 5 * kS + 100 * kMs});
  EXPECT_EQ(due, (std::vector<std::int64_t>{0, 100 * kMs, 5 * kS, 5 * kS + 100 * kMs}));
}

TEST(DeviceTimePacer, SameSamplesSameDecisionsWhateverTheWallClock) {
  std::vector<std::int64_t> samples;
  for (std::int64_t i = 0; i < 5000; i += 3) samples.push_back(i * kMs);
  // Samples every 3 ms from 0 to 4998 ms at 1 Hz: the first sample, then the first sample at or
  // after each whole second (1002, 2001, 3000, 4002 ms), worked out by hand.
  const std::vector<std::int64_t> expected{0, 1002 * kMs, 2001 * kMs, 3000 * kMs, 4002 * kMs};
  EXPECT_EQ(due_times(1.0, samples), expected);
  // and a second pacer, started later on the wall clock, decides the same
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_EQ(due_times(1.0, samples), expected);
}

TEST(RateMeter, SamplesPerHostSecondBetweenCalls) {
  RateMeter meter;
  EXPECT_DOUBLE_EQ(meter.update(0, 10 * kS), 0.0);
  EXPECT_DOUBLE_EQ(meter.update(1000, 11 * kS), 1000.0);
  EXPECT_DOUBLE_EQ(meter.update(1962, 12 * kS), 962.0);
  EXPECT_DOUBLE_EQ(meter.update(1962, 12 * kS), 0.0);  // no time passed
}

}  // namespace
}  // namespace gyrocompass::component
