// IncrementGenerator against independent truth: GeographicLib earth rate and gravity, closed-form
// integrals of the body rate, fine numeric quadrature, and the model's own attitude integrated
// back by a strapdown quaternion update.
#include "gyrocompass/hal/sim/increment_generator.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <GeographicLib/Constants.hpp>
#include <GeographicLib/NormalGravity.hpp>
#include <cmath>
#include <numbers>
#include <string>

#include "gyrocompass/hal/source_error.hpp"

namespace gyrocompass::hal::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kLat = 49.0;

Eigen::Vector3d earth_rate_n() {
  const double w = GeographicLib::Constants::WGS84_omega<double>();
  return w * Eigen::Vector3d(std::cos(kLat * kDeg), 0.0, -std::sin(kLat * kDeg));
}

Eigen::Vector3d gravity_n(double height_m = 0.0) {
  double gn = 0.0;
  double gu = 0.0;
  (void)GeographicLib::NormalGravity::WGS84().Gravity(kLat, height_m, gn, gu);
  return {gn, 0.0, -gu};
}

ImuErrorModel no_errors() {
  ImuErrorModel e;
  e.arw_deg_sqrt_h = 0.0;
  e.accel_noise_mg_sqrt_hz = 0.0;
  return e;
}

Eigen::Quaterniond rotation_vector(const Eigen::Vector3d& phi) {
  const double angle = phi.norm();
  if (angle < 1e-300) return Eigen::Quaterniond::Identity();
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, phi / angle));
}

double angle_deg(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle() / kDeg;
}

TEST(IncrementGenerator, StaticIncrementsAreEarthRateAndGravityTimesTheInterval) {
  Trajectory t;
  t.heading_deg = 37.0;
  t.pitch_deg = -4.0;
  t.roll_deg = 2.5;
  IncrementGenerator gen(t, kLat, 0.0, 1000.0, no_errors());
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(37.0 * kDeg, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(-4.0 * kDeg, Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(2.5 * kDeg, Eigen::Vector3d::UnitX()))
                                .toRotationMatrix();
  const Eigen::Vector3d dtheta = R.transpose() * earth_rate_n() * 1e-3;
  const Eigen::Vector3d dv = -(R.transpose() * gravity_n()) * 1e-3;
  for (int k = 0; k < 5; ++k) {
    const ImuIncrement inc = gen.next();
    EXPECT_DOUBLE_EQ(inc.t_s, (k + 1) * 1e-3);
    EXPECT_LT((inc.dtheta_rad - dtheta).norm(), 1e-18);
    EXPECT_LT((inc.dv_m_s - dv).norm(), 1e-15);
  }
}

// Roll sway at heading 0, pitch 0: omega_ib_b.x = roll' + omega_ie_north, so the x increment
// is the roll change plus omega_N dt in closed form; the y specific force is -g_D sin(roll),
// integrated here by a fine Simpson rule.
void check_roll_sway(double rate_hz) {
  Trajectory t;
  t.roll = {3.0, 2.0, 15.0};
  IncrementGenerator gen(t, kLat, 0.0, rate_hz, no_errors());
  const double dt = 1.0 / rate_hz;
  const Eigen::Vector3d wie = earth_rate_n();
  const double gD = gravity_n().z();
  const auto roll = [](double s) {
    return 3.0 * kDeg * std::sin(2.0 * std::numbers::pi * s / 2.0 + 15.0 * kDeg);
  };
  const int n = static_cast<int>(rate_hz * 0.5);
  double worst_dtheta = 0.0;
  double worst_dv = 0.0;
  for (int k = 0; k < n; ++k) {
    const ImuIncrement inc = gen.next_error_free();
    const double t0 = k * dt;
    const double t1 = (k + 1) * dt;
    worst_dtheta =
        std::max(worst_dtheta, std::abs(inc.dtheta_rad.x() - (roll(t1) - roll(t0) + wie.x() * dt)));
    const int m = 200;
    double simpson = 0.0;
    for (int i = 0; i <= m; ++i) {
      const double w = (i == 0 || i == m) ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0);
      simpson += w * std::sin(roll(t0 + dt * i / m));
    }
    simpson *= dt / (3.0 * m);
    worst_dv = std::max(worst_dv, std::abs(inc.dv_m_s.y() + gD * simpson));
  }
  EXPECT_LT(worst_dtheta, 1e-14) << rate_hz << " Hz";
  EXPECT_LT(worst_dv, 1e-12) << rate_hz << " Hz";
  EXPECT_NEAR(gen.exact(0).t_s, dt, 1e-15);
}

