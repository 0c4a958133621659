#include "gyrocompass/component/imu_measurement.hpp"

namespace gyrocompass::component {

estimator::ImuMeasurement to_measurement(const hal::ImuSample& sample) noexcept {
  estimator::ImuMeasurement m;
  m.t_ns = sample.t_ns;
  m.gyro_rad_s = Eigen::Vector3d(sample.gyro_rad_s[0], sample.gyro_rad_s[1], sample.gyro_rad_s[2]);
  m.accel_m_s2 = Eigen::Vector3d(sample.accel_m_s2[0], sample.accel_m_s2[1], sample.accel_m_s2[2]);
  m.valid = sample.all_valid();
  return m;
}

gyrocompass_ImuSample make_imu_sample(const hal::ImuSample& sample, const std::string& sensor_id,
                                      const gyrocompass_Time& stamp) noexcept {
  gyrocompass_ImuSample msg{};
  msg.sensor_id = const_cast<char*>(sensor_id.c_str());  // Cyclone only reads it
  msg.stamp = stamp;
  msg.t_device_ns = sample.t_ns;
  for (std::size_t i = 0; i < 3; ++i) {
    msg.gyro_rad_s[i] = sample.gyro_rad_s[i];
    msg.accel_m_s2[i] = sample.accel_m_s2[i];
  }
  msg.temperature_c = sample.temperature_c;
  msg.status = sample.status;
  msg.sequence = sample.sequence;
  return msg;
}

}  // namespace gyrocompass::component
