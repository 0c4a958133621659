// Monte Carlo: the reported heading sigma against the empirical scatter of many independent,
// noisy static alignments of a simulated KVH 1750 (1000 Hz, 30 s, 49 deg N).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <iostream>
#include <random>

#include "gyrocompass/estimator/alignment/static_aligner.hpp"
#include "static_imu_sim.hpp"

namespace gyrocompass::estimator {
namespace {

using testing::angle_diff;
using testing::kDeg;
using testing::kPi;
using testing::StaticImuSim;
using testing::truth_rotation;

struct Scatter {
  double rms_heading_rad = 0.0;
  double mean_heading_rad = 0.0;
  double mean_sigma_rad = 0.0;
  double rms_roll_rad = 0.0;
  double mean_roll_sigma_rad = 0.0;
};

/// `runs` independent 30 s static alignments at random attitudes (fixed seeds).
Scatter run_alignments(int runs, double lat_deg, std::uint64_t seed0) {
  const EarthModel earth(lat_deg, 0.0);
  AlignerConfig config;  // KVH 1750 noise model, 30 s window
  std::mt19937_64 attitude_rng(seed0);
  std::uniform_real_distribution<double> heading_dist(0.0, 2.0 * kPi);
  std::uniform_real_distribution<double> tilt_dist(-10.0 * kDeg, 10.0 * kDeg);
  Scatter out;
  double sum_sq = 0.0;
  double sum_roll_sq = 0.0;
  for (int run = 0; run < runs; ++run) {
    const double heading = heading_dist(attitude_rng);
    const double roll = tilt_dist(attitude_rng);
    const double pitch = tilt_dist(attitude_rng);
    StaticAligner aligner(config, earth);
    StaticImuSim sim(earth, config.noise, 1000.0, seed0 + 1000u + static_cast<std::uint64_t>(run));
    sim.set_attitude(truth_rotation(roll, pitch, heading));
    for (int i = 0; i < 30'000; ++i) {
      aligner.add(sim.next());
    }
    const auto& s = aligner.solution();
    EXPECT_EQ(s.state, AlignmentState::kAligned) << s.fault_reason;
    EXPECT_NEAR(s.averaging_s, 30.0, 1e-9);
    EXPECT_GE(s.attitude.heading_rad, 0.0);
    EXPECT_LT(s.attitude.heading_rad, 2.0 * kPi);
    const double err = angle_diff(s.attitude.heading_rad, heading);
    sum_sq += err * err;
    out.mean_heading_rad += err / runs;
    out.mean_sigma_rad += s.uncertainty.heading_std_rad / runs;
    sum_roll_sq += std::pow(s.attitude.roll_rad - roll, 2);
    out.mean_roll_sigma_rad += s.uncertainty.roll_std_rad / runs;
  }
  out.rms_heading_rad = std::sqrt(sum_sq / runs);
  out.rms_roll_rad = std::sqrt(sum_roll_sq / runs);
  return out;
}

TEST(HeadingSigma, GivenKvh1750At49DegFor30sThenScatterMatchesTheNoiseFloorAndTheReportedSigma) {
  // GIVEN 200 independent noisy static runs
  constexpr int kRuns = 200;
  const Scatter sc = run_alignments(kRuns, 49.0, 20240601);
  // the floor, written out: ARW / (sqrt(T) * Omega_e * cos(lat)), about 0.76 deg
  const double arw = 0.012 * kPi / 180.0 / 60.0;
  const double floor = arw / (std::sqrt(30.0) * 7.292115e-5 * std::cos(49.0 * kDeg));
  std::cout << "[ info ] " << kRuns << " runs, 30 s, lat 49: RMS heading error "
            << sc.rms_heading_rad / kDeg << " deg, mean error " << sc.mean_heading_rad / kDeg
            << " deg, mean reported sigma " << sc.mean_sigma_rad / kDeg << " deg, floor "
            << floor / kDeg << " deg, sigma/RMS " << sc.mean_sigma_rad / sc.rms_heading_rad
            << "; roll RMS " << sc.rms_roll_rad / kDeg << " deg vs sigma "
            << sc.mean_roll_sigma_rad / kDeg << " deg\n";
  ::testing::Test::RecordProperty("rms_heading_deg", std::to_string(sc.rms_heading_rad / kDeg));
  ::testing::Test::RecordProperty("mean_sigma_deg", std::to_string(sc.mean_sigma_rad / kDeg));
  // THEN with 200 runs the RMS of a Gaussian error has a relative spread of 1/sqrt(2N) = 5 %
  // (7 % for 100 runs), so these bounds are 4 and more of those spreads wide:
  // the RMS heading error is within 1.2x of the floor
  EXPECT_NEAR(floor / kDeg, 0.763, 0.001);
  EXPECT_LT(sc.rms_heading_rad, 1.2 * floor);
  EXPECT_GT(sc.rms_heading_rad, floor / 1.2);
  // AND the reported sigma is within 20 % of the empirical RMS
  EXPECT_NEAR(sc.mean_sigma_rad / sc.rms_heading_rad, 1.0, 0.2);
  // AND the error is unbiased (mean within 3 standard errors)
  EXPECT_LT(std::abs(sc.mean_heading_rad), 3.0 * sc.rms_heading_rad / std::sqrt(kRuns));
  // AND the tilt model holds too (roll sigma ~ 2.2e-5 rad)
  EXPECT_NEAR(sc.mean_roll_sigma_rad / sc.rms_roll_rad, 1.0, 0.2);
}

TEST(HeadingSigma, GivenTheSeedPaperSetupOf20RunsAt30sThenPrintTheFigure) {
  // The paper's precision experiment is a handful of 30 s alignments; with 20 runs the RMS has
  // a ~16 % spread, so this figure is printed for information and only loosely bounded.
  constexpr int kRuns = 20;
  const Scatter sc = run_alignments(kRuns, 49.0, 777);
  std::cout << "[ info ] " << kRuns << " runs, 30 s, lat 49: RMS heading error "
            << sc.rms_heading_rad / kDeg << " deg, mean reported sigma " << sc.mean_sigma_rad / kDeg
            << " deg (white noise only; the paper's 2.11 deg accuracy includes bias errors)\n";
  ::testing::Test::RecordProperty("rms_heading_deg_20_runs",
                                  std::to_string(sc.rms_heading_rad / kDeg));
  // No bound here: at 20 runs a 99.8 % interval of the ratio is [0.66, 1.84] (chi-square, 20
  // degrees of freedom), too wide to test anything; the 200-run test above checks it to 20 %.
  EXPECT_GT(sc.rms_heading_rad, 0.0);
}

}  // namespace
}  // namespace gyrocompass::estimator
