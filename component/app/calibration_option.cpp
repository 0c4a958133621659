#include "calibration_option.hpp"

#include <spdlog/spdlog.h>

#include <cstdio>
#include <ctime>

namespace gyrocompass::app {

namespace {

// "2024-05-01T12:00:00Z" -> ns since the POSIX epoch; 0 when it is not that form.
std::int64_t utc_ns(const std::string& iso) {
  std::tm tm{};
  char zone = 0;
  if (std::sscanf(iso.c_str(), "%4d-%2d-%2dT%2d:%2d:%2d%c", &tm.tm_year, &tm.tm_mon, &tm.tm_mday,
                  &tm.tm_hour, &tm.tm_min, &tm.tm_sec, &zone) != 7 ||
      zone != 'Z') {
    return 0;
  }
  tm.tm_year -= 1900;
  tm.tm_mon -= 1;
  const std::time_t t = ::timegm(&tm);
  return t < 0 ? 0 : static_cast<std::int64_t>(t) * 1000000000;
}

}  // namespace

std::optional<tools::CalibrationFile> apply_configured_calibration(config::Config& config) {
  if (config.calibration_file.empty()) return std::nullopt;
  tools::CalibrationFile file = tools::load_calibration(config.calibration_file);
  tools::apply_calibration(file, config);
  spdlog::info(
      "calibration {} ({}, {} poses): gyro bias [{:.3e}, {:.3e}, {:.3e}] rad/s, accel "
      "bias [{:.3e}, {:.3e}, {:.3e}] m/s^2",
      config.calibration_file, file.method, file.poses, file.gyro_bias_rad_s.x(),
      file.gyro_bias_rad_s.y(), file.gyro_bias_rad_s.z(), file.accel_bias_m_s2.x(),
      file.accel_bias_m_s2.y(), file.accel_bias_m_s2.z());
  return file;
}

component::CalibrationRecord calibration_record(const tools::CalibrationFile& file) {
  component::CalibrationRecord record;
  record.gyro_bias_rad_s = file.gyro_bias_rad_s;
  record.gyro_bias_std_rad_s = file.gyro_bias_std_rad_s;
  record.accel_bias_m_s2 = file.accel_bias_m_s2;
  record.accel_bias_std_m_s2 = file.accel_bias_std_m_s2;
  record.method = file.method;
  record.poses = file.poses;
  record.computed_wall_ns = utc_ns(file.created_utc);
  return record;
}

}  // namespace gyrocompass::app
