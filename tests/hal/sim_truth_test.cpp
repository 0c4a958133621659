// SimTruth against values computed here from first principles and GeographicLib, not from the
// simulator's code path.
#include "gyrocompass/hal/sim/sim_truth.hpp"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <GeographicLib/Constants.hpp>
#include <GeographicLib/NormalGravity.hpp>
#include <cmath>
#include <numbers>

namespace gyrocompass::hal::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

/// Textbook ZYX direction cosine matrix body -> NED, written out element by element.
Eigen::Matrix3d dcm_zyx(double yaw, double pitch, double roll) {
  const double cy = std::cos(yaw), sy = std::sin(yaw);
  const double cp = std::cos(pitch), sp = std::sin(pitch);
  const double cr = std::cos(roll), sr = std::sin(roll);
  Eigen::Matrix3d r;
  r << cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr,  //
      sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr,   //
      -sp, cp * sr, cp * cr;
  return r;
}

SimConfig attitude(double heading, double pitch, double roll, double lat, double height = 0.0) {
  SimConfig c;
  c.heading_deg = heading;
  c.pitch_deg = pitch;
  c.roll_deg = roll;
  c.lat_deg = lat;
  c.height_m = height;
  return c;
}

TEST(SimTruth, EarthConstantsMatchTheReferenceValues) {
  EXPECT_NEAR(sim_truth(attitude(0, 0, 0, 0)).gravity_m_s2, 9.7803253359, 1e-9);
  EXPECT_NEAR(sim_truth(attitude(0, 0, 0, 45)).gravity_m_s2, 9.8061977693, 1e-9);
  EXPECT_NEAR(sim_truth(attitude(0, 0, 0, 0)).earth_rate_rad_s, 7.292115e-5, 1e-12);
  for (const double lat : {-70.0, 12.0, 49.0, 89.0}) {
    EXPECT_NEAR(sim_truth(attitude(0, 0, 0, lat)).gravity_m_s2,
                GeographicLib::NormalGravity::WGS84().SurfaceGravity(lat), 1e-12)
        << lat;
  }
  // Gravity decreases with height by about 3.086e-6 m/s^2 per metre (free-air gradient).
  const double drop = sim_truth(attitude(0, 0, 0, 49, 0)).gravity_m_s2 -
                      sim_truth(attitude(0, 0, 0, 49, 1000)).gravity_m_s2;
  EXPECT_NEAR(drop, 3.086e-3, 0.01e-3);
}

TEST(SimTruth, LevelNorthFacingIsNedItself) {
  // GIVEN body = NED at lat 49 deg
  const auto t = sim_truth(attitude(0, 0, 0, 49));
  const double omega = 7.292115e-5;
  // THEN gyro = Omega (cos lat, 0, -sin lat); the down axis reads -g, the north axis a small
  // negative value (gravity's north component is tiny at h = 0)
  EXPECT_NEAR(t.gyro_rad_s.x(), omega * std::cos(49 * kDeg), 1e-15);
  EXPECT_NEAR(t.gyro_rad_s.y(), 0.0, 1e-18);
  EXPECT_NEAR(t.gyro_rad_s.z(), -omega * std::sin(49 * kDeg), 1e-15);
  EXPECT_NEAR(t.accel_m_s2.z(), -t.gravity_m_s2, 1e-6);
  EXPECT_NEAR(t.accel_m_s2.y(), 0.0, 1e-15);
  EXPECT_LT(std::abs(t.accel_m_s2.x()), 1e-4);
  EXPECT_TRUE(t.R_nb.isApprox(Eigen::Matrix3d::Identity(), 1e-15));
}

TEST(SimTruth, AxisPointingUpReadsPlusG) {
  // Nose up 90 deg: body x points up.
  const auto up = sim_truth(attitude(0, 90, 0, 30));
  EXPECT_NEAR(up.accel_m_s2.x(), up.gravity_m_s2, 1e-6);
  // Right side down 90 deg: body y points down and reads -g (body z points west).
  const auto right_down = sim_truth(attitude(0, 0, 90, 30));
  EXPECT_NEAR(right_down.accel_m_s2.y(), -right_down.gravity_m_s2, 1e-6);
  // Facing east: body y points south, so it sees minus the north earth-rate component.
  const auto east = sim_truth(attitude(90, 0, 0, 30));
  EXPECT_NEAR(east.gyro_rad_s.x(), 0.0, 1e-18);
  EXPECT_NEAR(east.gyro_rad_s.y(), -east.earth_rate_rad_s * std::cos(30 * kDeg), 1e-15);
}

