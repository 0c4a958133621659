// Navigation while moving (issue 12): the strapdown with transport rate on a travelling
// trajectory, and the filter aided by a simulated DVL and depth sensor: position against the
// simulator's truth and the filter's own sigma, outliers refused, loss of bottom lock, counters.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <GeographicLib/Geodesic.hpp>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "gyrocompass/estimator/alignment/strapdown.hpp"
#include "scenarios.hpp"

namespace gyrocompass::moving_base {
namespace {

using estimator::AlignmentState;
using estimator::DepthMeasurement;
using estimator::EarthModel;
using estimator::FilterAligner;
using estimator::FilterConfig;
using estimator::NavigationSolution;
using estimator::StepAccumulator;
using estimator::StrapdownState;
using estimator::VelocityMeasurement;

// Error-free increments of a 10 min run north-east at 2 m/s: the navigator with the transport
// rate stays on the track; without it the attitude drifts by about v t / R.
double travel_attitude_error_deg(bool transport_rate, double* position_error_m) {
  hal::sim::Trajectory t;
  t.heading_deg = 45.0;
  t.speed_m_s = 2.0;
  const double lat_deg = 49.0;
  const double rate_hz = 200.0;
  hal::sim::IncrementGenerator gen(t, lat_deg, 0.0, rate_hz, {});
  const EarthModel earth(lat_deg, 0.0);
  StrapdownState nav;
  nav.q_nb = Eigen::Quaterniond(gen.model().at(0.0).R_nb);
  nav.v_n_m_s = gen.model().at(0.0).velocity_n_m_s;
  StepAccumulator acc;
  const long n = std::lround(600.0 * rate_hz);
  double t_end = 0.0;
  for (long i = 0; i < n; ++i) {
    const auto inc = gen.next_error_free();
    acc.add(inc.dtheta_rad, inc.dv_m_s, 1.0 / rate_hz, std::llround(inc.t_s * 1e9));
    if (acc.samples() == 2) {
      const Eigen::Vector3d w_en =
          transport_rate ? earth.transport_rate_n_rad_s(nav.v_n_m_s) : Eigen::Vector3d::Zero();
      static_cast<void>(nav.propagate(acc.take(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                                      earth.omega_ie_n_rad_s(), earth.gravity_n_m_s2(), w_en));
    }
    t_end = inc.t_s;
  }
  const auto truth = gen.model().at(t_end);
  *position_error_m = (nav.p_n_m - truth.position_n_m).head<2>().norm();
  return Eigen::AngleAxisd(nav.q_nb.toRotationMatrix().transpose() * truth.R_nb).angle() / kDeg;
}

TEST(Navigation, StrapdownWithTransportRateFollowsATravellingVehicle) {
  double with_m = 0.0;
  double without_m = 0.0;
  const double with_deg = travel_attitude_error_deg(true, &with_m);
  const double without_deg = travel_attitude_error_deg(false, &without_m);
  // 1200 m over R = 6.4e6 m turns the local frame by 0.011 deg: without the transport rate
  // the attitude is off by about that, with it by much less.
  EXPECT_GT(without_deg, 0.005);
  EXPECT_LT(with_deg, 0.2 * without_deg);
  // 1200 m travelled free-inertially on error-free data; the rest is the earth model held at
  // the start latitude while the simulator's follows the vehicle.
  EXPECT_LT(with_m, 1.5);
  EXPECT_LT(with_m, without_m);
}

// A short survey: 60 s still, three 150 s legs at 1 m/s with 180-degree turns, a calibrated
// gyro (0.05 deg/h), DVL with 1 % outliers and a 30 s loss of bottom lock, depth sensor. 200 Hz
// keeps the test quick.
Scenario short_survey(std::uint64_t seed) {
  Scenario s = survey(seed, 60.0, 150.0, 3, 0.05);
  s.rate_hz = 200.0;
  s.dvl->dropouts = {{60.0 + 150.0 + 40.0 + 40.0, 30.0}};
  return s;
}

TEST(Navigation, DvlAidedSurveyKeepsPositionAndHeadingWithinTheirSigma) {
  for (std::uint64_t seed = 1; seed <= 2; ++seed) {
    const Scenario s = short_survey(seed);
    FilterAligner filter(s.filter, EarthModel(s.lat_deg, s.height_m));
    bool aided_lost = false;
    bool aided_back = false;
    double sigma_before_loss_m = 0.0;
    double sigma_in_loss_m = 0.0;
    const double loss_start = s.dvl->dropouts.front().start_s;
    const auto checks = run<FilterAligner>(
        s, filter, {s.duration_s - 0.5},
        [&](double t_s, const FilterAligner& f, const hal::sim::TrajectoryModel&) {
          const NavigationSolution& nav = f.navigation();
          const double sigma = std::sqrt(nav.velocity_cov_m2_s2.trace());
          if (t_s < loss_start && t_s > loss_start - 1.0) sigma_before_loss_m = sigma;
          if (t_s > loss_start + 20.0 && t_s < loss_start + 29.0) {
            aided_lost = aided_lost || !nav.velocity_aided;
            sigma_in_loss_m = std::max(sigma_in_loss_m, sigma);
          }
          if (t_s > loss_start + 40.0) aided_back = aided_back || nav.velocity_aided;
        });
    ASSERT_EQ(checks.size(), 1U);
    const Check& end = checks.front();
    const NavigationSolution& nav = filter.navigation();
    EXPECT_TRUE(nav.valid);
    EXPECT_TRUE(nav.velocity_aided);
    EXPECT_TRUE(nav.depth_aided);
    EXPECT_TRUE(estimator::is_aligned(end.state)) << seed;
    // Heading within 3 sigma; position within 3 sigma and within 0.5 % of the ~500 m + 1 m.
    EXPECT_LT(std::abs(end.heading_error_deg), 3.0 * end.heading_std_deg) << seed;
    EXPECT_GT(end.distance_m, 450.0);
    EXPECT_LT(end.position_error_m, 3.0 * end.position_std_m) << seed;
    EXPECT_LT(end.position_error_m, 0.005 * end.distance_m + 1.0) << seed;
    // The loss of bottom lock: unaided after the timeout, the velocity sigma grows, aided
    // again after.
    EXPECT_TRUE(aided_lost) << seed;
    EXPECT_TRUE(aided_back) << seed;
    EXPECT_GT(sigma_in_loss_m, sigma_before_loss_m) << seed;
    // 1 % outliers of 0.5 m/s among ~2700 valid pings: about 27 refused by the gate, few good
    // pings with them; no velocity restart was needed.
    const auto& v = nav.velocity;
    EXPECT_GT(v.rejected, 10U) << seed;
    EXPECT_LT(v.rejected, 80U) << seed;
    EXPECT_EQ(nav.velocity_restarts, 0U) << seed;
    EXPECT_GT(v.used, 2400U) << seed;
    // Every ping is accounted for (at most one still waiting).
    EXPECT_LE(v.received - (v.used + v.rejected + v.invalid + v.stale), 1U);
    EXPECT_GT(v.invalid, 140U);  // the 30 s loss at 5 Hz
    // Depth has no outliers: only the gate's 0.1 % false alarms (about 5 of 5000) are refused.
    EXPECT_LT(nav.depth.rejected, nav.depth.received / 200U);
  }
}

// A straight DVL-aided run from rest with an uncalibrated 1 deg/h gyro bias: on one heading the
// east bias and the heading cannot be told apart (sigma about bias / (Omega cos lat) = 5.8 deg),
// and a body-frame velocity adds nothing about heading. The filter must neither move its heading
// nor claim to know it (before the invariant velocity error it took 1-9 deg errors to 8-17 deg
// with a 1.5 deg sigma at the end of the acceleration; seed 7 is one of those).
TEST(Navigation, AStraightDvlRunFromRestDoesNotLearnAHeadingTheDataDoNotHold) {
  for (const std::uint64_t seed : {7U, 12U, 3U}) {
    Scenario s = survey(seed, 60.0, 240.0, 1, 1.0);
    s.rate_hz = 200.0;
    s.dvl->dropouts.clear();
    s.depth.reset();
    FilterAligner filter(s.filter, EarthModel(s.lat_deg, s.height_m));
    std::vector<double> times;
    for (double t = 60.0; t <= s.duration_s - 1.0; t += 10.0) times.push_back(t);
    const auto checks = run(s, filter, times);
    ASSERT_EQ(checks.size(), times.size());
    const double at_rest_deg = checks.front().heading_error_deg;
    for (const Check& c : checks) {
      EXPECT_LT(std::abs(c.heading_error_deg), 3.0 * c.heading_std_deg) << seed << " at " << c.t_s;
      EXPECT_GT(c.heading_std_deg, 3.0) << seed << " at " << c.t_s;
      EXPECT_LT(std::abs(c.heading_error_deg - at_rest_deg), 3.0) << seed << " at " << c.t_s;
    }
    EXPECT_GT(checks.back().distance_m, 200.0);
  }
}

// A DVL-aided run north at 3 m/s for 25 min (4.4 km): the filter's earth model follows the
// dead-reckoned position, to the latitude a WGS84 geodesic of the true distance reaches.
TEST(Navigation, TheEarthModelFollowsTheDeadReckonedPosition) {
  Scenario s;
  s.name = "north-run";
  s.rate_hz = 50.0;
  s.trajectory.speed_changes.push_back({60.0, 20.0, 3.0});
  s.errors.seed = 4;
  s.duration_s = 60.0 + 1500.0;
  s.filter = filter_config(0.05, 30.0);
  s.dvl = hal::sim::DvlModel{};
  s.depth.reset();
  FilterAligner filter(s.filter, EarthModel(s.lat_deg, s.height_m));
  double north_m = 0.0;
  double earth_lat_deg = 0.0;
  run<FilterAligner>(
      s, filter, {}, [&](double, const FilterAligner& f, const hal::sim::TrajectoryModel& m) {
        north_m = m.at(static_cast<double>(f.solution().t_ns) * 1e-9).position_n_m.x();
        earth_lat_deg = f.earth().latitude_deg();
      });
  ASSERT_GT(north_m, 4300.0);
  double lat2 = 0.0;
  double lon2 = 0.0;
  GeographicLib::Geodesic::WGS84().Direct(s.lat_deg, 0.0, 0.0, north_m, lat2, lon2);
  EXPECT_GT(earth_lat_deg - s.lat_deg, 0.035);  // moved: 0.039 deg
  EXPECT_NEAR(earth_lat_deg, lat2, 1.5e-3);     // refreshed every 1e-3 deg
  EXPECT_TRUE(filter.navigation().velocity_aided);
}

TEST(Navigation, DepthAidingHoldsTheVerticalPositionOfADive) {
  const Scenario s = short_survey(3);
  FilterAligner filter(s.filter, EarthModel(s.lat_deg, s.height_m));
  double worst_down_m = 0.0;
  double worst_ratio = 0.0;
  run<FilterAligner>(
      s, filter, {}, [&](double t_s, const FilterAligner& f, const hal::sim::TrajectoryModel& m) {
        const NavigationSolution& nav = f.navigation();
        if (t_s < 30.0 || !nav.valid) return;
        const double truth = m.at(static_cast<double>(nav.t_ns) * 1e-9).position_n_m.z() -
                             m.at(0.0).position_n_m.z();
        const double e = std::abs(nav.position_n_m.z() - truth);
        worst_down_m = std::max(worst_down_m, e);
        worst_ratio = std::max(worst_ratio, e / std::sqrt(nav.position_cov_m2(2, 2)));
      });
  // A 20 m dive measured at 1 cm: the down position follows within centimetres.
  EXPECT_LT(worst_down_m, 0.1);
  // The sigma covers it, the first reading's noise in the reference included (a still vehicle
  // averages the later readings down to millimetres, not the reference).
  EXPECT_LT(worst_ratio, 4.5);
  EXPECT_GT(filter.navigation().depth.used, 3000U);
}

TEST(Navigation, InvalidPingsAndReadingsAreCountedAndNotUsed) {
  FilterAligner filter(FilterConfig{}, EarthModel(49.0, 0.0));
  VelocityMeasurement v;
  v.sigma_m_s = Eigen::Vector3d::Constant(0.01);
  v.valid = false;
  EXPECT_FALSE(filter.add_velocity(v));
  v.valid = true;
  v.velocity_d_m_s.x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(filter.add_velocity(v));
  v.velocity_d_m_s.x() = 0.0;
  v.sigma_m_s.y() = 0.0;
  EXPECT_FALSE(filter.add_velocity(v));
  v.sigma_m_s.y() = 0.01;
  EXPECT_TRUE(filter.add_velocity(v));
  EXPECT_TRUE(filter.add_velocity(v));  // replaces the first: stale
  EXPECT_FALSE(filter.add_depth({0, 5.0, -1.0, true}));
  EXPECT_FALSE(filter.add_depth({0, std::numeric_limits<double>::infinity(), 0.1, true}));
  EXPECT_TRUE(filter.add_depth({0, 5.0, 0.1, true}));
  const NavigationSolution& nav = filter.navigation();
  EXPECT_EQ(nav.velocity.received, 5U);
  EXPECT_EQ(nav.velocity.invalid, 3U);
  EXPECT_EQ(nav.velocity.stale, 1U);
  EXPECT_EQ(nav.depth.received, 3U);
  EXPECT_EQ(nav.depth.invalid, 2U);
  EXPECT_FALSE(nav.valid);  // no IMU data yet
}

TEST(Navigation, BadAidingConfigurationNamesTheField) {
  FilterConfig c;
  c.aiding.dvl_R_bd(0, 0) = 2.0;
  try {
    FilterAligner f(c, EarthModel(49.0, 0.0));
    FAIL() << "accepted a non-rotation";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("aiding.dvl_R_bd"), std::string::npos) << e.what();
  }
  c = FilterConfig{};
  c.aiding.dvl_timeout_s = 0.0;
  EXPECT_THROW(FilterAligner(c, EarthModel(49.0, 0.0)), std::invalid_argument);
  c = FilterConfig{};
  c.aiding.dvl_scale_sigma = 0.5;
  EXPECT_THROW(FilterAligner(c, EarthModel(49.0, 0.0)), std::invalid_argument);
}

// A data gap while the vehicle moves: FAULT with the reason, then a clean re-alignment once
// the vehicle is still again.
TEST(Navigation, ADataGapWhileMovingIsAFaultWithAReasonAndAlignsAgain) {
  Scenario s = maneuvers(4, 60.0, 120.0);
  s.rate_hz = 200.0;
  s.duration_s = 60.0 + 120.0;
  FilterAligner filter(s.filter, EarthModel(s.lat_deg, s.height_m));
  hal::sim::IncrementGenerator gen(s.trajectory, s.lat_deg, s.height_m, s.rate_hz, s.errors);
  bool navigating = false;
  bool faulted = false;
  std::string reason;
  const double gap_at_s = 100.0;  // during the turns
  const auto n = static_cast<long>(std::lround(s.duration_s * s.rate_hz));
  for (long i = 0; i < n; ++i) {
    const auto inc = gen.next();
    if (inc.t_s > gap_at_s && inc.t_s < gap_at_s + 0.5) continue;  // 0.5 s of data lost
    estimator::ImuMeasurement m;
    m.t_ns = std::llround(inc.t_s * 1e9);
    m.gyro_rad_s = inc.dtheta_rad * s.rate_hz;
    m.accel_m_s2 = inc.dv_m_s * s.rate_hz;
    const AlignmentState state = filter.add(m);
    navigating = navigating || (inc.t_s < gap_at_s && state == AlignmentState::kNavigating);
    if (state == AlignmentState::kFault && !faulted) {
      faulted = true;
      reason = filter.solution().fault_reason;
    }
  }
  EXPECT_TRUE(navigating);
  EXPECT_TRUE(faulted);
  EXPECT_NE(reason.find("data gap"), std::string::npos) << reason;
  EXPECT_EQ(filter.status().restarts, 1U);
  // After the gap the filter starts again (moving-base coarse) and has a solution again.
  EXPECT_TRUE(filter.solution().attitude_valid);
  EXPECT_NE(filter.solution().state, AlignmentState::kFault);
}

}  // namespace
}  // namespace gyrocompass::moving_base
