// The reader-side stale-sample guard (stale_filter.hpp): ages are computed by hand from the
// stamps given, the filter's verdicts and counters are checked against them.

#include "gyrocompass/runtime/stale_filter.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>

namespace gyrocompass::runtime {
namespace {

using namespace std::chrono_literals;

constexpr std::int64_t kNowNs = 1'797'000'000'000'000'000;  // a wall-clock instant, ns

std::int64_t ms(std::int64_t v) { return v * 1'000'000; }

TEST(StaleFilter, GivenAgesAroundTheLimitThenOnlyOlderOnesAreDropped) {
  StaleFilter filter(500ms);
  EXPECT_TRUE(filter.accept(kNowNs - ms(1), kNowNs));      // 1 ms old
  EXPECT_TRUE(filter.accept(kNowNs - ms(500), kNowNs));    // exactly the limit: still fresh
  EXPECT_FALSE(filter.accept(kNowNs - ms(501), kNowNs));   // 1 ms too old
  EXPECT_FALSE(filter.accept(kNowNs - ms(2050), kNowNs));  // what Cyclone delivered in the probe
  EXPECT_EQ(filter.accepted(), 2U);
  EXPECT_EQ(filter.dropped(), 2U);
  EXPECT_EQ(filter.oldest_dropped_age_ns(), ms(2050));
  EXPECT_EQ(filter.from_future(), 0U);
}

TEST(StaleFilter, GivenStampsAheadOfTheReaderClockThenAcceptedAndFarOnesCountedAsSkew) {
  StaleFilter filter(500ms);
  // 200 ms ahead: within what unsynchronised-by-a-little clocks give, not counted
  EXPECT_TRUE(filter.accept(kNowNs + ms(200), kNowNs));
  // 3 s ahead: cannot be judged, accepted, and reported as clock skew
  EXPECT_TRUE(filter.accept(kNowNs + ms(3000), kNowNs));
  EXPECT_EQ(filter.accepted(), 2U);
  EXPECT_EQ(filter.from_future(), 1U);
  EXPECT_EQ(filter.dropped(), 0U);
}

TEST(StaleFilter, GivenMaxAgeZeroThenOffAndEverythingAccepted) {
  StaleFilter filter(0ms);
  EXPECT_FALSE(filter.enabled());
  EXPECT_TRUE(filter.accept(kNowNs - ms(60'000), kNowNs));
  EXPECT_TRUE(filter.accept(kNowNs + ms(60'000), kNowNs));
  EXPECT_EQ(filter.accepted(), 2U);
  EXPECT_EQ(filter.dropped(), 0U);
  EXPECT_EQ(filter.from_future(), 0U);
}

}  // namespace
}  // namespace gyrocompass::runtime
