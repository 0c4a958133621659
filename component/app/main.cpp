// gyrocompass: north-seeking attitude and heading reference on DDS.
// Subcommands: run, align, echo, simulate (commands.hpp); calibrate, allan, bearing
// (tool_commands.hpp); send (send_command.hpp).
// Exit codes: 0 success, 1 runtime error (bad file, source, config, DDS), 2 usage error.

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <string>

#include "commands.hpp"
#include "send_command.hpp"
#include "tool_commands.hpp"

namespace {

constexpr int kExitRuntimeError = 1;
constexpr int kExitUsage = 2;

/// One line on stderr, whatever the message holds (newlines would split it).
void print_error(const std::string& message) {
  std::string line = message;
  for (char& c : line) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  std::fprintf(stderr, "gyrocompass: error: %s\n", line.c_str());
}

void setup_logging() {
  auto logger = spdlog::stderr_color_mt("gyrocompass");
  logger->set_pattern("[%H:%M:%S.%e] [%^%l%$] %v");
  spdlog::set_default_logger(logger);
}

}  // namespace

int main(int argc, char** argv) {
  try {
    setup_logging();
    CLI::App app{
        "gyrocompass: north-seeking attitude and heading reference from a FOG IMU "
        "(KVH 1750), published on Cyclone DDS"};
    app.name("gyrocompass");
    app.require_subcommand(1, 1);
    gyrocompass::app::RunCommand run(app);
    gyrocompass::app::AlignCommand align(app);
    gyrocompass::app::EchoCommand echo(app);
    gyrocompass::app::MonitorCommand monitor(app);
    gyrocompass::app::SimulateCommand simulate(app);
    gyrocompass::app::CalibrateCommand calibrate(app);
    gyrocompass::app::AllanCommand allan(app);
    gyrocompass::app::BearingCommand bearing(app);
    gyrocompass::app::SendCommand send(app);

    try {
      app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
      if (e.get_exit_code() == 0) return app.exit(e);  // --help (of the selected subcommand)
      print_error(e.what());
      return kExitUsage;
    }

    if (run.selected()) return run.execute();
    if (align.selected()) return align.execute();
    if (echo.selected()) return echo.execute();
    if (monitor.selected()) return monitor.execute();
    if (simulate.selected()) return simulate.execute();
    if (calibrate.selected()) return calibrate.execute();
    if (allan.selected()) return allan.execute();
    if (bearing.selected()) return bearing.execute();
    if (send.selected()) return send.execute();
    print_error("no subcommand");
    return kExitUsage;
  } catch (const std::exception& e) {
    // hal::SourceError, config::ConfigError, std::invalid_argument, dds::Error, I/O failures.
    print_error(e.what());
    return kExitRuntimeError;
  } catch (...) {
    print_error("unknown failure");
    return kExitRuntimeError;
  }
}
