// calibrate_biases() on synthetic pose means (exact truth + Gaussian averaging noise), so that
// every property is checked against a known answer: exact recovery, the sign of the vertical
// earth-rate constraint, honest sigmas, observability refusals, the robust loss, the
// 9-parameter accelerometer model.
#include "gyrocompass/estimator/calibration/bias_calibration.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "calibration_support.hpp"
#include "gyrocompass/hal/sim/pose_schedule.hpp"
#include "gyrocompass/hal/sim/sim_pose.hpp"

namespace gyrocompass::estimator {
namespace {

using caltest::kDeg;
using caltest::kM_S2PerMg;
using caltest::kRadSPerDegH;

std::vector<Eigen::Matrix3d> attitudes(const std::vector<hal::sim::SimPose>& poses) {
  std::vector<Eigen::Matrix3d> out;
  for (const auto& p : poses) {
    out.push_back(hal::sim::attitude_from_euler_deg(p.heading_deg, p.pitch_deg, p.roll_deg));
  }
  return out;
}

/// Poses a static IMU with attitudes R would average over T seconds: earth rate and gravity in
/// the body, biases, accelerometer raw = M^-1 f + b_a, plus white noise of `noise` averaged
/// over T when `rng` is given. noise_dof = 0: the calibration weights with options.noise.
std::vector<StaticPose> synthetic(const EarthModel& earth, const std::vector<Eigen::Matrix3d>& R,
                                  const Eigen::Vector3d& gyro_bias,
                                  const Eigen::Vector3d& accel_bias, double T_s,
                                  std::mt19937_64* rng,
                                  const Eigen::Matrix3d& M = Eigen::Matrix3d::Identity(),
                                  const NoiseModel& noise = NoiseModel::kvh1750()) {
  std::normal_distribution<double> n01;
  std::vector<StaticPose> poses;
  for (const auto& r : R) {
    StaticPose p;
    p.duration_s = T_s;
    p.samples = static_cast<std::uint64_t>(T_s * 1000.0);
    p.gyro_mean_rad_s = r.transpose() * earth.omega_ie_n_rad_s() + gyro_bias;
    p.accel_mean_m_s2 = M.inverse() * (-(r.transpose() * earth.gravity_n_m_s2())) + accel_bias;
    if (rng) {
      for (int i = 0; i < 3; ++i) {
        p.gyro_mean_rad_s[i] += noise.gyro_arw_rad_sqrt_s / std::sqrt(T_s) * n01(*rng);
        p.accel_mean_m_s2[i] += noise.accel_vrw_m_s_sqrt_s / std::sqrt(T_s) * n01(*rng);
      }
    }
    poses.push_back(p);
  }
  return poses;
}

const Eigen::Vector3d kGyroBias = Eigen::Vector3d(1.0, -0.8, 1.2) * kRadSPerDegH;
const Eigen::Vector3d kAccelBias = Eigen::Vector3d(2.0, -1.5, 2.5) * kM_S2PerMg;

CalibrationOptions with(CalibrationMethod method, AccelModel model = AccelModel::kBias) {
  CalibrationOptions o;
  o.method = method;
  o.accel_model = model;
  return o;
}

TEST(BiasCalibration, NoiseFreePosesGiveTheBiasesExactly) {
  // GIVEN the 12 calibration attitudes, noise-free, at three latitudes
  for (const double lat : {49.0, -20.0, 0.0}) {
    const EarthModel earth(lat, 100.0);
    const auto poses = synthetic(earth, attitudes(hal::sim::calibration_poses_12()), kGyroBias,
                                 kAccelBias, 60.0, nullptr);
    for (const auto method : {CalibrationMethod::kJoint, CalibrationMethod::kPaper}) {
      // WHEN calibrated
      const CalibrationResult r = calibrate_biases(poses, earth, with(method));
      ASSERT_TRUE(r.ok) << r.reason;
      // THEN both biases come out to rounding, and every residual vanishes: in particular the
      // vertical one, (w - b_w) . u = +Omega sin(lat) with u = the specific force direction (up)
      EXPECT_LT((r.gyro_bias_rad_s - kGyroBias).norm(), 1e-12) << lat << to_string(method);
      EXPECT_LT((r.accel_bias_m_s2 - kAccelBias).norm(), 1e-10) << lat;
      for (const PoseResidual& res : r.residuals) {
        EXPECT_LT(std::abs(res.gyro_vertical_rad_s), 1e-14);
        EXPECT_LT(std::abs(res.gyro_magnitude_rad_s), 1e-14);
        EXPECT_LT(std::abs(res.accel_magnitude_m_s2), 1e-11);
      }
      EXPECT_EQ(r.poses, 12u);
      EXPECT_STREQ(to_string(r.method), method == CalibrationMethod::kJoint ? "joint" : "paper");
    }
  }
}

TEST(BiasCalibration, ReportedSigmasMatchTheScatterAndJointBeatsPaper) {
  // GIVEN 300 noisy 12-pose campaigns (60 s per pose, KVH 1750 noise) at 49 deg
  const EarthModel earth(49.0, 0.0);
  const auto R = attitudes(hal::sim::calibration_poses_12());
  std::mt19937_64 rng(42);
  constexpr int kTrials = 300;
  Eigen::Array3d z2_joint = Eigen::Array3d::Zero();
  Eigen::Array3d z2_accel = Eigen::Array3d::Zero();
  Eigen::Array3d err2_joint = Eigen::Array3d::Zero();
  Eigen::Array3d err2_paper = Eigen::Array3d::Zero();
  Eigen::Array3d z2_paper = Eigen::Array3d::Zero();
  for (int t = 0; t < kTrials; ++t) {
    const auto poses = synthetic(earth, R, kGyroBias, kAccelBias, 60.0, &rng);
    const auto joint = calibrate_biases(poses, earth, with(CalibrationMethod::kJoint));
    const auto paper = calibrate_biases(poses, earth, with(CalibrationMethod::kPaper));
    ASSERT_TRUE(joint.ok && paper.ok) << joint.reason << paper.reason;
    const Eigen::Array3d ej = (joint.gyro_bias_rad_s - kGyroBias).array();
    const Eigen::Array3d ep = (paper.gyro_bias_rad_s - kGyroBias).array();
    const Eigen::Array3d ea = (joint.accel_bias_m_s2 - kAccelBias).array();
    z2_joint += (ej / joint.gyro_bias_std_rad_s.array()).square();
    z2_paper += (ep / paper.gyro_bias_std_rad_s.array()).square();
    z2_accel += (ea / joint.accel_bias_std_m_s2.array()).square();
    err2_joint += ej.square();
    err2_paper += ep.square();
  }
  const Eigen::Array3d rz_joint = (z2_joint / kTrials).sqrt();
  const Eigen::Array3d rz_paper = (z2_paper / kTrials).sqrt();
  const Eigen::Array3d rz_accel = (z2_accel / kTrials).sqrt();
  const Eigen::Array3d ratio = (err2_joint / err2_paper).sqrt();
  std::printf(
      "RMS z gyro joint (%.2f %.2f %.2f) paper (%.2f %.2f %.2f) accel (%.2f %.2f %.2f); "
      "gyro error joint/paper (%.2f %.2f %.2f)\n",
      rz_joint[0], rz_joint[1], rz_joint[2], rz_paper[0], rz_paper[1], rz_paper[2], rz_accel[0],
      rz_accel[1], rz_accel[2], ratio[0], ratio[1], ratio[2]);
  // THEN the sigmas are honest: errors / sigma have an RMS near 1 (the covariance is scaled by
  // max(1, chi2/dof), which can only widen it)
  for (int i = 0; i < 3; ++i) {
    EXPECT_GT(rz_joint[i], 0.8);
    EXPECT_LT(rz_joint[i], 1.15);
    EXPECT_GT(rz_paper[i], 0.8);
    EXPECT_LT(rz_paper[i], 1.15);
    EXPECT_GT(rz_accel[i], 0.8);
    EXPECT_LT(rz_accel[i], 1.15);
    // AND the vertical constraint makes the gyro bias measurably better than magnitudes alone
    EXPECT_LT(ratio[i], 0.85);
  }
}

TEST(BiasCalibration, TooFewPosesAreRefusedWithFoundAndNeeded) {
  const EarthModel earth(49.0, 0.0);
  auto R = attitudes(hal::sim::calibration_poses_12());
  R.resize(5);
  const auto r = calibrate_biases(synthetic(earth, R, kGyroBias, kAccelBias, 60, nullptr), earth);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.reason.find("found 5 static poses, need 6"), std::string::npos) << r.reason;
  // The 9-parameter model needs 12 by default.
  R = attitudes(hal::sim::calibration_poses_12());
  R.resize(11);
  const auto full =
      calibrate_biases(synthetic(earth, R, kGyroBias, kAccelBias, 60, nullptr), earth,
                       with(CalibrationMethod::kJoint, AccelModel::kScaleMisalignment));
  EXPECT_FALSE(full.ok);
  EXPECT_NE(full.reason.find("found 11 static poses, need 12"), std::string::npos) << full.reason;
}

TEST(BiasCalibration, LevelPosesLeaveTheAccelerometerUnobservable) {
  // GIVEN eight level poses at different headings: gravity always along body z
  const EarthModel earth(49.0, 0.0);
  std::vector<Eigen::Matrix3d> R;
  for (int k = 0; k < 8; ++k) R.push_back(hal::sim::attitude_from_euler_deg(45.0 * k, 0.0, 0.0));
  const auto r = calibrate_biases(synthetic(earth, R, kGyroBias, kAccelBias, 60, nullptr), earth);
  // THEN refused, naming the sensor, the condition number and the weak direction (x or y)
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.reason.find("accelerometer calibration is not observable from these 8 poses: "
                          "condition number"),
            std::string::npos)
      << r.reason;
  EXPECT_NE(r.reason.find("exceeds 100"), std::string::npos) << r.reason;
  EXPECT_NE(r.reason.find("turn the IMU"), std::string::npos) << r.reason;
  EXPECT_GT(r.accel_condition, 100.0);
}

