#pragma once

#include <Eigen/Core>

#include "gyrocompass/estimator/noise_model.hpp"

namespace gyrocompass::estimator {

/// Predicted 1-sigma errors of a static alignment averaged over `averaging_s`.
struct AttitudeUncertainty {
  double roll_std_rad = 0.0;
  double pitch_std_rad = 0.0;
  double heading_std_rad = 0.0;
  /// Covariance of (roll, pitch, heading) errors [rad^2], row-major about those angles.
  /// Diagonal: the heading error's correlation with the tilt about north (the tan(lat) term)
  /// depends on the heading, which the model does not take; it is small and left out.
  Eigen::Matrix3d covariance_rpy_rad2 = Eigen::Matrix3d::Zero();
};

/// White-noise error model of the TRIAD alignment:
///   tilt sigma    = VRW / (sqrt(T) * g)
///   heading sigma = sqrt( (ARW / (sqrt(T) * Omega_e * cos(lat)))^2 + (tilt sigma * tan(lat))^2 )
/// The first heading term is the east gyro error over the horizontal earth rate; the second is
/// the levelling error leaking the vertical earth rate into east. Capped at pi (no information);
/// tilt sigmas are capped at pi/2. T <= 0, a non-finite latitude or a non-positive gravity or
/// earth rate give the caps.
/// @param averaging_s  averaging time T [s], > 0
/// @param latitude_rad geodetic latitude [rad]
[[nodiscard]] AttitudeUncertainty predict_uncertainty(const NoiseModel& noise, double averaging_s,
                                                      double latitude_rad, double gravity_m_s2,
                                                      double earth_rate_rad_s) noexcept;

}  // namespace gyrocompass::estimator
