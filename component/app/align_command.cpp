#include <iostream>

#include "calibration_option.hpp"
#include "commands.hpp"
#include "gyrocompass/hal/open_source.hpp"
#include "gyrocompass/runtime/signal_stopper.hpp"
#include "gyrocompass/runtime/stop_flag.hpp"
#include "gyrocompass/tools/alignment_report.hpp"
#include "gyrocompass/tools/offline_alignment.hpp"

namespace gyrocompass::app {

AlignCommand::AlignCommand(CLI::App& parent) {
  command_ = parent.add_subcommand(
      "align", "Offline north seeking of a recording (no DDS): heading, pitch, roll and sigmas");
  overrides_.add_to(*command_, {.source_required = true, .domain = false, .sensor_id = false});
  command_->add_flag("--json", json_, "print exactly one JSON object on stdout");
}

int AlignCommand::execute() {
  config::Config config = overrides_.build();
  (void)apply_configured_calibration(config);
  const auto source = hal::open_source(config.source);
  runtime::StopFlag stop;
  const runtime::SignalStopper stopper(stop);
  const tools::OfflineAlignment result = tools::align_recording(*source, config, &stop.requested);
  if (json_) {
    std::cout << tools::alignment_json(result).dump() << '\n';
  } else {
    std::cout << tools::alignment_text(result);
  }
  std::cout.flush();
  return 0;
}

}  // namespace gyrocompass::app
