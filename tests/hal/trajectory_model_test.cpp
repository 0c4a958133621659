// TrajectoryModel against numeric derivatives of its own attitude and position, and against
// kinematics written out here (pure rotation about a centre).
#include "gyrocompass/hal/sim/trajectory_model.hpp"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <numbers>

#include "gyrocompass/hal/source_error.hpp"

namespace gyrocompass::hal::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

Trajectory busy_trajectory() {
  Trajectory t;
  t.heading_deg = 30.0;
  t.pitch_deg = 5.0;
  t.roll_deg = -3.0;
  t.roll = {2.0, 7.0, 10.0};
  t.pitch = {1.0, 9.0, 40.0};
  t.yaw = {0.5, 15.0, -20.0};
  t.maneuvers.push_back({2.0, 4.0, 90.0, 10.0, -5.0});
  t.down = {0.3, 6.0, 0.0};
  t.north = {0.2, 11.0, 30.0};
  t.lever_arm_b_m = Eigen::Vector3d(1.1, -0.4, 0.3);
  return t;
}

Eigen::Vector3d vee(const Eigen::Matrix3d& m) {
  return {0.5 * (m(2, 1) - m(1, 2)), 0.5 * (m(0, 2) - m(2, 0)), 0.5 * (m(1, 0) - m(0, 1))};
}

TEST(TrajectoryModel, BodyRateIsTheDerivativeOfTheAttitude) {
  const TrajectoryModel model(busy_trajectory());
  const double h = 1e-5;
  for (const double t : {0.0, 1.3, 3.0, 4.9, 8.7}) {
    const TrajectoryModel::State s = model.at(t);
    // R_nb' = R_nb [omega x]  =>  [omega x] = R_nb^T R_nb'.
    const Eigen::Matrix3d dR = (model.at(t + h).R_nb - model.at(t - h).R_nb) / (2.0 * h);
    const Eigen::Vector3d omega = vee(s.R_nb.transpose() * dR);
    EXPECT_LT((omega - s.omega_nb_b_rad_s).norm(), 1e-8) << "t = " << t;
    const Eigen::Vector3d alpha =
        (model.at(t + h).omega_nb_b_rad_s - model.at(t - h).omega_nb_b_rad_s) / (2.0 * h);
    EXPECT_LT((alpha - s.alpha_nb_b_rad_s2).norm(), 1e-7) << "t = " << t;
    const Eigen::Vector3d v =
        (model.at(t + h).position_n_m - model.at(t - h).position_n_m) / (2.0 * h);
    EXPECT_LT((v - s.velocity_n_m_s).norm(), 1e-7) << "t = " << t;
    const Eigen::Vector3d a =
        (model.at(t + h).velocity_n_m_s - model.at(t - h).velocity_n_m_s) / (2.0 * h);
    EXPECT_LT((a - s.accel_n_m_s2).norm(), 1e-6) << "t = " << t;
  }
}

TEST(TrajectoryModel, ManeuverFollowsTheSmoothProfile) {
  Trajectory t;
  t.heading_deg = 10.0;
  t.maneuvers.push_back({5.0, 20.0, 180.0, 0.0, 0.0});
  const TrajectoryModel model(t);
  EXPECT_DOUBLE_EQ(model.at(4.0).heading_deg, 10.0);
  EXPECT_NEAR(model.at(15.0).heading_deg, 100.0, 1e-12);
  EXPECT_NEAR(model.at(25.0).heading_deg, 190.0, 1e-12);
  EXPECT_NEAR(model.at(40.0).heading_deg, 190.0, 1e-12);
  // Peak rate at the middle: angle * pi / (2 duration).
  EXPECT_NEAR(model.at(15.0).omega_nb_b_rad_s.z(), 180.0 * kDeg * std::numbers::pi / 40.0, 1e-12);
  EXPECT_NEAR(model.at(5.0).omega_nb_b_rad_s.norm(), 0.0, 1e-15);
}

TEST(TrajectoryModel, PureRotationAboutACentreHasCentripetalAcceleration) {
  Trajectory t;
  t.yaw = {20.0, 8.0, 0.0};
  t.lever_arm_b_m = Eigen::Vector3d(1.5, 0.0, 0.0);
  const TrajectoryModel model(t);
  const double amp = 20.0 * kDeg;
  const double w = 2.0 * std::numbers::pi / 8.0;
  for (const double time : {0.0, 0.7, 2.0, 3.3}) {
    const double psi = amp * std::sin(w * time);
    const double dpsi = amp * w * std::cos(w * time);
    const double ddpsi = -amp * w * w * std::sin(w * time);
    // r = L (cos psi, sin psi, 0)
    const double L = 1.5;
    const Eigen::Vector3d a(L * (-ddpsi * std::sin(psi) - dpsi * dpsi * std::cos(psi)),
                            L * (ddpsi * std::cos(psi) - dpsi * dpsi * std::sin(psi)), 0.0);
    const TrajectoryModel::State s = model.at(time);
    EXPECT_LT((s.accel_n_m_s2 - a).norm(), 1e-12) << "t = " << time;
    EXPECT_NEAR(s.position_n_m.x(), L * std::cos(psi), 1e-12);
    EXPECT_NEAR(s.position_n_m.y(), L * std::sin(psi), 1e-12);
  }
}

TEST(TrajectoryModel, StaticTrajectoryIsStatic) {
  Trajectory t;
  EXPECT_TRUE(t.is_static());
  t.lever_arm_b_m = Eigen::Vector3d(1.0, 2.0, 3.0);
  EXPECT_TRUE(t.is_static());
  t.maneuvers.push_back({1.0, 2.0, 0.0, 0.0, 0.0});
  EXPECT_TRUE(t.is_static());
  t.maneuvers.back().roll_deg = 1.0;
  EXPECT_FALSE(t.is_static());
  Trajectory heave;
  heave.down = {0.3, 6.0, 0.0};
  EXPECT_FALSE(heave.is_static());
}

TEST(TrajectoryModel, InvalidFieldsAreNamedWithTheirRange) {
  Trajectory t;
  t.roll = {2.0, 0.0, 0.0};
  try {
    const TrajectoryModel model(t);
    FAIL() << "expected SourceError";
  } catch (const SourceError& e) {
    EXPECT_NE(std::string(e.what()).find("sway.roll.period_s = 0"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("(0, 1e+06] s"), std::string::npos) << e.what();
  }
  Trajectory m;
  m.maneuvers.push_back({1.0, -2.0, 10.0, 0.0, 0.0});
  EXPECT_THROW((void)TrajectoryModel(m), SourceError);
  Trajectory l;
  l.lever_arm_b_m.y() = 5000.0;
  try {
    const TrajectoryModel model(l);
    FAIL() << "expected SourceError";
  } catch (const SourceError& e) {
    EXPECT_NE(std::string(e.what()).find("lever_arm_m[1]"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace gyrocompass::hal::sim
