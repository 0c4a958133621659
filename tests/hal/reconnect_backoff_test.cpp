#include "gyrocompass/hal/reconnect_backoff.hpp"

#include <gtest/gtest.h>

namespace gyrocompass::hal {
namespace {

using std::chrono::milliseconds;

TEST(ReconnectBackoff, DoublesUpToTheCapThenResets) {
  ReconnectBackoff backoff(milliseconds(100), milliseconds(5000));
  const long expected[] = {100, 200, 400, 800, 1600, 3200, 5000, 5000};
  for (const long ms : expected) EXPECT_EQ(backoff.next().count(), ms);
  backoff.reset();
  EXPECT_EQ(backoff.next().count(), 100);
}

TEST(ReconnectBackoff, RangesAreClamped) {
  ReconnectBackoff backoff(milliseconds(0), milliseconds(-5));
  EXPECT_EQ(backoff.min().count(), 1);
  EXPECT_EQ(backoff.max().count(), 1);
  EXPECT_EQ(backoff.next().count(), 1);
  EXPECT_EQ(backoff.next().count(), 1);
}

}  // namespace
}  // namespace gyrocompass::hal