struct AttitudeCase {
  double heading, pitch, roll, lat, height;
};

class SimTruthAttitudes : public ::testing::TestWithParam<AttitudeCase> {};

TEST_P(SimTruthAttitudes, BodyVectorsAreTheNedVectorsRotatedIntoTheBody) {
  const auto p = GetParam();
  const auto t = sim_truth(attitude(p.heading, p.pitch, p.roll, p.lat, p.height));
  // Independent truth: explicit DCM, earth rate and normal gravity straight from GeographicLib.
  const Eigen::Matrix3d r = dcm_zyx(p.heading * kDeg, p.pitch * kDeg, p.roll * kDeg);
  const double omega = GeographicLib::Constants::WGS84_omega<double>();
  const Eigen::Vector3d omega_n(omega * std::cos(p.lat * kDeg), 0, -omega * std::sin(p.lat * kDeg));
  double gy = 0, gz = 0;
  (void)GeographicLib::NormalGravity::WGS84().Gravity(p.lat, p.height, gy, gz);  // returns U
  const double g = std::hypot(gy, gz);
  const Eigen::Vector3d f_n(-gy, 0, gz);  // specific force = -gravity; NED down = -up

  EXPECT_TRUE(t.R_nb.isApprox(r, 1e-14)) << t.R_nb << "\nvs\n" << r;
  EXPECT_LT((t.gyro_rad_s - r.transpose() * omega_n).norm(), 1e-18);
  EXPECT_LT((t.accel_m_s2 - r.transpose() * f_n).norm(), 1e-13);
  EXPECT_NEAR(t.gravity_m_s2, g, 1e-14);
  // Invariants: magnitudes and the angle between gravity and the earth axis do not depend on
  // attitude.
  EXPECT_NEAR(t.gyro_rad_s.norm(), omega, 1e-18);
  EXPECT_NEAR(t.accel_m_s2.norm(), g, 1e-13);
  EXPECT_NEAR(t.gyro_rad_s.dot(t.accel_m_s2), omega_n.dot(f_n), 1e-17);
  EXPECT_NEAR(t.heading_rad, p.heading * kDeg, 1e-15);
}

INSTANTIATE_TEST_SUITE_P(
    Attitudes, SimTruthAttitudes,
    ::testing::Values(AttitudeCase{0, 0, 0, 49, 0}, AttitudeCase{45, 0, 0, 49, 0},
                      AttitudeCase{123.4, 2.5, -1.5, 49, 0}, AttitudeCase{-170, -10, 20, -33, 500},
                      AttitudeCase{270, 45, 179, 0, 0}, AttitudeCase{10, -89, 5, 80, 3000},
                      AttitudeCase{359, 0.1, -0.1, -89.5, -100}));

TEST(SimTruth, BiasesAreConvertedToSiUnits) {
  SimConfig c;
  c.gyro_bias_deg_h = {1.0, -2.0, 3600.0};
  c.accel_bias_mg = {1.0, -0.5, 1000.0};
  const auto t = sim_truth(c);
  EXPECT_NEAR(t.gyro_bias_rad_s.x(), std::numbers::pi / 180.0 / 3600.0, 1e-20);
  EXPECT_NEAR(t.gyro_bias_rad_s.y(), -2.0 * std::numbers::pi / 180.0 / 3600.0, 1e-20);
  EXPECT_NEAR(t.gyro_bias_rad_s.z(), std::numbers::pi / 180.0, 1e-16);  // 3600 deg/h = 1 deg/s
  EXPECT_NEAR(t.accel_bias_m_s2.x(), 9.80665e-3, 1e-17);
  EXPECT_NEAR(t.accel_bias_m_s2.z(), 9.80665, 1e-14);
}

}  // namespace
}  // namespace gyrocompass::hal::sim
