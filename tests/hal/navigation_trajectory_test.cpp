// Travelling trajectories (surge schedule, turns, dives, current) against an independent NED
// strapdown: GeographicLib gravity, earth rate and radii, latitude integrated from v_N / (M + h),
// coning, sculling, rotation, earth and transport rate. Integrating the error-free increments
// must return the model's attitude, velocity and position to within the strapdown's own error.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <GeographicLib/Constants.hpp>
#include <GeographicLib/NormalGravity.hpp>
#include <cmath>
#include <numbers>

#include "gyrocompass/hal/sim/increment_generator.hpp"
#include "gyrocompass/hal/sim/trajectory_model.hpp"

namespace gyrocompass::hal::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kLat = 49.0;
constexpr double kHeight_m = -50.0;

ImuErrorModel no_errors() {
  ImuErrorModel e;
  e.arw_deg_sqrt_h = 0.0;
  e.accel_noise_mg_sqrt_hz = 0.0;
  return e;
}

/// 10 min: accelerate to 1 m/s, 180 deg and -90 deg turns, a 20 m dive, slow down and
/// speed up again, sway on three axes, heave, a current, a lever arm.
Trajectory survey() {
  Trajectory t;
  t.heading_deg = 30.0;
  t.roll = {1.0, 8.0, 0.0};
  t.pitch = {0.5, 10.0, 30.0};
  t.yaw = {0.3, 12.0, 0.0};
  t.down = {0.2, 6.0, 0.0};
  t.lever_arm_b_m = {0.5, 0.2, -0.3};
  t.speed_changes = {{10.0, 20.0, 1.0}, {400.0, 15.0, -0.5}, {480.0, 15.0, 0.5}};
  t.maneuvers.push_back({120.0, 30.0, 180.0, 0.0, 0.0});
  t.maneuvers.push_back({300.0, 20.0, -90.0, 0.0, 0.0});
  t.depth_changes = {{200.0, 100.0, 20.0}};
  t.current_n_m_s = {0.1, -0.05, 0.0};
  return t;
}

Eigen::Quaterniond exp_q(const Eigen::Vector3d& phi) {
  const double angle = phi.norm();
  if (angle < 1e-300) return Eigen::Quaterniond::Identity();
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, phi / angle));
}

/// The earth terms at a latitude / height, straight from GeographicLib.
struct Earth {
  Eigen::Vector3d omega_ie_n;
  Eigen::Vector3d g_n;
  double rm = 0.0;  // M + h
  double rn = 0.0;  // N + h
};

Earth earth(double lat_rad, double h_m) {
  Earth e;
  const double w = GeographicLib::Constants::WGS84_omega<double>();
  e.omega_ie_n = w * Eigen::Vector3d(std::cos(lat_rad), 0.0, -std::sin(lat_rad));
  double gn = 0.0;
  double gu = 0.0;
  (void)GeographicLib::NormalGravity::WGS84().Gravity(lat_rad / kDeg, h_m, gn, gu);
  e.g_n = {gn, 0.0, -gu};
  const double a = GeographicLib::Constants::WGS84_a<double>();
  const double f = GeographicLib::Constants::WGS84_f<double>();
  const double e2 = f * (2.0 - f);
  const double s2 = std::sin(lat_rad) * std::sin(lat_rad);
  e.rn = a / std::sqrt(1.0 - e2 * s2) + h_m;
  e.rm = a * (1.0 - e2) / std::pow(1.0 - e2 * s2, 1.5) + h_m;
  return e;
}

Eigen::Vector3d transport_rate(const Earth& e, double lat_rad, const Eigen::Vector3d& v) {
  return {v.y() / e.rn, -v.x() / e.rm, -v.y() * std::tan(lat_rad) / e.rn};
}

