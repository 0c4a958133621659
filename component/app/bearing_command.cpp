#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <numbers>

#include "gyrocompass/common/units.hpp"
#include "gyrocompass/estimator/bearing/bearing.hpp"
#include "gyrocompass/tools/bearing_campaign.hpp"
#include "gyrocompass/tools/calibration_file.hpp"
#include "tool_commands.hpp"

namespace gyrocompass::app {
namespace {

constexpr double kDeg = common::kRadPerDeg;

std::array<double, 3> three(const std::vector<double>& v, const char* flag) {
  if (v.size() == 1) return {v[0], v[0], v[0]};
  if (v.size() == 3) return {v[0], v[1], v[2]};
  throw std::invalid_argument(std::string(flag) + " takes one value (all axes) or three (x,y,z)");
}

estimator::GeodeticPoint point(const std::vector<double>& v, const char* flag) {
  if (v.size() != 2) throw std::invalid_argument(std::string(flag) + " takes LAT,LON in degrees");
  return {v[0], v[1]};
}

}  // namespace

BearingCommand::BearingCommand(CLI::App& parent) {
  command_ = parent.add_subcommand(
      "bearing",
      "Landmark-bearing accuracy evaluation (paper section III.B): ground-truth azimuths, "
      "campaign evaluation by differences of bearings, simulated example campaigns");
  command_->require_subcommand(1, 1);

  azimuth_ = command_->add_subcommand(
      "azimuth", "Ground-truth heading from an observer to a landmark (WGS84 geodesic)");
  azimuth_->add_option("--observer", observer_, "observer LAT,LON [deg]")
      ->delimiter(',')
      ->required();
  azimuth_->add_option("--landmark", landmark_, "landmark LAT,LON [deg]")
      ->delimiter(',')
      ->required();
  azimuth_->add_flag("--json", json_, "print exactly one JSON object on stdout");

  evaluate_ = command_->add_subcommand(
      "evaluate",
      "Heading of each recording of a campaign through the tube mount (Eq. 9-10), compared as "
      "differences between bearings so that the tube misalignment drops out");
  evaluate_
      ->add_option("--campaign", campaign_,
                   "CSV: recording,observer_lat_deg,observer_lon_deg,landmark_lat_deg,"
                   "landmark_lon_deg[,landmark] (paths relative to the CSV)")
      ->required();
  evaluate_->add_option(
      "--calibration", calibration_,
      "calibration YAML (gyrocompass calibrate --out) applied to every recording");
  evaluate_
      ->add_option("--tube-rpy", tube_rpy_deg_,
                   "tube -> body rotation R_bt as roll,pitch,yaw [deg] (ZYX), default 0,0,0")
      ->delimiter(',')
      ->expected(3);
  evaluate_->add_option("--window", window_s_, "averaging window per recording [s]")
      ->capture_default_str();
  evaluate_->add_option("--height", height_m_, "observer height above the ellipsoid [m]")
      ->capture_default_str();
  evaluate_->add_flag("--pairs", pairs_, "list every pair of bearings");
  evaluate_->add_flag("--json", json_, "print exactly one JSON object on stdout");

  simulate_ = command_->add_subcommand(
      "simulate",
      "Simulate a campaign from a landmark spec CSV (landmark,observer_lat_deg,observer_lon_deg,"
      "landmark_lat_deg,landmark_lon_deg,repeats): one KVH recording per bearing, campaign.csv, "
      "and a 12-pose calibration.kvh with the same biases");
  simulate_->add_option("--spec", spec_, "landmark spec CSV")->required();
  simulate_->add_flag("--json", json_, "print exactly one JSON object on stdout");
  simulate_->add_option("--out", out_dir_, "output directory (created)")->required();
  simulate_
      ->add_option("--tube-misalignment", misalignment_deg_,
                   "true tube-to-IMU yaw the evaluation does not know [deg]")
      ->capture_default_str();
  simulate_->add_option("--gyro-bias", gyro_bias_deg_h_, "gyro bias [deg/h]: one value or x,y,z")
      ->delimiter(',');
  simulate_
      ->add_option("--accel-bias", accel_bias_mg_, "accelerometer bias [mg]: one value or x,y,z")
      ->delimiter(',');
  simulate_->add_option("--seed", seed_, "noise and set-up seed")->capture_default_str();
  simulate_->add_option("--duration", duration_s_, "length of each bearing recording [s]")
      ->capture_default_str();
  simulate_
      ->add_option("--calibration-hold", calibration_hold_s_,
                   "hold per pose of calibration.kvh [s] (0: do not write it)")
      ->capture_default_str();
}

int BearingCommand::execute() {
  if (azimuth_->parsed()) return azimuth();
  if (evaluate_->parsed()) return evaluate();
  return simulate();
}

int BearingCommand::azimuth() {
  const auto observer = point(observer_, "--observer");
  const auto landmark = point(landmark_, "--landmark");
  const estimator::LandmarkBearing b = estimator::landmark_bearing(observer, landmark);
  if (json_) {
    std::cout << nlohmann::json{{"azimuth_deg", b.azimuth_rad / kDeg},
                                {"azimuth_rad", b.azimuth_rad},
                                {"distance_m", b.distance_m}}
                     .dump()
              << '\n';
  } else {
    std::printf("azimuth %.6f deg (clockwise from true north), distance %.3f m\n",
                b.azimuth_rad / kDeg, b.distance_m);
  }
  return 0;
}

int BearingCommand::evaluate() {
  tools::BearingCampaignOptions options;
  if (tube_rpy_deg_.size() != 3) throw std::invalid_argument("--tube-rpy takes roll,pitch,yaw");
  options.R_bt = (Eigen::AngleAxisd(tube_rpy_deg_[2] * kDeg, Eigen::Vector3d::UnitZ()) *
                  Eigen::AngleAxisd(tube_rpy_deg_[1] * kDeg, Eigen::Vector3d::UnitY()) *
                  Eigen::AngleAxisd(tube_rpy_deg_[0] * kDeg, Eigen::Vector3d::UnitX()))
                     .toRotationMatrix();
  options.height_m = height_m_;
  options.aligner.window_s = window_s_;
  if (!calibration_.empty()) options.calibration = tools::load_calibration(calibration_);
  const tools::BearingCampaignResult result = tools::evaluate_campaign(campaign_, options);
  if (json_) {
    std::cout << tools::campaign_json(result).dump() << '\n';
  } else {
    std::cout << tools::campaign_text(result, pairs_);
  }
  return 0;
}

int BearingCommand::simulate() {
  tools::CampaignSimulation sim;
  sim.tube_misalignment_deg = misalignment_deg_;
  sim.gyro_bias_deg_h = three(gyro_bias_deg_h_, "--gyro-bias");
  sim.accel_bias_mg = three(accel_bias_mg_, "--accel-bias");
  sim.seed = seed_;
  sim.duration_s = duration_s_;
  sim.calibration_hold_s = calibration_hold_s_;
  const tools::SimulatedCampaign out = tools::simulate_campaign(spec_, out_dir_, sim);
  if (json_) {
    std::cout << nlohmann::json{{"campaign_csv", out.campaign_csv},
                                {"calibration_kvh", out.calibration_kvh},
                                {"recordings", out.recordings}}
                     .dump()
              << '\n';
  } else {
    std::printf("wrote %zu recordings and %s%s%s\n", out.recordings, out.campaign_csv.c_str(),
                out.calibration_kvh.empty() ? "" : " and ", out.calibration_kvh.c_str());
  }
  return 0;
}

}  // namespace gyrocompass::app
