// The simulator's coloured noise as a user reaches it: the sim:// keys and SimConfig fields, their
// ranges, the refusal together with poses, and the Gauss-Markov gyro and accel bias read back
// from a sim:// source against the discrete process's own moments (the earth rate and normal
// gravity of the truth straight from GeographicLib).
#include <gtest/gtest.h>
#include <unistd.h>

#include <GeographicLib/Constants.hpp>
#include <GeographicLib/NormalGravity.hpp>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include "gyrocompass/hal/sim/increment_generator.hpp"
#include "gyrocompass/hal/sim/increments_csv.hpp"
#include "gyrocompass/hal/sim/sim_options.hpp"
#include "gyrocompass/hal/sim/sim_source.hpp"
#include "gyrocompass/hal/source_error.hpp"
#include "gyrocompass/hal/source_uri.hpp"
#include "gyrocompass/hal/standard_gravity.hpp"

namespace gyrocompass::hal::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kRadSPerDegH = kDeg / 3600.0;
constexpr double kMilliG = 1e-3 * kStandardGravity_m_s2;

std::string error_of(const std::map<std::string, std::string>& options) {
  try {
    (void)sim_config_from_options(options);
  } catch (const SourceError& e) {
    return e.what();
  }
  return "(no error)";
}

std::string validate_error(const SimConfig& config) {
  try {
    validate(config);
  } catch (const SourceError& e) {
    return e.what();
  }
  return "(no error)";
}

std::vector<ImuSample> read_all(const std::string& uri) {
  const auto source = make_sim_source(sim_config_from_uri(parse_source_uri(uri)));
  std::vector<ImuSample> samples;
  ImuSample sample;
  while (source->read(sample, std::chrono::milliseconds(1000)) == ReadStatus::kSample) {
    samples.push_back(sample);
  }
  return samples;
}

TEST(SimColouredOptions, KeysParseIntoTheConfig) {
  const SimConfig c = sim_config_from_uri(parse_source_uri(
      "sim://?gyro_rrw=0.5&gyro_bias_instability=2&accel_bias_instability=0.05&bias_tau=120"));
  EXPECT_EQ(c.gyro_rrw_deg_h_sqrt_h, 0.5);
  EXPECT_EQ(c.gyro_bias_instability_deg_h, 2.0);
  EXPECT_EQ(c.accel_bias_instability_mg, 0.05);
  EXPECT_EQ(c.bias_correlation_time_s, 120.0);
  EXPECT_TRUE(has_coloured_noise(c));
  EXPECT_TRUE(uses_increments(c));

  const SimConfig defaults = sim_config_from_options({});
  EXPECT_EQ(defaults.gyro_rrw_deg_h_sqrt_h, 0.0);
  EXPECT_EQ(defaults.gyro_bias_instability_deg_h, 0.0);
  EXPECT_EQ(defaults.accel_bias_instability_mg, 0.0);
  EXPECT_EQ(defaults.bias_correlation_time_s, 300.0);
  EXPECT_FALSE(uses_increments(defaults));
  // A correlation time alone adds nothing: the frames stay on the static white-noise path.
  EXPECT_FALSE(uses_increments(sim_config_from_options({{"bias_tau", "50"}})));
  // Each level alone switches to the increment generator.
  EXPECT_TRUE(uses_increments(sim_config_from_options({{"gyro_rrw", "0.1"}})));
  EXPECT_TRUE(uses_increments(sim_config_from_options({{"accel_bias_instability", "0.1"}})));

  const ImuErrorModel e = imu_error_model(c);
  EXPECT_EQ(e.gyro_rrw_deg_h_sqrt_h, 0.5);
  EXPECT_EQ(e.gyro_bias_instability_deg_h, 2.0);
  EXPECT_EQ(e.accel_bias_instability_mg, 0.05);
  EXPECT_EQ(e.bias_correlation_time_s, 120.0);
}

