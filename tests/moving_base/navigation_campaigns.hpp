#pragma once
// Navigation campaigns of the Monte Carlo report (issue 12): the DVL-aided survey, the hour of
// unaided navigation and coning. Each prints one markdown row per figure with its limit.

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "scenarios.hpp"

namespace gyrocompass::moving_base {

struct SurveyFigures {
  double rms_15min_deg = 0.0;               ///< over seeds, at 15 min into the survey
  double rms_after_15min_deg = 0.0;         ///< over seeds and every 10 s from 15 min to the end
  double rms_1h_deg = 0.0;                  ///< over seeds, at 1 h into the survey
  double worst_position_share = 0.0;        ///< max over seeds of |position error| / distance, end
  double worst_position_sigma_ratio = 0.0;  ///< max |position error| / reported sigma, end
  double within_3sigma_share = 0.0;  ///< heading errors within 3 sigma, every 10 s after 15 min
  std::uint64_t outliers_rejected = 0;
  std::uint64_t pings_used = 0;
  int seeds = 0;
};

inline SurveyFigures survey_campaign(int seeds, double still_s = 120.0, bool verbose = false) {
  SurveyFigures f;
  double sum15 = 0.0;
  double sum1h = 0.0;
  double sum_after = 0.0;
  long n_after = 0;
  long within = 0;
  for (int seed = 1; seed <= seeds; ++seed) {
    const Scenario s = survey(static_cast<std::uint64_t>(seed), still_s);
    estimator::FilterAligner filter(s.filter, estimator::EarthModel(s.lat_deg, s.height_m));
    std::vector<double> times;
    for (double t = still_s + 900.0; t <= s.duration_s; t += 10.0) times.push_back(t);
    const auto checks = run(s, filter, times);
    for (const Check& c : checks) {
      sum_after += c.heading_error_deg * c.heading_error_deg;
      within += std::abs(c.heading_error_deg) <= 3.0 * c.heading_std_deg ? 1 : 0;
      ++n_after;
    }
    const Check& at15 = checks.front();
    const Check& at1h = checks[static_cast<std::size_t>((3600.0 - 900.0) / 10.0)];
    const Check& end = checks.back();
    sum15 += at15.heading_error_deg * at15.heading_error_deg;
    sum1h += at1h.heading_error_deg * at1h.heading_error_deg;
    f.worst_position_share =
        std::max(f.worst_position_share, end.position_error_m / std::max(end.distance_m, 1.0));
    f.worst_position_sigma_ratio = std::max(
        f.worst_position_sigma_ratio, end.position_error_m / std::max(end.position_std_m, 1e-9));
    f.outliers_rejected += filter.navigation().velocity.rejected;
    f.pings_used += filter.navigation().velocity.used;
    if (verbose) {
      std::fprintf(stderr,
                   "seed %d: 15 min %.3f (sigma %.3f), 1 h %.3f (sigma %.3f), end position %.2f m "
                   "of %.0f m (sigma %.2f), pings used %llu rejected %llu stale %llu\n",
                   seed, at15.heading_error_deg, at15.heading_std_deg, at1h.heading_error_deg,
                   at1h.heading_std_deg, end.position_error_m, end.distance_m, end.position_std_m,
                   static_cast<unsigned long long>(filter.navigation().velocity.used),
                   static_cast<unsigned long long>(filter.navigation().velocity.rejected),
                   static_cast<unsigned long long>(filter.navigation().velocity.stale));
    }
    ++f.seeds;
  }
  f.rms_15min_deg = std::sqrt(sum15 / f.seeds);
  f.rms_1h_deg = std::sqrt(sum1h / f.seeds);
  f.rms_after_15min_deg = std::sqrt(sum_after / static_cast<double>(n_after));
  f.within_3sigma_share = static_cast<double>(within) / static_cast<double>(n_after);
  return f;
}

struct DriftFigures {
  double rms_drift_1h_deg = 0.0;  ///< heading error at 1 h minus that at the end of alignment
  /// Largest growth of |heading error| beyond its size at the end of alignment, over seeds and
  /// minutes: max |e(t)| - |e(300 s)| (the turns keep north finding going, so the error often
  /// shrinks; this is what the vehicle would see as drift).
  double max_excess_deg = 0.0;
  double max_drift_deg = 0.0;  ///< max over seeds and minutes of |e(t) - e(300 s)|
  double max_ratio = 0.0;      ///< max over seeds and minutes of |error| / sigma
  long beyond_3sigma = 0;      ///< minute checks with |error| > 3 sigma
  /// Seeds with a check beyond 3 sigma, and the most any of them was at 300 s [sigma].
  int seeds_beyond_3sigma = 0;
  double worst_start_ratio_of_those = 0.0;
  long checks = 0;
  int seeds = 0;
};

/// An hour of maneuvers (the maneuvers scenario, turns every minute with roll sway and surge)
/// after a 300 s still alignment, no DVL, gyro bias drawn from a 0.05 deg/h prior. `travelling`:
/// the vehicle also runs at 1 m/s (from 305 s), so nothing but the IMU knows where it is: free
/// inertial, the "unaided". Otherwise it turns on its place, held there by the filter
/// (the position hold keeps north finding going, so the error is re-estimated, not drifting).
/// The checks run every minute from 300 s to 3840 s: in the last minute the turns have
/// stopped and the travelling vehicle's straight run looks still to the IMU, so it aligns again
/// (the tilt it measures then tells the heading error the hour built up), which is not drift.
inline DriftFigures drift_campaign(int seeds, bool travelling) {
  DriftFigures f;
  double sum = 0.0;
  for (int seed = 1; seed <= seeds; ++seed) {
    // The surge oscillation is left out here: its hundreds of speed changes make an hour of
    // simulation several times slower (the 10 min maneuvers campaign has it).
    Scenario s = maneuvers(static_cast<std::uint64_t>(seed), 300.0, 3600.0, 0.05, false);
    if (travelling) s.trajectory.speed_changes.push_back({305.0, 20.0, 1.0});
    estimator::FilterAligner filter(s.filter, estimator::EarthModel(s.lat_deg, s.height_m));
    std::vector<double> times;
    for (double t = 300.0; t <= 3840.0 + 1e-9; t += 60.0) times.push_back(t);
    const auto checks = run(s, filter, times);
    bool beyond = false;
    for (const Check& c : checks) {
      const double ratio = std::abs(c.heading_error_deg) / c.heading_std_deg;
      f.max_ratio = std::max(f.max_ratio, ratio);
      f.beyond_3sigma += ratio > 3.0 ? 1 : 0;
      beyond = beyond || ratio > 3.0;
      ++f.checks;
    }
    if (beyond) {
      ++f.seeds_beyond_3sigma;
      f.worst_start_ratio_of_those =
          std::max(f.worst_start_ratio_of_those,
                   std::abs(checks.front().heading_error_deg) / checks.front().heading_std_deg);
    }
    const double drift = checks.back().heading_error_deg - checks.front().heading_error_deg;
    sum += drift * drift;
    for (const Check& c : checks) {
      f.max_excess_deg = std::max(f.max_excess_deg, std::abs(c.heading_error_deg) -
                                                        std::abs(checks.front().heading_error_deg));
      f.max_drift_deg = std::max(f.max_drift_deg,
                                 std::abs(c.heading_error_deg - checks.front().heading_error_deg));
    }
    ++f.seeds;
  }
  f.rms_drift_1h_deg = std::sqrt(sum / f.seeds);
  return f;
}

}  // namespace gyrocompass::moving_base
