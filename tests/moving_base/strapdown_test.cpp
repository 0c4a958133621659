// Strapdown steps and navigator against the simulator's analytic trajectory: a still IMU stays
// put, coning is compensated, the inertial-frame coarse fit finds the start attitude.

#include "gyrocompass/estimator/alignment/strapdown.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "gyrocompass/estimator/alignment/inertial_coarse.hpp"
#include "gyrocompass/estimator/alignment/triad.hpp"
#include "scenarios.hpp"

namespace gyrocompass::moving_base {
namespace {

using estimator::EarthModel;
using estimator::InertialCoarseAligner;
using estimator::StepAccumulator;
using estimator::StepIncrement;
using estimator::StrapdownState;

double rotation_angle_deg(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle() / kDeg;
}

// Runs the navigator over error-free increments of `trajectory` for `duration_s` and returns
// the largest attitude difference to the truth [deg].
double navigate_error_free(const hal::sim::Trajectory& trajectory, double rate_hz,
                           double duration_s, int samples_per_step, StrapdownState* end = nullptr) {
  const double lat_deg = 49.0;
  hal::sim::IncrementGenerator gen(trajectory, lat_deg, 0.0, rate_hz, {});
  const EarthModel earth(lat_deg, 0.0);
  StrapdownState nav;
  nav.q_nb = Eigen::Quaterniond(gen.model().at(0.0).R_nb);
  nav.v_n_m_s = gen.model().at(0.0).velocity_n_m_s;
  StepAccumulator acc;
  const auto n = static_cast<long>(std::lround(duration_s * rate_hz));
  double worst_deg = 0.0;
  for (long i = 0; i < n; ++i) {
    const auto inc = gen.next_error_free();
    acc.add(inc.dtheta_rad, inc.dv_m_s, 1.0 / rate_hz, std::llround(inc.t_s * 1e9));
    if (static_cast<int>(acc.samples()) == samples_per_step) {
      const StepIncrement step = acc.take();
      static_cast<void>(nav.propagate(step, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                                      earth.omega_ie_n_rad_s(), earth.gravity_n_m_s2()));
      worst_deg = std::max(
          worst_deg, rotation_angle_deg(nav.q_nb.toRotationMatrix(), gen.model().at(inc.t_s).R_nb));
    }
  }
  if (end != nullptr) *end = nav;
  return worst_deg;
}

TEST(Strapdown, AStillImuStaysAtItsAttitudeAndPlaceWithEarthRateAndGravityTakenOut) {
  hal::sim::Trajectory t;
  t.heading_deg = 123.0;
  t.pitch_deg = 4.0;
  t.roll_deg = -7.0;
  StrapdownState end;
  const double worst_deg = navigate_error_free(t, 1000.0, 120.0, 10, &end);
  EXPECT_LT(worst_deg, 1e-6);
  // Velocity from gravity compensation errors alone: far below a ZUPT's millimetre.
  EXPECT_LT(end.v_n_m_s.norm(), 1e-6);
  EXPECT_LT(end.p_n_m.norm(), 1e-4);
}

TEST(Strapdown, ConingOfHalfADegreeAt10HzOnTwoAxesDriftsLessThanAHundredthOfADegreeIn10Min) {
  // Roll and pitch sway 0.5 deg at 10 Hz, a quarter period apart: the classic coning motion
  // whose uncompensated single-sample drift is about 0.4 deg/h at 1 kHz.
  hal::sim::Trajectory t;
  t.heading_deg = 30.0;
  t.roll = {0.5, 0.1, 0.0};
  t.pitch = {0.5, 0.1, 90.0};
  const double worst_deg = navigate_error_free(t, 1000.0, 600.0, 10);
  EXPECT_LT(worst_deg, 0.01);
}

TEST(Strapdown, SwayWithHeaveAndLeverArmIsFollowedInAttitudeAndVelocity) {
  hal::sim::Trajectory t;
  t.heading_deg = 250.0;
  t.roll = {2.0, 7.0, 10.0};
  t.pitch = {1.0, 9.0, -40.0};
  t.yaw = {0.5, 15.0, 70.0};
  t.down = {0.3, 6.0, 0.0};
  t.lever_arm_b_m = Eigen::Vector3d(0.4, 0.3, -0.98);
  for (double rate_hz : {100.0, 1000.0}) {
    const int per_step = rate_hz > 500.0 ? 10 : 1;
    StrapdownState end;
    EXPECT_LT(navigate_error_free(t, rate_hz, 60.0, per_step, &end), 2e-4) << rate_hz << " Hz";
    hal::sim::TrajectoryModel model(t);
    // Free-inertial velocity over a minute: the error-free data keep it within 1 cm/s.
    EXPECT_LT((end.v_n_m_s - model.at(60.0).velocity_n_m_s).norm(), 0.01) << rate_hz << " Hz";
  }
}

TEST(InertialCoarse, FindsTheStartAttitudeOfASwayingBaseFromGravityAndEarthRateAlone) {
  // Error-free data: what is left is the sway's bounded displacement against the t^3 growth.
  for (std::uint64_t seed : {1U, 2U, 3U}) {
    Scenario s = sway(seed, 60.0);
    hal::sim::IncrementGenerator gen(s.trajectory, s.lat_deg, 0.0, s.rate_hz, {});
    const EarthModel earth(s.lat_deg, 0.0);
    InertialCoarseAligner coarse(earth);
    StepAccumulator acc;
    for (int i = 0; i < 60000; ++i) {
      const auto inc = gen.next_error_free();
      acc.add(inc.dtheta_rad, inc.dv_m_s, 1e-3, std::llround(inc.t_s * 1e9));
      if (acc.samples() == 10)
        coarse.add(acc.take(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
    }
    const auto C0 = coarse.initial_attitude();
    ASSERT_TRUE(C0.has_value());
    const double error_deg = rotation_angle_deg(*C0, gen.model().at(0.0).R_nb);
    EXPECT_LT(error_deg, 1.0) << "seed " << seed;
    const auto C = coarse.current_attitude();
    ASSERT_TRUE(C.has_value());
    EXPECT_LT(rotation_angle_deg(*C, gen.model().at(60.0).R_nb), 1.0) << "seed " << seed;
  }
}

TEST(InertialCoarse, GivesNothingBeforeEnoughSteps) {
  const EarthModel earth(49.0, 0.0);
  InertialCoarseAligner coarse(earth);
  EXPECT_FALSE(coarse.initial_attitude().has_value());
  EXPECT_FALSE(coarse.current_attitude().has_value());
}

}  // namespace
}  // namespace gyrocompass::moving_base
