#pragma once

// The field-engineer tools of the gyrocompass executable: calibrate, allan, bearing. Same
// contract as commands.hpp: options registered in the constructor, work in execute() (exit
// code), bad input thrown and turned into one "gyrocompass: error:" line by main.cpp.

#include <CLI/CLI.hpp>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace gyrocompass::app {

/// `gyrocompass calibrate`: multi-position bias calibration of a recording.
class CalibrateCommand {
 public:
  explicit CalibrateCommand(CLI::App& parent);
  [[nodiscard]] bool selected() const { return command_->parsed(); }
  int execute();

 private:
  CLI::App* command_;
  CLI::Option* latitude_opt_ = nullptr;
  CLI::Option* height_opt_ = nullptr;
  CLI::Option* config_opt_ = nullptr;
  std::string source_;
  std::string config_file_;
  double latitude_deg_ = 49.0;
  double height_m_ = 0.0;
  std::string out_;
  bool json_ = false;
  std::string method_ = "joint";
  std::string accel_model_ = "bias";
  double min_pose_s_ = 10.0;
  std::size_t min_poses_ = 0;
  double block_s_ = 1.0;
  double trim_s_ = 1.0;
  double variance_factor_ = 4.0;
  double max_condition_ = 100.0;
  double huber_k_ = 1.5;
};

/// `gyrocompass allan`: overlapping Allan deviation of the six axes, noise terms, plot.
class AllanCommand {
 public:
  explicit AllanCommand(CLI::App& parent);
  [[nodiscard]] bool selected() const { return command_->parsed(); }
  int execute();

 private:
  CLI::App* command_;
  CLI::Option* config_opt_ = nullptr;
  std::string source_;
  std::string plot_;
  bool json_ = false;
  double max_duration_s_ = 0.0;
  std::string config_file_;
  std::string config_out_;
};

/// `gyrocompass bearing azimuth | evaluate | simulate`: the paper's landmark-bearing accuracy
/// evaluation (section III.B).
class BearingCommand {
 public:
  explicit BearingCommand(CLI::App& parent);
  [[nodiscard]] bool selected() const { return command_->parsed(); }
  int execute();

 private:
  int azimuth();
  int evaluate();
  int simulate();

  CLI::App* command_;
  CLI::App* azimuth_;
  CLI::App* evaluate_;
  CLI::App* simulate_;
  bool json_ = false;
  // azimuth
  std::vector<double> observer_;
  std::vector<double> landmark_;
  // evaluate
  std::string campaign_;
  std::string calibration_;
  std::vector<double> tube_rpy_deg_{0.0, 0.0, 0.0};
  double window_s_ = 30.0;
  double height_m_ = 0.0;
  bool pairs_ = false;
  // simulate
  std::string spec_;
  std::string out_dir_;
  double misalignment_deg_ = 1.5;
  std::vector<double> gyro_bias_deg_h_{1.0, -0.8, 1.2};
  std::vector<double> accel_bias_mg_{2.0, -1.5, 2.5};
  std::uint64_t seed_ = 1;
  double duration_s_ = 30.0;
  double calibration_hold_s_ = 60.0;
};

}  // namespace gyrocompass::app
