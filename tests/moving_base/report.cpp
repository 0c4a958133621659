// Monte Carlo of the moving-base alignment scenarios (scripts/accuracy.sh): per scenario and
// check time, heading RMS over the seeds, the mean reported sigma, their ratio, the worst
// |error| / sigma, and the acceptance limit with its verdict; the static aligner (triad) on the
// same data where it applies. Prints a markdown table.
// Usage: gyrocompass_moving_base_report [seeds] [scenario ...]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

#include "navigation_campaigns.hpp"
#include "scenarios.hpp"

namespace mb = gyrocompass::moving_base;
namespace est = gyrocompass::estimator;

namespace {

struct Row {
  double sum_e2 = 0.0;
  double sum_s2 = 0.0;
  double worst_ratio = 0.0;
  double sum_nees = 0.0;
  int n_nees = 0;
  int n = 0;
  int aligned = 0;
  [[nodiscard]] double rms() const { return std::sqrt(sum_e2 / n); }
  [[nodiscard]] double sigma() const { return std::sqrt(sum_s2 / n); }
  void add(const mb::Check& c) {
    sum_e2 += c.heading_error_deg * c.heading_error_deg;
    sum_s2 += c.heading_std_deg * c.heading_std_deg;
    worst_ratio = std::max(worst_ratio, std::abs(c.heading_error_deg) / c.heading_std_deg);
    if (std::isfinite(c.attitude_nees)) {
      sum_nees += c.attitude_nees;
      ++n_nees;
    }
    ++n;
    aligned += est::is_aligned(c.state) ? 1 : 0;
  }
};

// An acceptance limit on the RMS [deg] and a band for sigma / RMS (0 = none).
struct Limit {
  double rms_deg = 0.0;
  const char* what = "";
  double ratio_lo = 0.0;
  double ratio_hi = 0.0;
};

// Two-sided 95 % band of the mean of n chi-square(3) values (Wilson-Hilferty for chi2(3n)).
std::pair<double, double> nees_band(int n) {
  const double k = 3.0 * n;
  auto quantile = [k](double z) {
    const double c = 2.0 / (9.0 * k);
    return k * std::pow(1.0 - c + z * std::sqrt(c), 3.0);
  };
  return {quantile(-1.96) / n, quantile(1.96) / n};
}

// The attitude NEES of the filter at each check time: its mean over the seeds should lie in
// the 95 % band of chi-square(3) means when the 3 x 3 covariance is honest.
void print_nees(const std::string& name, const std::vector<double>& times,
                const std::vector<Row>& rows) {
  std::string text;
  for (std::size_t i = 0; i < times.size(); ++i) {
    const Row& r = rows[i];
    if (r.n_nees == 0) continue;
    const auto [lo, hi] = nees_band(r.n_nees);
    char part[160];
    std::snprintf(part, sizeof part, "%s%.0f s: %.2f (band [%.2f, %.2f], %s)",
                  text.empty() ? "" : "; ", times[i], r.sum_nees / r.n_nees, lo, hi,
                  r.sum_nees / r.n_nees >= lo && r.sum_nees / r.n_nees <= hi ? "in" : "out");
    text += part;
  }
  if (!text.empty()) {
    std::printf(
        "|  |  |  |  |  |  |  |  |  | %s attitude NEES (3 dof, mean over seeds): %s |  |  |\n",
        name.c_str(), text.c_str());
  }
}

void print_row(const std::string& name, const char* method, double t_s, const Row& r,
               const Limit& limit) {
  if (r.n == 0) return;
  const double ratio = r.sigma() / r.rms();
  std::string verdict = "-";
  if (limit.rms_deg > 0.0) {
    const bool rms_ok = r.rms() <= limit.rms_deg;
    const bool ratio_ok =
        limit.ratio_hi <= 0.0 || (ratio >= limit.ratio_lo && ratio <= limit.ratio_hi);
    verdict = rms_ok && ratio_ok ? "pass" : (rms_ok ? "fail (sigma/RMS)" : "fail (RMS)");
  }
  char ratio_band[32] = "-";
  if (limit.ratio_hi > 0.0) {
    std::snprintf(ratio_band, sizeof ratio_band, "[%.1f, %.1f]", limit.ratio_lo, limit.ratio_hi);
  }
  char limit_text[32] = "-";
  if (limit.rms_deg > 0.0) std::snprintf(limit_text, sizeof limit_text, "<= %.3f", limit.rms_deg);
  std::printf("| %s | %s | %.0f | %d | %.3f | %.3f | %.2f | %.2f | %d | %s | %s | %s |\n",
              name.c_str(), method, t_s, r.n, r.rms(), r.sigma(), ratio, r.worst_ratio, r.aligned,
              limit_text, ratio_band, verdict.c_str());
  if (limit.what[0] != '\0') std::printf("|  |  |  |  |  |  |  |  |  | (%s) |  |  |\n", limit.what);
  std::fflush(stdout);
}

template <typename Make, typename LimitOf>
void campaign(const std::string& name, int seeds, const std::vector<double>& times, Make make,
              LimitOf limit_of, bool with_triad) {
  std::vector<Row> filter_rows(times.size());
  std::vector<Row> triad_rows(times.size());
  int bias_within_3sigma = 0;
  int bias_checked = 0;
  double bias_sigma_max = 0.0;
  for (int seed = 1; seed <= seeds; ++seed) {
    const mb::Scenario s = make(static_cast<std::uint64_t>(seed));
    const est::EarthModel earth(s.lat_deg, s.height_m);
    est::FilterAligner filter(s.filter, earth);
    const auto checks = mb::run(s, filter, times);
    for (std::size_t i = 0; i < checks.size(); ++i) filter_rows[i].add(checks[i]);
    if (!s.trajectory.maneuvers.empty()) {
      for (int axis = 0; axis < 2; ++axis) {
        const auto a = static_cast<std::size_t>(axis);
        const double b = filter.status().gyro_bias_rad_s[axis] / mb::kRadPerDegH;
        const double sd = filter.status().gyro_bias_std_rad_s[axis] / mb::kRadPerDegH;
        bias_within_3sigma += std::abs(b - s.errors.gyro_bias_deg_h[a]) <= 3.0 * sd ? 1 : 0;
        bias_sigma_max = std::max(bias_sigma_max, sd);
        ++bias_checked;
      }
    }
    if (with_triad) {
      est::AlignerConfig ac;
      est::StaticAligner triad(ac, earth);
      const auto tchecks = mb::run(s, triad, times);
      for (std::size_t i = 0; i < tchecks.size(); ++i) {
        if (tchecks[i].valid) triad_rows[i].add(tchecks[i]);
      }
    }
  }
  for (std::size_t i = 0; i < times.size(); ++i) {
    const Limit limit = limit_of(times[i], filter_rows[i]);
    print_row(name, "filter", times[i], filter_rows[i], limit);
    if (with_triad) print_row(name, "triad", times[i], triad_rows[i], Limit{});
  }
  print_nees(name, times, filter_rows);
  if (bias_checked > 0) {
    std::printf(
        "|  |  |  |  |  |  |  |  |  | horizontal gyro bias: %d of %d within 3 sigma of "
        "the truth, largest sigma %.3f deg/h (limit 0.1) |  |  |\n",
        bias_within_3sigma, bias_checked, bias_sigma_max);
  }
}

// The tilt change: every solution of every seed; the share beyond 3 sigma (Gaussian: 0.27 %)
// and the worst |error| / sigma. The verdict allows 1 % and a worst of 4 (with thousands of
// correlated solutions, a worst just above 3 is what an honest sigma gives).
void tilt_campaign(int seeds) {
  double worst = 0.0;
  long beyond = 0;
  long total = 0;
  for (int seed = 1; seed <= seeds; ++seed) {
    const mb::Scenario s = mb::tilt_change(static_cast<std::uint64_t>(seed));
    est::FilterAligner filter(s.filter, est::EarthModel(s.lat_deg, s.height_m));
    std::int64_t last_t_ns = -1;
    mb::run<est::FilterAligner>(
        s, filter, {}, [&](double, const est::FilterAligner& f, const auto& model) {
          const auto& sol = f.solution();
          if (!sol.attitude_valid || sol.t_ns == last_t_ns) return;
          last_t_ns = sol.t_ns;
          const double truth = model.at(static_cast<double>(sol.t_ns) * 1e-9).heading_deg;
          const double e = mb::wrap_deg(sol.attitude.heading_rad / mb::kDeg - truth);
          const double ratio = std::abs(e) / (sol.uncertainty.heading_std_rad / mb::kDeg);
          worst = std::max(worst, ratio);
          beyond += ratio > 3.0 ? 1 : 0;
          ++total;
        });
  }
  const double share = 100.0 * static_cast<double>(beyond) / static_cast<double>(total);
  std::printf(
      "| tilt 30 deg at 15 s | filter | every 0.1 s | %d |  |  |  | %.2f |  | "
      "%.2f %% of %ld solutions beyond 3 sigma (limit 1 %%, worst 4) | - | %s |\n",
      seeds, worst, share, total, share <= 1.0 && worst <= 4.0 ? "pass" : "fail");
}

// Navigation without aiding: every solution after the 300 s still start, over 10 min of turns
// with sway. Limits (issue 12): a heading in every one, RMS <= 0.4 deg, max <= 0.6 deg, >= 95 %
// within 3 sigma.
void maneuvers_campaign(int seeds) {
  double sum_e2 = 0.0;
  double worst_deg = 0.0;
  double worst_growth_deg = 0.0;  // max over seeds of |e(t)| - |e(300 s)|
  long within = 0;
  long total = 0;
  long without_heading = 0;
  long navigating = 0;
  for (int seed = 1; seed <= seeds; ++seed) {
    const mb::Scenario s = mb::maneuvers(static_cast<std::uint64_t>(seed));
    est::FilterAligner filter(s.filter, est::EarthModel(s.lat_deg, s.height_m));
    std::int64_t last_t_ns = -1;
    double first_abs_deg = -1.0;  // |error| of the first solution after the still start
    mb::run<est::FilterAligner>(
        s, filter, {}, [&](double t_s, const est::FilterAligner& f, const auto& model) {
          const auto& sol = f.solution();
          if (t_s < 300.0 || sol.t_ns == last_t_ns) return;
          last_t_ns = sol.t_ns;
          if (!sol.attitude_valid || !est::is_aligned(sol.state)) ++without_heading;
          navigating += sol.state == est::AlignmentState::kNavigating ? 1 : 0;
          const double truth = model.at(static_cast<double>(sol.t_ns) * 1e-9).heading_deg;
          const double e = mb::wrap_deg(sol.attitude.heading_rad / mb::kDeg - truth);
          sum_e2 += e * e;
          worst_deg = std::max(worst_deg, std::abs(e));
          if (first_abs_deg < 0.0) first_abs_deg = std::abs(e);
          worst_growth_deg = std::max(worst_growth_deg, std::abs(e) - first_abs_deg);
          within += std::abs(e) <= 3.0 * sol.uncertainty.heading_std_rad / mb::kDeg ? 1 : 0;
          ++total;
        });
  }
  const double rms = std::sqrt(sum_e2 / static_cast<double>(total));
  const double share = 100.0 * static_cast<double>(within) / static_cast<double>(total);
  const bool ok = without_heading == 0 && rms <= 0.4 && worst_deg <= 0.6 && share >= 95.0;
  std::printf(
      "| maneuvers 300 s still + 600 s turns, unaided | filter | every 0.1 s | %d | %.3f |  |  |  "
      "|  | RMS <= 0.4, max %.3f (<= 0.6; of which at most %.3f grew while moving, the rest is "
      "the 300 s still alignment), %.1f %% within 3 sigma (>= 95 %%), %ld of %ld "
      "without heading (0), %.0f %% NAVIGATING | - | %s |\n",
      seeds, rms, worst_deg, worst_growth_deg, share, without_heading, total,
      100.0 * static_cast<double>(navigating) / static_cast<double>(total), ok ? "pass" : "fail");
}

bool wanted(const std::vector<std::string>& names, const std::string& name) {
  return names.empty() || std::find(names.begin(), names.end(), name) != names.end();
}

// The sway limits of the issue: RMS <= 1.2 x the filter's own bound (its mean sigma) and
// <= 2.5 / 1.5 / 1.2 x the still floor at 30 / 120 / 300 s; sigma / RMS in [0.7, 1.3].
Limit sway_limit(double t_s, const Row& r) {
  const double k = t_s < 60.0 ? 2.5 : (t_s < 200.0 ? 1.5 : 1.2);
  const double floor_limit = k * mb::floor_deg(t_s);
  const double bound_limit = 1.2 * r.sigma();
  Limit l;
  l.rms_deg = std::min(floor_limit, bound_limit);
  l.what = floor_limit < bound_limit ? "the floor multiple binds" : "1.2 x the filter bound";
  l.ratio_lo = 0.7;
  l.ratio_hi = 1.3;
  return l;
}

}  // namespace

