#pragma once

// The subcommands of the gyrocompass executable. Each registers its options on the parent
// CLI::App in its constructor and does its work in execute(), which returns the exit code and
// throws for bad input (caught in main.cpp and turned into one "gyrocompass: error:" line).

#include <CLI/CLI.hpp>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "overrides.hpp"

namespace gyrocompass::app {

/// `gyrocompass run`: the DDS component.
class RunCommand {
 public:
  explicit RunCommand(CLI::App& parent);
  [[nodiscard]] bool selected() const { return command_->parsed(); }
  int execute();

 private:
  CLI::App* command_;
  ConfigOverrides overrides_;
  bool tether_ = false;  // --tether: dds.profile = tether
};

/// `gyrocompass align`: offline north seeking of a recording, no DDS.
class AlignCommand {
 public:
  explicit AlignCommand(CLI::App& parent);
  [[nodiscard]] bool selected() const { return command_->parsed(); }
  int execute();

 private:
  /// The --dvl-mount-rpy-deg / --dvl-lever-arm-m / --depth-lever-arm-m values given.
  void apply_aiding_options(estimator::FilterConfig& filter) const;

  CLI::App* command_;
  ConfigOverrides overrides_;
  bool json_ = false;
  double every_s_ = 0.0;                   // --every: one JSON line per S seconds of device time
  std::string plot_;                       // --plot FILE.png
  std::string truth_;                      // --truth FILE (the simulator's truth CSV)
  double duration_s_ = 0.0;                // --duration: a live source stops after S seconds
  std::string velocity_;                   // --velocity FILE: DVL CSV
  std::string depth_;                      // --depth FILE: depth CSV
  std::string navigation_;                 // --navigation FILE: navigation CSV out
  double aiding_t0_s_ = 0.0;               // --aiding-t0-s
  std::vector<double> dvl_mount_rpy_deg_;  // --dvl-mount-rpy-deg R,P,Y
  std::vector<double> dvl_lever_arm_m_;    // --dvl-lever-arm-m X,Y,Z
  std::vector<double> depth_lever_arm_m_;  // --depth-lever-arm-m X,Y,Z
};

/// `gyrocompass echo`: prints the samples of one topic as JSON lines.
class EchoCommand {
 public:
  explicit EchoCommand(CLI::App& parent);
  [[nodiscard]] bool selected() const { return command_->parsed(); }
  int execute();

 private:
  CLI::App* command_;
  std::string topic_ = "Heading";
  std::uint64_t count_ = 0;
  double timeout_s_ = 0.0;
  std::uint32_t domain_id_ = 0;
  double max_age_ms_ = 0.0;  // --max-age-ms: drop samples older than this by source time; 0 off
  bool tether_ = false;      // --tether: the tether DDS profile
  bool exclusive_ = false;   // --exclusive: EXCLUSIVE ownership reader for Heading/Attitude
  std::vector<std::string> fields_;  // --fields: top-level fields to print, in order
  std::string format_ = "json";      // --format: json | table
  std::string security_file_;        // --security: YAML with the security.* keys
};

/// `gyrocompass monitor`: one terminal screen of every gyrocompass on a domain.
class MonitorCommand {
 public:
  explicit MonitorCommand(CLI::App& parent);
  [[nodiscard]] bool selected() const { return command_->parsed(); }
  int execute();

 private:
  CLI::App* command_;
  std::uint32_t domain_id_ = 0;
  double refresh_s_ = 0.5;
  double duration_s_ = 0.0;
  bool tether_ = false;  // --tether: the tether DDS profile
  bool plain_ = false;   // --plain: no ANSI clear-screen
};

/// `gyrocompass simulate`: writes a simulated recording.
class SimulateCommand {
 public:
  explicit SimulateCommand(CLI::App& parent);
  [[nodiscard]] bool selected() const { return command_->parsed(); }
  int execute();

 private:
  CLI::App* command_;
  std::string out_;
  std::string format_;
  double heading_deg_ = 0.0;
  double pitch_deg_ = 0.0;
  double roll_deg_ = 0.0;
  double latitude_deg_ = 49.0;
  double height_m_ = 0.0;
  double arw_deg_sqrt_h_ = 0.012;
  double accel_noise_mg_sqrt_hz_ = 0.12;
  std::vector<double> gyro_bias_deg_h_{0.0};  // one value (all axes) or x, y, z
  std::vector<double> accel_bias_mg_{0.0};
  std::uint64_t seed_ = 1;
  double duration_s_ = 60.0;
  double rate_hz_ = 1000.0;
  std::string poses_;  // --poses: preset or list (hal::sim::parse_pose_list)
  double hold_s_ = 60.0;
  double transition_s_ = 5.0;
  // Moving base (issue 11): a YAML trajectory and the common cases as option strings.
  std::string trajectory_;
  std::map<std::string, std::string> motion_;  // key of trajectory_option_keys() -> value
  std::string truth_;
  std::string dvl_;    // --dvl FILE (DVL CSV)
  std::string depth_;  // --depth FILE (depth sensor CSV)
  bool increments_ = false;
  double gyro_quantum_rad_ = 0.0;
  double accel_quantum_m_s_ = 0.0;
  double gyro_rrw_deg_h_sqrt_h_ = 0.0;  // coloured noise, defaults as in hal::sim::SimConfig
  double gyro_bias_instability_deg_h_ = 0.0;
  double accel_bias_instability_mg_ = 0.0;
  double bias_correlation_time_s_ = 300.0;
};

}  // namespace gyrocompass::app
