#include <spdlog/spdlog.h>

#include <algorithm>
#include <array>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "commands.hpp"
#include "gyrocompass/hal/option_values.hpp"
#include "gyrocompass/hal/recording_format.hpp"
#include "gyrocompass/hal/sim/aiding_yaml.hpp"
#include "gyrocompass/hal/sim/increments_csv.hpp"
#include "gyrocompass/hal/sim/sim_config.hpp"
#include "gyrocompass/hal/sim/sim_pose.hpp"
#include "gyrocompass/hal/sim/trajectory_model.hpp"
#include "gyrocompass/hal/sim/trajectory_options.hpp"
#include "gyrocompass/hal/sim/truth_csv.hpp"
#include "gyrocompass/hal/sim/write_simulation.hpp"

namespace gyrocompass::app {

namespace {

// Per-axis values from one number (all axes) or three.
std::array<double, 3> axes(const std::vector<double>& values, const char* flag) {
  if (values.size() == 1) return {values[0], values[0], values[0]};
  if (values.size() == 3) return {values[0], values[1], values[2]};
  throw std::invalid_argument(std::string(flag) +
                              " takes one value (all axes) or three (x,y,z), got " +
                              std::to_string(values.size()));
}

// A number inside `range`; the failure names the flag (CLI11 prefixes it), the range and unit.
CLI::Validator in_range(const hal::NumberRange& range) {
  return CLI::Validator(
      [range](const std::string& text) -> std::string {
        double value = 0.0;
        if (CLI::detail::lexical_cast(text, value) && range.contains(value)) return {};
        return "invalid value '" + text + "': expected a number in " + hal::to_string(range);
      },
      "");
}

}  // namespace

SimulateCommand::SimulateCommand(CLI::App& parent) {
  command_ = parent.add_subcommand(
      "simulate",
      "Write a recording of a simulated KVH 1750, static, multi-pose or on a moving base "
      "(Format A bytes or CSV)");
  command_->add_option("--out", out_, "recording to write (written as FILE.tmp, then renamed)")
      ->required();
  command_->add_option("--format", format_, "kvh (raw Format A) or csv; default by extension")
      ->check(CLI::IsMember({"kvh", "csv"}, CLI::ignore_case));
  command_->add_option("--heading", heading_deg_, "true heading of body x [deg], [-360, 360]")
      ->capture_default_str();
  command_->add_option("--pitch", pitch_deg_, "pitch, nose up positive [deg], [-90, 90]")
      ->capture_default_str();
  command_->add_option("--roll", roll_deg_, "roll, right side down positive [deg], [-180, 180]")
      ->capture_default_str();
  command_->add_option("--lat", latitude_deg_, "geodetic latitude [deg], [-90, 90]")
      ->capture_default_str();
  command_->add_option("--height", height_m_, "height above the WGS84 ellipsoid [m]")
      ->capture_default_str();
  command_->add_option("--arw", arw_deg_sqrt_h_, "gyro angle random walk [deg/sqrt(h)], [0, 10]")
      ->capture_default_str();
  command_
      ->add_option("--accel-noise", accel_noise_mg_sqrt_hz_,
                   "accelerometer white noise [mg/sqrt(Hz)], [0, 100]")
      ->capture_default_str();
  command_
      ->add_option("--gyro-bias", gyro_bias_deg_h_,
                   "constant gyro bias [deg/h]: one value for all axes or x,y,z")
      ->delimiter(',')
      ->capture_default_str();
  command_
      ->add_option("--accel-bias", accel_bias_mg_,
                   "constant accelerometer bias [mg]: one value for all axes or x,y,z")
      ->delimiter(',')
      ->capture_default_str();
  command_->add_option("--seed", seed_, "noise seed; same seed, same recording")
      ->capture_default_str();
  command_->add_option("--duration", duration_s_, "length of the recording [s], > 0")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  command_->add_option("--rate", rate_hz_, "output data rate [Hz], (0, 10000]")
      ->capture_default_str();
  command_->add_option("--poses", poses_,
                       "multi-pose recording (a calibration campaign): a preset (cal12, level4) or "
                       "'heading,pitch,roll[,hold_s[,transition_s]];...' [deg, s]; replaces "
                       "--heading/--pitch/--roll/--duration");
  command_->add_option("--hold", hold_s_, "with --poses: default hold per pose [s]")
      ->capture_default_str();
  command_
      ->add_option("--transition", transition_s_,
                   "with --poses: default rotation time into each pose after the first [s]")
      ->capture_default_str();
  command_->add_option("--trajectory", trajectory_,
                       "moving-base trajectory, a YAML file (docs/simulator.md); its base attitude "
                       "replaces --heading/--pitch/--roll unless they are given");
  const std::pair<const char*, const char*> motion[] = {
      {"sway_roll", "roll sway amplitude,period[,phase] [deg, s, deg]"},
      {"sway_pitch", "pitch sway amplitude,period[,phase] [deg, s, deg]"},
      {"sway_yaw", "heading sway amplitude,period[,phase] [deg, s, deg]"},
      {"heave", "down translation amplitude,period[,phase] [m, s, deg]"},
      {"surge", "translation along the base heading amplitude,period[,phase] [m, s, deg]"},
      {"lever_arm", "centre of rotation -> IMU x,y,z, body axes [m]"},
      {"turn", "heading changes start,duration,angle[;...] [s, s, deg]"},
      {"tilt", "tilt changes start,duration,dpitch,droll[;...] [s, s, deg, deg]"},
      {"surge_speed", "forward speed changes start,duration,delta[;...] [s, s, m/s]"},
      {"dive", "depth changes start,duration,delta[;...] [s, s, m], positive = deeper"},
      {"current", "constant water current north,east,down [m/s]"}};
  for (const auto& [key, help] : motion) {
    std::string flag = std::string("--") + key;
    std::replace(flag.begin(), flag.end(), '_', '-');
    command_->add_option_function<std::string>(
        flag, [this, k = std::string(key)](const std::string& v) { motion_[k] = v; }, help);
  }
  command_->add_option("--truth", truth_,
                       "also write the truth CSV (t_s,heading_deg,pitch_deg,roll_deg,north_m,"
                       "east_m,down_m,v_north_m_s,v_east_m_s,v_down_m_s,north_from_start_m,"
                       "east_from_start_m,down_from_start_m at 10 Hz)");
  command_->add_option("--dvl", dvl_,
                       "also write DVL bottom-track pings t_s,vx_m_s,vy_m_s,vz_m_s,sigma_m_s,valid "
                       "(DVL frame; model from the trajectory file's dvl section)");
  command_->add_option("--depth", depth_,
                       "also write depth sensor readings t_s,depth_m,sigma_m (model from the "
                       "trajectory file's depth_sensor section)");
  command_->add_flag("--increments", increments_,
                     "with --format csv: write increments t_s,dthx,dthy,dthz,dvx,dvy,dvz "
                     "[s, rad, m/s] (play back with ?rotfmt=delta) instead of rates");
  command_
      ->add_option("--gyro-quantum-rad", gyro_quantum_rad_,
                   "delta-angle quantum [rad], [0, 0.01]; 0 = not quantised")
      ->capture_default_str();
  command_
      ->add_option("--accel-quantum-m-s", accel_quantum_m_s_,
                   "delta-velocity quantum [m/s], [0, 1]; 0 = not quantised")
      ->capture_default_str();
  // Coloured noise (docs/simulator.md): any level > 0 draws the frames from the increment
  // generator; not with --poses.
  command_
      ->add_option("--gyro-rrw", gyro_rrw_deg_h_sqrt_h_,
                   "gyro rate random walk [deg/h/sqrt(h)], [0, 100]; 0 = none")
      ->check(in_range(hal::sim::kGyroRrwRange))
      ->capture_default_str();
  command_
      ->add_option("--gyro-bias-instability", gyro_bias_instability_deg_h_,
                   "gyro bias instability, Gauss-Markov sigma per axis [deg/h], [0, 100]; "
                   "0 = none")
      ->check(in_range(hal::sim::kGyroBiasInstabilityRange))
      ->capture_default_str();
  command_
      ->add_option("--accel-bias-instability", accel_bias_instability_mg_,
                   "accelerometer bias instability, Gauss-Markov sigma per axis [mg], [0, 100]; "
                   "0 = none")
      ->check(in_range(hal::sim::kAccelBiasInstabilityRange))
      ->capture_default_str();
  command_
      ->add_option("--bias-tau", bias_correlation_time_s_,
                   "correlation time of both bias instabilities [s], [1, 1e6]")
      ->check(in_range(hal::sim::kCorrelationTimeRange))
      ->capture_default_str();
}

int SimulateCommand::execute() {
  hal::sim::SimConfig sim;
  sim.heading_deg = heading_deg_;
  sim.pitch_deg = pitch_deg_;
  sim.roll_deg = roll_deg_;
  sim.lat_deg = latitude_deg_;
  sim.height_m = height_m_;
  sim.arw_deg_sqrt_h = arw_deg_sqrt_h_;
  sim.accel_noise_mg_sqrt_hz = accel_noise_mg_sqrt_hz_;
  sim.gyro_bias_deg_h = axes(gyro_bias_deg_h_, "--gyro-bias");
  sim.accel_bias_mg = axes(accel_bias_mg_, "--accel-bias");
  sim.seed = seed_;
  sim.duration_s = duration_s_;
  sim.rate_hz = rate_hz_;
  if (!poses_.empty()) sim.poses = hal::sim::parse_pose_list(poses_, hold_s_, transition_s_);
  sim.gyro_quantum_rad = gyro_quantum_rad_;
  sim.accel_quantum_m_s = accel_quantum_m_s_;
  sim.gyro_rrw_deg_h_sqrt_h = gyro_rrw_deg_h_sqrt_h_;
  sim.gyro_bias_instability_deg_h = gyro_bias_instability_deg_h_;
  sim.accel_bias_instability_mg = accel_bias_instability_mg_;
  sim.bias_correlation_time_s = bias_correlation_time_s_;
  if (!trajectory_.empty()) {
    sim.trajectory = hal::sim::load_trajectory_yaml(trajectory_);
    if (command_->count("--heading") == 0) sim.heading_deg = sim.trajectory.heading_deg;
    if (command_->count("--pitch") == 0) sim.pitch_deg = sim.trajectory.pitch_deg;
    if (command_->count("--roll") == 0) sim.roll_deg = sim.trajectory.roll_deg;
  }
  hal::sim::apply_trajectory_options(motion_, sim.heading_deg, sim.trajectory);
  hal::sim::validate(sim);
  // The aiding sensors' settings are checked before anything is written.
  std::optional<hal::sim::AidingSensors> aiding;
  if (!dvl_.empty() || !depth_.empty()) {
    if (!sim.poses.empty())
      throw std::invalid_argument("--dvl/--depth cannot be used with --poses");
    aiding =
        trajectory_.empty() ? hal::sim::AidingSensors{} : hal::sim::load_aiding_yaml(trajectory_);
  }
  const hal::RecordingFormat format =
      format_.empty() ? hal::recording_format_for_path(out_) : hal::parse_recording_format(format_);
  if (increments_ && format != hal::RecordingFormat::kCsv) {
    throw std::invalid_argument("--increments needs --format csv (or a .csv --out)");
  }
  const std::uint64_t frames = increments_ ? hal::sim::write_increments_csv(sim, out_)
                                           : hal::sim::write_simulation(sim, out_, format);
  if (!truth_.empty()) {
    const hal::sim::TrajectoryModel model(hal::sim::effective_trajectory(sim));
    hal::sim::write_truth_csv(truth_, model, hal::sim::schedule_duration_s(sim));
    spdlog::info("wrote truth {}", truth_);
  }
  if (aiding) {
    const hal::sim::TrajectoryModel model(hal::sim::effective_trajectory(sim));
    const double duration_s = hal::sim::schedule_duration_s(sim);
    if (!dvl_.empty()) {
      hal::sim::DvlSimulator dvl(model, sim.lat_deg, sim.height_m, aiding->dvl, sim.seed);
      const std::uint64_t pings = hal::sim::write_dvl_csv(dvl_, dvl, duration_s);
      spdlog::info("wrote DVL {} ({} pings at {} Hz)", dvl_, pings, aiding->dvl.rate_hz);
    }
    if (!depth_.empty()) {
      hal::sim::DepthSimulator depth(model, sim.height_m, aiding->depth_sensor, sim.seed);
      const std::uint64_t readings = hal::sim::write_depth_csv(depth_, depth, duration_s);
      spdlog::info("wrote depth {} ({} readings at {} Hz)", depth_, readings,
                   aiding->depth_sensor.rate_hz);
    }
  }
  spdlog::info("wrote {} ({} frames, {} s at {} Hz, {}{})", out_, frames,
               hal::sim::schedule_duration_s(sim), rate_hz_, hal::to_string(format),
               sim.poses.empty() ? "" : ", " + std::to_string(sim.poses.size()) + " poses");
  return 0;
}

}  // namespace gyrocompass::app
