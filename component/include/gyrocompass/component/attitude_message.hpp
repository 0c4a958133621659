#pragma once

#include <gyrocompass.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>

#include "gyrocompass/estimator/alignment/static_aligner.hpp"

namespace gyrocompass::component {

/// Builds an Attitude from the aligner's solution: Euler angles, the quaternion of R_nb and the
/// estimator's (roll, pitch, yaw) covariance, copied row-major.
/// Without an estimate (attitude_valid false): zero angles, identity quaternion, covariance
/// diag(pi^2) (no information), never all zeros.
/// @param sensor_id key; the returned sample points into this string (keep it alive)
/// @param stamp     mapped device time of solution.t_ns (see StampClock)
[[nodiscard]] gyrocompass_Attitude make_attitude(const estimator::AlignmentSolution& solution,
                                                 const std::string& sensor_id,
                                                 const gyrocompass_Time& stamp) noexcept;

/// Unit quaternion of a body->NED rotation, Hamilton, sign chosen so that w >= 0.
[[nodiscard]] Eigen::Quaterniond quaternion_nb(const Eigen::Matrix3d& R_nb) noexcept;

/// The rotation matrix R_nb of an Attitude sample's quaternion (for consumers and tests).
[[nodiscard]] Eigen::Matrix3d rotation_nb(const gyrocompass_Attitude& attitude) noexcept;

}  // namespace gyrocompass::component