TEST(NavigationTrajectory, StrapdownOfTheIncrementsReturnsTheTruthAfterTenMinutes) {
  const double rate_hz = 1000.0;
  const double dt = 1.0 / rate_hz;
  IncrementGenerator gen(survey(), kLat, kHeight_m, rate_hz, no_errors());
  const TrajectoryModel& model = gen.model();
  const TrajectoryModel::State s0 = model.at(0.0);

  Eigen::Quaterniond q(s0.R_nb);
  Eigen::Vector3d v = s0.velocity_n_m_s;
  Eigen::Vector3d v_prev = v;  // for the mid-step extrapolation
  Eigen::Vector3d p = s0.position_n_m;
  double lat = kLat * kDeg + 0.0;
  double lat_prev = lat;
  // The IMU starts at the lever arm from the origin: its own latitude.
  lat += p.x() / earth(lat, kHeight_m).rm;
  lat_prev = lat;
  Eigen::Vector3d dth_prev = Eigen::Vector3d::Zero();
  Eigen::Vector3d dv_prev = Eigen::Vector3d::Zero();
  const auto steps = static_cast<int>(600.0 * rate_hz);
  for (int k = 0; k < steps; ++k) {
    const ImuIncrement inc = gen.next_error_free();
    const Eigen::Vector3d& dth = inc.dtheta_rad;
    const Eigen::Vector3d& dvb = inc.dv_m_s;
    // Mid-step navigation terms from an extrapolated velocity and position.
    const Eigen::Vector3d v_mid = 1.5 * v - 0.5 * v_prev;
    const double lat_mid = 1.5 * lat - 0.5 * lat_prev;
    const double h_mid = kHeight_m - p.z() - 0.5 * v_mid.z() * dt;
    const Earth e = earth(lat_mid, h_mid);
    const Eigen::Vector3d w_en = transport_rate(e, lat_mid, v_mid);
    const Eigen::Vector3d zeta = (e.omega_ie_n + w_en) * dt;

    // Velocity: rotation + sculling, frame rotation, gravity and Coriolis.
    const Eigen::Vector3d dv_body =
        dvb + 0.5 * dth.cross(dvb) + (dth_prev.cross(dvb) + dv_prev.cross(dth)) / 12.0;
    const Eigen::Matrix3d R = q.toRotationMatrix();
    Eigen::Matrix3d skew;
    skew << 0, -zeta.z(), zeta.y(), zeta.z(), 0, -zeta.x(), -zeta.y(), zeta.x(), 0;
    const Eigen::Vector3d dv_n = (Eigen::Matrix3d::Identity() - 0.5 * skew) * R * dv_body +
                                 (e.g_n - (2.0 * e.omega_ie_n + w_en).cross(v_mid)) * dt;
    const Eigen::Vector3d v_new = v + dv_n;
    // Position (trapezoid) and latitude.
    const Eigen::Vector3d v_avg = 0.5 * (v + v_new);
    lat_prev = lat;
    lat += v_avg.x() / e.rm * dt;
    p += v_avg * dt;
    v_prev = v;
    v = v_new;
    // Attitude: coning, then the navigation frame's rotation.
    const Eigen::Vector3d phi = dth + dth_prev.cross(dth) / 12.0;
    q = (exp_q(-zeta) * q * exp_q(phi)).normalized();
    dth_prev = dth;
    dv_prev = dvb;
  }
  const TrajectoryModel::State truth = model.at(600.0);
  // It ended about 200 m from the start (over 500 m travelled).
  EXPECT_GT((truth.position_n_m - s0.position_n_m).norm(), 150.0);
  const double attitude_err_deg =
      Eigen::AngleAxisd(q.toRotationMatrix().transpose() * truth.R_nb).angle() / kDeg;
  // Measured: 7e-10 deg, 1.3e-7 m/s, 3.5e-5 m (the strapdown's own mid-point errors).
  EXPECT_LT(attitude_err_deg, 1e-8);
  EXPECT_LT((v - truth.velocity_n_m_s).norm(), 1e-6);
  EXPECT_LT((p - truth.position_n_m).norm(), 5e-4);
  RecordProperty("attitude_err_deg", std::to_string(attitude_err_deg));
  RecordProperty("velocity_err_m_s", std::to_string((v - truth.velocity_n_m_s).norm()));
  RecordProperty("position_err_m", std::to_string((p - truth.position_n_m).norm()));
  std::printf("strapdown after 600 s: attitude %.3g deg, velocity %.3g m/s, position %.3g m\n",
              attitude_err_deg, (v - truth.velocity_n_m_s).norm(), (p - truth.position_n_m).norm());
}

