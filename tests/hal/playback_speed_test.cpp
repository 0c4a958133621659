#include "gyrocompass/hal/playback_speed.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <string>

#include "gyrocompass/hal/pacer.hpp"
#include "gyrocompass/hal/source_error.hpp"

namespace gyrocompass::hal {
namespace {

using std::chrono::milliseconds;
using Clock = Pacer::Clock;

TEST(PlaybackSpeed, KeywordsAndFactors) {
  EXPECT_EQ(parse_playback_speed("max"), PlaybackSpeed::max());
  EXPECT_EQ(parse_playback_speed("MAX"), PlaybackSpeed::max());
  EXPECT_EQ(parse_playback_speed("realtime"), PlaybackSpeed::realtime());
  EXPECT_EQ(parse_playback_speed("0.5"), (PlaybackSpeed{true, 0.5}));
  EXPECT_EQ(parse_playback_speed("10"), (PlaybackSpeed{true, 10.0}));
  EXPECT_EQ(parse_playback_speed("1e2"), (PlaybackSpeed{true, 100.0}));
  EXPECT_EQ(parse_playback_speed("+2"), (PlaybackSpeed{true, 2.0}));
  EXPECT_EQ(to_string(PlaybackSpeed::max()), "max");
  EXPECT_EQ(to_string(PlaybackSpeed::realtime()), "realtime");
  EXPECT_EQ(to_string(PlaybackSpeed{true, 0.5}), "0.5");
}

TEST(PlaybackSpeed, InvalidValuesNameTheValueAndTheAllowedForms) {
  for (const char* bad : {"", "0", "-1", "fast", "2x", "nan", "inf", "1e7", "+-1", " 1"}) {
    try {
      (void)parse_playback_speed(bad);
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const SourceError& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find(std::string("'") + bad + "'"), std::string::npos) << message;
      EXPECT_NE(message.find("'speed'"), std::string::npos) << message;
      EXPECT_NE(message.find("max, realtime, or a speed-up factor"), std::string::npos) << message;
    }
  }
}

TEST(Pacer, MaxIsAlwaysDueNow) {
  Pacer pacer(PlaybackSpeed::max());
  const auto now = Clock::now();
  EXPECT_EQ(pacer.due(0, now), now);
  EXPECT_EQ(pacer.due(5'000'000'000, now), now);
}

TEST(Pacer, MapsDeviceTimeToWallTimeFromTheFirstSample) {
  // GIVEN real time, first sample at t = 5 s WHEN asked at wall time w0
  Pacer pacer(PlaybackSpeed::realtime());
  const auto w0 = Clock::now();
  EXPECT_EQ(pacer.due(5'000'000'000, w0), w0);
  // THEN t = 6.5 s is due 1.5 s after w0, whenever asked
  EXPECT_EQ(pacer.due(6'500'000'000, w0 + milliseconds(3)), w0 + milliseconds(1500));
}

TEST(Pacer, FactorScalesWallTime) {
  Pacer fast(PlaybackSpeed{true, 10.0});
  Pacer slow(PlaybackSpeed{true, 0.5});
  const auto w0 = Clock::now();
  (void)fast.due(0, w0);
  (void)slow.due(0, w0);
  EXPECT_EQ(fast.due(1'000'000'000, w0), w0 + milliseconds(100));
  EXPECT_EQ(slow.due(1'000'000'000, w0), w0 + milliseconds(2000));
}

TEST(Pacer, ResetReanchors) {
  Pacer pacer(PlaybackSpeed::realtime());
  const auto w0 = Clock::now();
  (void)pacer.due(0, w0);
  pacer.reset();
  const auto w1 = w0 + milliseconds(50);
  EXPECT_EQ(pacer.due(9'000'000'000, w1), w1);
}

TEST(Pacer, DeadlineNeverOverflows) {
  const auto now = Clock::now();
  EXPECT_GT(Pacer::deadline_after(milliseconds::max()), now + std::chrono::hours(24 * 300));
  const auto negative = Pacer::deadline_after(milliseconds(-5));
  EXPECT_LE(negative, Clock::now());
  EXPECT_GE(Pacer::deadline_after(milliseconds(100)), now + milliseconds(100));
}

TEST(Pacer, WaitSleepsUntilDueOrStopsAtTheDeadline) {
  Pacer pacer(PlaybackSpeed::realtime());
  const auto start = Clock::now();
  ASSERT_TRUE(pacer.wait(0, start));  // anchors; due at once
  // WHEN the next sample is 60 ms later but the deadline is 10 ms away THEN false after ~10 ms
  EXPECT_FALSE(pacer.wait(60'000'000, Clock::now() + milliseconds(10)));
  EXPECT_GE(Clock::now() - start, milliseconds(10));
  // WHEN the deadline is generous THEN true, not before 60 ms
  EXPECT_TRUE(pacer.wait(60'000'000, Clock::now() + milliseconds(1000)));
  EXPECT_GE(Clock::now() - start, milliseconds(60));
}

}  // namespace
}  // namespace gyrocompass::hal