TEST(SimColouredOptions, OutOfRangeValuesNameTheKeyAndRange) {
  EXPECT_EQ(error_of({{"gyro_rrw", "-1"}}),
            "invalid value '-1' for option 'gyro_rrw': expected a number in [0, 100] "
            "deg/h/sqrt(h)");
  EXPECT_EQ(error_of({{"gyro_bias_instability", "200"}}),
            "invalid value '200' for option 'gyro_bias_instability': expected a number in "
            "[0, 100] deg/h");
  EXPECT_EQ(error_of({{"accel_bias_instability", "100.5"}}),
            "invalid value '100.5' for option 'accel_bias_instability': expected a number in "
            "[0, 100] mg");
  EXPECT_EQ(error_of({{"bias_tau", "0.5"}}),
            "invalid value '0.5' for option 'bias_tau': expected a number in [1, 1e+06] s");
  EXPECT_EQ(error_of({{"bias_tau", "abc"}}),
            "invalid value 'abc' for option 'bias_tau': expected a number in [1, 1e+06] s");
  EXPECT_NE(error_of({{"bias_time", "10"}})
                .find("gyro_quantum, accel_quantum, gyro_rrw, gyro_bias_instability, "
                      "accel_bias_instability, bias_tau, sway_roll"),
            std::string::npos)
      << error_of({{"bias_time", "10"}});
}

TEST(SimColouredOptions, ValidateNamesTheFieldAndRange) {
  SimConfig c;
  c.gyro_rrw_deg_h_sqrt_h = 101.0;
  EXPECT_EQ(validate_error(c),
            "invalid simulator setting gyro_rrw_deg_h_sqrt_h = 101: expected [0, 100] "
            "deg/h/sqrt(h)");
  c = SimConfig{};
  c.gyro_bias_instability_deg_h = -1.0;
  EXPECT_EQ(validate_error(c),
            "invalid simulator setting gyro_bias_instability_deg_h = -1: expected [0, 100] deg/h");
  c = SimConfig{};
  c.accel_bias_instability_mg = std::nan("");
  EXPECT_EQ(validate_error(c),
            "invalid simulator setting accel_bias_instability_mg = nan: expected [0, 100] mg");
  c = SimConfig{};
  c.bias_correlation_time_s = 0.0;
  EXPECT_EQ(validate_error(c),
            "invalid simulator setting bias_correlation_time_s = 0: expected [1, 1e+06] s");
}

TEST(SimColouredOptions, ColouredNoiseWithPosesIsRefused) {
  SimConfig c;
  c.poses = {SimPose{0.0, 0.0, 0.0, 10.0, 0.0}, SimPose{90.0, 0.0, 0.0, 10.0, 5.0}};
  c.bias_correlation_time_s = 50.0;  // a correlation time alone is harmless
  EXPECT_EQ(validate_error(c), "(no error)");
  c.gyro_bias_instability_deg_h = 1.0;
  c.accel_bias_instability_mg = 0.02;
  EXPECT_EQ(validate_error(c),
            "invalid simulator settings: coloured noise (gyro_bias_instability_deg_h = 1, "
            "accel_bias_instability_mg = 0.02) cannot be combined with poses: a multi-pose "
            "recording is drawn from the pose means with white noise only; set the coloured "
            "levels to 0 or simulate each pose as a recording of its own");
  c = SimConfig{};
  c.poses = named_poses("level4", 10.0, 5.0);
  c.gyro_rrw_deg_h_sqrt_h = 0.5;
  EXPECT_NE(validate_error(c).find("coloured noise (gyro_rrw_deg_h_sqrt_h = 0.5) cannot be "
                                   "combined with poses"),
            std::string::npos)
      << validate_error(c);
}

