#include <spdlog/fmt/fmt.h>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <vector>

#include "calibration_option.hpp"
#include "commands.hpp"
#include "gyrocompass/common/units.hpp"
#include "gyrocompass/hal/open_source.hpp"
#include "gyrocompass/hal/playback_speed.hpp"
#include "gyrocompass/hal/source_uri.hpp"
#include "gyrocompass/runtime/signal_stopper.hpp"
#include "gyrocompass/runtime/stop_flag.hpp"
#include "gyrocompass/tools/alignment_plot.hpp"
#include "gyrocompass/tools/alignment_report.hpp"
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

}  // namespace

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
}

int AlignCommand::execute() {
  config::Config config = overrides_.build();
  (void)apply_configured_calibration(config);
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
  const tools::OfflineAlignment result =
      tools::align_recording(*source, config, &stop.requested, std::chrono::seconds(10), options);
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
