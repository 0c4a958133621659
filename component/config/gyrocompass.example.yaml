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

# north seeking: method, averaging window, motion check, filter priors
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
  # triad: static TRIAD over the window (still base only); filter: bias-estimating Kalman filter, still or moving base, north finding; one of triad, filter
  method: "filter"
  # filter: 1-sigma gyro bias left after calibration (per axis); [0, 36000] deg/h
  gyro_bias_prior_deg_h: 0.05
  # filter: 1-sigma accelerometer bias left after calibration (per axis); [0, 1000] mg
  accel_bias_prior_mg: 0.5
  # filter: lever arm (x, y, z) from the centre of rotation to the IMU, body axes; each in [-100, 100] m
  lever_arm_m: [0.0, 0.0, 0.0]
  # filter: 1-sigma uncertainty of the lever arm per axis; 0 = known; [0, 100] m
  lever_arm_sigma_m: 2.0

# filter aiding by the Velocity (DVL) and Depth inputs: mounting and trust
aiding:
  # filter: a Velocity or Depth older than this when a filter block closes is not used; (0, 5] s
  max_age_s: 0.5
  # filter: a DVL ping slower than this (and 3 sigma) lets a still-looking block hold zero velocity; [0, 1] m/s
  still_speed_m_s: 0.02
  # Doppler velocity log: mount rotation, lever arm, scale, timeout
  dvl:
    # DVL mount: ZYX angles (roll, pitch, yaw) of the DVL frame in the body frame, R_bd = Rz(yaw) Ry(pitch) Rx(roll), v_body = R_bd v_dvl; each in [-180, 180] deg
    mount_rpy_deg: [0.0, 0.0, 0.0]
    # lever arm (x, y, z) from the IMU to the DVL, body axes; each in [-100, 100] m
    lever_arm_m: [0.0, 0.0, 0.0]
    # 1-sigma DVL scale error; grows the position sigma with the distance travelled; [0, 0.1]
    scale_sigma: 0.002
    # no DVL ping (or depth) used for this long: Navigation is unaided again; (0, 600] s
    timeout_s: 5.0
  # pressure depth sensor
  depth:
    # lever arm (x, y, z) from the IMU to the depth sensor, body axes; each in [-100, 100] m
    lever_arm_m: [0.0, 0.0, 0.0]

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
  # Navigation rate (device time) while the filter runs; 0 = not published; 1 on a slow tether (docs/tether.md); [0, 100] Hz
  navigation_rate_hz: 10.0
  # Attitude rate (device time), plus every state change; 0 = with every Heading; 1 on a slow tether (docs/tether.md); [0, 100] Hz
  attitude_rate_hz: 0.0
  # raw ImuSample rate, decimated on the writer by device time, in the onboard partition; 0 = not published; [0, 1000] Hz
  imu_rate_hz: 0.0

# DDS participant: domain, transport profile, ownership
dds:
  # DDS domain; [0, 232]
  domain_id: 0
  # transport profile: default (CYCLONEDDS_URI as given) or tether (the shipped tether profile ahead of CYCLONEDDS_URI, docs/tether.md); one of default, tether
  profile: "default"
  # Heading/Attitude ownership: shared, or exclusive for redundant gyrocompasses (readers must ask for the same, docs/qos.md); one of shared, exclusive
  ownership: "shared"
  # exclusive ownership: readers follow the strongest live writer; [0, 2147483647]
  ownership_strength: 0

# NMEA 0183 output to a serial port or UDP (docs/nmea.md)
nmea:
  # send NMEA 0183 sentences (nmea.sentences) to nmea.destination; one of false, true
  enabled: "false"
  # udp://HOST:PORT (one datagram per sentence) or serial:///dev/ttyX?baud=4800 (4800..115200 baud, 8N1); 1..1024 chars
  destination: "udp://127.0.0.1:10110"
  # sentence groups per second of device time; (0, 100] Hz
  rate_hz: 1.0
  # before ALIGNED: invalid sends HDT with an empty heading, silent leaves HDT (and PHTRO without attitude) out; one of invalid, silent
  when_not_aligned: "invalid"
  # talker id of HDT and THS (HE gyro, IN integrated navigation, HC, GP, ...); gpsd 3.22 drops HE, reads IN and HC (docs/nmea.md); 2..2 chars of [A-Z]
  talker: "HE"
  # the sentences of one group, in the order sent: hdt (true heading), ths (true heading and mode), phtro (pitch, roll), pgyro (status), rot (rate of turn); 1..5 of hdt, ths, phtro, pgyro, rot, no repeats
  sentences: [hdt, phtro, pgyro]

# ROS 2 mirror topics (docs/interop.md)
ros2:
  # publish the ROS 2 mirror: sensor_msgs/Imu on rt/<namespace>/imu/data, std_msgs/Float64 on rt/<namespace>/heading and (filter) nav_msgs/Odometry on rt/<namespace>/odom (docs/interop.md); one of false, true
  enabled: "false"
  # ROS 2 namespace of the mirror topics, without leading slash; 1..64 chars of [A-Za-z0-9_/]
  namespace: "gyrocompass"

# DDS Security (docs/security.md)
security:
  # run with DDS Security (Cyclone plugins); needs every security file below (scripts/make-security.sh, docs/security.md); one of false, true
  enabled: "false"
  # identity CA certificate (PEM); file path, "" = none; 0..4096 chars
  identity_ca: ""
  # this participant's certificate (PEM), signed by the identity CA; file path, "" = none; 0..4096 chars
  identity_certificate: ""
  # this participant's private key (PEM); file path, "" = none; 0..4096 chars
  private_key: ""
  # permissions CA certificate (PEM); file path, "" = none; 0..4096 chars
  permissions_ca: ""
  # governance XML signed by the permissions CA (S/MIME); file path, "" = none; 0..4096 chars
  governance: ""
  # permissions XML signed by the permissions CA (S/MIME); file path, "" = none; 0..4096 chars
  permissions: ""