TEST(NavigationTrajectory, TheModelVelocityIsTheDerivativeOfItsPosition) {
  const TrajectoryModel model(survey());
  for (const double t : {5.0, 25.0, 135.0, 250.0, 310.0, 405.0, 599.0}) {
    const double h = 1e-3;
    const TrajectoryModel::State s = model.at(t);
    const Eigen::Vector3d dp =
        (model.at(t + h).position_n_m - model.at(t - h).position_n_m) / (2.0 * h);
    const Eigen::Vector3d dv =
        (model.at(t + h).velocity_n_m_s - model.at(t - h).velocity_n_m_s) / (2.0 * h);
    EXPECT_LT((dp - s.velocity_n_m_s).norm(), 1e-6) << "t = " << t;
    EXPECT_LT((dv - s.accel_n_m_s2).norm(), 1e-5) << "t = " << t;
  }
}

TEST(NavigationTrajectory, ConstantSpeedAlongAFixedHeadingIsAStraightLine) {
  Trajectory t;
  t.heading_deg = 30.0;
  t.speed_m_s = 1.5;
  t.current_n_m_s = {0.2, 0.0, 0.0};
  t.depth_changes = {{10.0, 20.0, -5.0}};
  const TrajectoryModel model(t);
  const TrajectoryModel::State s = model.at(100.0);
  EXPECT_NEAR(s.position_n_m.x(), 150.0 * std::cos(30.0 * kDeg) + 20.0, 1e-9);
  EXPECT_NEAR(s.position_n_m.y(), 150.0 * std::sin(30.0 * kDeg), 1e-9);
  EXPECT_NEAR(s.position_n_m.z(), -5.0, 1e-12);  // a climb of 5 m, complete at 30 s
  EXPECT_NEAR(model.at(20.0).velocity_n_m_s.z(), -5.0 * std::numbers::pi / 40.0, 1e-12);
}

TEST(NavigationTrajectory, AHalfTurnAtSpeedComesBackParallel) {
  // 1 m/s north, a 180 deg turn in 30 s: afterwards the vehicle heads south and has moved east
  // by the turn's diameter-like offset; north speed -1 m/s.
  Trajectory t;
  t.speed_m_s = 1.0;
  t.maneuvers.push_back({10.0, 30.0, 180.0, 0.0, 0.0});
  const TrajectoryModel model(t);
  const TrajectoryModel::State s = model.at(100.0);
  EXPECT_NEAR(s.velocity_n_m_s.x(), -1.0, 1e-12);
  EXPECT_NEAR(s.velocity_n_m_s.y(), 0.0, 1e-12);
  EXPECT_GT(s.position_n_m.y(), 10.0);
  // Symmetric turn: the north position after the turn equals the north distance before it,
  // minus the straight south leg: 10 + x_turn - 60.
  const double north_after_turn = model.at(40.0).position_n_m.x();
  EXPECT_NEAR(s.position_n_m.x(), north_after_turn - 60.0, 1e-9);
}

TEST(NavigationTrajectory, TravelAddsTheTransportRateToTheGyros) {
  // A current of 1 m/s east over a still vehicle heading north: omega_en = (v_E / (N + h), 0,
  // -v_E tan(lat) / (N + h)) appears in the gyro.
  Trajectory t;
  t.current_n_m_s = {0.0, 1.0, 0.0};
  const IncrementGenerator gen(t, kLat, 0.0, 100.0, no_errors());
  const Earth e = earth(kLat * kDeg, 0.0);
  Eigen::Vector3d w;
  Eigen::Vector3d f;
  gen.body_rates(0.0, w, f);
  const Eigen::Vector3d expected =
      e.omega_ie_n + Eigen::Vector3d(1.0 / e.rn, 0.0, -std::tan(kLat * kDeg) / e.rn);
  EXPECT_LT((w - expected).norm(), 1e-15);
  EXPECT_TRUE(t.travels());
  EXPECT_FALSE(t.is_static());
}

}  // namespace
}  // namespace gyrocompass::hal::sim