int main(int argc, char** argv) {
  const int seeds = argc > 1 ? std::atoi(argv[1]) : 50;
  std::vector<std::string> names;
  for (int i = 2; i < argc; ++i) names.emplace_back(argv[i]);
  std::printf(
      "| scenario | method | t [s] | seeds | RMS [deg] | sigma [deg] | sigma/RMS | "
      "max abs(e)/sigma | aligned | limit [deg] | sigma/RMS band | verdict |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  auto no_limit = [](double, const Row&) { return Limit{}; };
  if (wanted(names, "still")) {
    // 30 s on four times the seeds: the RMS of 50 errors alone scatters by 10 %.
    campaign(
        "still", 4 * seeds, {30.0}, [](std::uint64_t seed) { return mb::still(seed, 30.0); },
        [](double, const Row&) {
          return Limit{1.1 * mb::floor_deg(30.0), "", 0.8, 1.2};
        },
        true);
    campaign(
        "still", seeds, {120.0, 300.0}, [](std::uint64_t seed) { return mb::still(seed, 300.0); },
        no_limit, true);
  }
  if (wanted(names, "vibration")) {
    campaign(
        "still + engine vibration", seeds, {30.0, 120.0},
        [](std::uint64_t seed) { return mb::vibration(seed, 120.0); }, no_limit, true);
  }
  if (wanted(names, "noise-mismatch")) {
    // Informative (issue 14): the data's noise 2 x / 0.5 x what the filter is told.
    for (const double factor : {2.0, 0.5}) {
      char name[64];
      std::snprintf(name, sizeof name, "still, data noise %.1f x the configured", factor);
      campaign(
          name, seeds, {30.0, 120.0, 300.0},
          [factor](std::uint64_t seed) { return mb::noise_mismatch(seed, 300.0, factor); },
          no_limit, true);
    }
    campaign(
        "still, coloured noise not modelled", seeds, {30.0, 120.0, 300.0},
        [](std::uint64_t seed) { return mb::coloured_noise(seed, 300.0); }, no_limit, true);
  }
  if (wanted(names, "sway")) {
    campaign(
        "sway", seeds, {30.0, 120.0, 300.0},
        [](std::uint64_t seed) { return mb::sway(seed, 300.0); }, sway_limit, true);
  }
  if (wanted(names, "sway-100Hz-quantised")) {
    campaign(
        "sway-100Hz-quantised", seeds, {30.0, 120.0, 300.0},
        [](std::uint64_t seed) { return mb::sway_100hz_quantised(seed, 300.0); }, sway_limit,
        false);
  }
  if (wanted(names, "one-position")) {
    campaign(
        "one-position, 1 deg/h", seeds, {300.0},
        [](std::uint64_t seed) { return mb::one_position_uncalibrated(seed); }, no_limit, true);
  }
  if (wanted(names, "two-position")) {
    campaign(
        "two-position", seeds, {150.0, 320.0},
        [](std::uint64_t seed) { return mb::two_position(seed); },
        [](double t, const Row&) {
          return t > 300.0 ? Limit{1.3 * mb::floor_deg(300.0), "1.3 x floor(300 s)", 0.0, 0.0}
                           : Limit{};
        },
        false);
  }
  if (wanted(names, "four-position")) {
    campaign(
        "four-position", seeds, {150.0, 660.0},
        [](std::uint64_t seed) { return mb::four_position(seed); },
        [](double t, const Row&) {
          return t > 600.0 ? Limit{1.3 * mb::floor_deg(600.0), "1.3 x floor(600 s still)", 0.0, 0.0}
                           : Limit{};
        },
        false);
  }
  if (wanted(names, "maytag")) {
    campaign(
        "maytag", seeds, {60.0, 540.0}, [](std::uint64_t seed) { return mb::maytag(seed); },
        [](double t, const Row&) {
          return t > 500.0 ? Limit{1.3 * mb::floor_deg(420.0), "1.3 x floor(420 s still)", 0.0, 0.0}
                           : Limit{};
        },
        false);
  }
  if (wanted(names, "tilt")) tilt_campaign(seeds);
  if (wanted(names, "maneuvers")) maneuvers_campaign(seeds);
  if (wanted(names, "drift")) {
    // An hour of 1 kHz data per seed: 30 seeds (the minimum) unless fewer are asked.
    const mb::DriftFigures f = mb::drift_campaign(std::min(seeds, 30), true);
    const bool ok = f.max_drift_deg <= 0.1 && f.beyond_3sigma == 0;
    std::printf(
        "| 1 h unaided: turns at 1 m/s without DVL after 300 s still, bias 0.05 deg/h | filter | "
        "every minute, 300-3840 s | %d | - |  |  | %.2f |  | heading drift beyond the error at "
        "300 s: max abs(e(t) - e(300 s)) %.3f (<= 0.1), e(3840 s) - e(300 s) RMS %.3f; %ld of %ld "
        "minute checks beyond 3 sigma (0), in %d seed(s) that were already %.2f sigma off at "
        "300 s | - | %s |\n",
        f.seeds, f.max_ratio, f.max_drift_deg, f.rms_drift_1h_deg, f.beyond_3sigma, f.checks,
        f.seeds_beyond_3sigma, f.worst_start_ratio_of_those, ok ? "pass" : "fail");
  }
  if (wanted(names, "hover")) {
    // Informative (no acceptance limit of its own): 15 seeds keep the hour-long runs in budget.
    const mb::DriftFigures f = mb::drift_campaign(std::min(seeds, 15), false);
    std::printf(
        "| 1 h of turns on the spot after 300 s still (position hold), bias 0.05 deg/h | filter | "
        "every minute | %d | - |  |  | %.2f |  | north finding goes on in the turns: abs(error) "
        "beyond its size at 300 s max %.3f, e(1 h) - e(300 s) RMS %.3f; %ld of %ld minute "
        "checks beyond 3 sigma | - | - |\n",
        f.seeds, f.max_ratio, f.max_excess_deg, f.rms_drift_1h_deg, f.beyond_3sigma, f.checks);
  }
  if (wanted(names, "survey")) {
    const mb::SurveyFigures f =
        mb::survey_campaign(seeds, 120.0, std::getenv("VERBOSE") != nullptr);
    const bool ok = f.rms_15min_deg <= 0.25 && f.rms_after_15min_deg <= 0.25 &&
                    f.rms_1h_deg <= 0.17 && f.worst_position_share <= 0.005;
    std::printf(
        "| DVL survey: 120 s still, 6 x 10 min legs at 1 m/s, 180 deg turns, 1 deg/h bias | "
        "filter | 15 min / 1 h | %d | %.3f / %.3f |  |  |  |  | RMS <= 0.25 at 15 min (%.3f over "
        "15-60 min), <= 0.17 at 1 h; position %.3f %% of distance (<= 0.5 %%), max %.1f sigma; "
        "%.1f %% within 3 sigma; %llu of %llu pings rejected | - | %s |\n",
        f.seeds, f.rms_15min_deg, f.rms_1h_deg, f.rms_after_15min_deg,
        100.0 * f.worst_position_share, f.worst_position_sigma_ratio, 100.0 * f.within_3sigma_share,
        static_cast<unsigned long long>(f.outliers_rejected),
        static_cast<unsigned long long>(f.outliers_rejected + f.pings_used), ok ? "pass" : "fail");
  }
  return 0;
}
