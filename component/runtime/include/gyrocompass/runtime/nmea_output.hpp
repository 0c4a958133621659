#pragma once

#include <memory>

#include "gyrocompass/config/config.hpp"
#include "gyrocompass/estimator/alignment/static_aligner.hpp"
#include "gyrocompass/nmea/output.hpp"

namespace gyrocompass::runtime {

/// The NMEA 0183 output configured by `nmea.*` (docs/nmea.md), or nullptr when nmea.enabled is
/// false. Opens the destination (resolves the UDP host, opens the serial port) once.
/// `simulator`: the IMU source is the simulator (THS mode S instead of A).
/// @throws config::ConfigError naming nmea.destination, nmea.talker or nmea.sentences and
///         what is allowed; std::runtime_error when the destination cannot
///         be opened.
[[nodiscard]] std::unique_ptr<nmea::Output> make_nmea_output(const config::NmeaConfig& config,
                                                             bool simulator = false);

/// The solution in NMEA terms: heading valid only when ALIGNED or NAVIGATING; pitch and roll
/// (and the predicted heading sigma) while the attitude is valid in COLLECTING, ALIGNED or
/// NAVIGATING. The rate of turn is the heading's rate from the mean body rate of the last block
/// with the earth's rotation (`omega_ie_n_rad_s`, NED) taken out.
[[nodiscard]] nmea::Fix to_nmea_fix(
    const estimator::AlignmentSolution& solution,
    const Eigen::Vector3d& omega_ie_n_rad_s = Eigen::Vector3d::Zero()) noexcept;

}  // namespace gyrocompass::runtime
