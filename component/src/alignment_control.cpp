#include "gyrocompass/component/alignment_control.hpp"

#include "gyrocompass/estimator/earth_model.hpp"

namespace gyrocompass::component {

void AlignmentControl::set_site(double latitude_deg, double height_m) {
  aligner_.set_earth(estimator::EarthModel(latitude_deg, height_m));
  config_.latitude_deg = latitude_deg;
  config_.height_m = height_m;
}

void AlignmentControl::set_biases(const Eigen::Vector3d& gyro_bias_rad_s,
                                  const Eigen::Vector3d& accel_bias_m_s2) noexcept {
  config_.alignment.gyro_bias_rad_s = gyro_bias_rad_s;
  config_.alignment.accel_bias_m_s2 = accel_bias_m_s2;
}

void AlignmentControl::rebuild_aligner() {
  const estimator::EarthModel earth = aligner_.earth();
  aligner_ = config::make_aligner(config_, earth);
}

}  // namespace gyrocompass::component
