#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>
#include <vector>

namespace gyrocompass::app {

/// `gyrocompass send`: writes one Command, Position, Velocity (DVL ping) or Depth sample to
/// running gyrocompasses (the operator's side of the input topics, docs/topics.md). Validated
/// locally first, with the component's own rules; waits for a matched reader and its
/// acknowledgement.
class SendCommand {
 public:
  explicit SendCommand(CLI::App& parent);
  [[nodiscard]] bool selected() const { return command_->parsed(); }
  int execute();

 private:
  [[nodiscard]] int send_velocity(std::int64_t stamp_ns);
  [[nodiscard]] int send_depth(std::int64_t stamp_ns);
  /// Throws when an option of another topic than `topic_` was given.
  void check_topic_options() const;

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
  // Velocity (a DVL ping) and Depth
  std::vector<double> velocity_dvl_m_s_;  ///< x, y, z in the DVL frame [m/s]
  std::vector<double> sigma_m_s_;         ///< one (every axis) or three [m/s]
  bool invalid_ = false;                  ///< valid = false (no bottom lock, a bad reading)
  double depth_m_ = 0.0;
  double sigma_m_ = 0.0;
  CLI::Option* velocity_opt_ = nullptr;
  CLI::Option* sigma_m_s_opt_ = nullptr;
  CLI::Option* depth_opt_ = nullptr;
  CLI::Option* sigma_m_opt_ = nullptr;
};

}  // namespace gyrocompass::app
