#include "gyrocompass/component/imu_measurement.hpp"

namespace gyrocompass::component {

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
