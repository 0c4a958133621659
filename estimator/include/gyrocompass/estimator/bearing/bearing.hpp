#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace gyrocompass::estimator {

/// A point on the WGS84 ellipsoid.
struct GeodeticPoint {
  double latitude_deg = 0.0;   ///< geodetic latitude [deg], [-90, 90]
  double longitude_deg = 0.0;  ///< longitude [deg], [-540, 540]
};

/// Ground truth of a landmark sighting (paper Fig. 4b).
struct LandmarkBearing {
  double azimuth_rad = 0.0;  ///< azimuth observer -> landmark, clockwise from true north, [0, 2 pi)
  double distance_m = 0.0;   ///< geodesic distance [m]
};

/// Azimuth and distance from `observer` to `landmark` on the WGS84 ellipsoid
/// (GeographicLib::Geodesic::WGS84().Inverse, azimuth at the observer).
/// @throws std::invalid_argument for a latitude outside [-90, 90], a longitude outside
///         [-540, 540], non-finite values, or coincident points (no direction).
[[nodiscard]] LandmarkBearing landmark_bearing(const GeodeticPoint& observer,
                                               const GeodeticPoint& landmark);

/// Paper Eq. 9-10: the heading of the bearing tube's axis p_t^t = (1, 0, 0),
///   p_n = R_nb R_bt p_t,   beta = atan2(p_n,y, p_n,x)  (NED: clockwise from north), [0, 2 pi).
/// R_bt maps tube vectors to body vectors (the paper's R_t^b, fixed by the mechanical design).
[[nodiscard]] double tube_heading_rad(const Eigen::Matrix3d& R_nb,
                                      const Eigen::Matrix3d& R_bt) noexcept;

/// One bearing of a campaign: the tube heading measured by the gyrocompass and the ground truth.
struct BearingObservation {
  std::string name;           ///< e.g. the recording
  std::string landmark;       ///< which landmark (pairs are formed across landmarks)
  double measured_rad = 0.0;  ///< tube heading from the gyrocompass (Eq. 10) [rad]
  double truth_rad = 0.0;     ///< geodesic azimuth [rad]
};

/// A pair of bearings to different landmarks: the measured and the true angle between them.
/// The unknown tube-to-IMU misalignment adds the same angle to both bearings and drops out.
struct BearingPair {
  std::size_t first = 0;  ///< index into the observations
  std::size_t second = 0;
  double measured_delta_rad = 0.0;  ///< measured(second) - measured(first), (-pi, pi]
  double truth_delta_rad = 0.0;     ///< truth(second) - truth(first), (-pi, pi]
  double deviation_rad = 0.0;       ///< measured_delta - truth_delta, (-pi, pi]
};

/// Campaign evaluation as in the paper (section III.B).
struct BearingEvaluation {
  std::vector<BearingPair> pairs;       ///< every pair of observations of different landmarks
  double mean_abs_deviation_rad = 0.0;  ///< the paper's figure: mean |deviation| over the pairs
  double max_abs_deviation_rad = 0.0;
  double rms_deviation_rad = 0.0;
  /// The common offset: circular mean of measured - truth (misalignment plus mean error).
  double offset_rad = 0.0;
  /// Per observation, measured - truth - offset, (-pi, pi]: a misalignment-free error per
  /// bearing (one degree of freedom spent on the offset); the pair deviations are differences
  /// of these, so their spread is about sqrt(2) larger.
  std::vector<double> residual_rad;
  double residual_mean_abs_rad = 0.0;
  double residual_rms_rad = 0.0;
};

/// Pairs every two observations of different landmarks (i < j) and summarises the deviations.
/// Fewer than two landmarks: no pairs, zero deviations (the residuals are still computed).
[[nodiscard]] BearingEvaluation evaluate_bearings(std::span<const BearingObservation> observations);

}  // namespace gyrocompass::estimator
