#pragma once

#include <gyrocompass.h>

#include <Eigen/Core>
#include <cstdint>
#include <string>

#include "gyrocompass/component/input_validation.hpp"

namespace gyrocompass::component {

// Validation of the aiding inputs (Velocity, Depth) of `gyrocompass run`: pure functions, no DDS,
// no logging, like validate_position(). A refused sample gets a reason naming the field, the
// value and what is allowed; the component logs and counts it (Health.velocities_rejected,
// depths_rejected). A sample flagged not valid (no bottom lock) passes with its values ignored:
// the filter counts it (velocities_invalid).

/// Limits of the aiding inputs.
inline constexpr double kMaxDvlSpeedM_s = 20.0;   ///< |v| of a ping [m/s]
inline constexpr double kMaxDvlSigmaM_s = 5.0;    ///< per-axis 1-sigma of a ping, (0, 5] m/s
inline constexpr double kMinDepthM = -100.0;      ///< above the surface (a sensor on a crane)
inline constexpr double kMaxDepthM = 12000.0;     ///< the deepest trench, with margin
inline constexpr double kMaxDepthSigmaM = 100.0;  ///< 1-sigma of a reading, (0, 100] m

/// A DVL ping that passed validation; the stamp is still on the wall clock.
struct VelocityPing {
  std::int64_t stamp_ns = 0;  ///< Velocity.stamp [ns since the POSIX epoch]
  bool valid = false;         ///< bottom lock; false: the values below are zero
  Eigen::Vector3d velocity_dvl_m_s = Eigen::Vector3d::Zero();  ///< DVL frame [m/s]
  Eigen::Vector3d sigma_m_s = Eigen::Vector3d::Zero();         ///< 1-sigma per axis [m/s]
  std::string source;                                          ///< Velocity.source (logged)
};

/// A depth reading that passed validation.
struct DepthReading {
  std::int64_t stamp_ns = 0;  ///< Depth.stamp [ns since the POSIX epoch]
  bool valid = false;         ///< false: the values below are zero
  double depth_m = 0.0;       ///< positive down [m]
  double sigma_m = 0.0;       ///< 1-sigma [m]
  std::string source;         ///< Depth.source (logged)
};

/// A stamp that is set (not 0) with nanosec in [0, 999999999]; "" when so, else why not.
[[nodiscard]] std::string check_stamp(const gyrocompass_Time& stamp);

/// Stamp set; when valid: every component finite, |velocity| <= 20 m/s, each sigma in (0, 5] m/s.
[[nodiscard]] Validated<VelocityPing> validate_velocity(const gyrocompass_Velocity& msg);
/// Stamp set; when valid: depth_m in [-100, 12000] m, sigma_m in (0, 100] m, finite.
[[nodiscard]] Validated<DepthReading> validate_depth(const gyrocompass_Depth& msg);

}  // namespace gyrocompass::component
