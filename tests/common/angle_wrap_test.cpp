#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "gyrocompass/common/units.hpp"

namespace gyrocompass::common {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(AngleWrap, EdgesLandInsideTheHalfOpenRanges) {
  EXPECT_EQ(wrap_two_pi(-1e-17), 0.0);  // -tiny + 2 pi rounds to 2 pi, outside [0, 2 pi)
  EXPECT_EQ(wrap_two_pi(2.0 * kPi), 0.0);
  EXPECT_DOUBLE_EQ(wrap_two_pi(-kPi / 2.0), 1.5 * kPi);
  EXPECT_DOUBLE_EQ(wrap_pi(-kPi), kPi);  // (-pi, pi]
  EXPECT_DOUBLE_EQ(wrap_pi(3.0 * kPi), kPi);
  EXPECT_DOUBLE_EQ(wrap_pi(1.5 * kPi), -0.5 * kPi);
  EXPECT_EQ(wrap_180_deg(-180.0), 180.0);  // (-180, 180]
  EXPECT_EQ(wrap_180_deg(540.0), 180.0);
  EXPECT_EQ(wrap_180_deg(190.0), -170.0);
  EXPECT_EQ(heading_rad_to_deg(-1e-17), 0.0);
}

TEST(AngleWrap, AWrappedAngleDiffersByWholeTurnsAndIsInRange) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> angle(-100.0, 100.0);
  for (int i = 0; i < 10000; ++i) {
    const double a = angle(rng);
    const double two_pi = wrap_two_pi(a);
    const double pi = wrap_pi(a);
    const double deg = wrap_180_deg(a * 57.0);
    EXPECT_GE(two_pi, 0.0);
    EXPECT_LT(two_pi, 2.0 * kPi);
    EXPECT_GT(pi, -kPi);
    EXPECT_LE(pi, kPi);
    EXPECT_GT(deg, -180.0);
    EXPECT_LE(deg, 180.0);
    // The same direction: sine and cosine agree.
    EXPECT_NEAR(std::sin(two_pi), std::sin(a), 1e-12);
    EXPECT_NEAR(std::cos(two_pi), std::cos(a), 1e-12);
    EXPECT_NEAR(std::sin(pi), std::sin(a), 1e-12);
    EXPECT_NEAR(std::cos(pi), std::cos(a), 1e-12);
    EXPECT_NEAR(std::remainder(deg - a * 57.0, 360.0), 0.0, 1e-9);
  }
}

}  // namespace
}  // namespace gyrocompass::common