TEST(SimColouredOptions, ZeroLevelsGiveTheSameRecording) {
  // Levels of 0 and another correlation time: the static white-noise path, bit for bit.
  const auto plain = read_all("sim://?duration=0.5&speed=max&seed=7");
  const auto zeros = read_all(
      "sim://?duration=0.5&speed=max&seed=7&gyro_rrw=0&gyro_bias_instability=0&"
      "accel_bias_instability=0&bias_tau=20");
  ASSERT_EQ(plain.size(), 500u);
  ASSERT_EQ(zeros.size(), plain.size());
  for (std::size_t i = 0; i < plain.size(); ++i) {
    ASSERT_EQ(plain[i].gyro_rad_s, zeros[i].gyro_rad_s) << i;
    ASSERT_EQ(plain[i].accel_m_s2, zeros[i].accel_m_s2) << i;
  }
}

TEST(SimColouredOptions, IncrementsCsvCarriesTheColouredNoise) {
  // The CSV writer's increments equal an IncrementGenerator given the four levels directly.
  SimConfig c;
  c.duration_s = 2.0;
  c.rate_hz = 100.0;
  c.seed = 5;
  c.gyro_rrw_deg_h_sqrt_h = 3.0;
  c.gyro_bias_instability_deg_h = 20.0;
  c.accel_bias_instability_mg = 2.0;
  c.bias_correlation_time_s = 30.0;
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() /
      ("sim_coloured_increments_" + std::to_string(::getpid()) + ".csv");
  ASSERT_EQ(write_increments_csv(c, path), 200u);
  ImuErrorModel e;
  e.seed = 5;
  e.gyro_rrw_deg_h_sqrt_h = 3.0;
  e.gyro_bias_instability_deg_h = 20.0;
  e.accel_bias_instability_mg = 2.0;
  e.bias_correlation_time_s = 30.0;
  IncrementGenerator gen(Trajectory{}, c.lat_deg, c.height_m, c.rate_hz, e);
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  int rows = 0;
  while (std::getline(in, line)) {
    std::array<double, 7> v{};
    ASSERT_EQ(std::sscanf(line.c_str(), "%lf,%lf,%lf,%lf,%lf,%lf,%lf", &v[0], &v[1], &v[2], &v[3],
                          &v[4], &v[5], &v[6]),
              7)
        << line;
    const ImuIncrement inc = gen.next();
    for (int axis = 0; axis < 3; ++axis) {
      ASSERT_EQ(v[1 + static_cast<std::size_t>(axis)], inc.dtheta_rad[axis]) << rows;
      ASSERT_EQ(v[4 + static_cast<std::size_t>(axis)], inc.dv_m_s[axis]) << rows;
    }
    ++rows;
  }
  EXPECT_EQ(rows, 200);
  std::filesystem::remove(path);
}

// Moments of the block means of one axis: the mean of B consecutive samples (the bias of a sample
// is the first-order Gauss-Markov state, AR(1) with a = exp(-dt / tau) and variance sigma^2,
// plus independent white noise).
struct BlockMoments {
  double variance = 0.0;  // E[m_b^2] (zero-mean)
  double lag_cov = 0.0;   // E[m_b m_{b+L}]
  double lag_corr = 0.0;  // lag_cov / variance
};

// The discrete process's block-mean moments, from the AR(1) autocovariance sigma^2 a^|k|:
// Var = sigma^2 / B (1 + 2 sum_{k=1}^{B-1} (1 - k/B) a^k) + white / B,
// Cov(lag L blocks) = sigma^2 a^(L B) (1/B sum_j a^j) (1/B sum_i a^-i).
BlockMoments expected_moments(double sigma, double a, int block, int lag_blocks, double white_var) {
  double s = 1.0;
  double up = 0.0;
  double down = 0.0;
  for (int k = 1; k < block; ++k)
    s += 2.0 * (1.0 - static_cast<double>(k) / block) * std::pow(a, k);
  for (int j = 0; j < block; ++j) {
    up += std::pow(a, j);
    down += std::pow(a, -j);
  }
  BlockMoments m;
  m.variance = sigma * sigma * s / block + white_var / block;
  m.lag_cov = sigma * sigma * std::pow(a, lag_blocks * block) * (up / block) * (down / block);
  m.lag_corr = m.lag_cov / m.variance;
  return m;
}

