#include <cstdio>
#include <iostream>

#include "gyrocompass/config/config.hpp"
#include "gyrocompass/hal/open_source.hpp"
#include "gyrocompass/tools/calibration_file.hpp"
#include "gyrocompass/tools/calibration_run.hpp"
#include "tool_commands.hpp"

namespace gyrocompass::app {

CalibrateCommand::CalibrateCommand(CLI::App& parent) {
  command_ = parent.add_subcommand(
      "calibrate",
      "Multi-position calibration: find the static poses of a recording (the IMU turned into "
      "several orientations, held still in each) and estimate the gyro and accelerometer biases");
  command_->add_option("--source", source_, "recording or live source URI (file://, sim://, ...)")
      ->required();
  config_opt_ = command_->add_option(
      "--config", config_file_,
      "YAML configuration: position and noise.* (the detector's thresholds and the weights)");
  latitude_opt_ = command_->add_option("--lat", latitude_deg_,
                                       "geodetic latitude [deg], [-89, 89] (default: config, 49)");
  height_opt_ = command_->add_option("--height", height_m_,
                                     "height above the WGS84 ellipsoid [m] (default: config, 0)");
  command_->add_option("--out", out_,
                       "write the calibration YAML here (for align/run --calibration)");
  command_->add_flag("--json", json_, "print exactly one JSON object on stdout");
  command_
      ->add_option("--method", method_,
                   "joint: magnitudes + the vertical earth-rate component (default); paper: "
                   "magnitudes only (Eq. 6-7)")
      ->check(CLI::IsMember({"joint", "paper"}))
      ->capture_default_str();
  command_
      ->add_option("--accel-model", accel_model_,
                   "bias (3 parameters) or full (bias, scale, misalignment: 9; >= 12 poses)")
      ->check(CLI::IsMember({"bias", "full"}))
      ->capture_default_str();
  command_
      ->add_option("--min-pose", min_pose_s_,
                   "shortest still interval used as a pose [s], [1, 1e5]")
      ->capture_default_str();
  command_
      ->add_option("--min-poses", min_poses_,
                   "fewest poses accepted (0: accelerometer parameters + 3)")
      ->capture_default_str();
  command_->add_option("--block", block_s_, "static-detector block [s], [0.01, 10]")
      ->capture_default_str();
  command_->add_option("--trim", trim_s_, "cut from both ends of each still interval [s], [0, 60]")
      ->capture_default_str();
  command_
      ->add_option("--variance-factor", variance_factor_,
                   "still when every axis's variance < factor x the noise model's, [1.2, 1e4]")
      ->capture_default_str();
  command_
      ->add_option("--max-condition", max_condition_,
                   "refuse above this condition number (poses too similar), [10, 1e8]")
      ->capture_default_str();
  command_
      ->add_option("--huber", huber_k_,
                   "Huber threshold on standardised residuals, 0 = plain least squares")
      ->capture_default_str();
}

int CalibrateCommand::execute() {
  const config::Config config =
      config_opt_->count() > 0 ? config::load_config(config_file_) : config::Config{};
  tools::CalibrationRunOptions options;
  options.latitude_deg = latitude_opt_->count() > 0 ? latitude_deg_ : config.latitude_deg;
  options.height_m = height_opt_->count() > 0 ? height_m_ : config.height_m;
  if (!(options.latitude_deg >= -89.0 && options.latitude_deg <= 89.0)) {
    throw std::invalid_argument("--lat " + std::to_string(options.latitude_deg) +
                                ": allowed [-89, 89] deg");
  }
  options.detector.noise = config.alignment.noise;
  options.detector.min_pose_s = min_pose_s_;
  options.detector.block_s = block_s_;
  options.detector.trim_s = trim_s_;
  options.detector.variance_factor = variance_factor_;
  options.calibration.method = method_ == "paper" ? estimator::CalibrationMethod::kPaper
                                                  : estimator::CalibrationMethod::kJoint;
  options.calibration.accel_model = accel_model_ == "full"
                                        ? estimator::AccelModel::kScaleMisalignment
                                        : estimator::AccelModel::kBias;
  options.calibration.min_poses = min_poses_;
  options.calibration.max_condition = max_condition_;
  options.calibration.huber_k = huber_k_;
  options.calibration.noise = config.alignment.noise;

  const auto source = hal::open_source(source_);
  const tools::CalibrationRun run = tools::run_calibration(*source, options);
  if (json_) {
    std::cout << tools::calibration_json(run).dump() << '\n';
  } else {
    std::cout << tools::calibration_text(run);
  }
  std::cout.flush();
  if (!run.result.ok) {
    std::fprintf(stderr, "gyrocompass: error: calibration refused: %s\n", run.refusal().c_str());
    return 1;
  }
  if (!out_.empty()) {
    tools::save_calibration(tools::calibration_file_from(run.result, run.source_description,
                                                         options.latitude_deg, options.height_m),
                            out_);
    std::fprintf(stderr, "gyrocompass: wrote %s (use: gyrocompass align|run --calibration %s)\n",
                 out_.c_str(), out_.c_str());
  }
  return 0;
}

}  // namespace gyrocompass::app
