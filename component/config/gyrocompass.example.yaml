# gyrocompass configuration: the defaults (config::default_config_yaml()).
# Every key is optional: a key left out keeps the default shown here. Units are
# part of the key names; each value is checked at load against the range given
# (docs/configuration.md).

# key of every published sample (the DDS instance key); 1..64 chars of [A-Za-z0-9_.-]
sensor_id: "gyrocompass"
# IMU source URI, parsed by the HAL (sim://, file:///run.kvh, ...); 1..1024 chars
source: "sim://"

# where the IMU is
position:
  # geodetic latitude (WGS84); north seeking degrades as sec(latitude); [-89, 89] deg
  latitude_deg: 49.0
  # height above the WGS84 ellipsoid; [-12000, 20000] m
  height_m: 0.0

# static alignment: averaging window and motion check
alignment:
  # averaging time until ALIGNED, then the length of the sliding window; [1, 3600] s
  window_s: 30.0
  # block length of the motion check and the sliding window; [0.01, 1] s, <= alignment.window_s
  block_s: 0.1
  # a block mean this many predicted sigmas from the window mean is motion; [3, 100]
  motion_k_sigma: 8.0
  # smallest gyro step called motion; [0, 1] rad/s
  motion_gyro_floor_rad_s: 2.0e-5
  # smallest accelerometer step called motion; [0, 10] m/s^2
  motion_accel_floor_m_s2: 0.005
  # allowed relative difference of |mean accel| from normal gravity; (0, 1]
  gravity_tolerance: 0.05

# IMU white noise, in datasheet units (KVH 1750 defaults)
noise:
  # gyro angle random walk (datasheet units; stored in rad/sqrt(s)); (0, 10] deg/sqrt(h)
  gyro_arw_deg_sqrt_h: 0.012
  # accelerometer noise density (datasheet units; stored in m/s^2/sqrt(Hz)); (0, 100] mg/sqrt(Hz)
  accel_noise_mg_sqrt_hz: 0.12

# sensor biases, e.g. captured at start-up and persisted
bias:
  # gyro bias (x, y, z), subtracted from every sample; each in [-0.01, 0.01] rad/s
  gyro_rad_s: [0.0, 0.0, 0.0]
  # accelerometer bias (x, y, z), subtracted from every sample; each in [-1, 1] m/s^2
  accel_m_s2: [0.0, 0.0, 0.0]
  # calibration YAML (gyrocompass calibrate --out) whose biases replace bias.gyro_rad_s and bias.accel_m_s2; "" = none; 0..4096 chars
  calibration_file: ""

# DDS publish rates
publish:
  # Heading and Attitude publish rate; [0.1, 100] Hz
  heading_rate_hz: 10.0
  # Health publish rate; [0.01, 10] Hz
  health_rate_hz: 1.0

# DDS participant
dds:
  # DDS domain; [0, 232]
  domain_id: 0
