// Acceptance of the foundation issue: on simulated KVH 1750-class 30 s static recordings at 49 deg
// latitude (20 seeds, bias-free), the RMS heading error is within 1.2x of the white-noise floor
// ARW / (sqrt(T) * Omega_e * cos(lat)) and the reported heading sigma is within 20 % of the
// empirical RMS. The whole chain runs: simulator -> Format A bytes -> decoder -> aligner.
//
// Truth is independent of the code under test: the heading each recording was simulated with,
// and the floor computed here from GeographicLib's earth rate and the datasheet ARW.

#include <gtest/gtest.h>

#include <GeographicLib/Constants.hpp>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "gyrocompass/estimator/alignment/static_aligner.hpp"
#include "gyrocompass/hal/open_source.hpp"

namespace {

using gyrocompass::estimator::AlignmentState;
using gyrocompass::estimator::ImuMeasurement;

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kLatitudeDeg = 49.0;
constexpr double kWindowS = 30.0;
constexpr double kArwDegSqrtH = 0.012;

double wrap_pi(double angle_rad) { return std::remainder(angle_rad, 2.0 * std::numbers::pi); }

struct RunResult {
  double heading_error_rad = 0.0;
  double reported_std_rad = 0.0;
  AlignmentState state = AlignmentState::kWaiting;
  std::uint64_t samples = 0;
};

RunResult align_simulated(double heading_deg, double pitch_deg, double roll_deg, int seed) {
  char uri[256];
  std::snprintf(uri, sizeof uri,
                "sim://?heading=%.6f&pitch=%.3f&roll=%.3f&lat=%.1f&duration=%.1f&seed=%d&speed=max",
                heading_deg, pitch_deg, roll_deg, kLatitudeDeg, kWindowS, seed);
  auto source = gyrocompass::hal::open_source(uri);

  gyrocompass::estimator::AlignerConfig config;
  config.window_s = kWindowS;
  gyrocompass::estimator::StaticAligner aligner(
      config, gyrocompass::estimator::EarthModel(kLatitudeDeg, 0.0));

  gyrocompass::hal::ImuSample sample;
  while (source->read(sample, std::chrono::milliseconds(1000)) ==
         gyrocompass::hal::ReadStatus::kSample) {
    ImuMeasurement m;
    m.t_ns = sample.t_ns;
    m.gyro_rad_s = Eigen::Vector3d(sample.gyro_rad_s.data());
    m.accel_m_s2 = Eigen::Vector3d(sample.accel_m_s2.data());
    m.valid = sample.all_valid();
    aligner.add(m);
  }
  const auto& solution = aligner.solution();
  return {wrap_pi(solution.attitude.heading_rad - heading_deg * kDeg),
          solution.uncertainty.heading_std_rad, solution.state, solution.samples};
}

TEST(NorthSeekingAcceptance, TwentySeedsAtLatitude49ReachTheNoiseFloor) {
  // GIVEN 20 bias-free 30 s recordings, headings spread over the circle, small random tilts
  const double omega_e_rad_s = GeographicLib::Constants::WGS84_omega<double>();
  const double arw_rad_sqrt_s = kArwDegSqrtH * kDeg / 60.0;
  const double floor_rad =
      arw_rad_sqrt_s / (std::sqrt(kWindowS) * omega_e_rad_s * std::cos(kLatitudeDeg * kDeg));

  double sum_sq = 0.0;
  double sum_std = 0.0;
  constexpr int kRuns = 20;
  for (int seed = 1; seed <= kRuns; ++seed) {
    const double heading_deg = std::fmod(seed * 47.3, 360.0);
    const double pitch_deg = ((seed * 7) % 11) - 5.0;
    const double roll_deg = ((seed * 5) % 13) - 6.0;
    // WHEN each is aligned over the full 30 s window
    const RunResult r = align_simulated(heading_deg, pitch_deg, roll_deg, seed);
    ASSERT_EQ(r.state, AlignmentState::kAligned) << "seed " << seed;
    ASSERT_EQ(r.samples, 30000u) << "seed " << seed;
    sum_sq += r.heading_error_rad * r.heading_error_rad;
    sum_std += r.reported_std_rad;
  }
  const double rms_rad = std::sqrt(sum_sq / kRuns);
  const double mean_std_rad = sum_std / kRuns;
  std::printf(
      "floor %.3f deg, RMS heading error %.3f deg (%.2fx floor), mean reported sigma %.3f deg"
      " (%.1f %% of RMS)\n",
      floor_rad / kDeg, rms_rad / kDeg, rms_rad / floor_rad, mean_std_rad / kDeg,
      100.0 * mean_std_rad / rms_rad);

  // THEN the error is at the physical floor and the reported sigma is honest
  EXPECT_NEAR(floor_rad / kDeg, 0.76, 0.01);
  EXPECT_LE(rms_rad, 1.2 * floor_rad);
  EXPECT_NEAR(mean_std_rad / rms_rad, 1.0, 0.20);
}

}  // namespace
