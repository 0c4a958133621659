// Monte Carlo of the moving-base alignment scenarios (scripts/accuracy.sh --moving-base):
// per scenario and check time, heading RMS over the seeds, the mean reported sigma, their
// ratio, the worst |error| / sigma, and the same for the static aligner (triad) where it
// applies. Usage: gyrocompass_moving_base_report [seeds] [scenario ...]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "scenarios.hpp"

namespace mb = gyrocompass::moving_base;
namespace est = gyrocompass::estimator;

namespace {

struct Row {
  double sum_e2 = 0.0;
  double sum_s2 = 0.0;
  double worst_ratio = 0.0;
  int n = 0;
  int aligned = 0;
};

void print_rows(const char* method, const std::string& name, const std::vector<double>& times,
                const std::vector<Row>& rows) {
  for (std::size_t i = 0; i < times.size(); ++i) {
    const Row& r = rows[i];
    if (r.n == 0) continue;
    const double rms = std::sqrt(r.sum_e2 / r.n);
    const double sigma = std::sqrt(r.sum_s2 / r.n);
    std::printf(
        "%-22s %-6s t=%6.0f s  n=%3d  RMS %7.3f deg  sigma %7.3f deg  sigma/RMS %5.2f"
        "  max|e|/sigma %5.2f  aligned %3d\n",
        name.c_str(), method, times[i], r.n, rms, sigma, sigma / rms, r.worst_ratio, r.aligned);
  }
}

template <typename Make>
void campaign(const std::string& name, int seeds, const std::vector<double>& times, Make make,
              bool with_triad) {
  std::vector<Row> filter_rows(times.size());
  std::vector<Row> triad_rows(times.size());
  for (int seed = 1; seed <= seeds; ++seed) {
    mb::Scenario s = make(static_cast<std::uint64_t>(seed));
    if (std::getenv("KNOWN")) {
      s.filter.lever_arm_b_m = s.trajectory.lever_arm_b_m;
      s.filter.lever_arm_prior_m = 1e-4;
    }
    if (std::getenv("LPRIOR")) s.filter.lever_arm_prior_m = std::atof(std::getenv("LPRIOR"));
    if (std::getenv("POSINT")) s.filter.position_interval_s = std::atof(std::getenv("POSINT"));
    const est::EarthModel earth(s.lat_deg, s.height_m);
    est::FilterAligner filter(s.filter, earth);
    const auto checks = mb::run(s, filter, times);
    for (std::size_t i = 0; i < checks.size(); ++i) {
      Row& r = filter_rows[i];
      const auto& c = checks[i];
      r.sum_e2 += c.heading_error_deg * c.heading_error_deg;
      r.sum_s2 += c.heading_std_deg * c.heading_std_deg;
      r.worst_ratio = std::max(r.worst_ratio, std::abs(c.heading_error_deg) / c.heading_std_deg);
      ++r.n;
      r.aligned += c.state == est::AlignmentState::kAligned ? 1 : 0;
    }
    if (with_triad) {
      est::AlignerConfig ac;
      ac.window_s = 30.0;
      est::StaticAligner triad(ac, earth);
      const auto tchecks = mb::run(s, triad, times);
      for (std::size_t i = 0; i < tchecks.size(); ++i) {
        Row& r = triad_rows[i];
        const auto& c = tchecks[i];
        if (!c.valid) continue;
        r.sum_e2 += c.heading_error_deg * c.heading_error_deg;
        r.sum_s2 += c.heading_std_deg * c.heading_std_deg;
        r.worst_ratio = std::max(r.worst_ratio, std::abs(c.heading_error_deg) / c.heading_std_deg);
        ++r.n;
        r.aligned += c.state == est::AlignmentState::kAligned ? 1 : 0;
      }
    }
    std::fflush(stdout);
  }
  print_rows("filter", name, times, filter_rows);
  if (with_triad) print_rows("triad", name, times, triad_rows);
}

bool wanted(const std::vector<std::string>& names, const std::string& name) {
  return names.empty() || std::find(names.begin(), names.end(), name) != names.end();
}

}  // namespace

int main(int argc, char** argv) {
  const int seeds = argc > 1 ? std::atoi(argv[1]) : 50;
  std::vector<std::string> names;
  for (int i = 2; i < argc; ++i) names.emplace_back(argv[i]);
  if (wanted(names, "still"))
    campaign(
        "still", seeds, {30.0, 120.0, 300.0},
        [](std::uint64_t seed) { return mb::still(seed, 300.0); }, true);
  if (wanted(names, "sway"))
    campaign(
        "sway", seeds, {30.0, 120.0, 300.0},
        [](std::uint64_t seed) { return mb::sway(seed, 300.0); }, true);
  if (wanted(names, "sway-100Hz-quantised"))
    campaign(
        "sway-100Hz-quantised", seeds, {30.0, 120.0, 300.0},
        [](std::uint64_t seed) { return mb::sway_100hz_quantised(seed, 300.0); }, false);
  if (wanted(names, "one-position"))
    campaign(
        "one-position-1deg/h", seeds, {300.0},
        [](std::uint64_t seed) { return mb::one_position_uncalibrated(seed); }, true);
  if (wanted(names, "two-position"))
    campaign(
        "two-position", seeds, {150.0, 320.0},
        [](std::uint64_t seed) { return mb::two_position(seed); }, false);
  if (wanted(names, "four-position"))
    campaign(
        "four-position", seeds, {150.0, 660.0},
        [](std::uint64_t seed) { return mb::four_position(seed); }, false);
  if (wanted(names, "maytag"))
    campaign(
        "maytag", seeds, {60.0, 540.0}, [](std::uint64_t seed) { return mb::maytag(seed); }, false);
  return 0;
}
