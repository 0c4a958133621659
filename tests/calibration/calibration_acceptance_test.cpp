// Acceptance of the calibration issue on simulated KVH 1750 campaigns at 49 deg N:
//  - 12 poses x 60 s, gyro biases ~1 deg/h and accelerometer biases ~2 mg per axis: every
//    estimated bias within 3 reported sigmas of the truth (seed 1), and the reported sigmas
//    within a factor 2 of the empirical scatter over 20 seeds;
//  - 30 s north seeking with that calibration applied: RMS heading error within 1.3x of the
//    white-noise floor over 20 seeds; without it, several degrees;
//  - the joint estimator's gyro-bias error is measurably smaller than --method paper's.
// The whole estimator chain runs (multi-pose simulator -> static detector -> calibration ->
// StaticAligner); samples come from SimSampleSource (the decoder's numbers without the byte
// path, proven bit-identical in sim_multi_pose_test.cpp).
#include <gtest/gtest.h>

#include <GeographicLib/Constants.hpp>
#include <cmath>
#include <cstdio>
#include <random>

#include "calibration_support.hpp"
#include "gyrocompass/estimator/alignment/static_aligner.hpp"

namespace gyrocompass::estimator {
namespace {

using caltest::kDeg;
using caltest::kM_S2PerMg;
using caltest::kRadSPerDegH;

constexpr double kLatitudeDeg = 49.0;
constexpr double kWindowS = 30.0;
constexpr int kSeeds = 20;

struct Truth {
  Eigen::Vector3d gyro_bias_rad_s;
  Eigen::Vector3d accel_bias_m_s2;
};

/// Biases of "about 1 deg/h" and "about 2 mg" per axis: random sign, size 0.7..1.3 deg/h and
/// 1.4..2.6 mg, drawn per seed.
Truth biases_for(std::uint64_t seed, hal::sim::SimConfig& config) {
  std::mt19937_64 rng(seed * 7919);
  std::uniform_real_distribution<double> size(0.7, 1.3);
  std::bernoulli_distribution negative(0.5);
  for (std::size_t i = 0; i < 3; ++i) {
    config.gyro_bias_deg_h[i] = (negative(rng) ? -1.0 : 1.0) * size(rng);
    config.accel_bias_mg[i] = (negative(rng) ? -2.0 : 2.0) * size(rng);
  }
  Truth t;
  for (int i = 0; i < 3; ++i) {
    t.gyro_bias_rad_s[i] = config.gyro_bias_deg_h[static_cast<std::size_t>(i)] * kRadSPerDegH;
    t.accel_bias_m_s2[i] = config.accel_bias_mg[static_cast<std::size_t>(i)] * kM_S2PerMg;
  }
  return t;
}

double wrap_pi(double a) { return std::remainder(a, 2.0 * std::numbers::pi); }

TEST(CalibrationAcceptance, TwelvePoseCampaignsCalibrateNorthSeekingToTheNoiseFloor) {
  const EarthModel earth(kLatitudeDeg, 0.0);
  Eigen::Array3d z2_gyro = Eigen::Array3d::Zero();
  Eigen::Array3d z2_accel = Eigen::Array3d::Zero();
  Eigen::Array3d err2_gyro = Eigen::Array3d::Zero();
  Eigen::Array3d err2_accel = Eigen::Array3d::Zero();
  Eigen::Array3d var_gyro = Eigen::Array3d::Zero();  // mean reported variance
  Eigen::Array3d var_accel = Eigen::Array3d::Zero();
  double err2_joint_total = 0.0;
  double err2_paper_total = 0.0;
  double max_abs_z = 0.0;
  double sum_sq_calibrated = 0.0;
  double sum_sq_uncalibrated = 0.0;

  for (int seed = 1; seed <= kSeeds; ++seed) {
    // GIVEN a 12-pose campaign (60 s holds, 5 s turns) with this seed's biases
    hal::sim::SimConfig campaign = caltest::twelve_pose_campaign(static_cast<std::uint64_t>(seed));
    const Truth truth = biases_for(static_cast<std::uint64_t>(seed), campaign);
    // WHEN segmented and calibrated, jointly (default) and as in the paper
    const StaticDetector detector = caltest::detect(campaign);
    ASSERT_EQ(detector.poses().size(), 12u) << "seed " << seed;
    const CalibrationResult joint = calibrate_biases(detector.poses(), earth);
    CalibrationOptions paper_options;
    paper_options.method = CalibrationMethod::kPaper;
    const CalibrationResult paper = calibrate_biases(detector.poses(), earth, paper_options);
    ASSERT_TRUE(joint.ok) << joint.reason;
    ASSERT_TRUE(paper.ok) << paper.reason;

    const Eigen::Array3d eg = (joint.gyro_bias_rad_s - truth.gyro_bias_rad_s).array();
    const Eigen::Array3d ea = (joint.accel_bias_m_s2 - truth.accel_bias_m_s2).array();
    const Eigen::Array3d zg = eg / joint.gyro_bias_std_rad_s.array();
    const Eigen::Array3d za = ea / joint.accel_bias_std_m_s2.array();
    if (seed == 1) {
      // THEN (the recording) every bias is within 3 of its sigmas of the truth
      std::printf(
          "seed 1: gyro bias error (%.4f, %.4f, %.4f) deg/h, sigma (%.4f, %.4f, %.4f) "
          "deg/h; accel bias error (%.4f, %.4f, %.4f) mg, sigma (%.4f, %.4f, %.4f) mg\n",
          eg[0] / kRadSPerDegH, eg[1] / kRadSPerDegH, eg[2] / kRadSPerDegH,
          joint.gyro_bias_std_rad_s[0] / kRadSPerDegH, joint.gyro_bias_std_rad_s[1] / kRadSPerDegH,
          joint.gyro_bias_std_rad_s[2] / kRadSPerDegH, ea[0] / kM_S2PerMg, ea[1] / kM_S2PerMg,
          ea[2] / kM_S2PerMg, joint.accel_bias_std_m_s2[0] / kM_S2PerMg,
          joint.accel_bias_std_m_s2[1] / kM_S2PerMg, joint.accel_bias_std_m_s2[2] / kM_S2PerMg);
      for (int i = 0; i < 3; ++i) {
        EXPECT_LE(std::abs(zg[i]), 3.0) << "gyro axis " << i;
        EXPECT_LE(std::abs(za[i]), 3.0) << "accel axis " << i;
      }
    }
    z2_gyro += zg.square();
    z2_accel += za.square();
    err2_gyro += eg.square();
    err2_accel += ea.square();
    var_gyro += joint.gyro_bias_std_rad_s.array().square();
    var_accel += joint.accel_bias_std_m_s2.array().square();
    max_abs_z = std::max({max_abs_z, zg.abs().maxCoeff(), za.abs().maxCoeff()});
    err2_joint_total += eg.square().sum();
    err2_paper_total += (paper.gyro_bias_rad_s - truth.gyro_bias_rad_s).squaredNorm();

    // AND a 30 s north-seeking recording with the same biases, another seed, aligned with and
    // without the calibration (the same samples through two aligners)
    hal::sim::SimConfig still;
    still.lat_deg = kLatitudeDeg;
    still.heading_deg = std::fmod(seed * 47.3, 360.0);
    still.pitch_deg = ((seed * 7) % 11) - 5.0;
    still.roll_deg = ((seed * 5) % 13) - 6.0;
    still.duration_s = kWindowS;
    still.gyro_bias_deg_h = campaign.gyro_bias_deg_h;
    still.accel_bias_mg = campaign.accel_bias_mg;
    still.seed = 1000 + static_cast<std::uint64_t>(seed);
    AlignerConfig calibrated;
    calibrated.window_s = kWindowS;
    calibrated.gyro_bias_rad_s = joint.gyro_bias_rad_s;
    calibrated.accel_bias_m_s2 = joint.accel_bias_m_s2;
    AlignerConfig uncalibrated;
    uncalibrated.window_s = kWindowS;
    StaticAligner with_cal(calibrated, earth);
    StaticAligner without_cal(uncalibrated, earth);
    hal::sim::SimSampleSource source(still);
    hal::ImuSample s;
    while (source.read(s, std::chrono::milliseconds(0)) == hal::ReadStatus::kSample) {
      const ImuMeasurement m = caltest::to_measurement(s);
      with_cal.add(m);
      without_cal.add(m);
    }
    ASSERT_EQ(with_cal.solution().state, AlignmentState::kAligned);
    const double e_cal =
        wrap_pi(with_cal.solution().attitude.heading_rad - still.heading_deg * kDeg);
    const double e_raw =
        wrap_pi(without_cal.solution().attitude.heading_rad - still.heading_deg * kDeg);
    sum_sq_calibrated += e_cal * e_cal;
    sum_sq_uncalibrated += e_raw * e_raw;
  }

  const Eigen::Array3d scatter_gyro = (err2_gyro / kSeeds).sqrt();
  const Eigen::Array3d scatter_accel = (err2_accel / kSeeds).sqrt();
  const Eigen::Array3d sigma_gyro = (var_gyro / kSeeds).sqrt();
  const Eigen::Array3d sigma_accel = (var_accel / kSeeds).sqrt();
  const double omega = GeographicLib::Constants::WGS84_omega<double>();
  const double floor_rad = NoiseModel::kvh1750().gyro_arw_rad_sqrt_s /
                           (std::sqrt(kWindowS) * omega * std::cos(kLatitudeDeg * kDeg));
  const double rms_cal = std::sqrt(sum_sq_calibrated / kSeeds);
  const double rms_raw = std::sqrt(sum_sq_uncalibrated / kSeeds);
  const double joint_vs_paper = std::sqrt(err2_joint_total / err2_paper_total);
  std::printf(
      "over %d seeds: gyro sigma/scatter (%.2f, %.2f, %.2f), accel sigma/scatter "
      "(%.2f, %.2f, %.2f), max |z| %.2f\n",
      kSeeds, sigma_gyro[0] / scatter_gyro[0], sigma_gyro[1] / scatter_gyro[1],
      sigma_gyro[2] / scatter_gyro[2], sigma_accel[0] / scatter_accel[0],
      sigma_accel[1] / scatter_accel[1], sigma_accel[2] / scatter_accel[2], max_abs_z);
  std::printf("gyro bias RMS error: joint %.4f deg/h, paper %.4f deg/h (ratio %.2f)\n",
              std::sqrt(err2_joint_total / (3 * kSeeds)) / kRadSPerDegH,
              std::sqrt(err2_paper_total / (3 * kSeeds)) / kRadSPerDegH, joint_vs_paper);
  std::printf(
      "30 s north seeking at 49 deg: floor %.3f deg, RMS calibrated %.3f deg (%.2fx), "
      "uncalibrated %.2f deg\n",
      floor_rad / kDeg, rms_cal / kDeg, rms_cal / floor_rad, rms_raw / kDeg);

  // THEN the reported sigmas are within a factor 2 of the scatter, for all six biases
  for (int i = 0; i < 3; ++i) {
    EXPECT_GT(sigma_gyro[i] / scatter_gyro[i], 0.5) << i;
    EXPECT_LT(sigma_gyro[i] / scatter_gyro[i], 2.0) << i;
    EXPECT_GT(sigma_accel[i] / scatter_accel[i], 0.5) << i;
    EXPECT_LT(sigma_accel[i] / scatter_accel[i], 2.0) << i;
  }
  EXPECT_LT(max_abs_z, 4.5);
  // AND the joint estimator beats the paper's magnitude-only estimator measurably
  EXPECT_LT(joint_vs_paper, 0.85);
  // AND calibrated 30 s north seeking is at the noise floor; uncalibrated it is degrees off
  EXPECT_LE(rms_cal, 1.3 * floor_rad);
  EXPECT_GE(rms_raw, 3.0 * kDeg);
}

}  // namespace
}  // namespace gyrocompass::estimator
