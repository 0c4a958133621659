#include <unistd.h>

#include "commands.hpp"
#include "gyrocompass/component/dds_profile.hpp"
#include "gyrocompass/component/monitor.hpp"
#include "gyrocompass/runtime/signal_stopper.hpp"
#include "gyrocompass/runtime/stop_flag.hpp"

namespace gyrocompass::app {

MonitorCommand::MonitorCommand(CLI::App& parent) {
  command_ = parent.add_subcommand(
      "monitor",
      "Show every gyrocompass on a DDS domain on one terminal screen (sensor_id, state, heading "
      "+/- sigma, progress, source, device, rates, errors, readers), from Heading and Health; "
      "with the filter also DVL/depth aiding, speed, position from the start and the aiding "
      "counters, from Navigation and Health");
  command_->add_option("--domain", domain_id_, "DDS domain id, [0, 232]")
      ->check(CLI::Range(0, 232))
      ->capture_default_str();
  command_->add_option("--refresh", refresh_s_, "seconds between screens, [0.1, 60]")
      ->check(CLI::Range(0.1, 60.0))
      ->capture_default_str();
  command_
      ->add_option("--duration", duration_s_,
                   "exit after S seconds (0: until Ctrl-C / SIGTERM), [0, 604800]")
      ->check(CLI::Range(0.0, 604800.0))
      ->capture_default_str();
  command_->add_flag("--tether", tether_,
                     "use the shipped tether DDS profile (peers from GYROCOMPASS_PEERS, "
                     "docs/tether.md), as run and echo select it");
  command_->add_flag("--plain", plain_,
                     "no ANSI clear-screen: frames one after another (default when stdout is "
                     "not a terminal)");
}

int MonitorCommand::execute() {
  if (tether_) component::select_dds_profile(config::DdsProfile::kTether);
  runtime::StopFlag stop;
  const runtime::SignalStopper stopper(stop);
  const component::MonitorOptions options{.domain_id = domain_id_,
                                          .refresh_s = refresh_s_,
                                          .duration_s = duration_s_,
                                          .ansi = !plain_ && ::isatty(STDOUT_FILENO) == 1,
                                          .tether = tether_};
  return component::run_monitor(options, stop);
}

}  // namespace gyrocompass::app
