#pragma once

#include <Eigen/Core>
#include <cstdint>

namespace gyrocompass::estimator {

/// One measurement handed to the estimator (body frame = IMU case axes).
struct ImuMeasurement {
  std::int64_t t_ns = 0;                                 ///< device time [ns]
  Eigen::Vector3d gyro_rad_s = Eigen::Vector3d::Zero();  ///< angular rate [rad/s]
  Eigen::Vector3d accel_m_s2 = Eigen::Vector3d::Zero();  ///< specific force [m/s^2]
  bool valid = true;                                     ///< all device status bits set
};

}  // namespace gyrocompass::estimator
