calibration:
  gyro_bias_rad_s: [1e-6, 0, 0]
  accel_bias_m_s2: [0, 0.01, 0]
