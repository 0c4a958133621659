#include "gyrocompass/hal/sim/sim_truth.hpp"

#include <Eigen/Geometry>
#include <GeographicLib/Constants.hpp>
#include <GeographicLib/NormalGravity.hpp>
#include <numbers>

#include "gyrocompass/common/units.hpp"
#include "gyrocompass/hal/standard_gravity.hpp"

namespace gyrocompass::hal::sim {
namespace {

using common::kRadPerDeg;
constexpr double kSecondsPerHour = 3600.0;
constexpr double kG0PerMilliG = 1e-3 * kStandardGravity_m_s2;  // [m/s^2 per mg]

}  // namespace

SimTruth sim_truth(const SimConfig& config) {
  SimTruth truth;
  truth.heading_rad = config.heading_deg * kRadPerDeg;
  truth.pitch_rad = config.pitch_deg * kRadPerDeg;
  truth.roll_rad = config.roll_deg * kRadPerDeg;
  truth.lat_rad = config.lat_deg * kRadPerDeg;
  truth.R_nb = (Eigen::AngleAxisd(truth.heading_rad, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(truth.pitch_rad, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(truth.roll_rad, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();

  truth.earth_rate_rad_s = GeographicLib::Constants::WGS84_omega<double>();
  truth.omega_ie_n = truth.earth_rate_rad_s *
                     Eigen::Vector3d(std::cos(truth.lat_rad), 0.0, -std::sin(truth.lat_rad));

  double gamma_north = 0.0;
  double gamma_up = 0.0;
  // Gravity() returns the normal potential U; the acceleration comes out in the arguments.
  (void)GeographicLib::NormalGravity::WGS84().Gravity(config.lat_deg, config.height_m, gamma_north,
                                                      gamma_up);
  truth.g_n = Eigen::Vector3d(gamma_north, 0.0, -gamma_up);  // gamma_up < 0: g_n points down
  truth.gravity_m_s2 = truth.g_n.norm();

  truth.gyro_rad_s = truth.R_nb.transpose() * truth.omega_ie_n;
  truth.accel_m_s2 = -(truth.R_nb.transpose() * truth.g_n);
  for (int axis = 0; axis < 3; ++axis) {
    const auto i = static_cast<std::size_t>(axis);
    truth.gyro_bias_rad_s[axis] = config.gyro_bias_deg_h[i] * kRadPerDeg / kSecondsPerHour;
    truth.accel_bias_m_s2[axis] = config.accel_bias_mg[i] * kG0PerMilliG;
  }
  return truth;
}

}  // namespace gyrocompass::hal::sim