TEST(BiasCalibration, TurnsAboutTheEarthAxisHideTheGyroFromMagnitudesButNotFromJoint) {
  // GIVEN poses that differ only by rotations about the earth's axis: the earth rate in the
  // body never changes, while gravity does
  const EarthModel earth(49.0, 0.0);
  const Eigen::Vector3d axis_n = earth.omega_ie_n_rad_s().normalized();
  const Eigen::Matrix3d R0 = hal::sim::attitude_from_euler_deg(20.0, 10.0, -5.0);
  std::vector<Eigen::Matrix3d> R;
  for (int k = 0; k < 8; ++k) R.push_back(Eigen::AngleAxisd(k * 45.0 * kDeg, axis_n) * R0);
  const auto poses = synthetic(earth, R, kGyroBias, kAccelBias, 60, nullptr);
  // WHEN calibrated with magnitudes only: refused, the gyro is not observable
  const auto paper = calibrate_biases(poses, earth, with(CalibrationMethod::kPaper));
  EXPECT_FALSE(paper.ok);
  EXPECT_NE(paper.reason.find("gyro calibration is not observable"), std::string::npos)
      << paper.reason;
  // AND with the vertical constraint: the changing vertical pins the bias down
  const auto joint = calibrate_biases(poses, earth, with(CalibrationMethod::kJoint));
  ASSERT_TRUE(joint.ok) << joint.reason;
  EXPECT_LT((joint.gyro_bias_rad_s - kGyroBias).norm(), 1e-12);
}

