#pragma once

namespace gyrocompass::estimator {

/// White-noise densities of the IMU, per axis, in SI units.
struct NoiseModel {
  /// Gyro angle random walk [rad/sqrt(s)] (= rate noise density in rad/s/sqrt(Hz)).
  double gyro_arw_rad_sqrt_s = 0.0;
  /// Accelerometer velocity random walk [m/s/sqrt(s)] (= noise density in m/s^2/sqrt(Hz)).
  double accel_vrw_m_s_sqrt_s = 0.0;

  /// From datasheet units: ARW [deg/sqrt(h)], accelerometer noise density [mg/sqrt(Hz)].
  /// The mg -> m/s^2 step uses standard gravity g0 = 9.80665 m/s^2, the definition of the unit.
  [[nodiscard]] static NoiseModel from_datasheet(double gyro_arw_deg_sqrt_h,
                                                 double accel_noise_mg_sqrt_hz) noexcept;
  /// KVH 1750 class: ARW 0.012 deg/sqrt(h), accelerometer 0.12 mg/sqrt(Hz).
  [[nodiscard]] static NoiseModel kvh1750() noexcept { return from_datasheet(0.012, 0.12); }
};

}  // namespace gyrocompass::estimator
