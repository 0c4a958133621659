#include "gyrocompass/estimator/calibration/calibration_campaign.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace gyrocompass::estimator {

namespace {

constexpr std::size_t kMaxPoses = 100;

std::size_t accel_parameters(AccelModel model) noexcept {
  return model == AccelModel::kScaleMisalignment ? 9 : 3;
}

double angle_deg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) noexcept {
  const double c = a.normalized().dot(b.normalized());
  return std::acos(std::clamp(c, -1.0, 1.0)) * 180.0 / std::numbers::pi;
}

std::string count_text(std::size_t n, std::size_t of) {
  return std::to_string(n) + " of " + std::to_string(of) + " poses collected";
}

}  // namespace

const char* to_string(CampaignState state) noexcept {
  switch (state) {
    case CampaignState::kIdle:
      return "IDLE";
    case CampaignState::kCollecting:
      return "COLLECTING";
    case CampaignState::kSucceeded:
      return "SUCCEEDED";
    case CampaignState::kFailed:
      return "FAILED";
  }
  return "?";
}

CalibrationCampaign::CalibrationCampaign(const CampaignConfig& config, const EarthModel& earth)
    : config_(config), earth_(earth), detector_(config.detector, earth) {
  const std::size_t least = accel_parameters(config.calibration.accel_model) + 3;
  if (config.poses_required < least || config.poses_required > kMaxPoses) {
    throw std::invalid_argument(
        "campaign poses_required = " + std::to_string(config.poses_required) + ": allowed [" +
        std::to_string(least) + ", " + std::to_string(kMaxPoses) + "]");
  }
  if (!(config.min_separation_deg >= 0.0 && config.min_separation_deg <= 90.0)) {
    throw std::invalid_argument(
        "campaign min_separation_deg = " + std::to_string(config.min_separation_deg) +
        ": allowed [0, 90] deg");
  }
  // The options are checked here (calibrate_biases throws for options out of range); with no
  // poses it refuses without solving.
  (void)calibrate_biases({}, earth_, config_.calibration);
  const double block_s = config.detector.block_s;
  const double trim_s = std::ceil(config.detector.trim_s / block_s) * block_s;
  hold_needed_s_ = config.detector.min_pose_s + 2.0 * trim_s + block_s;
  poses_.reserve(config.poses_required);
  progress_.state = CampaignState::kCollecting;
  progress_.poses_required = config.poses_required;
  update_prompt();
}

void CalibrationCampaign::take_new_poses() noexcept {
  const std::vector<StaticPose>& found = detector_.poses();
  for (; detector_poses_seen_ < found.size(); ++detector_poses_seen_) {
    const StaticPose& pose = found[detector_poses_seen_];
    const bool distinct = std::none_of(poses_.begin(), poses_.end(), [&](const StaticPose& p) {
      return angle_deg(p.accel_mean_m_s2, pose.accel_mean_m_s2) < config_.min_separation_deg;
    });
    if (distinct && poses_.size() < config_.poses_required) {
      poses_.push_back(pose);  // capacity reserved: no allocation
    } else if (!distinct) {
      ++duplicates_;
    }
  }
  progress_.poses_collected = poses_.size();
}

void CalibrationCampaign::solve() noexcept {
  try {
    result_ = calibrate_biases(poses_, earth_, config_.calibration);
  } catch (const std::exception& e) {
    result_ = CalibrationResult{};
    result_.reason = e.what();
  }
  progress_.state = result_.ok ? CampaignState::kSucceeded : CampaignState::kFailed;
  try {
    if (result_.ok) {
      const double to_deg_h = 180.0 / std::numbers::pi * 3600.0;
      progress_.prompt = "calibrated from " + std::to_string(poses_.size()) +
                         " poses: gyro bias [" +
                         std::to_string(result_.gyro_bias_rad_s.x() * to_deg_h) + ", " +
                         std::to_string(result_.gyro_bias_rad_s.y() * to_deg_h) + ", " +
                         std::to_string(result_.gyro_bias_rad_s.z() * to_deg_h) + "] deg/h";
    } else {
      progress_.prompt = "calibration refused: " + result_.reason;
    }
  } catch (...) {
    progress_.prompt.clear();
  }
}

void CalibrationCampaign::update_prompt() noexcept {
  const std::size_t n = poses_.size();
  const std::size_t of = config_.poses_required;
  const double still_s = detector_.open_still_s();
  try {
    if (still_s <= 0.0) {
      progress_.prompt =
          duplicates_ > 0 && n > 0
              ? "rotate to a new orientation: the last one repeated an earlier pose (" +
                    count_text(n, of) + ")"
              : "hold still in a new orientation (" + count_text(n, of) + ")";
    } else if (still_s < hold_needed_s_) {
      const auto left_s = static_cast<long>(std::ceil(hold_needed_s_ - still_s));
      progress_.prompt = "hold still: " + std::to_string(left_s) +
                         " s more in this orientation (pose " + std::to_string(n + 1) + " of " +
                         std::to_string(of) + ")";
    } else {
      progress_.prompt = "rotate to a new orientation (pose " + std::to_string(n + 1) + " of " +
                         std::to_string(of) + " held long enough)";
    }
  } catch (...) {
    progress_.prompt.clear();
  }
}

bool CalibrationCampaign::add(const ImuMeasurement& m) noexcept {
  if (progress_.state != CampaignState::kCollecting) return false;
  const double still_before_s = detector_.open_still_s();
  const std::size_t duplicates_before = duplicates_;
  const std::size_t poses_before = poses_.size();
  detector_.add(m);
  take_new_poses();
  if (poses_.size() < config_.poses_required && poses_.size() + 1 == config_.poses_required &&
      detector_.open_still_s() >= hold_needed_s_) {
    // The last pose: held long enough, close it now rather than waiting for the next turn.
    detector_.finish();
    take_new_poses();
  }
  if (poses_.size() >= config_.poses_required) {
    solve();
    return true;
  }
  // The prompt changes with whole seconds of holding, a pose, or the start/end of a still run.
  const double still_s = detector_.open_still_s();
  if (std::floor(still_s) != std::floor(still_before_s) ||
      (still_s > 0.0) != (still_before_s > 0.0) || poses_.size() != poses_before ||
      duplicates_ != duplicates_before) {
    update_prompt();
  }
  return false;
}

}  // namespace gyrocompass::estimator
