#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>

namespace gyrocompass::app {

/// `gyrocompass send`: writes one Command or Position sample to running gyrocompasses (the
/// operator's side of the input topics, docs/topics.md). Validated locally first, with the
/// component's own rules; waits for a matched reader and its acknowledgement.
class SendCommand {
 public:
  explicit SendCommand(CLI::App& parent);
  [[nodiscard]] bool selected() const { return command_->parsed(); }
  int execute();

 private:
  CLI::App* command_;
  std::string topic_ = "Command";
  std::string kind_;
  std::string sensor_id_ = "gyrocompass";
  double latitude_deg_ = 0.0;
  double longitude_deg_ = 0.0;
  double height_m_ = 0.0;
  std::uint32_t poses_ = 0;
  std::string procedure_ = "two_position";  // start_north_finding
  double hold_s_ = 0.0;                     // start_north_finding: 0 = default (150 s)
  std::uint32_t domain_id_ = 0;
  double timeout_s_ = 5.0;
  std::string issuer_ = "gyrocompass send";
  std::string source_ = "operator";
};

}  // namespace gyrocompass::app