TEST(BiasCalibration, HuberLossResistsAnOutlierPose) {
  // GIVEN 12 noisy poses, one of which was disturbed: its accelerometer mean is off by 0.5 mg
  // along its own gravity direction (40 sigma) and its gyro by 0.3 deg/h
  const EarthModel earth(49.0, 0.0);
  std::mt19937_64 rng(5);
  auto poses = synthetic(earth, attitudes(hal::sim::calibration_poses_12()), kGyroBias, kAccelBias,
                         60.0, &rng);
  StaticPose& bad = poses[6];
  bad.accel_mean_m_s2 += bad.accel_mean_m_s2.normalized() * 0.5 * kM_S2PerMg;
  bad.gyro_mean_rad_s += bad.gyro_mean_rad_s.normalized() * 0.3 * kRadSPerDegH;
  CalibrationOptions plain;
  plain.huber_k = 0.0;
  // WHEN calibrated with plain least squares and with the default Huber loss
  const auto ls = calibrate_biases(poses, earth, plain);
  const auto robust = calibrate_biases(poses, earth);
  ASSERT_TRUE(ls.ok && robust.ok);
  // THEN the robust fit is much closer to the truth and has down-weighted that pose
  const double ls_error = (ls.accel_bias_m_s2 - kAccelBias).norm();
  const double robust_error = (robust.accel_bias_m_s2 - kAccelBias).norm();
  std::printf(
      "accel bias error: least squares %.4f mg, Huber %.4f mg; weight of the bad pose "
      "%.3f; gyro error %.4f vs %.4f deg/h\n",
      ls_error / kM_S2PerMg, robust_error / kM_S2PerMg, robust.residuals[6].accel_weight,
      (ls.gyro_bias_rad_s - kGyroBias).norm() / kRadSPerDegH,
      (robust.gyro_bias_rad_s - kGyroBias).norm() / kRadSPerDegH);
  EXPECT_LT(robust_error, 0.5 * ls_error);
  EXPECT_LT(robust.residuals[6].accel_weight, 0.2);
  EXPECT_LT(robust.residuals[6].gyro_weight, 0.5);
  for (std::size_t i = 0; i < poses.size(); ++i) {
    if (i != 6) {
      EXPECT_GT(robust.residuals[i].accel_weight, 0.5) << i;
    }
  }
  // AND the residuals point at the disturbed pose
  EXPECT_GT(std::abs(robust.residuals[6].accel_magnitude_m_s2), 0.3 * kM_S2PerMg);
}

