// Allan deviation: white-noise theory ADEV(tau) = sigma / sqrt(tau * fs), exact agreement with a
// brute-force overlapping computation on the same cluster grid, random-walk slope, the noise
// read-off, and memory that does not grow with the record.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include "gyrocompass/estimator/allan/allan_accumulator.hpp"
#include "gyrocompass/estimator/allan/noise_readout.hpp"

namespace gyrocompass::estimator {
namespace {

TEST(AllanDeviation, WhiteNoiseFollowsSigmaOverSqrtTauFs) {
  // GIVEN six channels of white noise (sigmas spanning gyro and accelerometer magnitudes) at
  // 1 kHz for 2000 s, with offsets
  const double fs = 1000.0;
  const std::vector<double> sigma{1.1e-4, 2.0e-4, 5.0e-5, 3.7e-2, 1.0e-2, 8.0e-2};
  const std::vector<double> offset{7e-5, -3e-5, 1e-5, 0.1, -9.8, 3.0};
  AllanAccumulator allan(1.0 / fs, 6);
  std::mt19937_64 rng(3);
  std::normal_distribution<double> n01;
  std::vector<double> v(6);
  for (int k = 0; k < 2'000'000; ++k) {
    for (std::size_t c = 0; c < 6; ++c) v[c] = offset[c] + sigma[c] * n01(rng);
    allan.add(v);
  }
  // WHEN the curve is computed
  const auto curve = allan.curve();
  ASSERT_FALSE(curve.empty());
  EXPECT_DOUBLE_EQ(curve.front().tau_s, 1e-3);
  EXPECT_GT(curve.back().tau_s, 400.0);  // up to a third of the record
  // THEN every point with >= 10 clusters is on the theory within 4 of its relative errors
  int checked = 0;
  for (const AllanPoint& p : curve) {
    if (p.clusters < 10.0) continue;
    for (std::size_t c = 0; c < 6; ++c) {
      const double theory = sigma[c] / std::sqrt(p.tau_s * fs);
      EXPECT_NEAR(p.adev[c] / theory, 1.0, 4.0 * p.relative_error + 0.01)
          << "tau " << p.tau_s << " channel " << c;
      ++checked;
    }
  }
  EXPECT_GT(checked, 6 * 50);
  // AND the read-off density is sigma / sqrt(fs) within 2 %, with no bias-instability floor
  for (std::size_t c = 0; c < 6; ++c) {
    const ChannelNoise noise = read_channel_noise(curve, c);
    EXPECT_NEAR(noise.white_density / (sigma[c] / std::sqrt(fs)), 1.0, 0.02) << c;
    EXPECT_GT(noise.white_points, 30u);
    EXPECT_FALSE(noise.bias_instability_found) << c;
    EXPECT_GT(noise.bias_instability_tau_s, 100.0);
  }
}

TEST(AllanDeviation, EqualsBruteForceOverlappingAdevOnTheSameClusterGrid) {
  // GIVEN 40000 samples of one channel (white noise plus a slow sine)
  const std::size_t N = 40000;
  std::vector<double> y(N);
  std::mt19937_64 rng(9);
  std::normal_distribution<double> n01;
  for (std::size_t k = 0; k < N; ++k)
    y[k] = n01(rng) + 0.3 * std::sin(1e-3 * static_cast<double>(k));
  AllanConfig config;
  config.base_lag = 8;
  config.points_per_octave = 2;
  AllanAccumulator allan(0.01, 1, config);
  for (const double v : y) allan.add({&v, 1});
  std::vector<double> theta(N + 1, 0.0);
  for (std::size_t k = 0; k < N; ++k) theta[k + 1] = theta[k] + y[k];
  // WHEN each point is recomputed by brute force: clusters of M = tau / T0 samples starting at
  // every multiple of the level's decimation D (D = 1 for tau < 2K T0, fully overlapping)
  for (const AllanPoint& p : allan.curve()) {
    const auto M = static_cast<std::size_t>(std::llround(p.tau_s / 0.01));
    std::size_t D = 1;
    while (M / D >= 2 * config.base_lag) D *= 2;
    const std::size_t usable = (N / D) * D;
    double sum = 0.0;
    std::uint64_t count = 0;
    for (std::size_t k = 0; k + 2 * M <= usable; k += D) {
      const double d = (theta[k + 2 * M] - 2.0 * theta[k + M] + theta[k]) / static_cast<double>(M);
      sum += d * d;
      ++count;
    }
    // THEN identical up to rounding
    ASSERT_EQ(count, p.terms) << "tau " << p.tau_s;
    EXPECT_NEAR(p.adev[0], std::sqrt(sum / (2.0 * static_cast<double>(count))), 1e-9 * p.adev[0])
        << "tau " << p.tau_s;
  }
}

TEST(AllanDeviation, RandomWalkRisesAtPlusOneHalfAndIsReadAsK) {
  // GIVEN a rate random walk (integrated white noise, K = q sqrt(fs)) on top of white noise
  const double fs = 100.0;
  const double q = 2e-4;  // per-sample increment std
  const double white = 1e-3;
  AllanAccumulator allan(1.0 / fs, 1);
  std::mt19937_64 rng(17);
  std::normal_distribution<double> n01;
  double walk = 0.0;
  for (int k = 0; k < 2'000'000; ++k) {
    walk += q * n01(rng);
    const double v = walk + white * n01(rng);
    allan.add({&v, 1});
  }
  const ChannelNoise noise = read_channel_noise(allan.curve(), 0);
  // THEN K = q * sqrt(fs) within 15 % (few long clusters), white density within 5 %, and the
  // minimum between them is found as a floor
  EXPECT_NEAR(noise.random_walk / (q * std::sqrt(fs)), 1.0, 0.15);
  EXPECT_NEAR(noise.white_density / (white / std::sqrt(fs)), 1.0, 0.05);
  EXPECT_TRUE(noise.bias_instability_found);
}

TEST(AllanDeviation, MemoryDoesNotGrowWithTheRecord) {
  AllanAccumulator allan(1e-3, 6);
  const std::size_t initial = allan.memory_bytes();
  std::vector<double> v(6, 1.0);
  for (int k = 0; k < 1'000'000; ++k) {
    v[0] = static_cast<double>(k % 7);
    allan.add(v);
  }
  EXPECT_EQ(allan.memory_bytes(), initial);
  EXPECT_LT(initial, 2u * 1024u * 1024u);
  EXPECT_EQ(allan.samples(), 1'000'000u);
}

TEST(AllanDeviation, BadArgumentsThrow) {
  EXPECT_THROW(AllanAccumulator(0.0, 6), std::invalid_argument);
  EXPECT_THROW(AllanAccumulator(1e-3, 0), std::invalid_argument);
  AllanConfig config;
  config.base_lag = 2;
  EXPECT_THROW(AllanAccumulator(1e-3, 6, config), std::invalid_argument);
}

}  // namespace
}  // namespace gyrocompass::estimator
