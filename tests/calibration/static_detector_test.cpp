// The static detector on simulated campaigns with motion: poses found at the right times with
// the right means, short holds, bumps, slow turns, gaps and noisy data rejected with reasons.
#include "gyrocompass/estimator/calibration/static_detector.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>
#include <string>

#include "calibration_support.hpp"
#include "gyrocompass/hal/sim/pose_schedule.hpp"
#include "gyrocompass/hal/sim/sim_truth.hpp"

namespace gyrocompass::estimator {
namespace {

using caltest::kDeg;
using hal::sim::SimConfig;
using hal::sim::SimPose;

std::string joined(const std::vector<std::string>& lines) {
  std::string all;
  for (const auto& l : lines) all += l + "\n";
  return all;
}

TEST(StaticDetector, TwelvePoseCampaignGivesTwelvePosesInsideTheHolds) {
  // GIVEN the 12-pose campaign (60 s holds, 5 s turns) with biases and KVH 1750 noise
  const SimConfig config = caltest::twelve_pose_campaign(3);
  const hal::sim::PoseSchedule schedule(config);
  const hal::sim::SimTruth truth = hal::sim::sim_truth(config);
  // WHEN segmented
  const StaticDetector detector = caltest::detect(config);
  // THEN there are 12 poses, each inside its hold minus the 1 s trim, covering >= 56 s of it
  ASSERT_EQ(detector.poses().size(), 12u) << joined(detector.rejection_summary());
  for (std::size_t p = 0; p < 12; ++p) {
    const StaticPose& pose = detector.poses()[p];
    const auto& hold = schedule.hold_of(p);
    const double start_s = static_cast<double>(pose.t_start_ns) * 1e-9;
    const double end_s = static_cast<double>(pose.t_end_ns) * 1e-9;
    EXPECT_GE(start_s, hold.t_start_s + 1.0 - 1e-6) << p;
    EXPECT_LE(end_s, hold.t_end_s - 1.0) << p;
    EXPECT_GE(pose.duration_s, 56.0) << p;
    EXPECT_EQ(pose.samples, static_cast<std::uint64_t>(std::llround(pose.duration_s * 1000.0)));
    // AND its means are the pose's truth plus bias within 5 sigma of the averaging noise
    const Eigen::Matrix3d& R = schedule.pose_attitude(p);
    const Eigen::Vector3d w = R.transpose() * truth.omega_ie_n + truth.gyro_bias_rad_s;
    const Eigen::Vector3d f = -(R.transpose() * truth.g_n) + truth.accel_bias_m_s2;
    const double root_t = std::sqrt(pose.duration_s);
    const NoiseModel noise = NoiseModel::kvh1750();
    EXPECT_LT((pose.gyro_mean_rad_s - w).cwiseAbs().maxCoeff(),
              5 * noise.gyro_arw_rad_sqrt_s / root_t);
    EXPECT_LT((pose.accel_mean_m_s2 - f).cwiseAbs().maxCoeff(),
              5 * noise.accel_vrw_m_s_sqrt_s / root_t);
    // AND the noise measured inside it is the simulated density (57 dof: within 30 %)
    EXPECT_GE(pose.noise_dof, 55u);
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(pose.gyro_density_rad_sqrt_s[i] / noise.gyro_arw_rad_sqrt_s, 1.0, 0.3) << p;
      EXPECT_NEAR(pose.accel_density_m_s_sqrt_s[i] / noise.accel_vrw_m_s_sqrt_s, 1.0, 0.3) << p;
    }
  }
  // AND the turns are the 11 motion intervals between them
  std::size_t motion = 0;
  for (const auto& i : detector.intervals()) motion += i.kind == IntervalKind::kMotion ? 1 : 0;
  EXPECT_EQ(motion, 11u);
  EXPECT_NEAR(detector.gyro_variance_ratio(), 1.0, 0.1);
  EXPECT_NEAR(detector.accel_variance_ratio(), 1.0, 0.1);
  EXPECT_EQ(detector.samples(), 775000u);
}

TEST(StaticDetector, ShortHoldIsRejectedWithItsDurationAndTheMinimum) {
  // GIVEN three poses, the middle one held for 6 s only
  SimConfig config;
  config.poses = {{0, 0, 0, 30, 0}, {90, 0, 180, 6, 3}, {180, 90, 0, 30, 3}};
  config.speed = hal::PlaybackSpeed::max();
  const StaticDetector detector = caltest::detect(config);
  // THEN two poses, and the short one is reported as too short, with its length
  ASSERT_EQ(detector.poses().size(), 2u);
  bool found = false;
  for (const auto& i : detector.intervals()) {
    if (i.kind != IntervalKind::kTooShort) continue;
    found = true;
    EXPECT_NEAR(i.t_start_s, 33.0, 1.01);
    EXPECT_NE(i.reason.find("shorter than the 10.0 s minimum pose"), std::string::npos) << i.reason;
  }
  EXPECT_TRUE(found);
  const std::string summary = joined(detector.rejection_summary());
  EXPECT_NE(summary.find("1 still interval(s) shorter than the 10.0 s minimum pose (at 3"),
            std::string::npos)
      << summary;
  // AND with a 5 s minimum it is kept
  StaticDetectorConfig relaxed;
  relaxed.min_pose_s = 3.0;
  EXPECT_EQ(caltest::detect(config, relaxed).poses().size(), 3u);
}

TEST(StaticDetector, BumpInsideAHoldSplitsThePose) {
  // GIVEN a hold interrupted by a quick 2 deg nudge (0.3 s) after 25 s
  SimConfig config;
  config.poses = {{0, 0, 0, 25, 0}, {0, 2, 0, 25, 0.3}};
  const StaticDetector detector = caltest::detect(config);
  // THEN two poses on either side of a motion interval around 25 s
  ASSERT_EQ(detector.poses().size(), 2u) << joined(detector.rejection_summary());
  EXPECT_LT(static_cast<double>(detector.poses()[0].t_end_ns) * 1e-9, 25.0);
  EXPECT_GT(static_cast<double>(detector.poses()[1].t_start_ns) * 1e-9, 25.3);
}

TEST(StaticDetector, SlowSteadyTurnIsMotionEvenWithoutVariance) {
  // GIVEN a pose, then a slow 3 deg turn over 30 s (0.1 deg/s: the gyro is steady, so its
  // variance stays at the noise level), then a pose
  SimConfig config;
  config.poses = {{0, 0, 0, 20, 0}, {3, 0, 0, 20, 30}};
  const StaticDetector detector = caltest::detect(config);
  // THEN the turn is not a pose: its blocks fail the earth-rate check and say so
  ASSERT_EQ(detector.poses().size(), 2u) << joined(detector.rejection_summary());
  bool turning = false;
  for (const auto& i : detector.intervals()) {
    if (i.kind == IntervalKind::kMotion && i.reason.find("turning") != std::string::npos) {
      turning = true;
      EXPECT_LT(i.t_start_s, 26.0);
      EXPECT_GT(i.t_end_s, 44.0);
    }
  }
  EXPECT_TRUE(turning) << joined(detector.rejection_summary());
}

TEST(StaticDetector, GapInTheStampsEndsThePose) {
  // GIVEN 20 s still, 3 s without samples, 20 s still (same attitude)
  StaticDetector detector({}, EarthModel(49.0, 0.0));
  SimConfig config;
  config.duration_s = 43.0;
  hal::sim::SimSampleSource source(config);
  hal::ImuSample s;
  while (source.read(s, std::chrono::milliseconds(0)) == hal::ReadStatus::kSample) {
    if (s.t_ns >= 20'000'000'000 && s.t_ns < 23'000'000'000) continue;
    detector.add(caltest::to_measurement(s));
  }
  detector.finish();
  // THEN two poses and a gap interval of 3 s
  ASSERT_EQ(detector.poses().size(), 2u);
  bool gap = false;
  for (const auto& i : detector.intervals()) {
    if (i.kind == IntervalKind::kGap) {
      gap = true;
      EXPECT_NEAR(i.t_end_s - i.t_start_s, 3.001, 1e-6);
    }
  }
  EXPECT_TRUE(gap);
  EXPECT_NE(joined(detector.rejection_summary()).find("1 gap(s)"), std::string::npos);
}

TEST(StaticDetector, DataNoisierThanTheModelFindsNoPoseAndSaysWhy) {
  // GIVEN a still recording whose gyro is 4x noisier than the KVH 1750 model (16x variance)
  SimConfig config;
  config.duration_s = 30.0;
  config.arw_deg_sqrt_h = 0.048;
  const StaticDetector detector = caltest::detect(config);
  // THEN no pose, and the summary points at the noise model and the allan tool
  EXPECT_TRUE(detector.poses().empty());
  const std::string summary = joined(detector.rejection_summary());
  EXPECT_NE(summary.find("variance"), std::string::npos) << summary;
  EXPECT_NE(summary.find("noisier than the noise model"), std::string::npos) << summary;
  EXPECT_NE(summary.find("gyrocompass allan"), std::string::npos) << summary;
  EXPECT_NEAR(detector.gyro_variance_ratio(), 16.0, 1.5);
  // AND with the measured noise configured, the recording is one pose
  StaticDetectorConfig measured;
  measured.noise = NoiseModel::from_datasheet(0.048, 0.12);
  EXPECT_EQ(caltest::detect(config, measured).poses().size(), 1u);
}

TEST(StaticDetector, InvalidSamplesAreSkippedAndCounted) {
  StaticDetector detector({}, EarthModel(49.0, 0.0));
  SimConfig config;
  config.duration_s = 15.0;
  hal::sim::SimSampleSource source(config);
  hal::ImuSample s;
  std::uint64_t n = 0;
  while (source.read(s, std::chrono::milliseconds(0)) == hal::ReadStatus::kSample) {
    ImuMeasurement m = caltest::to_measurement(s);
    if (++n % 100 == 0) m.valid = false;
    if (n % 333 == 0) m.accel_m_s2[1] = std::nan("");
    detector.add(m);
  }
  detector.finish();
  EXPECT_EQ(detector.samples(), 15000u);
  EXPECT_EQ(detector.invalid_samples(), 150u + 45u);  // multiples of 100, of 333 (none of both)
  EXPECT_EQ(detector.poses().size(), 1u);
}

TEST(StaticDetector, ConfigOutOfRangeIsNamed) {
  StaticDetectorConfig bad;
  bad.min_pose_s = 0.5;
  try {
    StaticDetector detector(bad, EarthModel(49.0, 0.0));
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("min_pose_s = 0.5 is outside [1, 1e5] s"),
              std::string::npos)
        << e.what();
  }
  bad = {};
  bad.noise.gyro_arw_rad_sqrt_s = 0.0;
  EXPECT_THROW(StaticDetector(bad, EarthModel(49.0, 0.0)), std::invalid_argument);
}

}  // namespace
}  // namespace gyrocompass::estimator