struct Measured {
  BlockMoments gyro;
  BlockMoments accel;
};

// Block means of all three gyro and accel axes minus the error-free truth of a level IMU at
// heading 0 (gyro: earth rate omega (cos lat, 0, -sin lat); accel: -g_n = (-gamma_north, 0,
// gamma_up) of WGS84 normal gravity), pooled over axes and seeds.
Measured measure(const std::string& uri_base, int seeds, int block, int lag_blocks,
                 double lat_deg) {
  const double omega = GeographicLib::Constants::WGS84_omega<double>();
  const double lat = lat_deg * kDeg;
  const std::array<double, 3> gyro_truth{omega * std::cos(lat), 0.0, -omega * std::sin(lat)};
  double gamma_north = 0.0;
  double gamma_up = 0.0;
  (void)GeographicLib::NormalGravity::WGS84().Gravity(lat_deg, 0.0, gamma_north, gamma_up);
  const std::array<double, 3> accel_truth{-gamma_north, 0.0, gamma_up};

  std::array<double, 4> sums{};  // gyro sq, gyro lag, accel sq, accel lag
  double n_sq = 0.0;
  double n_lag = 0.0;
  for (int seed = 1; seed <= seeds; ++seed) {
    const auto samples = read_all(uri_base + "&seed=" + std::to_string(seed));
    const std::size_t blocks = samples.size() / static_cast<std::size_t>(block);
    EXPECT_GT(blocks, static_cast<std::size_t>(lag_blocks));
    for (std::size_t axis = 0; axis < 3; ++axis) {
      std::vector<double> g(blocks, 0.0);
      std::vector<double> f(blocks, 0.0);
      for (std::size_t i = 0; i < blocks * static_cast<std::size_t>(block); ++i) {
        g[i / static_cast<std::size_t>(block)] += samples[i].gyro_rad_s[axis] - gyro_truth[axis];
        f[i / static_cast<std::size_t>(block)] += samples[i].accel_m_s2[axis] - accel_truth[axis];
      }
      for (std::size_t b = 0; b < blocks; ++b) {
        g[b] /= block;
        f[b] /= block;
        sums[0] += g[b] * g[b];
        sums[2] += f[b] * f[b];
        if (b >= static_cast<std::size_t>(lag_blocks)) {
          sums[1] += g[b] * g[b - static_cast<std::size_t>(lag_blocks)];
          sums[3] += f[b] * f[b - static_cast<std::size_t>(lag_blocks)];
        }
      }
      n_sq += static_cast<double>(blocks);
      n_lag += static_cast<double>(blocks - static_cast<std::size_t>(lag_blocks));
    }
  }
  Measured m;
  m.gyro = {sums[0] / n_sq, sums[1] / n_lag, (sums[1] / n_lag) / (sums[0] / n_sq)};
  m.accel = {sums[2] / n_sq, sums[3] / n_lag, (sums[3] / n_lag) / (sums[2] / n_sq)};
  return m;
}