TEST(IncrementGenerator, RollSwayAt100Hz) { check_roll_sway(100.0); }
TEST(IncrementGenerator, RollSwayAt5kHz) { check_roll_sway(5000.0); }

// Coning: 0.5 deg at 10 Hz on roll and pitch in quadrature. Integrating the 1 kHz increments
// with the two-sample coning correction must give back the model's attitude; without the
// correction the attitude drifts, which shows that coning is in the data.
TEST(IncrementGenerator, ConingIsInTheIncrements) {
  Trajectory t;
  t.heading_deg = 20.0;
  t.roll = {0.5, 0.1, 0.0};
  t.pitch = {0.5, 0.1, 90.0};
  IncrementGenerator gen(t, kLat, 0.0, 1000.0, no_errors());
  const double dt = 1e-3;
  const Eigen::Quaterniond earth = rotation_vector(-earth_rate_n() * dt);
  Eigen::Quaterniond q_corrected(gen.model().at(0.0).R_nb);
  Eigen::Quaterniond q_plain = q_corrected;
  Eigen::Vector3d previous = Eigen::Vector3d::Zero();
  const int n = 60000;
  for (int k = 0; k < n; ++k) {
    const ImuIncrement inc = gen.next_error_free();
    const Eigen::Vector3d phi = inc.dtheta_rad + previous.cross(inc.dtheta_rad) / 12.0;
    q_corrected = (earth * q_corrected * rotation_vector(phi)).normalized();
    q_plain = (earth * q_plain * rotation_vector(inc.dtheta_rad)).normalized();
    previous = inc.dtheta_rad;
  }
  const Eigen::Matrix3d truth = gen.model().at(n * dt).R_nb;
  EXPECT_LT(angle_deg(truth, q_corrected.toRotationMatrix()), 0.001);
  EXPECT_GT(angle_deg(truth, q_plain.toRotationMatrix()), 0.003);
}

