// ROS frame conversions (REP 103 / 145): NED/FRD <-> ENU/FLU on attitudes whose ROS picture is
// known by construction (where the nose, the left side and the top of the body point in ENU).

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "gyrocompass/estimator/alignment/triad.hpp"
#include "gyrocompass/estimator/ros_frames.hpp"

namespace gyrocompass::estimator {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kRadPerDeg = kPi / 180.0;

const Eigen::Vector3d kForward(1.0, 0.0, 0.0);  // FLU body axes
const Eigen::Vector3d kLeft(0.0, 1.0, 0.0);
const Eigen::Vector3d kUp(0.0, 0.0, 1.0);
const Eigen::Vector3d kEast(1.0, 0.0, 0.0);  // ENU world axes
const Eigen::Vector3d kNorth(0.0, 1.0, 0.0);
const Eigen::Vector3d kZenith(0.0, 0.0, 1.0);

Eigen::Matrix3d R_enu_flu(double roll_deg, double pitch_deg, double heading_deg) {
  return R_enu_flu_from_R_nb(
      rotation_from_euler(roll_deg * kRadPerDeg, pitch_deg * kRadPerDeg, heading_deg * kRadPerDeg));
}

// ZYX angles of a rotation (as ROS's tf2 getRPY gives them), written out independently.
Eigen::Vector3d zyx_rpy(const Eigen::Matrix3d& R) {
  return {std::atan2(R(2, 1), R(2, 2)), -std::asin(R(2, 0)), std::atan2(R(1, 0), R(0, 0))};
}

void expect_vector_near(const Eigen::Vector3d& actual, const Eigen::Vector3d& expected) {
  EXPECT_LT((actual - expected).norm(), 1e-12)
      << actual.transpose() << " vs " << expected.transpose();
}

TEST(RosFrames, ChangesOfCoordinatesAreProperRotationsAndTheirOwnInverse) {
  for (const Eigen::Matrix3d& c : {C_enu_ned(), C_flu_frd()}) {
    EXPECT_NEAR(c.determinant(), 1.0, 1e-15);
    EXPECT_TRUE((c * c).isIdentity(1e-15));
  }
  expect_vector_near(C_enu_ned() * Eigen::Vector3d(1.0, 0.0, 0.0), kNorth);    // north
  expect_vector_near(C_enu_ned() * Eigen::Vector3d(0.0, 1.0, 0.0), kEast);     // east
  expect_vector_near(C_enu_ned() * Eigen::Vector3d(0.0, 0.0, 1.0), -kZenith);  // down
}

TEST(RosFrames, LevelHeadingNorthPointsTheNoseNorthAndTheLeftSideWest) {
  const Eigen::Matrix3d R = R_enu_flu(0.0, 0.0, 0.0);
  expect_vector_near(R * kForward, kNorth);
  expect_vector_near(R * kLeft, -kEast);
  expect_vector_near(R * kUp, kZenith);
  EXPECT_NEAR(zyx_rpy(R).z(), 90.0 * kRadPerDeg, 1e-12);  // ROS yaw: 90 deg from east
}

TEST(RosFrames, LevelHeadingEastIsRosYawZero) {
  const Eigen::Matrix3d R = R_enu_flu(0.0, 0.0, 90.0);
  expect_vector_near(R * kForward, kEast);
  expect_vector_near(R * kLeft, kNorth);
  EXPECT_TRUE(R.isIdentity(1e-12));
  const Eigen::Quaterniond q = q_enu_flu_from_R_nb(rotation_from_euler(0.0, 0.0, kPi / 2.0));
  EXPECT_NEAR(q.w(), 1.0, 1e-12);
  EXPECT_NEAR(q.vec().norm(), 0.0, 1e-12);
}

TEST(RosFrames, NoseUpPitchIsNegativeRosPitch) {
  // GIVEN the nose 30 deg up (NED pitch +30) heading north
  const Eigen::Matrix3d R = R_enu_flu(0.0, 30.0, 0.0);
  // THEN the nose points north and up, and ROS (rotation about y = left) calls it pitch -30
  expect_vector_near(
      R * kForward, Eigen::Vector3d(0.0, std::cos(30.0 * kRadPerDeg), std::sin(30.0 * kRadPerDeg)));
  const Eigen::Vector3d rpy = zyx_rpy(R);
  EXPECT_NEAR(rpy.x(), 0.0, 1e-12);
  EXPECT_NEAR(rpy.y(), -30.0 * kRadPerDeg, 1e-12);
  EXPECT_NEAR(rpy.z(), 90.0 * kRadPerDeg, 1e-12);
}

TEST(RosFrames, RightSideDownRollIsTheSameRosRoll) {
  // GIVEN the right side 20 deg down (NED roll +20) heading north
  const Eigen::Matrix3d R = R_enu_flu(20.0, 0.0, 0.0);
  // THEN the left side points west and up
  expect_vector_near(
      R * kLeft, Eigen::Vector3d(-std::cos(20.0 * kRadPerDeg), 0.0, std::sin(20.0 * kRadPerDeg)));
  EXPECT_NEAR(zyx_rpy(R).x(), 20.0 * kRadPerDeg, 1e-12);
}

TEST(RosFrames, GeneralAttitudeMapsToRosEulerAnglesAndBack) {
  for (const double heading_deg : {0.0, 45.0, 123.4, 200.0, 359.0}) {
    const Eigen::Matrix3d R_nb =
        rotation_from_euler(-3.0 * kRadPerDeg, 5.0 * kRadPerDeg, heading_deg * kRadPerDeg);
    const Eigen::Matrix3d R = R_enu_flu_from_R_nb(R_nb);
    const Eigen::Vector3d rpy = zyx_rpy(R);
    EXPECT_NEAR(rpy.x(), -3.0 * kRadPerDeg, 1e-12);
    EXPECT_NEAR(rpy.y(), -5.0 * kRadPerDeg, 1e-12);
    EXPECT_NEAR(rpy.z(), enu_yaw_from_heading_rad(heading_deg * kRadPerDeg), 1e-12);
    EXPECT_TRUE(R_nb_from_R_enu_flu(R).isApprox(R_nb, 1e-12));
    const Eigen::Quaterniond q = q_enu_flu_from_R_nb(R_nb);
    EXPECT_GE(q.w(), 0.0);
    EXPECT_NEAR(q.norm(), 1.0, 1e-12);
    EXPECT_TRUE(q.toRotationMatrix().isApprox(R, 1e-12));
  }
}

TEST(RosFrames, EnuYawIsQuarterTurnMinusHeadingWrapped) {
  EXPECT_NEAR(enu_yaw_from_heading_rad(0.0), kPi / 2.0, 1e-15);
  EXPECT_NEAR(enu_yaw_from_heading_rad(kPi / 2.0), 0.0, 1e-15);
  EXPECT_NEAR(enu_yaw_from_heading_rad(kPi), -kPi / 2.0, 1e-15);
  EXPECT_NEAR(enu_yaw_from_heading_rad(3.0 * kPi / 2.0), kPi, 1e-15);  // west: +pi, not -pi
  EXPECT_NEAR(enu_yaw_from_heading_rad(7.0 * kPi / 4.0), 3.0 * kPi / 4.0, 1e-15);
}

TEST(RosFrames, LevelAccelerometerAtRestReadsPlusGUpInFlu) {
  const double g_m_s2 = 2.5;  // any magnitude (not gravity): the test is about sign and axis
  expect_vector_near(flu_from_frd(Eigen::Vector3d(0.0, 0.0, -g_m_s2)),
                     Eigen::Vector3d(0.0, 0.0, g_m_s2));
  const Eigen::Vector3d v(0.1, -0.2, 0.3);
  expect_vector_near(flu_from_frd(v), Eigen::Vector3d(0.1, 0.2, -0.3));
  expect_vector_near(frd_from_flu(flu_from_frd(v)), v);
}

TEST(RosFrames, RpyCovarianceFollowsTheNumericalJacobianOfTheAngleChange) {
  // GIVEN an attitude and a full (roll, pitch, heading) covariance in NED/FRD
  const Eigen::Vector3d rpy0(-3.0 * kRadPerDeg, 5.0 * kRadPerDeg, 123.4 * kRadPerDeg);
  Eigen::Matrix3d cov;
  cov << 4e-6, 1e-6, 2e-6,  //
      1e-6, 5e-6, -1.5e-6,  //
      2e-6, -1.5e-6, 1e-4;
  // WHEN the ENU/FLU angles are differentiated numerically through the rotation matrices
  auto ros_rpy = [](const Eigen::Vector3d& rpy) {
    return zyx_rpy(R_enu_flu_from_R_nb(rotation_from_euler(rpy.x(), rpy.y(), rpy.z())));
  };
  Eigen::Matrix3d J;
  const double h = 1e-6;
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d dk = Eigen::Vector3d::Unit(k) * h;
    J.col(k) = (ros_rpy(rpy0 + dk) - ros_rpy(rpy0 - dk)) / (2.0 * h);
  }
  // THEN the conversion equals J cov J^T
  const Eigen::Matrix3d expected = J * cov * J.transpose();
  const Eigen::Matrix3d actual = rpy_covariance_enu_flu_from_ned_frd(cov);
  EXPECT_LT((actual - expected).norm(), 1e-9 * cov.norm()) << actual << "\n" << expected;
  EXPECT_DOUBLE_EQ(actual(0, 1), -cov(0, 1));
  EXPECT_DOUBLE_EQ(actual(1, 2), cov(1, 2));
}

}  // namespace
}  // namespace gyrocompass::estimator
