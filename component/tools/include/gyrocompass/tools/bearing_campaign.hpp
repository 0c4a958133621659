#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "gyrocompass/estimator/alignment/static_aligner.hpp"
#include "gyrocompass/estimator/bearing/bearing.hpp"
#include "gyrocompass/tools/calibration_file.hpp"

namespace gyrocompass::tools {

/// One row of a campaign CSV: a recording taken with the bearing tube on a landmark.
/// Columns (header row required, any order, extra columns ignored): recording,
/// observer_lat_deg, observer_lon_deg, landmark_lat_deg, landmark_lon_deg, landmark (optional:
/// the name; rows without one are told apart by their coordinates). Blank lines and lines
/// starting with '#' are skipped.
struct CampaignRow {
  std::string recording;  ///< a source URI, or a path relative to the CSV's directory
  estimator::GeodeticPoint observer;
  estimator::GeodeticPoint landmark;
  std::string landmark_name;
  std::size_t line = 0;  ///< in the CSV, for messages
};

/// Thrown for a malformed CSV: names the file, the line and the column.
class CampaignError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

[[nodiscard]] std::vector<CampaignRow> read_campaign_csv(const std::string& path);

/// How the recordings of a campaign are turned into tube headings.
struct BearingCampaignOptions {
  /// Tube -> body rotation (the paper's R_t^b), from the mechanical design.
  Eigen::Matrix3d R_bt = Eigen::Matrix3d::Identity();
  double height_m = 0.0;  ///< observer height above the ellipsoid [m] (latitude: the CSV's)
  /// Aligner settings (window, noise, motion check); biases come from `calibration` if given.
  estimator::AlignerConfig aligner;
  std::optional<CalibrationFile> calibration;
};

/// A recording's bearing: measured tube heading (Eq. 9-10) and ground truth (geodesic).
struct RecordingBearing {
  CampaignRow row;
  std::string uri;
  estimator::AlignmentState state = estimator::AlignmentState::kWaiting;
  double averaging_s = 0.0;
  double measured_rad = 0.0;
  double heading_std_rad = 0.0;  ///< predicted white-noise sigma of the heading
  double truth_rad = 0.0;
  double distance_m = 0.0;
};

struct BearingCampaignResult {
  std::vector<RecordingBearing> recordings;
  estimator::BearingEvaluation evaluation;
  bool calibrated = false;
};

/// Aligns every recording (StaticAligner over the whole recording, the last window_s) and
/// evaluates the bearings pairwise (estimator::evaluate_bearings).
/// @throws CampaignError / hal::SourceError / std::runtime_error naming the row at fault (a
///         recording that cannot be opened or never reaches a valid attitude).
[[nodiscard]] BearingCampaignResult evaluate_campaign(const std::string& csv_path,
                                                      const BearingCampaignOptions& options);

/// Table of recordings and pairs, then the mean absolute pair deviation (the paper's number).
[[nodiscard]] std::string campaign_text(const BearingCampaignResult& result, bool list_pairs);
[[nodiscard]] nlohmann::json campaign_json(const BearingCampaignResult& result);

/// A landmark of a simulated example campaign (spec CSV columns: landmark, observer_lat_deg,
/// observer_lon_deg, landmark_lat_deg, landmark_lon_deg, repeats).
struct LandmarkSpec {
  std::string name;
  estimator::GeodeticPoint observer;
  estimator::GeodeticPoint landmark;
  int repeats = 3;  ///< bearings taken on it, [1, 100]
  std::size_t line = 0;
};
[[nodiscard]] std::vector<LandmarkSpec> read_landmark_spec(const std::string& path);

/// How an example campaign is simulated.
struct CampaignSimulation {
  /// True tube-to-IMU yaw misalignment [deg] that the evaluation does not know (it assumes
  /// R_bt = I); it must drop out of the pair deviations.
  double tube_misalignment_deg = 1.5;
  std::array<double, 3> gyro_bias_deg_h{1.0, -0.8, 1.2};  ///< same for every recording
  std::array<double, 3> accel_bias_mg{2.0, -1.5, 2.5};
  double arw_deg_sqrt_h = 0.012;
  double accel_noise_mg_sqrt_hz = 0.12;
  double duration_s = 30.0;        ///< per bearing [s]
  std::uint64_t seed = 1;          ///< bearing k gets seed + k; setups (tilt, roll) from it too
  double max_roll_deg = 5.0;       ///< uniform in [-max, max]
  double max_elevation_deg = 2.0;  ///< tube elevation, uniform in [-max, max]
  /// Also write calibration.kvh: the 12-pose campaign with the same biases (0 = none).
  double calibration_hold_s = 60.0;
};

/// What simulate_campaign() wrote.
struct SimulatedCampaign {
  std::string campaign_csv;     ///< OUT/campaign.csv (recording paths relative to OUT)
  std::string calibration_kvh;  ///< OUT/calibration.kvh (empty when not written)
  std::size_t recordings = 0;
};

/// Simulates one 30 s recording per bearing (the tube pointing at the landmark through the
/// misaligned mount, random roll and elevation), writes them as KVH Format A files into
/// `out_dir` (created) with campaign.csv, and optionally a calibration recording.
/// @throws CampaignError / hal::SourceError for a bad spec or an I/O error.
SimulatedCampaign simulate_campaign(const std::string& spec_path, const std::string& out_dir,
                                    const CampaignSimulation& simulation);

}  // namespace gyrocompass::tools