TEST(SimColouredOptions, GaussMarkovBiasThroughTheSimSourceHasItsVarianceAndCorrelation) {
  // GIVEN sim:// recordings, 100 Hz for 2000 s (200 correlation times) per seed, of a level IMU
  // with the default white noise (ARW 0.012 deg/sqrt(h), 0.12 mg/sqrt(Hz)) and Gauss-Markov
  // biases of sigma 50 deg/h and 5 mg, tau 10 s: the 1 s block means carry a white share of
  // (0.72 deg/h)^2 and (0.12 mg)^2, about 2e-4 and 6e-4 of sigma^2.
  constexpr double kSigmaDegH = 50.0;
  constexpr double kSigmaMg = 5.0;
  constexpr double kTau_s = 10.0;
  constexpr double kRate_hz = 100.0;
  constexpr int kBlock = 100;     // 1 s
  constexpr int kLagBlocks = 10;  // one tau
  constexpr int kSeeds = 4;
  constexpr double kLat_deg = 49.0;
  const std::string common = "sim://?rate=100&duration=2000&speed=max&bias_tau=10";
  const double a = std::exp(-1.0 / (kRate_hz * kTau_s));
  const double gyro_white =
      std::pow(0.012 * kDeg / 60.0, 2) * kRate_hz;  // per-sample variance [rad^2/s^2]
  const double accel_white = std::pow(0.12 * kMilliG, 2) * kRate_hz;
  const double gyro_sigma = kSigmaDegH * kRadSPerDegH;
  const double accel_sigma = kSigmaMg * kMilliG;
  const BlockMoments gyro_expected =
      expected_moments(gyro_sigma, a, kBlock, kLagBlocks, gyro_white);
  const BlockMoments accel_expected =
      expected_moments(accel_sigma, a, kBlock, kLagBlocks, accel_white);

  // WHEN the biases are switched on through the keys
  const Measured on = measure(common + "&gyro_bias_instability=50&accel_bias_instability=5", kSeeds,
                              kBlock, kLagBlocks, kLat_deg);
  // THEN the block-mean variance minus the white share is the Gauss-Markov one (0.967 sigma^2
  // for 1 s means at tau 10 s) and the block means one tau apart correlate as the process does
  // (0.380, e^-1 = 0.368 raised by the averaging). 4 seeds x 3 axes x 2000 blocks = 24000 block
  // means with a lag-one correlation of 0.91: the variance ratio has a standard error of about
  // sqrt(2 / 24000 x (1 + 0.91^2) / (1 - 0.91^2)) = 0.03, the correlation about 0.02; the
  // margins of 0.15 and 0.08 are 4-5 of them (the seeds are fixed, so the figures only move if
  // the draws change) and still fail for a sigma off by 8 % or a tau off by 30 %.
  const double gyro_ratio =
      (on.gyro.variance - gyro_white / kBlock) / (gyro_expected.variance - gyro_white / kBlock);
  const double accel_ratio =
      (on.accel.variance - accel_white / kBlock) / (accel_expected.variance - accel_white / kBlock);
  std::printf("gyro: block variance ratio %.4f, lag-tau corr %.4f (expected %.4f)\n", gyro_ratio,
              on.gyro.lag_corr, gyro_expected.lag_corr);
  std::printf("accel: block variance ratio %.4f, lag-tau corr %.4f (expected %.4f)\n", accel_ratio,
              on.accel.lag_corr, accel_expected.lag_corr);
  EXPECT_NEAR(gyro_ratio, 1.0, 0.15);
  EXPECT_NEAR(accel_ratio, 1.0, 0.15);
  EXPECT_NEAR(on.gyro.lag_corr, gyro_expected.lag_corr, 0.08);
  EXPECT_NEAR(on.accel.lag_corr, accel_expected.lag_corr, 0.08);

  // AND the same URI without the levels is white noise: block variance at the white share
  // (24000 independent means, standard error 0.9 %) and no correlation one tau apart.
  const Measured off = measure(common, kSeeds, kBlock, kLagBlocks, kLat_deg);
  std::printf("off: gyro block variance / white share %.4f, corr %.4f; accel %.4f, corr %.4f\n",
              off.gyro.variance / (gyro_white / kBlock), off.gyro.lag_corr,
              off.accel.variance / (accel_white / kBlock), off.accel.lag_corr);
  EXPECT_NEAR(off.gyro.variance / (gyro_white / kBlock), 1.0, 0.05);
  EXPECT_NEAR(off.accel.variance / (accel_white / kBlock), 1.0, 0.05);
  EXPECT_LT(off.gyro.variance, 1e-3 * gyro_sigma * gyro_sigma);
  EXPECT_LT(off.accel.variance, 1e-3 * accel_sigma * accel_sigma);
  EXPECT_NEAR(off.gyro.lag_corr, 0.0, 0.03);
  EXPECT_NEAR(off.accel.lag_corr, 0.0, 0.03);
}

}  // namespace
}  // namespace gyrocompass::hal::sim
