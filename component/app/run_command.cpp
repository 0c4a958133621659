#include <spdlog/fmt/fmt.h>
#include <spdlog/spdlog.h>

#include <memory>
#include <stdexcept>

#include "calibration_option.hpp"
#include "commands.hpp"
#include "gyrocompass/component/calibration_record.hpp"
#include "gyrocompass/component/component.hpp"
#include "gyrocompass/component/dds_profile.hpp"
#include "gyrocompass/component/dds_security.hpp"
#include "gyrocompass/hal/open_source.hpp"
#include "gyrocompass/runtime/signal_stopper.hpp"
#include "gyrocompass/tools/sample_loop.hpp"

namespace gyrocompass::app {

RunCommand::RunCommand(CLI::App& parent) {
  command_ = parent.add_subcommand(
      "run",
      "Run the component: read the IMU, seek north, publish Heading, Attitude and Health on DDS "
      "until the source ends or SIGINT/SIGTERM");
  overrides_.add_to(*command_, {.source_required = false, .domain = true, .sensor_id = true});
  command_->add_flag("--tether", tether_,
                     "use the shipped tether DDS profile (unicast peers from GYROCOMPASS_PEERS, "
                     "docs/tether.md); same as --set dds.profile=tether");
}

int RunCommand::execute() {
  config::Config config = overrides_.build();
  if (tether_) config.dds_profile = config::DdsProfile::kTether;
  if (component::apply_tether_rates(config)) {
    spdlog::info("tether profile: Heading {} Hz, Attitude {} Hz, Health {} Hz (docs/tether.md)",
                 config.heading_rate_hz, config.attitude_rate_hz, config.health_rate_hz);
  }
  const auto calibration = apply_configured_calibration(config);
  // Before the participant exists: Cyclone reads CYCLONEDDS_URI when the domain is created.
  component::select_dds_profile(config.dds_profile);
  component::select_run_sizing();  // flat RSS, no huge input samples (docs/performance.md)
  component::select_dds_security(config.security);
  component::Component component(config, hal::open_source(config.source));
  if (calibration) component.use_calibration(calibration_record(*calibration));
  const runtime::SignalStopper stopper(component);
  const component::RunSummary summary = component.run();
  if (summary.end_of_stream && summary.samples_total == 0) {
    // Health with the counters went out on DDS; the operator gets the same on stderr.
    throw std::runtime_error(fmt::format("no IMU samples decoded from {} ({})",
                                         summary.source_description,
                                         tools::counters_text(summary.source_health)));
  }
  return 0;
}

}  // namespace gyrocompass::app
