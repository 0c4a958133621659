#include <cstddef>

#include "gyrocompass/component/calibration_record.hpp"

namespace gyrocompass::component {

CalibrationRecord calibration_from_config(const config::Config& config) {
  CalibrationRecord record;
  record.gyro_bias_rad_s = config.alignment.gyro_bias_rad_s;
  record.accel_bias_m_s2 = config.alignment.accel_bias_m_s2;
  record.method = "config";
  return record;
}

gyrocompass_Calibration make_calibration(const CalibrationRecord& record,
                                         const std::string& sensor_id,
                                         gyrocompass_Time stamp) noexcept {
  gyrocompass_Calibration msg{};
  msg.sensor_id = const_cast<char*>(sensor_id.c_str());  // Cyclone only reads the strings
  msg.stamp = stamp;
  for (Eigen::Index i = 0; i < 3; ++i) {
    const auto k = static_cast<std::size_t>(i);
    msg.gyro_bias_rad_s[k] = record.gyro_bias_rad_s[i];
    msg.accel_bias_m_s2[k] = record.accel_bias_m_s2[i];
    msg.gyro_bias_std_rad_s[k] = record.gyro_bias_std_rad_s[i];
    msg.accel_bias_std_m_s2[k] = record.accel_bias_std_m_s2[i];
  }
  msg.method = const_cast<char*>(record.method.c_str());
  msg.poses = record.poses;
  return msg;
}

bool same_calibration(const CalibrationRecord& a, const CalibrationRecord& b) noexcept {
  return a.gyro_bias_rad_s == b.gyro_bias_rad_s && a.accel_bias_m_s2 == b.accel_bias_m_s2 &&
         a.gyro_bias_std_rad_s == b.gyro_bias_std_rad_s &&
         a.accel_bias_std_m_s2 == b.accel_bias_std_m_s2 && a.method == b.method &&
         a.poses == b.poses;
}

}  // namespace gyrocompass::component