TEST(BiasCalibration, NineParameterModelRecoversScaleAndMisalignment) {
  // GIVEN an accelerometer with scale errors (-700 .. +800 ppm) and non-orthogonality
  // (up to 0.5 mrad), 18 poses (the 12 plus six more tilts), 120 s each
  const EarthModel earth(49.0, 0.0);
  Eigen::Matrix3d M;
  M << 1.0005, 3e-4, -2e-4,  //
      0.0, 0.9993, 5e-4,     //
      0.0, 0.0, 1.0008;
  auto set = hal::sim::calibration_poses_12();
  for (const auto& extra : std::vector<hal::sim::SimPose>{{10, 60, 30, 0, 0},
                                                          {110, -20, -100, 0, 0},
                                                          {200, 70, 170, 0, 0},
                                                          {290, -70, -30, 0, 0},
                                                          {50, 30, 100, 0, 0},
                                                          {240, -40, -160, 0, 0}}) {
    set.push_back(extra);
  }
  std::mt19937_64 rng(11);
  const auto poses = synthetic(earth, attitudes(set), kGyroBias, kAccelBias, 120.0, &rng, M);
  // WHEN fitted with the 9-parameter model
  const auto full = calibrate_biases(
      poses, earth, with(CalibrationMethod::kJoint, AccelModel::kScaleMisalignment));
  ASSERT_TRUE(full.ok) << full.reason;
  // THEN bias, scale and misalignment are within 4 sigma of the truth, with small sigmas
  for (int i = 0; i < 3; ++i) {
    EXPECT_LT(std::abs(full.accel_bias_m_s2[i] - kAccelBias[i]), 4 * full.accel_bias_std_m_s2[i]);
    for (int j = i; j < 3; ++j) {
      EXPECT_LT(std::abs(full.accel_matrix(i, j) - M(i, j)),
                4 * full.accel_matrix_std(i, j) + 1e-12)
          << i << j << " got " << full.accel_matrix(i, j);
      EXPECT_LT(full.accel_matrix_std(i, j), 5e-5);
    }
  }
  EXPECT_LT(full.accel_chi2_dof, 3.0);
  // AND the bias-only model on the same data does not fit: chi2 far above 1, residuals of the
  // size of the scale errors, its sigmas widened accordingly
  const auto bias_only = calibrate_biases(poses, earth);
  ASSERT_TRUE(bias_only.ok);
  EXPECT_GT(bias_only.accel_chi2_dof, 100.0);
  EXPECT_GT(bias_only.accel_residual_rms_m_s2, 10.0 * full.accel_residual_rms_m_s2);
  EXPECT_GT(bias_only.accel_bias_std_m_s2.minCoeff(), 3.0 * full.accel_bias_std_m_s2.maxCoeff());
}

TEST(BiasCalibration, OptionsOutOfRangeThrow) {
  const EarthModel earth(49.0, 0.0);
  const std::vector<StaticPose> none;
  CalibrationOptions o;
  o.max_condition = 1.0;
  EXPECT_THROW((void)calibrate_biases(none, earth, o), std::invalid_argument);
  o = {};
  o.min_poses = 3;
  EXPECT_THROW((void)calibrate_biases(none, earth, o), std::invalid_argument);
  o = {};
  o.huber_k = -1.0;
  EXPECT_THROW((void)calibrate_biases(none, earth, o), std::invalid_argument);
}

}  // namespace
}  // namespace gyrocompass::estimator
