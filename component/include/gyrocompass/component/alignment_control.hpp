#pragma once

#include <Eigen/Core>

#include "gyrocompass/config/config.hpp"
#include "gyrocompass/estimator/alignment/aligner.hpp"

namespace gyrocompass::component {

/// The component's configuration and aligner as its inputs (Command, Position, Velocity, Depth,
/// the calibration) see them: read-only views, and the few named changes an input may make.
/// The Component owns both and outlives this view; InputController holds only this, so every
/// change an input makes to the component is one of the methods below.
class AlignmentControl {
 public:
  AlignmentControl(config::Config& config, estimator::Aligner& aligner) noexcept
      : config_(config), aligner_(aligner) {}

  [[nodiscard]] const config::Config& config() const noexcept { return config_; }
  [[nodiscard]] const estimator::Aligner& aligner() const noexcept { return aligner_; }

  /// A new site (Position, Command set_position): the aligner's earth model first, then the
  /// configuration's latitude and height. @throws std::invalid_argument from EarthModel for
  /// values outside its ranges; nothing changed then.
  void set_site(double latitude_deg, double height_m);
  /// New sensor biases (a calibration): alignment.gyro_bias_rad_s and accel_bias_m_s2 of the
  /// configuration. The aligner keeps its biases until rebuild_aligner().
  void set_biases(const Eigen::Vector3d& gyro_bias_rad_s,
                  const Eigen::Vector3d& accel_bias_m_s2) noexcept;
  /// A new aligner from the configuration (config::make_aligner) at the current earth model:
  /// the alignment starts again with the configuration's biases. @throws like make_aligner.
  void rebuild_aligner();
  /// The alignment starts again (Command start_alignment, a calibration campaign).
  void restart_alignment() noexcept { aligner_.restart(); }
  /// Aiding for the filter; false when the aligner did not take it (estimator::Aligner).
  bool add_velocity(const estimator::VelocityMeasurement& v) noexcept {
    return aligner_.add_velocity(v);
  }
  bool add_depth(const estimator::DepthMeasurement& d) noexcept { return aligner_.add_depth(d); }

 private:
  config::Config& config_;
  estimator::Aligner& aligner_;
};

}  // namespace gyrocompass::component
