#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "gyrocompass/estimator/alignment/static_aligner.hpp"
#include "gyrocompass/estimator/calibration/bias_calibration.hpp"
#include "gyrocompass/estimator/calibration/static_detector.hpp"
#include "gyrocompass/estimator/earth_model.hpp"

namespace gyrocompass::estimator {

/// State of a live calibration campaign (IDL CampaignState, same order and values).
enum class CampaignState : std::uint8_t {
  kIdle = 0,        ///< no campaign
  kCollecting = 1,  ///< collecting static poses; the prompt says what the operator should do
  kSucceeded = 2,   ///< solved; result() holds the biases
  kFailed = 3,      ///< refused (result().reason); the prompt says why
};
[[nodiscard]] const char* to_string(CampaignState state) noexcept;

/// Settings of a CalibrationCampaign.
struct CampaignConfig {
  /// Distinct static poses to collect before solving, [accelerometer parameters + 3, 100]
  /// (6 for the bias model).
  std::size_t poses_required = 12;
  /// A pose whose gravity direction (in the body) is within this angle of an earlier pose's
  /// is not counted: it adds little to the accelerometer fit [deg], [0, 90].
  double min_separation_deg = 10.0;
  StaticDetectorConfig detector;   ///< segmentation (min_pose_s, trim_s, thresholds, noise)
  CalibrationOptions calibration;  ///< method, model, conditioning limit
};

/// What the operator is told, as Health carries it.
struct CampaignProgress {
  CampaignState state = CampaignState::kIdle;
  std::size_t poses_collected = 0;
  std::size_t poses_required = 0;
  /// "hold still: 12 s more in this orientation (pose 3 of 12)", "rotate to a new orientation
  /// (3 of 12 poses collected)", "hold still in a new orientation ...", the result or the
  /// reason of a refusal.
  std::string prompt;
};

/// A multi-position calibration run live, sample by sample: the operator turns the IMU into
/// poses_required distinct orientations and holds each still; the static detector finds the
/// poses, and once enough distinct poses are in (the last one held for min_pose_s + 2 trim_s)
/// the biases are solved with calibrate_biases(). Feed raw measurements (no bias removed).
/// Never throws after construction.
class CalibrationCampaign {
 public:
  /// @throws std::invalid_argument for settings out of range (naming the field).
  CalibrationCampaign(const CampaignConfig& config, const EarthModel& earth);

  /// Feeds one measurement; returns true exactly once, with the sample that ended the campaign
  /// (state kSucceeded or kFailed). Samples after the end are ignored.
  bool add(const ImuMeasurement& m) noexcept;

  [[nodiscard]] const CampaignProgress& progress() const noexcept { return progress_; }
  /// Valid once the state is kSucceeded or kFailed.
  [[nodiscard]] const CalibrationResult& result() const noexcept { return result_; }
  /// The distinct poses collected so far, in time order.
  [[nodiscard]] const std::vector<StaticPose>& poses() const noexcept { return poses_; }

 private:
  void take_new_poses() noexcept;
  void solve() noexcept;
  void update_prompt() noexcept;

  CampaignConfig config_;
  EarthModel earth_;
  StaticDetector detector_;
  std::vector<StaticPose> poses_;  // distinct poses
  std::size_t detector_poses_seen_ = 0;
  std::size_t duplicates_ = 0;
  double hold_needed_s_ = 0.0;  // still time that makes a pose: min_pose_s + 2 trim + a block
  CampaignProgress progress_;
  CalibrationResult result_;
};

}  // namespace gyrocompass::estimator
