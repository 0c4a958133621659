#include "gyrocompass/runtime/imu_measurement.hpp"

namespace gyrocompass::runtime {

estimator::ImuMeasurement to_measurement(const hal::ImuSample& sample) noexcept {
  estimator::ImuMeasurement m;
  m.t_ns = sample.t_ns;
  m.gyro_rad_s = Eigen::Vector3d(sample.gyro_rad_s[0], sample.gyro_rad_s[1], sample.gyro_rad_s[2]);
  m.accel_m_s2 = Eigen::Vector3d(sample.accel_m_s2[0], sample.accel_m_s2[1], sample.accel_m_s2[2]);
  m.valid = sample.all_valid();
  return m;
}

}  // namespace gyrocompass::runtime
