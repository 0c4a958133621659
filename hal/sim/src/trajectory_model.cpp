#include "gyrocompass/hal/sim/trajectory_model.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <utility>

namespace gyrocompass::hal::sim {
namespace {

constexpr double kRadPerDeg = std::numbers::pi / 180.0;
constexpr double kTwoPi = 2.0 * std::numbers::pi;

/// A scalar and its first two time derivatives.
struct Jet {
  double value = 0.0;
  double rate = 0.0;
  double accel = 0.0;
};

/// A sin(w t + phase) and its derivatives (units of amplitude).
Jet sinusoid(double amplitude, double period_s, double phase_deg, double t_s) {
  if (amplitude == 0.0) return {};
  const double w = kTwoPi / period_s;
  const double arg = w * t_s + phase_deg * kRadPerDeg;
  const double s = std::sin(arg);
  return {amplitude * s, amplitude * w * std::cos(arg), -amplitude * w * w * s};
}

/// The profile s(u) = (1 - cos(pi u)) / 2 of a maneuver and its time derivatives.
Jet profile(const Maneuver& m, double t_s) {
  const double u = (t_s - m.start_s) / m.duration_s;
  if (u <= 0.0) return {};
  if (u >= 1.0) return {1.0, 0.0, 0.0};
  const double k = std::numbers::pi / m.duration_s;
  const double a = std::numbers::pi * u;
  return {0.5 * (1.0 - std::cos(a)), 0.5 * k * std::sin(a), 0.5 * k * k * std::cos(a)};
}

void add_scaled(Jet& to, const Jet& from, double scale) {
  to.value += scale * from.value;
  to.rate += scale * from.rate;
  to.accel += scale * from.accel;
}

}  // namespace

TrajectoryModel::TrajectoryModel(Trajectory trajectory) : trajectory_(std::move(trajectory)) {
  validate(trajectory_);
}

TrajectoryModel::State TrajectoryModel::at(double t_s) const noexcept {
  const Trajectory& tr = trajectory_;
  // Euler angles [rad] with their first and second derivatives.
  Jet psi{tr.heading_deg * kRadPerDeg, 0.0, 0.0};
  Jet theta{tr.pitch_deg * kRadPerDeg, 0.0, 0.0};
  Jet phi{tr.roll_deg * kRadPerDeg, 0.0, 0.0};
  add_scaled(psi, sinusoid(tr.yaw.amplitude_deg, tr.yaw.period_s, tr.yaw.phase_deg, t_s),
             kRadPerDeg);
  add_scaled(theta, sinusoid(tr.pitch.amplitude_deg, tr.pitch.period_s, tr.pitch.phase_deg, t_s),
             kRadPerDeg);
  add_scaled(phi, sinusoid(tr.roll.amplitude_deg, tr.roll.period_s, tr.roll.phase_deg, t_s),
             kRadPerDeg);
  for (const Maneuver& m : tr.maneuvers) {
    const Jet s = profile(m, t_s);
    add_scaled(psi, s, m.heading_deg * kRadPerDeg);
    add_scaled(theta, s, m.pitch_deg * kRadPerDeg);
    add_scaled(phi, s, m.roll_deg * kRadPerDeg);
  }

  State state;
  state.heading_deg = psi.value / kRadPerDeg;
  state.pitch_deg = theta.value / kRadPerDeg;
  state.roll_deg = phi.value / kRadPerDeg;
  state.R_nb = (Eigen::AngleAxisd(psi.value, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(theta.value, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(phi.value, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();

  // ZYX Euler-rate kinematics: omega_nb_b = [phi' - psi' s_th;
  //   th' c_ph + psi' c_th s_ph; -th' s_ph + psi' c_th c_ph], and its derivative.
  const double sth = std::sin(theta.value), cth = std::cos(theta.value);
  const double sph = std::sin(phi.value), cph = std::cos(phi.value);
  const double dpsi = psi.rate, dth = theta.rate, dph = phi.rate;
  state.omega_nb_b_rad_s = {dph - dpsi * sth,                //
                            dth * cph + dpsi * cth * sph,    //
                            -dth * sph + dpsi * cth * cph};  //
  state.alpha_nb_b_rad_s2 = {phi.accel - psi.accel * sth - dpsi * dth * cth,
                             theta.accel * cph - dth * dph * sph + psi.accel * cth * sph -
                                 dpsi * dth * sth * sph + dpsi * dph * cth * cph,
                             -theta.accel * sph - dth * dph * cph + psi.accel * cth * cph -
                                 dpsi * dth * sth * cph - dpsi * dph * cth * sph};

  // Centre of rotation, then the IMU point r = centre + R_nb l. The derivative of the
  // body-to-NED rotation is R_nb [omega_nb_b x], and d/dt (R_nb omega_nb_b) = R_nb alpha_nb_b.
  const Jet cn = sinusoid(tr.north.amplitude_m, tr.north.period_s, tr.north.phase_deg, t_s);
  const Jet ce = sinusoid(tr.east.amplitude_m, tr.east.period_s, tr.east.phase_deg, t_s);
  const Jet cd = sinusoid(tr.down.amplitude_m, tr.down.period_s, tr.down.phase_deg, t_s);
  const Eigen::Vector3d& l = tr.lever_arm_b_m;
  const Eigen::Vector3d& w = state.omega_nb_b_rad_s;
  const Eigen::Vector3d& alpha = state.alpha_nb_b_rad_s2;
  state.position_n_m = Eigen::Vector3d(cn.value, ce.value, cd.value) + state.R_nb * l;
  state.velocity_n_m_s = Eigen::Vector3d(cn.rate, ce.rate, cd.rate) + state.R_nb * w.cross(l);
  state.accel_n_m_s2 = Eigen::Vector3d(cn.accel, ce.accel, cd.accel) +
                       state.R_nb * (alpha.cross(l) + w.cross(w.cross(l)));
  return state;
}

}  // namespace gyrocompass::hal::sim
