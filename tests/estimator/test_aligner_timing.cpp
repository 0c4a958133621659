// StaticAligner timing edge cases: gaps, time running backwards, low and changing sample rates,
// long runs of the sliding window.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>

#include "gyrocompass/estimator/alignment/static_aligner.hpp"
#include "static_imu_sim.hpp"

namespace gyrocompass::estimator {
namespace {

using testing::angle_diff;
using testing::feed;
using testing::kDeg;
using testing::StaticImuSim;
using testing::truth_rotation;

NoiseModel no_noise() { return NoiseModel{}; }

TEST(AlignerTiming, GivenAGapInTheStreamThenTheGapIsNotAveragingTime) {
  // GIVEN 10.05 s of data, a 5 s gap in mid-block, then 10 s more
  const EarthModel earth(49.0, 0.0);
  StaticAligner aligner(AlignerConfig{}, earth);
  StaticImuSim sim(earth, NoiseModel::kvh1750(), 1000.0, 43);
  feed(aligner, sim, 10.05);
  sim.skip(5.0);
  const ImuMeasurement after_gap = sim.next();
  // WHEN the first sample after the gap arrives, THEN the block spanning the gap closes at once
  aligner.add(after_gap);
  EXPECT_EQ(aligner.solution().samples, 10'050u);
  EXPECT_EQ(aligner.solution().t_ns, 10'049'000'000);
  feed(aligner, sim, 9.999);
  // AND the averaging time counts samples, not wall time
  const auto& s = aligner.solution();
  EXPECT_EQ(s.state, AlignmentState::kCollecting);
  EXPECT_NEAR(s.averaging_s, static_cast<double>(s.samples) * 1e-3, 1e-9);
  EXPECT_LT(s.averaging_s, 20.1);
  EXPECT_GT(s.averaging_s, 19.9);
}

TEST(AlignerTiming, GivenTimeRunningBackwardsThenTheStreamContinuesSanely) {
  const EarthModel earth(49.0, 0.0);
  StaticAligner aligner(AlignerConfig{}, earth);
  StaticImuSim sim(earth, NoiseModel::kvh1750(), 1000.0, 47);
  const double heading = 33.0 * kDeg;
  sim.set_attitude(truth_rotation(0.0, 0.0, heading));
  feed(aligner, sim, 20.05);
  sim.set_t0_ns(-50'000'000'000);  // device clock reset: 50 s back
  feed(aligner, sim, 12.0);
  const auto& s = aligner.solution();
  EXPECT_EQ(s.state, AlignmentState::kAligned);
  EXPECT_NEAR(s.averaging_s, 30.0, 0.1 + 1e-9);
  EXPECT_LT(std::abs(angle_diff(s.attitude.heading_rad, heading)),
            4.0 * s.uncertainty.heading_std_rad);
}

class AlignerLowRate : public ::testing::TestWithParam<double> {};

TEST_P(AlignerLowRate, GivenSamplesSlowerThanTheBlockThenTheWindowStillSpansWindowS) {
  // GIVEN a noise-free IMU sampled slower than block_s (every block holds one sample)
  const double rate_hz = GetParam();
  const EarthModel earth(49.0, 0.0);
  StaticAligner aligner(AlignerConfig{}, earth);
  StaticImuSim sim(earth, no_noise(), rate_hz, 1);
  const double heading = 290.0 * kDeg;
  sim.set_attitude(truth_rotation(0.1, 0.2, heading));
  // WHEN 29 s and then 31 s have been fed
  feed(aligner, sim, 29.0);
  EXPECT_EQ(aligner.solution().state, AlignmentState::kCollecting);
  feed(aligner, sim, 31.0);
  // THEN ALIGNED with a 30 s window (not 300 blocks of one sample), exact attitude
  const auto& s = aligner.solution();
  EXPECT_EQ(s.state, AlignmentState::kAligned);
  EXPECT_NEAR(s.averaging_s, 30.0, 1.0 / rate_hz + 1e-9);
  EXPECT_NEAR(angle_diff(s.attitude.heading_rad, heading), 0.0, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Rates, AlignerLowRate, ::testing::Values(1.0, 5.0, 9.0));

TEST(AlignerTiming, GivenTheRateDropsMidWindowThenTheMeanStaysATimeAverageWithHonestSigma) {
  // GIVEN 15 s at 1000 Hz then 20 s at 100 Hz (=DR change), many independent runs
  const EarthModel earth(49.0, 0.0);
  const double heading = 10.0 * kDeg;
  double sum_sq = 0.0;
  double sigma = 0.0;
  constexpr int kRuns = 60;
  for (int run = 0; run < kRuns; ++run) {
    StaticAligner aligner(AlignerConfig{}, earth);
    StaticImuSim fast(earth, NoiseModel::kvh1750(), 1000.0, 500u + static_cast<unsigned>(run));
    fast.set_attitude(truth_rotation(0.0, 0.0, heading));
    feed(aligner, fast, 15.0);
    StaticImuSim slow(earth, NoiseModel::kvh1750(), 100.0, 900u + static_cast<unsigned>(run));
    slow.set_attitude(truth_rotation(0.0, 0.0, heading));
    slow.set_t0_ns(15'000'000'000);
    feed(aligner, slow, 20.0);
    const auto& s = aligner.solution();
    ASSERT_EQ(s.state, AlignmentState::kAligned) << s.fault_reason;
    // THEN the window is 30 s of time (10 s fast + 20 s slow), not 30 s worth of samples
    EXPECT_NEAR(s.averaging_s, 30.0, 0.11);
    sum_sq += std::pow(angle_diff(s.attitude.heading_rad, heading), 2);
    sigma = s.uncertainty.heading_std_rad;
  }
  // AND the scatter matches sigma (equal weights per sample would be 1.5x worse here).
  // 60 runs: the RMS has a ~9 % statistical spread.
  const double rms = std::sqrt(sum_sq / kRuns);
  EXPECT_NEAR(rms / sigma, 1.0, 0.3) << "rms " << rms / kDeg << " deg, sigma " << sigma / kDeg;
}

class AlignerArrivalTimes : public ::testing::TestWithParam<int> {};

TEST_P(AlignerArrivalTimes,
       GivenBurstyOrJitteryTimestampsThenAveragingTimeIsStillSamplesTimesPeriod) {
  // GIVEN 1000 Hz data stamped on arrival: a USB-serial adapter delivers bursts of `burst`
  // samples sharing one timestamp (burst 1: +-0.4 ms jitter on every stamp instead)
  const int burst = GetParam();
  const EarthModel earth(49.0, 0.0);
  StaticAligner aligner(AlignerConfig{}, earth);
  StaticImuSim sim(earth, NoiseModel::kvh1750(), 1000.0, 53);
  const double heading = 77.0 * kDeg;
  sim.set_attitude(truth_rotation(0.0, 0.0, heading));
  std::int64_t jitter_state = 12345;
  for (int i = 0; i < 35'000; ++i) {
    ImuMeasurement m = sim.next();
    if (burst > 1) {
      m.t_ns = (static_cast<std::int64_t>(i / burst) + 1) * burst * 1'000'000;
    } else {
      jitter_state = (jitter_state * 1103515245 + 12345) % 2147483648;
      m.t_ns += (jitter_state % 800'001) - 400'000;
    }
    aligner.add(m);
  }
  // THEN the window is 30 s of averaging, not 16x that, and the answer is honest
  const auto& s = aligner.solution();
  EXPECT_EQ(s.state, AlignmentState::kAligned);
  EXPECT_NEAR(s.averaging_s, static_cast<double>(s.samples) * 1e-3, 0.002 * s.averaging_s);
  EXPECT_NEAR(s.averaging_s, 30.0, 0.2);
  EXPECT_LT(std::abs(angle_diff(s.attitude.heading_rad, heading)),
            4.0 * s.uncertainty.heading_std_rad);
}

INSTANTIATE_TEST_SUITE_P(Stamps, AlignerArrivalTimes, ::testing::Values(1, 4, 16, 30));

TEST(AlignerTiming, GivenAbsurdTimestampsThenNoOverflowAndTheStreamRecovers) {
  const EarthModel earth(49.0, 0.0);
  StaticAligner aligner(AlignerConfig{}, earth);
  StaticImuSim sim(earth, NoiseModel::kvh1750(), 1000.0, 59);
  feed(aligner, sim, 1.0);
  for (const std::int64_t t :
       {std::numeric_limits<std::int64_t>::max(), std::numeric_limits<std::int64_t>::min(),
        std::numeric_limits<std::int64_t>::max()}) {
    ImuMeasurement m = sim.next();
    m.t_ns = t;
    aligner.add(m);
  }
  sim.set_t0_ns(0);
  feed(aligner, sim, 31.0);
  EXPECT_EQ(aligner.solution().state, AlignmentState::kAligned);
  EXPECT_TRUE(std::isfinite(aligner.solution().averaging_s));
}

TEST(AlignerTiming, GivenHoursOfSlidingThenNoDriftInTheSums) {
  // GIVEN a noise-free IMU at 100 Hz for 2 h with a 30 s sliding window
  const EarthModel earth(-49.0, 0.0);
  StaticAligner aligner(AlignerConfig{}, earth);
  StaticImuSim sim(earth, no_noise(), 100.0, 1);
  const Eigen::Matrix3d R = truth_rotation(-0.3, 0.6, 5.0);
  sim.set_attitude(R);
  feed(aligner, sim, 7200.0);
  // THEN the answer is still exact and the window still 30 s
  const auto& s = aligner.solution();
  EXPECT_EQ(s.state, AlignmentState::kAligned);
  EXPECT_LT((s.attitude.R_nb - R).norm(), 1e-9);
  EXPECT_NEAR(s.averaging_s, 30.0, 1e-6);
  EXPECT_EQ(s.samples, 3000u);
}

}  // namespace
}  // namespace gyrocompass::estimator
