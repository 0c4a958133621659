// White noise of the simulator against the configured densities, computed here from the
// datasheet units: per-sample std = density * sqrt(rate).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <numbers>
#include <vector>

#include "gyrocompass/hal/sim/sim_source.hpp"
#include "gyrocompass/hal/sim/sim_truth.hpp"

namespace gyrocompass::hal::sim {
namespace {

using std::chrono::milliseconds;

struct AxisStats {
  double mean = 0.0;
  double std = 0.0;
  double lag1 = 0.0;  // lag-1 autocorrelation
};

struct Stats {
  std::array<AxisStats, 3> gyro;
  std::array<AxisStats, 3> accel;
  double gyro_xy_correlation = 0.0;
  std::size_t n = 0;
};

AxisStats stats_of(const std::vector<double>& x) {
  AxisStats s;
  const auto n = static_cast<double>(x.size());
  for (double v : x) s.mean += v;
  s.mean /= n;
  double var = 0.0;
  double cov1 = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    var += (x[i] - s.mean) * (x[i] - s.mean);
    if (i > 0) cov1 += (x[i] - s.mean) * (x[i - 1] - s.mean);
  }
  s.std = std::sqrt(var / (n - 1));
  s.lag1 = cov1 / var;
  return s;
}

Stats run(const SimConfig& config) {
  auto source = make_sim_source(config);
  std::array<std::vector<double>, 6> columns;
  ImuSample sample;
  while (source->read(sample, milliseconds(1000)) == ReadStatus::kSample) {
    for (std::size_t a = 0; a < 3; ++a) {
      columns[a].push_back(sample.gyro_rad_s[a]);
      columns[3 + a].push_back(sample.accel_m_s2[a]);
    }
  }
  Stats out;
  out.n = columns[0].size();
  for (std::size_t a = 0; a < 3; ++a) {
    out.gyro[a] = stats_of(columns[a]);
    out.accel[a] = stats_of(columns[3 + a]);
  }
  double cross = 0.0;
  for (std::size_t i = 0; i < out.n; ++i) {
    cross += (columns[0][i] - out.gyro[0].mean) * (columns[1][i] - out.gyro[1].mean);
  }
  out.gyro_xy_correlation =
      cross / (static_cast<double>(out.n - 1) * out.gyro[0].std * out.gyro[1].std);
  return out;
}

struct NoiseCase {
  double rate_hz, duration_s, arw_deg_sqrt_h, accel_mg_sqrt_hz;
  RotationFormat rotation;
};

class SimNoise : public ::testing::TestWithParam<NoiseCase> {};

TEST_P(SimNoise, SampleStdMatchesTheConfiguredDensity) {
  // GIVEN a simulation with white noise
  const auto p = GetParam();
  SimConfig config;
  config.heading_deg = 77;
  config.pitch_deg = 1.5;
  config.rate_hz = p.rate_hz;
  config.duration_s = p.duration_s;
  config.arw_deg_sqrt_h = p.arw_deg_sqrt_h;
  config.accel_noise_mg_sqrt_hz = p.accel_mg_sqrt_hz;
  config.rotation = p.rotation;
  config.speed = PlaybackSpeed::max();
  config.seed = 7;
  // WHEN all samples are collected
  const Stats s = run(config);
  const SimTruth truth = sim_truth(config);
  // THEN std = density * sqrt(rate) within 3 % (the estimate's own 1-sigma error is
  // 1/sqrt(2n) < 0.6 % here), means at the truth, and the noise is white and uncorrelated
  const double arw_rad_sqrt_s = p.arw_deg_sqrt_h * (std::numbers::pi / 180.0) / 60.0;
  const double gyro_std = arw_rad_sqrt_s * std::sqrt(p.rate_hz);
  const double accel_std = p.accel_mg_sqrt_hz * 1e-3 * 9.80665 * std::sqrt(p.rate_hz);
  const double n = static_cast<double>(s.n);
  ASSERT_EQ(s.n, static_cast<std::size_t>(std::llround(p.rate_hz * p.duration_s)));
  for (std::size_t a = 0; a < 3; ++a) {
    const int i = static_cast<int>(a);
    EXPECT_NEAR(s.gyro[a].std / gyro_std, 1.0, 0.03) << "gyro axis " << a;
    EXPECT_NEAR(s.accel[a].std / accel_std, 1.0, 0.03) << "accel axis " << a;
    EXPECT_NEAR(s.gyro[a].mean, truth.gyro_rad_s[i], 5.0 * gyro_std / std::sqrt(n));
    EXPECT_NEAR(s.accel[a].mean, truth.accel_m_s2[i], 5.0 * accel_std / std::sqrt(n));
    EXPECT_LT(std::abs(s.gyro[a].lag1), 5.0 / std::sqrt(n)) << "gyro axis " << a;
    EXPECT_LT(std::abs(s.accel[a].lag1), 5.0 / std::sqrt(n)) << "accel axis " << a;
  }
  EXPECT_LT(std::abs(s.gyro_xy_correlation), 5.0 / std::sqrt(n));
}

INSTANTIATE_TEST_SUITE_P(Densities, SimNoise,
                         ::testing::Values(NoiseCase{1000, 60, 0.012, 0.12,
                                                     RotationFormat::kDelta},  // KVH 1750
                                           NoiseCase{1000, 30, 0.012, 0.12, RotationFormat::kRate},
                                           NoiseCase{200, 100, 0.1, 1.0, RotationFormat::kDelta},
                                           NoiseCase{100, 200, 0.5, 5.0, RotationFormat::kDelta}));

TEST(SimNoise, SameSeedSameStreamOtherSeedOtherStream) {
  SimConfig config;
  config.duration_s = 0.1;
  config.speed = PlaybackSpeed::max();
  const auto collect = [](const SimConfig& c) {
    auto source = make_sim_source(c);
    std::vector<double> gx;
    ImuSample sample;
    while (source->read(sample, milliseconds(100)) == ReadStatus::kSample) {
      gx.push_back(sample.gyro_rad_s[0]);
    }
    return gx;
  };
  const auto a = collect(config);
  EXPECT_EQ(a, collect(config));
  config.seed = 2;
  const auto b = collect(config);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_NE(a, b);
}

}  // namespace
}  // namespace gyrocompass::hal::sim
