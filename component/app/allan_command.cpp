#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>

#include "gyrocompass/common/atomic_file.hpp"
#include "gyrocompass/config/config.hpp"
#include "gyrocompass/hal/open_source.hpp"
#include "gyrocompass/tools/allan_run.hpp"
#include "tool_commands.hpp"

namespace gyrocompass::app {

AllanCommand::AllanCommand(CLI::App& parent) {
  command_ = parent.add_subcommand(
      "allan",
      "Overlapping Allan deviation of the six axes of a still recording: angle/velocity random "
      "walk and bias instability, in the configuration's noise keys (bounded memory: hours of "
      "1 kHz data are fine)");
  command_->add_option("--source", source_, "recording or live source URI (file://, sim://, ...)")
      ->required();
  command_->add_option("--plot", plot_,
                       "write a PNG plot (gnuplot; without it, the data and the script are kept)");
  command_->add_flag("--json", json_, "print exactly one JSON object on stdout");
  command_
      ->add_option("--max-duration", max_duration_s_,
                   "analyse at most this much of the source [s] (0 = all; for live sources), "
                   "[0, 2592000]")
      ->check(CLI::Range(0.0, 2592000.0));
  config_opt_ = command_->add_option("--config", config_file_,
                                     "base configuration for --config-out (default: the defaults)");
  command_->add_option("--config-out", config_out_,
                       "write a configuration with the measured noise.* values here");
}

int AllanCommand::execute() {
  const auto source = hal::open_source(source_);
  tools::AllanRunOptions options;
  if (max_duration_s_ > 0.0) {
    options.max_samples =
        static_cast<std::uint64_t>(std::llround(max_duration_s_ * source->nominal_rate_hz()));
  }
  const tools::AllanRun run = tools::run_allan(*source, options);
  if (json_) {
    std::cout << tools::allan_json(run).dump() << '\n';
  } else {
    std::cout << tools::allan_text(run);
  }
  std::cout.flush();
  if (!plot_.empty()) {
    const tools::PlotOutcome plot = tools::plot_allan(run, plot_);
    std::fprintf(stderr, "gyrocompass: %s\n", plot.message.c_str());
  }
  if (!config_out_.empty()) {
    config::Config config =
        config_opt_->count() > 0 ? config::load_config(config_file_) : config::Config{};
    if (!(run.gyro_arw_deg_sqrt_h > 0.0) || !(run.accel_noise_mg_sqrt_hz > 0.0)) {
      throw std::runtime_error("no white-noise region in the Allan deviation: cannot write " +
                               config_out_);
    }
    config::set_key(config, "noise.gyro_arw_deg_sqrt_h", std::to_string(run.gyro_arw_deg_sqrt_h));
    config::set_key(config, "noise.accel_noise_mg_sqrt_hz",
                    std::to_string(run.accel_noise_mg_sqrt_hz));
    config::validate(config);
    common::write_file_atomically(config_out_, config::to_yaml(config));
    std::fprintf(stderr, "gyrocompass: wrote %s with the measured noise\n", config_out_.c_str());
  }
  return 0;
}

}  // namespace gyrocompass::app
