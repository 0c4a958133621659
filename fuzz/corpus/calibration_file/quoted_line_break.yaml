# gyrocompass calibration
calibration:
  method: multi-positxo(nоооооооооооооооооооооооооооооооооооооооооооооооооооооооооооооо                                                  оо
  accel_model: scale_misalignment
  source: "kvh on:
 ulti-po╧itiррррррррррррррррibration
calibration:

  gyro_bbration:
  :00Z"
  latitude_deg: 49.0
  height_m: 120.5
  poses: 12
  gyro_bias_rad_s: [1.2e-06, -3.4e-07, 5.6e-07]
  gyro_bias_std_rad_s: [1e-08, 1e-08, 1e-08]
  accel_bias_m_s2: [0.0012, -0.0034, 0.0056]
  accel_bias_std_m_s2: [1e-05 ,1e-05, 1e-05]
  accel_matrix:
    - [1.0001, 0.0002, -0.0001]
    - [0.0, 0.9998, 0.0003]
    - [0.0001, 0.0, 1.0002]
  gyro_residual_rms_rad_s: 2.1e-07