TEST(IncrementGenerator, LeverArmSpecificForceHasCentripetalTerms) {
  Trajectory t;
  t.yaw = {20.0, 8.0, 0.0};
  t.lever_arm_b_m = Eigen::Vector3d(1.5, 0.0, 0.0);
  IncrementGenerator gen(t, kLat, 0.0, 1000.0, no_errors());
  const double amp = 20.0 * kDeg;
  const double w = 2.0 * std::numbers::pi / 8.0;
  const double L = 1.5;
  for (const double time : {0.0, 1.0, 2.0, 3.1}) {
    const double psi = amp * std::sin(w * time);
    const double dpsi = amp * w * std::cos(w * time);
    const double ddpsi = -amp * w * w * std::sin(w * time);
    // In the body (x along the arm): centripetal -L psi'^2 on x, tangential L psi'' on y.
    const Eigen::Matrix3d R = Eigen::AngleAxisd(psi, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const Eigen::Vector3d v_n = R * Eigen::Vector3d(0.0, L * dpsi, 0.0);
    const Eigen::Vector3d f = Eigen::Vector3d(-L * dpsi * dpsi, L * ddpsi, 0.0) +
                              R.transpose() * (-gravity_n() + 2.0 * earth_rate_n().cross(v_n));
    Eigen::Vector3d omega;
    Eigen::Vector3d f_b;
    gen.body_rates(time, omega, f_b);
    EXPECT_LT((f_b - f).norm(), 1e-12) << "t = " << time;
  }
  // At t = 0 the rate peaks: the centripetal term is amp^2 w^2 L = 0.113 m/s^2 (11 mg); the
  // Coriolis term 2 omega_ie v (v = 0.32 m/s) adds at most 5e-5 m/s^2.
  Eigen::Vector3d omega;
  Eigen::Vector3d f_b;
  gen.body_rates(0.0, omega, f_b);
  EXPECT_NEAR(f_b.x() + gravity_n().x(), -L * amp * amp * w * w, 1e-4);
}

TEST(IncrementGenerator, QuantisedIncrementsAreCountsAndTrackTheSum) {
  Trajectory t;
  t.roll = {2.0, 7.0, 0.0};
  t.down = {0.3, 6.0, 0.0};
  ImuErrorModel exact_errors;  // default noise
  exact_errors.gyro_bias_deg_h = {1.0, -1.0, 0.5};
  ImuErrorModel quantised = exact_errors;
  quantised.gyro_quantum_rad = 0.1 / 3600.0 * kDeg;  // 0.1 arcsec
  quantised.accel_quantum_m_s = 125e-6 * 9.80665;    // 125 ug.s (ug of g0)
  IncrementGenerator plain(t, kLat, 0.0, 100.0, exact_errors);
  IncrementGenerator counted(t, kLat, 0.0, 100.0, quantised);
  Eigen::Vector3d sum_plain_theta = Eigen::Vector3d::Zero();
  Eigen::Vector3d sum_counted_theta = Eigen::Vector3d::Zero();
  Eigen::Vector3d sum_plain_v = Eigen::Vector3d::Zero();
  Eigen::Vector3d sum_counted_v = Eigen::Vector3d::Zero();
  for (int k = 0; k < 3000; ++k) {
    const ImuIncrement a = plain.next();
    const ImuIncrement b = counted.next();
    for (int axis = 0; axis < 3; ++axis) {
      const double ct = b.dtheta_rad[axis] / quantised.gyro_quantum_rad;
      const double cv = b.dv_m_s[axis] / quantised.accel_quantum_m_s;
      ASSERT_NEAR(ct, std::round(ct), 1e-6);
      ASSERT_NEAR(cv, std::round(cv), 1e-6);
    }
    sum_plain_theta += a.dtheta_rad;
    sum_counted_theta += b.dtheta_rad;
    sum_plain_v += a.dv_m_s;
    sum_counted_v += b.dv_m_s;
    for (int axis = 0; axis < 3; ++axis) {
      ASSERT_LE(std::abs(sum_counted_theta[axis] - sum_plain_theta[axis]),
                0.5 * quantised.gyro_quantum_rad * (1.0 + 1e-6));
      ASSERT_LE(std::abs(sum_counted_v[axis] - sum_plain_v[axis]),
                0.5 * quantised.accel_quantum_m_s * (1.0 + 1e-6));
    }
  }
}

TEST(IncrementGenerator, NoiseAndBiasFollowTheErrorModel) {
  Trajectory t;
  t.yaw = {1.0, 10.0, 0.0};
  ImuErrorModel e;
  e.arw_deg_sqrt_h = 0.012;
  e.accel_noise_mg_sqrt_hz = 0.12;
  e.gyro_bias_deg_h = {0.0, 0.0, 36.0};
  IncrementGenerator noisy(t, kLat, 0.0, 400.0, e);
  const int n = 20000;
  double gyro_sq = 0.0;
  double accel_sq = 0.0;
  double gyro_z_mean = 0.0;
  for (int k = 0; k < n; ++k) {
    const ImuIncrement exact = noisy.exact(static_cast<std::uint64_t>(k));
    const ImuIncrement inc = noisy.next();
    gyro_sq += std::pow(inc.dtheta_rad.x() - exact.dtheta_rad.x(), 2);
    accel_sq += std::pow(inc.dv_m_s.y() - exact.dv_m_s.y(), 2);
    gyro_z_mean += (inc.dtheta_rad.z() - exact.dtheta_rad.z()) / n;
  }
  const double dt = 1.0 / 400.0;
  const double gyro_sigma = 0.012 * kDeg / 60.0 * std::sqrt(dt);
  const double accel_sigma = 0.12e-3 * 9.80665 * std::sqrt(dt);
  EXPECT_NEAR(std::sqrt(gyro_sq / n) / gyro_sigma, 1.0, 0.03);
  EXPECT_NEAR(std::sqrt(accel_sq / n) / accel_sigma, 1.0, 0.03);
  EXPECT_NEAR(gyro_z_mean, 36.0 / 3600.0 * kDeg * dt, 3.0 * gyro_sigma / std::sqrt(n));
}

TEST(IncrementGenerator, InvalidSettingsNameTheFieldAndRange) {
  ImuErrorModel e;
  e.gyro_quantum_rad = -1.0;
  try {
    IncrementGenerator gen(Trajectory{}, kLat, 0.0, 1000.0, e);
    FAIL() << "expected SourceError";
  } catch (const SourceError& error) {
    EXPECT_NE(std::string(error.what()).find("gyro_quantum_rad = -1: expected [0, 0.01] rad"),
              std::string::npos)
        << error.what();
  }
  EXPECT_THROW(IncrementGenerator(Trajectory{}, kLat, 0.0, 0.0, no_errors()), SourceError);
  EXPECT_THROW(IncrementGenerator(Trajectory{}, 95.0, 0.0, 100.0, no_errors()), SourceError);
}

}  // namespace
}  // namespace gyrocompass::hal::sim
