#include <spdlog/fmt/fmt.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <optional>
#include <stdexcept>
#include <vector>

#include "calibration_option.hpp"
#include "commands.hpp"
#include "gyrocompass/common/units.hpp"
#include "gyrocompass/hal/open_source.hpp"
#include "gyrocompass/hal/playback_speed.hpp"
#include "gyrocompass/hal/source_uri.hpp"
#include "gyrocompass/runtime/signal_stopper.hpp"
#include "gyrocompass/runtime/stop_flag.hpp"
#include "gyrocompass/tools/aiding_replay.hpp"
#include "gyrocompass/tools/alignment_plot.hpp"
#include "gyrocompass/tools/alignment_report.hpp"
#include "gyrocompass/tools/navigation_csv.hpp"
#include "gyrocompass/tools/offline_alignment.hpp"

namespace gyrocompass::app {

namespace {

// A source without an end: a device (serial, CAN) or the simulator paced by the wall clock
// (its default, speed=realtime). A file plays to its end at any speed.
bool live_source(const std::string& uri) {
  const hal::SourceUri parsed = hal::parse_source_uri(uri);
  if (parsed.scheme == "serial" || parsed.scheme == "can") return true;
  if (parsed.scheme != "sim") return false;
  const auto speed = parsed.options.find("speed");
  return speed == parsed.options.end() || hal::parse_playback_speed(speed->second).paced;
}

void print_progress(const tools::AlignmentSnapshot& s) {
  const estimator::AlignmentSolution& sol = s.solution;
  std::string line = fmt::format("align: {:.0f} s, {} {:.0f} %", s.t_s,
                                 estimator::to_string(sol.state), 100.0 * sol.progress);
  if (sol.attitude_valid) {
    line += fmt::format(", heading {:.2f} +/- {:.2f} deg",
                        common::heading_rad_to_deg(sol.attitude.heading_rad),
                        sol.uncertainty.heading_std_rad * common::kDegPerRad);
  }
  if (s.has_filter) line += fmt::format(", base {}", estimator::to_string(s.filter.motion));
  std::fprintf(stderr, "%s\n", line.c_str());
}

Eigen::Vector3d vector3(const std::vector<double>& v) { return {v[0], v[1], v[2]}; }

}  // namespace

void AlignCommand::apply_aiding_options(estimator::FilterConfig& filter) const {
  if (dvl_mount_rpy_deg_.size() == 3) {
    const Eigen::Vector3d rpy_rad = vector3(dvl_mount_rpy_deg_) * common::kRadPerDeg;
    filter.aiding.dvl_R_bd = (Eigen::AngleAxisd(rpy_rad.z(), Eigen::Vector3d::UnitZ()) *
                              Eigen::AngleAxisd(rpy_rad.y(), Eigen::Vector3d::UnitY()) *
                              Eigen::AngleAxisd(rpy_rad.x(), Eigen::Vector3d::UnitX()))
                                 .toRotationMatrix();
  }
  if (dvl_lever_arm_m_.size() == 3) filter.aiding.dvl_lever_arm_b_m = vector3(dvl_lever_arm_m_);
  if (depth_lever_arm_m_.size() == 3) {
    filter.aiding.depth_lever_arm_b_m = vector3(depth_lever_arm_m_);
  }
}

AlignCommand::AlignCommand(CLI::App& parent) {
  command_ = parent.add_subcommand(
      "align",
      "North seeking of a recording or a live source (no DDS): heading, pitch, roll and sigmas");
  overrides_.add_to(*command_, {.source_required = true, .domain = false, .sensor_id = false});
  command_->add_flag("--json", json_, "print exactly one JSON object on stdout");
  command_
      ->add_option("--every", every_s_,
                   "also print one JSON line per S seconds of device time (t_s, state, "
                   "heading, sigma, pitch, roll, filter biases, motion) before the result [s]")
      ->check(CLI::PositiveNumber);
  CLI::Option* plot = command_->add_option(
      "--plot", plot_, "draw heading +/- 1 sigma over time into FILE.png (gnuplot)");
  command_
      ->add_option("--truth", truth_,
                   "truth CSV of the simulator (simulate --truth): drawn on the --plot")
      ->needs(plot);
  command_
      ->add_option("--duration", duration_s_,
                   "stop after S seconds of device time (a live source otherwise stops once "
                   "ALIGNED) [s]")
      ->check(CLI::PositiveNumber);
  // Aiding data (filter only): docs/align.md#aiding-data.
  command_->add_option(
      "--velocity", velocity_,
      "DVL CSV t_s,vx_m_s,vy_m_s,vz_m_s,sigma_m_s[,valid] (DVL frame; simulate --dvl) replayed "
      "into the filter by time");
  command_->add_option(
      "--depth", depth_,
      "depth CSV t_s,depth_m,sigma_m[,valid] (simulate --depth) replayed likewise");
  command_->add_option("--navigation", navigation_,
                       "write the navigation solution (velocity and position NED, sigmas, "
                       "counters) as CSV, one row per second of device time");
  command_
      ->add_option("--aiding-t0-s", aiding_t0_s_,
                   "aiding time of the start of the first IMU interval (the aiding files' t_s "
                   "minus this is the simulator's time base) [s]")
      ->capture_default_str();
  command_
      ->add_option("--dvl-mount-rpy-deg", dvl_mount_rpy_deg_,
                   "DVL -> body rotation R_bd as roll,pitch,yaw (ZYX) [deg], each [-180, 180]")
      ->delimiter(',')
      ->expected(3)
      ->check(CLI::Range(-180.0, 180.0));
  command_->add_option("--dvl-lever-arm-m", dvl_lever_arm_m_, "IMU -> DVL, body axes X,Y,Z [m]")
      ->delimiter(',')
      ->expected(3)
      ->check(CLI::Range(-1000.0, 1000.0));
  command_
      ->add_option("--depth-lever-arm-m", depth_lever_arm_m_,
                   "IMU -> depth sensor, body axes X,Y,Z [m]")
      ->delimiter(',')
      ->expected(3)
      ->check(CLI::Range(-1000.0, 1000.0));
}

int AlignCommand::execute() {
  config::Config config = overrides_.build();
  (void)apply_configured_calibration(config);
  const bool aided = !velocity_.empty() || !depth_.empty();
  if ((aided || !navigation_.empty()) &&
      config.alignment_method != estimator::AlignmentMethod::kFilter) {
    throw std::invalid_argument(
        "--velocity, --depth and --navigation need --method filter (the triad method has no "
        "navigation solution)");
  }
  const std::vector<tools::TruthRow> truth =
      truth_.empty() ? std::vector<tools::TruthRow>{} : tools::read_truth_csv(truth_);
  const bool live = live_source(config.source);
  const auto source = hal::open_source(config.source);
  runtime::StopFlag stop;
  const runtime::SignalStopper stopper(stop);

  std::vector<tools::AlignmentSnapshot> series;
  tools::AlignOptions options;
  options.until_aligned = live;
  options.duration_s = duration_s_;
  if (every_s_ > 0.0 || !plot_.empty()) {
    // The plot takes ten points per window at least, or the --every grid.
    options.every_s = every_s_ > 0.0 ? every_s_ : std::min(1.0, config.alignment.window_s / 10.0);
    options.on_every = [&](const tools::AlignmentSnapshot& s) {
      if (every_s_ > 0.0) std::cout << tools::snapshot_json(s).dump() << '\n';
      if (!plot_.empty()) series.push_back(s);
    };
  }
  if (live) options.on_progress = &print_progress;
  options.adjust_filter = [this](estimator::FilterConfig& filter) { apply_aiding_options(filter); };
  // Device time (0 at the first IMU sample) = aiding t_s - t0 - one IMU interval (simulator:
  // sample k ends its interval at t = (k + 1) / rate).
  const double device_offset_s = aiding_t0_s_ + 1.0 / source->nominal_rate_hz();
  std::optional<tools::AidingReplay> aiding;
  if (aided) {
    aiding.emplace(velocity_, depth_, device_offset_s);
    options.aiding = &*aiding;
  }
  std::optional<tools::NavigationCsv> navigation;
  if (!navigation_.empty()) {
    navigation.emplace(navigation_);
    options.navigation_every_s = 1.0;
    options.on_navigation = [&](std::int64_t t_ns, estimator::AlignmentState state,
                                const estimator::NavigationSolution& n) {
      const std::int64_t at_ns = n.valid ? n.t_ns : t_ns;
      navigation->add(static_cast<double>(at_ns) / common::kNsPerS + device_offset_s,
                      static_cast<double>(at_ns) / common::kNsPerS, state, n);
    };
  }
  const tools::OfflineAlignment result =
      tools::align_recording(*source, config, &stop.requested, std::chrono::seconds(10), options);
  if (navigation) navigation->commit();
  if (json_ || every_s_ > 0.0) {
    std::cout << tools::alignment_json(result).dump() << '\n';
  } else {
    std::cout << tools::alignment_text(result);
  }
  std::cout.flush();
  if (!plot_.empty()) tools::plot_alignment(series, truth, plot_);
  return 0;
}

}  // namespace gyrocompass::app
