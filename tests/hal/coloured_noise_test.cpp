// The simulator's coloured noise against the processes' own definitions: the variance of a rate
// random walk grows as K^2 t, a Gauss-Markov bias keeps its steady-state variance and
// decorrelates as exp(-lag / tau); the bias is read back from the increments minus the exact
// integrals (white noise off), over many independent seeds and axes.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "gyrocompass/hal/sim/increment_generator.hpp"
#include "gyrocompass/hal/source_error.hpp"
#include "gyrocompass/hal/standard_gravity.hpp"

namespace gyrocompass::hal::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kRadSPerDegH = kDeg / 3600.0;

ImuErrorModel coloured_only(std::uint64_t seed) {
  ImuErrorModel e;
  e.arw_deg_sqrt_h = 0.0;
  e.accel_noise_mg_sqrt_hz = 0.0;
  e.seed = seed;
  return e;
}

// Bias of one increment [rad/s] or [m/s^2]: (increment - exact integral) / dt.
Eigen::Vector3d gyro_bias(IncrementGenerator& gen, const ImuIncrement& inc, std::uint64_t k) {
  return (inc.dtheta_rad - gen.exact(k).dtheta_rad) * gen.rate_hz();
}

TEST(ColouredNoise, RateRandomWalkVarianceGrowsAsKSquaredTimesTime) {
  constexpr double kRrwDegHSqrtH = 2.0;
  constexpr double kRate_hz = 100.0;
  constexpr double kT_s = 600.0;
  const double K_rad_s_sqrt_s = kRrwDegHSqrtH * kRadSPerDegH / 60.0;
  double sum_sq = 0.0;
  int n = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    ImuErrorModel e = coloured_only(seed);
    e.gyro_rrw_deg_h_sqrt_h = kRrwDegHSqrtH;
    IncrementGenerator gen(Trajectory{}, 49.0, 0.0, kRate_hz, e);
    const auto samples = static_cast<std::uint64_t>(kT_s * kRate_hz);
    Eigen::Vector3d first = Eigen::Vector3d::Zero();
    Eigen::Vector3d last = Eigen::Vector3d::Zero();
    for (std::uint64_t k = 0; k < samples; ++k) {
      const ImuIncrement inc = gen.next();
      if (k == 0) first = gyro_bias(gen, inc, k);
      if (k + 1 == samples) last = gyro_bias(gen, inc, k);
    }
    EXPECT_EQ(first.norm(), 0.0) << "the walk starts at zero";
    sum_sq += last.squaredNorm();
    n += 3;
  }
  // 60 independent chi-square(1) draws: the ratio's standard error is sqrt(2/60) = 0.18.
  const double ratio = sum_sq / n / (K_rad_s_sqrt_s * K_rad_s_sqrt_s * kT_s);
  EXPECT_GT(ratio, 0.5);
  EXPECT_LT(ratio, 1.6);
}

TEST(ColouredNoise, GaussMarkovBiasKeepsItsVarianceAndDecorrelatesOverItsTime) {
  constexpr double kSigmaDegH = 0.5;
  constexpr double kSigmaMg = 0.3;
  constexpr double kTau_s = 5.0;
  constexpr double kRate_hz = 50.0;
  const auto lag = static_cast<std::uint64_t>(kTau_s * kRate_hz);
  double gyro_sq = 0.0;
  double accel_sq = 0.0;
  double gyro_lag = 0.0;
  int n = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    ImuErrorModel e = coloured_only(seed);
    e.gyro_bias_instability_deg_h = kSigmaDegH;
    e.accel_bias_instability_mg = kSigmaMg;
    e.bias_correlation_time_s = kTau_s;
    IncrementGenerator gen(Trajectory{}, 49.0, 0.0, kRate_hz, e);
    // 400 s = 80 correlation times per seed, sampled every tau against the one tau later.
    Eigen::Vector3d previous = Eigen::Vector3d::Zero();
    const std::uint64_t samples = 80 * lag;
    for (std::uint64_t k = 0; k < samples; ++k) {
      const ImuIncrement inc = gen.next();
      if (k % lag != 0) continue;
      const Eigen::Vector3d b = gyro_bias(gen, inc, k);
      const Eigen::Vector3d f = (inc.dv_m_s - gen.exact(k).dv_m_s) * kRate_hz;
      gyro_sq += b.squaredNorm();
      accel_sq += f.squaredNorm();
      if (k > 0) gyro_lag += b.dot(previous);
      previous = b;
      n += 3;
    }
  }
  const double gyro_var = kSigmaDegH * kRadSPerDegH * kSigmaDegH * kRadSPerDegH;
  const double accel_sigma = kSigmaMg * 1e-3 * kStandardGravity_m_s2;
  // 2400 samples, about 2400 / 2 independent ones (lag-one correlation e^-1): +/-6 % is 1 SE.
  EXPECT_NEAR(gyro_sq / n / gyro_var, 1.0, 0.25);
  EXPECT_NEAR(accel_sq / n / (accel_sigma * accel_sigma), 1.0, 0.25);
  EXPECT_NEAR(gyro_lag / (n - 30) / gyro_var, std::exp(-1.0), 0.12);
}

TEST(ColouredNoise, WithoutItTheDataAreThoseOfTheWhiteModel) {
  // The coloured draws come after the white ones and only when configured: a model with them
  // switched off (correlation time changed) gives the same increments bit for bit.
  Trajectory t;
  t.roll = {2.0, 7.0, 0.0};
  ImuErrorModel white;
  ImuErrorModel off = white;
  off.bias_correlation_time_s = 50.0;
  IncrementGenerator a(t, 49.0, 0.0, 200.0, white);
  IncrementGenerator b(t, 49.0, 0.0, 200.0, off);
  for (int k = 0; k < 1000; ++k) {
    const ImuIncrement x = a.next();
    const ImuIncrement y = b.next();
    ASSERT_EQ(x.dtheta_rad, y.dtheta_rad) << k;
    ASSERT_EQ(x.dv_m_s, y.dv_m_s) << k;
  }
}

TEST(ColouredNoise, InvalidLevelsNameTheFieldAndRange) {
  ImuErrorModel e;
  e.gyro_rrw_deg_h_sqrt_h = -1.0;
  try {
    IncrementGenerator gen(Trajectory{}, 49.0, 0.0, 100.0, e);
    FAIL() << "expected SourceError";
  } catch (const SourceError& error) {
    EXPECT_NE(std::string(error.what()).find("gyro_rrw_deg_h_sqrt_h = -1: expected [0, 100]"),
              std::string::npos)
        << error.what();
  }
  e = ImuErrorModel{};
  e.bias_correlation_time_s = 0.5;
  EXPECT_THROW(IncrementGenerator(Trajectory{}, 49.0, 0.0, 100.0, e), SourceError);
}

}  // namespace
}  // namespace gyrocompass::hal::sim
