#include "gyrocompass/tools/allan_run.hpp"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <stdexcept>

#include "gyrocompass/common/atomic_file.hpp"
#include "gyrocompass/common/text.hpp"
#include "gyrocompass/common/units.hpp"
#include "gyrocompass/estimator/noise_model.hpp"
#include "gyrocompass/tools/sample_loop.hpp"

extern char** environ;

namespace gyrocompass::tools {
namespace {

constexpr double kDegHPerRadS = common::kDegPerRad * 3600.0;
constexpr double kMgPerM_S2 = 1.0 / (1e-3 * common::kStandardGravity_m_s2);
constexpr std::uint64_t kMinSamples = 100;
constexpr char kAxis[3] = {'x', 'y', 'z'};

using common::format;

double arw_deg_sqrt_h(double rad_sqrt_s) {
  return rad_sqrt_s / estimator::NoiseModel::from_datasheet(1.0, 1.0).gyro_arw_rad_sqrt_s;
}
double noise_mg_sqrt_hz(double m_s_sqrt_s) {
  return m_s_sqrt_s / estimator::NoiseModel::from_datasheet(1.0, 1.0).accel_vrw_m_s_sqrt_s;
}

std::string shortest(double x) { return format("%.4g", x); }

}  // namespace

AllanRun run_allan(hal::ImuSource& source, const AllanRunOptions& options) {
  AllanRun run;
  run.source_description = source.describe();
  const double nominal_period_s = 1.0 / source.nominal_rate_hz();
  estimator::AllanAccumulator allan(nominal_period_s, 6, options.allan);
  std::array<double, 6> values{};
  const ReadSummary summary = read_all(
      source,
      [&](const hal::ImuSample& s) {
        if (!s.all_valid()) return;
        for (std::size_t i = 0; i < 3; ++i) {
          values[i] = s.gyro_rad_s[i];
          values[3 + i] = s.accel_m_s2[i];
        }
        allan.add(values);
      },
      options.stop, options.max_samples);
  if (allan.samples() < kMinSamples) {
    throw std::runtime_error(
        format("%s: %llu valid samples, too few for an Allan deviation "
               "(need %llu; hours give the bias instability)",
               run.source_description.c_str(), static_cast<unsigned long long>(allan.samples()),
               static_cast<unsigned long long>(kMinSamples)));
  }
  run.samples = summary.samples;
  run.rate_hz = summary.rate_hz;
  run.duration_s = static_cast<double>(summary.samples) / summary.rate_hz;
  run.stopped = summary.stopped;
  run.memory_bytes = allan.memory_bytes();
  run.curve = allan.curve();
  // The accumulator ran on the nominal period; the cluster times follow the measured one.
  const double scale = (1.0 / summary.rate_hz) / nominal_period_s;
  for (auto& p : run.curve) p.tau_s *= scale;
  for (std::size_t c = 0; c < 6; ++c) run.noise[c] = estimator::read_channel_noise(run.curve, c);
  for (std::size_t i = 0; i < 3; ++i) {
    run.gyro_arw_deg_sqrt_h =
        std::max(run.gyro_arw_deg_sqrt_h, arw_deg_sqrt_h(run.noise[i].white_density));
    run.accel_noise_mg_sqrt_hz =
        std::max(run.accel_noise_mg_sqrt_hz, noise_mg_sqrt_hz(run.noise[3 + i].white_density));
  }
  return run;
}

std::string allan_text(const AllanRun& run) {
  std::string out = "source: " + run.source_description + "\n";
  out += format("samples: %llu, %.1f s at %.3f Hz; accumulator memory %.1f KiB\n",
                static_cast<unsigned long long>(run.samples), run.duration_s, run.rate_hz,
                static_cast<double>(run.memory_bytes) / 1024.0);
  out +=
      "      tau_s   gyro_x_deg_h   gyro_y_deg_h   gyro_z_deg_h   accel_x_mg   accel_y_mg   "
      "accel_z_mg  clusters\n";
  for (const auto& p : run.curve) {
    out +=
        format("  %9.4g  %13.5g  %13.5g  %13.5g  %11.5g  %11.5g  %11.5g  %8.0f\n", p.tau_s,
               p.adev[0] * kDegHPerRadS, p.adev[1] * kDegHPerRadS, p.adev[2] * kDegHPerRadS,
               p.adev[3] * kMgPerM_S2, p.adev[4] * kMgPerM_S2, p.adev[5] * kMgPerM_S2, p.clusters);
  }
  for (std::size_t i = 0; i < 3; ++i) {
    const auto& g = run.noise[i];
    out += format("gyro %c:  ARW %.4g deg/sqrt(h) (%zu points)", kAxis[i],
                  arw_deg_sqrt_h(g.white_density), g.white_points);
    out += format(", bias instability %s%.3g deg/h at %.4g s", g.bias_instability_found ? "" : "< ",
                  g.bias_instability * kDegHPerRadS, g.bias_instability_tau_s);
    if (g.random_walk > 0.0) {
      out += format(", rate random walk %.3g deg/h/sqrt(h)", g.random_walk * kDegHPerRadS * 60.0);
    }
    out += "\n";
  }
  for (std::size_t i = 0; i < 3; ++i) {
    const auto& a = run.noise[3 + i];
    out += format("accel %c: noise %.4g mg/sqrt(Hz) (%zu points)", kAxis[i],
                  noise_mg_sqrt_hz(a.white_density), a.white_points);
    out += format(", bias instability %s%.3g mg at %.4g s", a.bias_instability_found ? "" : "< ",
                  a.bias_instability * kMgPerM_S2, a.bias_instability_tau_s);
    out += "\n";
  }
  const bool any_floor = std::any_of(run.noise.begin(), run.noise.end(),
                                     [](const auto& n) { return !n.bias_instability_found; });
  if (any_floor) {
    out +=
        "('<': the curve still falls at its end; the record is too short to show the bias "
        "instability floor, the value is an upper bound)\n";
  }
  out += "# measured noise in the configuration's keys (largest axis):\nnoise:\n";
  out += "  gyro_arw_deg_sqrt_h: " + shortest(run.gyro_arw_deg_sqrt_h) + "\n";
  out += "  accel_noise_mg_sqrt_hz: " + shortest(run.accel_noise_mg_sqrt_hz) + "\n";
  return out;
}

nlohmann::json allan_json(const AllanRun& run) {
  nlohmann::json j;
  j["source"] = run.source_description;
  j["samples"] = run.samples;
  j["rate_hz"] = run.rate_hz;
  j["duration_s"] = run.duration_s;
  j["memory_bytes"] = run.memory_bytes;
  nlohmann::json curve = nlohmann::json::array();
  for (const auto& p : run.curve) {
    curve.push_back({{"tau_s", p.tau_s},
                     {"gyro_adev_rad_s", {p.adev[0], p.adev[1], p.adev[2]}},
                     {"accel_adev_m_s2", {p.adev[3], p.adev[4], p.adev[5]}},
                     {"clusters", p.clusters}});
  }
  j["curve"] = curve;
  nlohmann::json gyro = nlohmann::json::array();
  nlohmann::json accel = nlohmann::json::array();
  for (std::size_t i = 0; i < 3; ++i) {
    const auto& g = run.noise[i];
    gyro.push_back({{"arw_rad_sqrt_s", g.white_density},
                    {"arw_deg_sqrt_h", arw_deg_sqrt_h(g.white_density)},
                    {"bias_instability_rad_s", g.bias_instability},
                    {"bias_instability_tau_s", g.bias_instability_tau_s},
                    {"bias_instability_found", g.bias_instability_found},
                    {"rate_random_walk_rad_s_sqrt_s", g.random_walk}});
    const auto& a = run.noise[3 + i];
    accel.push_back({{"vrw_m_s_sqrt_s", a.white_density},
                     {"noise_mg_sqrt_hz", noise_mg_sqrt_hz(a.white_density)},
                     {"bias_instability_m_s2", a.bias_instability},
                     {"bias_instability_tau_s", a.bias_instability_tau_s},
                     {"bias_instability_found", a.bias_instability_found},
                     {"random_walk_m_s2_sqrt_s", a.random_walk}});
  }
  j["gyro"] = gyro;
  j["accel"] = accel;
  j["config"] = {{"noise.gyro_arw_deg_sqrt_h", run.gyro_arw_deg_sqrt_h},
                 {"noise.accel_noise_mg_sqrt_hz", run.accel_noise_mg_sqrt_hz}};
  return j;
}

std::string allan_tsv(const AllanRun& run) {
  std::string out =
      "# tau_s\tgyro_x_deg_h\tgyro_y_deg_h\tgyro_z_deg_h\taccel_x_mg\taccel_y_mg\t"
      "accel_z_mg\tclusters\n";
  for (const auto& p : run.curve) {
    out +=
        format("%.9g\t%.9g\t%.9g\t%.9g\t%.9g\t%.9g\t%.9g\t%.1f\n", p.tau_s,
               p.adev[0] * kDegHPerRadS, p.adev[1] * kDegHPerRadS, p.adev[2] * kDegHPerRadS,
               p.adev[3] * kMgPerM_S2, p.adev[4] * kMgPerM_S2, p.adev[5] * kMgPerM_S2, p.clusters);
  }
  return out;
}

namespace {

/// Runs `gnuplot script` (PATH lookup, no shell); returns its exit status, -1 if not found.
int run_gnuplot(const std::string& script) {
  pid_t pid = 0;
  std::string program = "gnuplot";
  std::string arg = script;
  char* argv[] = {program.data(), arg.data(), nullptr};
  if (posix_spawnp(&pid, "gnuplot", nullptr, nullptr, argv, environ) != 0) return -1;
  int status = 0;
  if (waitpid(pid, &status, 0) < 0) return -1;
  if (!WIFEXITED(status)) return -2;
  return WEXITSTATUS(status) == 127 ? -1 : WEXITSTATUS(status);
}

void write_text(const std::string& path, const std::string& text) {
  common::write_file_atomically(path, text);  // AtomicFileError is a std::runtime_error
}

std::string gnuplot_string(const std::string& s) {
  std::string out = "'";
  for (const char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

}  // namespace

PlotOutcome plot_allan(const AllanRun& run, const std::string& png_path) {
  PlotOutcome outcome;
  outcome.data_path = png_path + ".tsv";
  outcome.script_path = png_path + ".gp";
  write_text(outcome.data_path, allan_tsv(run));
  // White-noise lines N / sqrt(tau) read off the curve, in the plotted units.
  double gyro_n = 0.0;
  double accel_n = 0.0;
  for (std::size_t i = 0; i < 3; ++i) {
    gyro_n = std::max(gyro_n, run.noise[i].white_density * kDegHPerRadS);
    accel_n = std::max(accel_n, run.noise[3 + i].white_density * kMgPerM_S2);
  }
  const std::string data = gnuplot_string(outcome.data_path);
  std::string gp;
  gp +=
      "# gnuplot script written by `gyrocompass allan`; run: gnuplot " + outcome.script_path + "\n";
  gp += "set terminal pngcairo size 1200,500 font ',10'\n";
  gp += "set output " + gnuplot_string(png_path) + "\n";
  gp += "set logscale xy\nset grid xtics ytics mxtics mytics\nset key bottom left\n";
  gp += "set format x '10^{%L}'\nset xlabel 'cluster time tau [s]'\n";
  gp += "set multiplot layout 1,2 title " +
        gnuplot_string("Overlapping Allan deviation: " + run.source_description.substr(0, 90)) +
        "\n";
  gp += "set title 'gyro'\nset ylabel 'ADEV [deg/h]'\n";
  gp += format(
      "plot %s u 1:2 w lp pt 7 ps 0.5 t 'x', '' u 1:3 w lp pt 7 ps 0.5 t 'y', "
      "'' u 1:4 w lp pt 7 ps 0.5 t 'z', %.9g/sqrt(x) dt 2 lc rgb 'black' t "
      "'ARW %.4g deg/sqrt(h)'\n",
      data.c_str(), gyro_n, run.gyro_arw_deg_sqrt_h);
  gp += "set title 'accelerometer'\nset ylabel 'ADEV [mg]'\n";
  gp += format(
      "plot %s u 1:5 w lp pt 7 ps 0.5 t 'x', '' u 1:6 w lp pt 7 ps 0.5 t 'y', "
      "'' u 1:7 w lp pt 7 ps 0.5 t 'z', %.9g/sqrt(x) dt 2 lc rgb 'black' t "
      "'%.4g mg/sqrt(Hz)'\n",
      data.c_str(), accel_n, run.accel_noise_mg_sqrt_hz);
  gp += "unset multiplot\n";
  write_text(outcome.script_path, gp);
  const int status = run_gnuplot(outcome.script_path);
  if (status == -1) {
    outcome.message =
        "gnuplot not found: no plot (install gnuplot-nox, e.g. scripts/setup.sh); "
        "the data is in " +
        outcome.data_path + ", run `gnuplot " + outcome.script_path + "` to plot it";
  } else if (status != 0) {
    outcome.message =
        format("gnuplot failed (status %d) on %s", status, outcome.script_path.c_str());
  } else {
    outcome.plotted = true;
    outcome.message = "wrote " + png_path;
  }
  return outcome;
}

}  // namespace gyrocompass::tools
