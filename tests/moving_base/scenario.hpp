#pragma once
// Moving-base scenarios for the alignment filter: a trajectory from hal::sim, its exact
// increments with sensor errors, fed to an aligner as the HAL would (rates = increment / dt,
// rounded to float32 as Format A carries them), and the heading error against the
// trajectory's own truth at chosen times.

#include <Eigen/Cholesky>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <numbers>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "gyrocompass/estimator/alignment/filter_aligner.hpp"
#include "gyrocompass/estimator/alignment/static_aligner.hpp"
#include "gyrocompass/hal/sim/depth_simulator.hpp"
#include "gyrocompass/hal/sim/dvl_simulator.hpp"
#include "gyrocompass/hal/sim/increment_generator.hpp"

namespace gyrocompass::moving_base {

inline constexpr double kDeg = std::numbers::pi / 180.0;

/// One Monte Carlo case: everything a run needs, drawn from a seed.
struct Scenario {
  std::string name;
  hal::sim::Trajectory trajectory;
  hal::sim::ImuErrorModel errors;
  double lat_deg = 49.0;
  double height_m = 0.0;
  double rate_hz = 1000.0;
  double duration_s = 60.0;
  bool float32 = true;  ///< round rates to float32 (the Format A wire type)
  estimator::FilterConfig filter;
  /// Aiding sensors (filter only): pings handed to add_velocity / add_depth as the IMU time
  /// passes theirs.
  std::optional<hal::sim::DvlModel> dvl;
  std::optional<hal::sim::DepthSensorModel> depth;
};

/// What a run saw at one check time.
struct Check {
  double t_s = 0.0;
  double heading_error_deg = 0.0;  ///< estimate - truth, wrapped to (-180, 180]
  double heading_std_deg = 0.0;
  /// Normalised estimation error squared of (roll, pitch, heading) with the reported 3 x 3
  /// covariance; NaN when that covariance is not positive definite.
  double attitude_nees = 0.0;
  estimator::AlignmentState state = estimator::AlignmentState::kWaiting;
  bool valid = false;
  /// Navigation (FilterAligner only): horizontal position error [m], its reported 1-sigma
  /// (largest horizontal axis) [m] and the true horizontal distance travelled [m].
  double position_error_m = 0.0;
  double position_std_m = 0.0;
  double distance_m = 0.0;
};

/// Wrapped difference a - b in degrees, in (-180, 180].
inline double wrap_deg(double d) {
  d = std::fmod(d, 360.0);
  if (d > 180.0) d -= 360.0;
  if (d <= -180.0) d += 360.0;
  return d;
}

/// Runs `aligner` (FilterAligner or StaticAligner) over the scenario; calls `every` after
/// each sample with the time and the aligner (for continuous checks), and records the
/// solution at each of `check_times_s`.
template <typename Aligner>
std::vector<Check> run(const Scenario& s, Aligner& aligner,
                       const std::vector<double>& check_times_s,
                       const std::function<void(double, const Aligner&,
                                                const hal::sim::TrajectoryModel&)>& every = {}) {
  hal::sim::IncrementGenerator gen(s.trajectory, s.lat_deg, s.height_m, s.rate_hz, s.errors);
  std::optional<hal::sim::DvlSimulator> dvl;
  std::optional<hal::sim::DvlSample> ping;
  if (s.dvl) {
    dvl.emplace(gen.model(), s.lat_deg, s.height_m, *s.dvl, s.errors.seed);
    ping = dvl->next();
  }
  std::optional<hal::sim::DepthSimulator> depth;
  std::optional<hal::sim::DepthSample> reading;
  if (s.depth) {
    depth.emplace(gen.model(), s.height_m, *s.depth, s.errors.seed);
    reading = depth->next();
  }
  double distance_m = 0.0;
  Eigen::Vector2d last_p = Eigen::Vector2d::Zero();
  Eigen::Vector3d start_p = Eigen::Vector3d::Zero();
  bool have_start = false;
  const auto n = static_cast<std::uint64_t>(std::llround(s.duration_s * s.rate_hz));
  const double dt = 1.0 / s.rate_hz;
  std::vector<Check> checks;
  std::size_t next = 0;
  for (std::uint64_t i = 0; i < n; ++i) {
    const hal::sim::ImuIncrement inc = gen.next();
    estimator::ImuMeasurement m;
    m.t_ns = static_cast<std::int64_t>(std::llround(inc.t_s * 1e9));
    for (int a = 0; a < 3; ++a) {
      double g = inc.dtheta_rad[a] / dt;
      double f = inc.dv_m_s[a] / dt;
      if (s.float32) {
        g = static_cast<double>(static_cast<float>(g));
        f = static_cast<double>(static_cast<float>(f));
      }
      m.gyro_rad_s[a] = g;
      m.accel_m_s2[a] = f;
    }
    aligner.add(m);
    if constexpr (std::is_same_v<Aligner, estimator::FilterAligner>) {
      while (ping && ping->t_s <= inc.t_s + 1e-9) {
        estimator::VelocityMeasurement v;
        v.t_ns = static_cast<std::int64_t>(std::llround(ping->t_s * 1e9));
        v.velocity_d_m_s = ping->velocity_d_m_s;
        v.sigma_m_s = Eigen::Vector3d::Constant(ping->sigma_m_s);
        v.valid = ping->valid;
        aligner.add_velocity(v);
        ping = dvl->next();
      }
      while (reading && reading->t_s <= inc.t_s + 1e-9) {
        aligner.add_depth({static_cast<std::int64_t>(std::llround(reading->t_s * 1e9)),
                           reading->depth_m, reading->sigma_m, true});
        reading = depth->next();
      }
      // The navigation start: where the fine filter began (the IMU point then).
      if (!have_start && aligner.navigation().valid) {
        have_start = true;
        const double t0 = static_cast<double>(aligner.navigation().t_ns) * 1e-9;
        start_p = gen.model().at(t0).position_n_m;
        last_p = start_p.head<2>();
      }
      if (have_start && i % 100 == 0) {
        const Eigen::Vector2d p = gen.model().at(inc.t_s).position_n_m.head<2>();
        distance_m += (p - last_p).norm();
        last_p = p;
      }
    }
    if (every) every(inc.t_s, aligner, gen.model());
    while (next < check_times_s.size() && inc.t_s + 1e-9 >= check_times_s[next]) {
      const auto& sol = aligner.solution();
      // The solution is that of the last closed block; compare with the truth at its time.
      const double t_sol = static_cast<double>(sol.t_ns) * 1e-9;
      const double truth = gen.model().at(t_sol).heading_deg;
      Check c;
      c.t_s = check_times_s[next];
      c.valid = sol.attitude_valid;
      c.state = sol.state;
      c.heading_error_deg = wrap_deg(sol.attitude.heading_rad / kDeg - truth);
      c.heading_std_deg = sol.uncertainty.heading_std_rad / kDeg;
      const auto truth_attitude = gen.model().at(t_sol);
      const Eigen::Vector3d e_rad(
          wrap_deg(sol.attitude.roll_rad / kDeg - truth_attitude.roll_deg) * kDeg,
          wrap_deg(sol.attitude.pitch_rad / kDeg - truth_attitude.pitch_deg) * kDeg,
          c.heading_error_deg * kDeg);
      const Eigen::LLT<Eigen::Matrix3d> llt(sol.uncertainty.covariance_rpy_rad2);
      c.attitude_nees = llt.info() == Eigen::Success ? e_rad.dot(llt.solve(e_rad))
                                                     : std::numeric_limits<double>::quiet_NaN();
      if constexpr (std::is_same_v<Aligner, estimator::FilterAligner>) {
        const estimator::NavigationSolution& nav = aligner.navigation();
        const Eigen::Vector3d truth_p =
            gen.model().at(static_cast<double>(nav.t_ns) * 1e-9).position_n_m - start_p;
        c.position_error_m = (nav.position_n_m - truth_p).head<2>().norm();
        c.position_std_m =
            std::sqrt(std::max(nav.position_cov_m2(0, 0), nav.position_cov_m2(1, 1)));
        c.distance_m = distance_m;
      }
      checks.push_back(c);
      ++next;
    }
  }
  return checks;
}

}  // namespace gyrocompass::moving_base
