// TRIAD (paper Eq. 1-3) and the Euler conventions, noise-free: must be exact at any attitude.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <string>
#include <tuple>
#include <vector>

#include "gyrocompass/estimator/alignment/triad.hpp"
#include "gyrocompass/estimator/earth_model.hpp"
#include "static_imu_sim.hpp"

namespace gyrocompass::estimator {
namespace {

using testing::angle_diff;
using testing::kDeg;
using testing::kPi;
using testing::static_truth;
using testing::truth_rotation;

constexpr double kExact = 1e-9;  // Frobenius norm of R errors and angle errors [rad]

void expect_proper_rotation(const Eigen::Matrix3d& R) {
  EXPECT_LT((R * R.transpose() - Eigen::Matrix3d::Identity()).norm(), 1e-12);
  EXPECT_NEAR(R.determinant(), 1.0, 1e-12);
}

void expect_heading_in_range(double heading_rad) {
  EXPECT_GE(heading_rad, 0.0);
  EXPECT_LT(heading_rad, 2.0 * kPi);
}

const std::vector<double> kHeadingsDeg = {0.0, 0.01, 45.0, 90.0, 180.0, 270.0, 359.99};
const std::vector<double> kTiltsDeg = {-80.0, -45.0, -10.0, 0.0, 5.0, 30.0, 80.0};
const std::vector<double> kLatitudesDeg = {-80.0, -49.0, -10.0, 0.0, 10.0, 49.0, 80.0};

TEST(RotationFromEuler, GivenEulerGridThenMatchesEigenAngleAxisZyxProduct) {
  for (const double h : kHeadingsDeg) {
    for (const double p : kTiltsDeg) {
      for (const double r : kTiltsDeg) {
        const Eigen::Matrix3d R = rotation_from_euler(r * kDeg, p * kDeg, h * kDeg);
        EXPECT_LT((R - truth_rotation(r * kDeg, p * kDeg, h * kDeg)).norm(), 1e-14)
            << h << " " << p << " " << r;
        expect_proper_rotation(R);
      }
    }
  }
}

TEST(AttitudeFromRotation, GivenEulerGridThenRecoversTheAnglesWithHeadingIn0To2Pi) {
  for (const double h : kHeadingsDeg) {
    for (const double p : kTiltsDeg) {
      for (const double r : {-179.0, -80.0, 0.0, 45.0, 180.0}) {
        const Attitude a = attitude_from_rotation(truth_rotation(r * kDeg, p * kDeg, h * kDeg));
        expect_heading_in_range(a.heading_rad);
        EXPECT_NEAR(angle_diff(a.heading_rad, h * kDeg), 0.0, 1e-12) << h << " " << p << " " << r;
        EXPECT_NEAR(a.pitch_rad, p * kDeg, 1e-12);
        EXPECT_NEAR(angle_diff(a.roll_rad, r * kDeg), 0.0, 1e-12);
      }
    }
  }
}

TEST(AttitudeFromRotation, GivenHeadingJustBelowZeroThenWrapsIntoTheHalfOpenRange) {
  // atan2 gives -1e-17; naive wrapping (+2 pi) would round to exactly 2 pi, outside [0, 2 pi).
  for (const double h : {-1e-17, -1e-300, -0.0, 2.0 * kPi, 2.0 * kPi - 1e-16, -2.0 * kPi}) {
    const Attitude a = attitude_from_rotation(rotation_from_euler(0.0, 0.0, h));
    expect_heading_in_range(a.heading_rad);
    EXPECT_NEAR(std::abs(angle_diff(a.heading_rad, h)), 0.0, 1e-15) << h;
  }
}

// GIVEN a static, noise-free IMU at (heading, latitude) and a grid of roll and pitch up to 80 deg
class TriadExactGrid : public ::testing::TestWithParam<std::tuple<double, double>> {};

TEST_P(TriadExactGrid, GivenNoiseFreeStaticImuThenTriadRecoversTheAttitudeExactly) {
  const auto [heading_deg, lat_deg] = GetParam();
  const EarthModel surface(lat_deg, 0.0);      // g_n along the ellipsoid normal
  const EarthModel mountain(lat_deg, 3000.0);  // g_n tilted by 2.5e-6 rad
  for (const double pitch_deg : kTiltsDeg) {
    for (const double roll_deg : kTiltsDeg) {
      SCOPED_TRACE("roll " + std::to_string(roll_deg) + " pitch " + std::to_string(pitch_deg));
      const double r = roll_deg * kDeg;
      const double p = pitch_deg * kDeg;
      const double h = heading_deg * kDeg;
      // truth from the implementation's Euler convention and, independently, from AngleAxis
      const Eigen::Matrix3d R_euler = rotation_from_euler(r, p, h);
      const Eigen::Matrix3d R_true = truth_rotation(r, p, h);
      ASSERT_LT((R_euler - R_true).norm(), 1e-14);
      // WHEN TRIAD runs on the true body vectors (from both constructions): Eq. 1-3 at the
      // surface, the reference-vector form on a mountain
      for (const Eigen::Matrix3d& R : {R_true, R_euler}) {
        const auto at_surface = static_truth(surface, R);
        const auto at_height = static_truth(mountain, R);
        for (const auto& att :
             {triad_attitude(at_surface.accel_m_s2, at_surface.gyro_rad_s),
              triad_attitude(at_height.accel_m_s2, at_height.gyro_rad_s, mountain.gravity_n_m_s2(),
                             mountain.omega_ie_n_rad_s())}) {
          // THEN R_nb is exact, a proper rotation, and the Euler angles are the true ones
          ASSERT_TRUE(att.has_value());
          EXPECT_LT((att->R_nb - R_true).norm(), kExact);
          expect_proper_rotation(att->R_nb);
          expect_heading_in_range(att->heading_rad);
          EXPECT_NEAR(angle_diff(att->heading_rad, h), 0.0, kExact);
          EXPECT_NEAR(att->pitch_rad, p, kExact);
          EXPECT_NEAR(att->roll_rad, r, kExact);
        }
      }
    }
  }
}

TEST(Triad, GivenHeightThenEq1To3GivesThePlumbLineAndTheReferenceFormGeodeticNed) {
  // GIVEN a level IMU 3000 m above the ellipsoid, where normal gravity tilts by 2.5e-6 rad
  const EarthModel mountain(49.0, 3000.0);
  const Eigen::Matrix3d R = truth_rotation(0.0, 0.0, 0.3);
  const auto t = static_truth(mountain, R);
  const double deflection =
      std::atan2(mountain.gravity_n_m_s2().x(), mountain.gravity_n_m_s2().z());
  ASSERT_GT(std::abs(deflection), 2e-6);
  // WHEN both forms run
  const auto plumb = triad_attitude(t.accel_m_s2, t.gyro_rad_s);
  const auto geodetic = triad_attitude(t.accel_m_s2, t.gyro_rad_s, mountain.gravity_n_m_s2(),
                                       mountain.omega_ie_n_rad_s());
  ASSERT_TRUE(plumb && geodetic);
  // THEN Eq. 1-3 levels to the plumb line (off by exactly the deflection), the other is exact
  EXPECT_NEAR((plumb->R_nb - R).norm(), std::sqrt(2.0) * std::abs(deflection), 1e-9);
  EXPECT_LT((geodetic->R_nb - R).norm(), kExact);
}

INSTANTIATE_TEST_SUITE_P(HeadingsAndLatitudes, TriadExactGrid,
                         ::testing::Combine(::testing::ValuesIn(kHeadingsDeg),
                                            ::testing::ValuesIn(kLatitudesDeg)));

// GIVEN each of the six body axes pointing straight down (upside down, on a side, on the nose)
class TriadAxisDown : public ::testing::TestWithParam<int> {};

TEST_P(TriadAxisDown, GivenAnyBodyAxisPointingDownThenTriadIsExact) {
  const int which = GetParam();
  Eigen::Vector3d axis_b = Eigen::Vector3d::Zero();
  axis_b[which % 3] = which < 3 ? 1.0 : -1.0;
  const Eigen::Vector3d down_n = Eigen::Vector3d::UnitZ();
  // x or -x down: pitch -/+90 deg, the ZYX Euler angles are gimbal-locked
  const bool gimbal_locked = (which % 3) == 0;
  for (const double lat_deg : kLatitudesDeg) {
    const EarthModel earth(lat_deg, 0.0);
    for (const double heading_deg : kHeadingsDeg) {
      SCOPED_TRACE("lat " + std::to_string(lat_deg) + " spin " + std::to_string(heading_deg));
      // a rotation taking the body axis to down, then any spin about the vertical
      const Eigen::Matrix3d R_true = (Eigen::AngleAxisd(heading_deg * kDeg, down_n) *
                                      Eigen::Quaterniond::FromTwoVectors(axis_b, down_n))
                                         .toRotationMatrix();
      ASSERT_LT((R_true * axis_b - down_n).norm(), 1e-15);
      const auto truth = static_truth(earth, R_true);
      const auto att = triad_attitude(truth.accel_m_s2, truth.gyro_rad_s);
      ASSERT_TRUE(att.has_value());
      EXPECT_LT((att->R_nb - R_true).norm(), kExact);
      expect_proper_rotation(att->R_nb);
      expect_heading_in_range(att->heading_rad);
      const Attitude expected = attitude_from_rotation(R_true);
      // the Euler angles always reproduce the rotation, locked or not
      EXPECT_LT(
          (rotation_from_euler(att->roll_rad, att->pitch_rad, att->heading_rad) - R_true).norm(),
          kExact);
      if (gimbal_locked) {
        EXPECT_NEAR(std::abs(att->pitch_rad), kPi / 2.0, 1e-7);
        EXPECT_EQ(att->roll_rad, 0.0);  // convention: the vertical rotation goes to heading
      } else {
        // heading of body x, independent of the Euler code: its horizontal direction
        const Eigen::Vector3d x_n = R_true.col(0);
        const double heading_truth = std::atan2(x_n.y(), x_n.x());
        EXPECT_NEAR(angle_diff(att->heading_rad, heading_truth), 0.0, kExact);
        EXPECT_NEAR(att->pitch_rad, expected.pitch_rad, kExact);
        EXPECT_NEAR(angle_diff(att->roll_rad, expected.roll_rad), 0.0, kExact);
      }
    }
  }
}

std::string axis_down_name(const ::testing::TestParamInfo<int>& p) {
  static const char* const kNames[] = {"PlusX", "PlusY", "PlusZ", "MinusX", "MinusY", "MinusZ"};
  return std::string(kNames[p.param]) + "Down";
}

INSTANTIATE_TEST_SUITE_P(SixAxes, TriadAxisDown, ::testing::Range(0, 6), axis_down_name);

TEST(Triad, GivenInputsInAnyScaleThenOnlyDirectionsMatter) {
  const EarthModel earth(49.0, 0.0);
  const Eigen::Matrix3d R = truth_rotation(0.1, -0.2, 2.0);
  const auto truth = static_truth(earth, R);
  const auto a =
      triad_attitude(truth.accel_m_s2 / testing::kStandardGravity, truth.gyro_rad_s / kDeg);
  ASSERT_TRUE(a.has_value());
  EXPECT_LT((a->R_nb - R).norm(), kExact);
}

TEST(Triad, GivenDegenerateInputsThenNoAttitude) {
  const EarthModel pole(90.0, 0.0);
  const auto at_pole = static_truth(pole, Eigen::Matrix3d::Identity());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Eigen::Vector3d up = -pole.gravity_n_m_s2();
  const Eigen::Vector3d w(7e-5, 0.0, -1e-5);
  EXPECT_FALSE(triad_attitude(at_pole.accel_m_s2, at_pole.gyro_rad_s).has_value());  // parallel
  EXPECT_FALSE(triad_attitude(Eigen::Vector3d::Zero(), w).has_value());
  EXPECT_FALSE(triad_attitude(up, Eigen::Vector3d::Zero()).has_value());
  EXPECT_FALSE(triad_attitude(Eigen::Vector3d(nan, 0.0, -1.0), w).has_value());
  EXPECT_FALSE(
      triad_attitude(up, Eigen::Vector3d(0.0, std::numeric_limits<double>::infinity(), 0.0))
          .has_value());
  EXPECT_FALSE(triad_attitude(at_pole.accel_m_s2, at_pole.gyro_rad_s, pole.gravity_n_m_s2(),
                              pole.omega_ie_n_rad_s())
                   .has_value());
  // but 89.9 deg still works (noise-free)
  const EarthModel near_pole(89.9, 0.0);
  const Eigen::Matrix3d R = truth_rotation(0.0, 0.0, 1.0);
  const auto t = static_truth(near_pole, R);
  const auto a = triad_attitude(t.accel_m_s2, t.gyro_rad_s);
  ASSERT_TRUE(a.has_value());
  EXPECT_LT((a->R_nb - R).norm(), 1e-9);
}

}  // namespace
}  // namespace gyrocompass::estimator
