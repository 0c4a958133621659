#include "gyrocompass/runtime/nmea_output.hpp"

#include <spdlog/spdlog.h>

#include <Eigen/Core>
#include <cmath>
#include <stdexcept>
#include <string>

#include "gyrocompass/common/units.hpp"
#include "gyrocompass/nmea/destination.hpp"
#include "gyrocompass/nmea/sinks.hpp"

namespace gyrocompass::runtime {
using common::kDegPerRad;

std::unique_ptr<nmea::Output> make_nmea_output(const config::NmeaConfig& config, bool simulator) {
  if (!config.enabled) return nullptr;
  nmea::OutputOptions options{
      .rate_hz = config.rate_hz, .talker = config.talker, .simulator = simulator};
  nmea::Destination destination;
  std::string names;
  try {
    options.when_not_aligned = config.when_not_aligned == config::NmeaNotAligned::kSilent
                                   ? nmea::NotAligned::kSilent
                                   : nmea::NotAligned::kInvalid;
    options.sentences.clear();
    for (const std::string& name : config.sentences) {
      options.sentences.push_back(nmea::parse_sentence_kind(name));
      names += (names.empty() ? "" : ", ") + name;
    }
    destination = nmea::parse_destination(config.destination);
  } catch (const std::invalid_argument& e) {
    throw config::ConfigError(std::string("nmea: ") + e.what());
  }
  std::unique_ptr<nmea::Output> output;
  try {
    output = std::make_unique<nmea::Output>(options, nmea::open_sink(destination));
  } catch (const std::invalid_argument& e) {  // rate, talker, sentences
    throw config::ConfigError(std::string("nmea: ") + e.what());
  }
  spdlog::info("NMEA 0183 to {} at {} Hz (talker {}: {}; before ALIGNED: {}{})",
               nmea::to_string(destination), config.rate_hz, config.talker, names,
               nmea::to_string(options.when_not_aligned),
               simulator ? "; THS mode S, simulator" : "");
  return output;
}

nmea::Fix to_nmea_fix(const estimator::AlignmentSolution& solution,
                      const Eigen::Vector3d& omega_ie_n_rad_s) noexcept {
  using estimator::AlignmentState;
  const bool levelled = solution.attitude_valid && (solution.state == AlignmentState::kCollecting ||
                                                    estimator::is_aligned(solution.state));
  nmea::Fix fix;
  fix.aligned = levelled && estimator::is_aligned(solution.state);
  fix.attitude_valid = levelled;
  fix.heading_deg = common::heading_rad_to_deg(solution.attitude.heading_rad);
  fix.pitch_deg = solution.attitude.pitch_rad * kDegPerRad;
  fix.roll_deg = solution.attitude.roll_rad * kDegPerRad;
  fix.state = estimator::to_string(solution.state);
  if (levelled) fix.heading_std_deg = solution.uncertainty.heading_std_rad * kDegPerRad;
  fix.progress = solution.progress;
  fix.motion_restarts = solution.motion_restarts;
  fix.navigating = solution.state == AlignmentState::kNavigating;
  if (levelled) {
    // Body rate relative to NED, then the ZYX Euler rate of heading:
    // psi' = (sin(roll) w_y + cos(roll) w_z) / cos(pitch).
    const estimator::Attitude& a = solution.attitude;
    const Eigen::Vector3d w_nb_b = solution.gyro_mean_rad_s - a.R_nb.transpose() * omega_ie_n_rad_s;
    const double cos_pitch = std::cos(a.pitch_rad);
    if (std::abs(cos_pitch) > 1e-3) {
      const double rate_rad_s =
          (std::sin(a.roll_rad) * w_nb_b.y() + std::cos(a.roll_rad) * w_nb_b.z()) / cos_pitch;
      fix.rate_of_turn_deg_min = rate_rad_s * kDegPerRad * 60.0;
    }
  }
  return fix;
}

}  // namespace gyrocompass::runtime
