#include "gyrocompass/hal/sim/trajectory_model.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <mutex>
#include <numbers>
#include <utility>

#include "gyrocompass/common/units.hpp"

namespace gyrocompass::hal::sim {
namespace {

using common::kRadPerDeg;
constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kMaxSurgeCell_s = 0.25;
constexpr double kMinSurgeCell_s = 1e-3;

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

/// The profile s(u) = (1 - cos(pi u)) / 2 over [start_s, start_s + duration_s] and its time
/// derivatives.
Jet profile(double start_s, double duration_s, double t_s) {
  const double u = (t_s - start_s) / duration_s;
  if (u <= 0.0) return {};
  if (u >= 1.0) return {1.0, 0.0, 0.0};
  const double k = std::numbers::pi / duration_s;
  const double a = std::numbers::pi * u;
  return {0.5 * (1.0 - std::cos(a)), 0.5 * k * std::sin(a), 0.5 * k * k * std::cos(a)};
}

void add_scaled(Jet& to, const Jet& from, double scale) {
  to.value += scale * from.value;
  to.rate += scale * from.rate;
  to.accel += scale * from.accel;
}

/// Heading [rad] with its derivatives.
Jet heading(const Trajectory& tr, double t_s) {
  Jet psi{tr.heading_deg * kRadPerDeg, 0.0, 0.0};
  add_scaled(psi, sinusoid(tr.yaw.amplitude_deg, tr.yaw.period_s, tr.yaw.phase_deg, t_s),
             kRadPerDeg);
  for (const Maneuver& m : tr.maneuvers) {
    if (m.heading_deg != 0.0)
      add_scaled(psi, profile(m.start_s, m.duration_s, t_s), m.heading_deg * kRadPerDeg);
  }
  return psi;
}

/// Forward speed u(t) [m/s] with its derivatives.
Jet speed(const Trajectory& tr, double t_s) {
  Jet u{tr.speed_m_s, 0.0, 0.0};
  for (const SpeedChange& c : tr.speed_changes)
    add_scaled(u, profile(c.start_s, c.duration_s, t_s), c.delta_m_s);
  return u;
}

/// Depth change of the centre [m] with its derivatives.
Jet depth(const Trajectory& tr, double t_s) {
  Jet d;
  for (const DepthChange& c : tr.depth_changes)
    add_scaled(d, profile(c.start_s, c.duration_s, t_s), c.delta_m);
  return d;
}

}  // namespace

/// Surge displacement at the cell boundaries k * cell_s, filled in order as first needed.
struct TrajectoryModel::SurgeTrack {
  std::mutex mutex;
  std::vector<Eigen::Vector2d> at_cell{Eigen::Vector2d::Zero()};
};

TrajectoryModel::TrajectoryModel(Trajectory trajectory)
    : trajectory_(std::move(trajectory)), track_(std::make_shared<SurgeTrack>()) {
  validate(trajectory_);
  const Trajectory& tr = trajectory_;
  surges_ =
      tr.speed_m_s != 0.0 || std::any_of(tr.speed_changes.begin(), tr.speed_changes.end(),
                                         [](const SpeedChange& c) { return c.delta_m_s != 0.0; });
  // Cells resolve the fastest heading sway (20 per period) and each turn or speed change
  // (8 per duration); the kinks split the cells they fall in.
  cell_s_ = kMaxSurgeCell_s;
  if (tr.yaw.amplitude_deg > 0.0) cell_s_ = std::min(cell_s_, tr.yaw.period_s / 20.0);
  for (const Maneuver& m : tr.maneuvers) {
    if (m.heading_deg == 0.0) continue;
    cell_s_ = std::min(cell_s_, m.duration_s / 8.0);
    kinks_s_.push_back(m.start_s);
    kinks_s_.push_back(m.start_s + m.duration_s);
  }
  for (const SpeedChange& c : tr.speed_changes) {
    cell_s_ = std::min(cell_s_, c.duration_s / 8.0);
    kinks_s_.push_back(c.start_s);
    kinks_s_.push_back(c.start_s + c.duration_s);
  }
  cell_s_ = std::max(cell_s_, kMinSurgeCell_s);
  std::sort(kinks_s_.begin(), kinks_s_.end());
}

Eigen::Vector2d TrajectoryModel::surge_integral(double a_s, double b_s) const noexcept {
  // 5-point Gauss-Legendre on [-1, 1].
  constexpr double kNodes[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831,
                                0.9061798459386640};
  constexpr double kWeights[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                                  0.4786286704993665, 0.2369268850561891};
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  const auto piece = [&](double a, double b) {
    if (!(b > a)) return;
    const double half = 0.5 * (b - a);
    const double mid = 0.5 * (a + b);
    for (int n = 0; n < 5; ++n) {
      const double t = mid + half * kNodes[n];
      const double u = speed(trajectory_, t).value;
      const double psi = heading(trajectory_, t).value;
      sum += half * kWeights[n] * u * Eigen::Vector2d(std::cos(psi), std::sin(psi));
    }
  };
  double from = a_s;
  auto it = std::upper_bound(kinks_s_.begin(), kinks_s_.end(), a_s);
  for (; it != kinks_s_.end() && *it < b_s; ++it) {
    piece(from, *it);
    from = *it;
  }
  piece(from, b_s);
  return sum;
}

Eigen::Vector2d TrajectoryModel::surge_displacement_m(double t_s) const noexcept {
  if (!surges_) return Eigen::Vector2d::Zero();
  if (t_s <= 0.0) return -surge_integral(t_s, 0.0);
  const auto cell = static_cast<std::size_t>(std::floor(t_s / cell_s_));
  Eigen::Vector2d base;
  {
    const std::lock_guard lock(track_->mutex);
    std::vector<Eigen::Vector2d>& at_cell = track_->at_cell;
    while (at_cell.size() <= cell) {
      const double a = static_cast<double>(at_cell.size() - 1) * cell_s_;
      at_cell.push_back(at_cell.back() + surge_integral(a, a + cell_s_));
    }
    base = at_cell[cell];
  }
  return base + surge_integral(static_cast<double>(cell) * cell_s_, t_s);
}

TrajectoryModel::State TrajectoryModel::at(double t_s) const noexcept {
  const Trajectory& tr = trajectory_;
  // Euler angles [rad] with their first and second derivatives.
  const Jet psi = heading(tr, t_s);
  Jet theta{tr.pitch_deg * kRadPerDeg, 0.0, 0.0};
  Jet phi{tr.roll_deg * kRadPerDeg, 0.0, 0.0};
  add_scaled(theta, sinusoid(tr.pitch.amplitude_deg, tr.pitch.period_s, tr.pitch.phase_deg, t_s),
             kRadPerDeg);
  add_scaled(phi, sinusoid(tr.roll.amplitude_deg, tr.roll.period_s, tr.roll.phase_deg, t_s),
             kRadPerDeg);
  for (const Maneuver& m : tr.maneuvers) {
    const Jet s = profile(m.start_s, m.duration_s, t_s);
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
  Eigen::Vector3d centre_m(cn.value, ce.value, cd.value);
  Eigen::Vector3d centre_m_s(cn.rate, ce.rate, cd.rate);
  Eigen::Vector3d centre_m_s2(cn.accel, ce.accel, cd.accel);
  if (tr.travels()) {
    // Surge along the heading, the depth profile and the current.
    const Jet u = speed(tr, t_s);
    const Jet dz = depth(tr, t_s);
    const double c = std::cos(psi.value), s = std::sin(psi.value);
    const Eigen::Vector2d surge = surge_displacement_m(t_s);
    centre_m += Eigen::Vector3d(surge.x(), surge.y(), dz.value) + tr.current_n_m_s * t_s;
    centre_m_s += Eigen::Vector3d(u.value * c, u.value * s, dz.rate) + tr.current_n_m_s;
    centre_m_s2 += Eigen::Vector3d(u.rate * c - u.value * psi.rate * s,
                                   u.rate * s + u.value * psi.rate * c, dz.accel);
  }
  const Eigen::Vector3d& l = tr.lever_arm_b_m;
  const Eigen::Vector3d& w = state.omega_nb_b_rad_s;
  const Eigen::Vector3d& alpha = state.alpha_nb_b_rad_s2;
  state.position_n_m = centre_m + state.R_nb * l;
  state.velocity_n_m_s = centre_m_s + state.R_nb * w.cross(l);
  state.accel_n_m_s2 = centre_m_s2 + state.R_nb * (alpha.cross(l) + w.cross(w.cross(l)));
  return state;
}

}  // namespace gyrocompass::hal::sim
