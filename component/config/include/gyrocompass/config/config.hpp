#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "gyrocompass/config/choices.hpp"
#include "gyrocompass/estimator/alignment/aligner.hpp"
#include "gyrocompass/estimator/alignment/filter_aligner.hpp"
#include "gyrocompass/estimator/alignment/static_aligner.hpp"
#include "gyrocompass/estimator/earth_model.hpp"

namespace gyrocompass::config {

/// Thrown by load_config()/validate(): the message names the file, the key, the bad value and
/// what is allowed, e.g. "site.yaml: position.latitude_deg = 95: out of range, allowed [-89, 89]
/// deg (line 3, column 17)". Errors found in a YAML text end with the line and column of the value.
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The optional NMEA 0183 output of `gyrocompass run` (docs/nmea.md).
struct NmeaConfig {
  bool enabled = false;  ///< send NMEA sentences
  /// udp://HOST:PORT or serial:///dev/ttyX[?baud=4800] (nmea::parse_destination)
  std::string destination = "udp://127.0.0.1:10110";
  double rate_hz = 1.0;  ///< sentence groups per second of device time, (0, 100]
  NmeaNotAligned when_not_aligned = NmeaNotAligned::kInvalid;  ///< invalid (empty HDT) | silent
  /// Talker id of HDT and THS: two upper-case letters ("HE" gyro north seeking, "IN" integrated
  /// navigation, "HC", "GP", ...); gpsd 3.22 drops $HE (docs/nmea.md).
  std::string talker = "HE";
  /// The sentences of one group, in the order sent; each of "hdt", "ths", "phtro", "pgyro",
  /// "rot", 1..5 of them without repeats. Kept as text: the schema checks each item at load and
  /// the runtime turns them into nmea::SentenceKind, an enum this library cannot link.
  std::vector<std::string> sentences = {"hdt", "phtro", "pgyro"};
};

/// The optional ROS 2 mirror of `gyrocompass run` (docs/interop.md): sensor_msgs/Imu on
/// rt/<namespace>/imu/data and std_msgs/Float64 on rt/<namespace>/heading.
struct Ros2Config {
  bool enabled = false;                       ///< publish the mirror topics
  std::string ros_namespace = "gyrocompass";  ///< ROS namespace, no leading "/", 1..64 chars
};

/// DDS Security (docs/security.md): file paths of the PKI and the signed documents made by
/// scripts/make-security.sh. All are needed when enabled.
struct SecurityConfig {
  bool enabled = false;              ///< run the participant with the Cyclone security plugins
  std::string identity_ca;           ///< identity CA certificate (PEM)
  std::string identity_certificate;  ///< this participant's certificate (PEM)
  std::string private_key;           ///< this participant's private key (PEM)
  std::string permissions_ca;        ///< permissions CA certificate (PEM)
  std::string governance;            ///< governance document signed by the permissions CA
  std::string permissions;           ///< permissions document signed by the permissions CA
};

/// The moving-base filter's own keys (alignment.method: filter), in the units of the YAML keys;
/// window, noise model and calibration biases are shared with the triad settings (alignment).
struct FilterSettings {
  double gyro_bias_prior_deg_h = 0.05;  ///< 1-sigma gyro bias left after calibration, [0, 36000]
  double accel_bias_prior_mg = 0.5;     ///< 1-sigma accelerometer bias left, [0, 1000]
  /// Lever arm from the base's centre of rotation to the IMU, body axes [m], each [-100, 100].
  Eigen::Vector3d lever_arm_m = Eigen::Vector3d::Zero();
  double lever_arm_sigma_m = 2.0;  ///< 1-sigma of the lever arm per axis [m], [0, 100]
};

/// Where the aiding sensors of the filter sit and how far their data is trusted (aiding.*), in
/// the units of the YAML keys; filter_config() turns them into estimator::AidingConfig.
struct AidingSettings {
  /// DVL mount: ZYX angles [roll, pitch, yaw] of the DVL frame in the body [deg], each
  /// [-180, 180]: R_bd = Rz(yaw) Ry(pitch) Rx(roll), v_b = R_bd v_d.
  Eigen::Vector3d dvl_mount_rpy_deg = Eigen::Vector3d::Zero();
  Eigen::Vector3d dvl_lever_arm_m = Eigen::Vector3d::Zero();  ///< IMU -> DVL, body [m]
  double dvl_scale_sigma = 0.002;  ///< 1-sigma DVL scale error [1], [0, 0.1]
  double dvl_timeout_s = 5.0;      ///< no ping used this long: unaided [s], (0, 600]
  Eigen::Vector3d depth_lever_arm_m = Eigen::Vector3d::Zero();  ///< IMU -> depth sensor [m]
  double max_age_s = 0.5;         ///< older inputs at a block's close are not used [s], (0, 5]
  double still_speed_m_s = 0.02;  ///< a ping below this lets a still block hold zero velocity
};

/// Everything `gyrocompass run` and `align` need. Defaults are the embedded defaults.
struct Config {
  /// Key of every published sample; 1..64 chars of [A-Za-z0-9_.-].
  std::string sensor_id = "gyrocompass";
  std::string source = "sim://";  ///< IMU source URI (see hal/source_uri.hpp); 1..1024 chars
  double latitude_deg = 49.0;     ///< geodetic latitude [deg], [-89, 89]
  double height_m = 0.0;          ///< height above WGS84 ellipsoid [m], [-12000, 20000]
  /// Averaging window, motion check and noise model. Noise in SI units (NoiseModel).
  estimator::AlignerConfig alignment;
  /// alignment.method: triad (StaticAligner) or filter (FilterAligner).
  estimator::AlignmentMethod alignment_method = estimator::AlignmentMethod::kFilter;
  FilterSettings filter;  ///< the filter's keys (alignment.*_prior_*, alignment.lever_arm_*)
  AidingSettings aiding;  ///< the filter's DVL and depth aiding (aiding.*)
  /// Calibration YAML (`gyrocompass calibrate --out`, tools/calibration_file.hpp); when set,
  /// its biases replace alignment.gyro_bias_rad_s / accel_bias_m_s2 (applied by the executable,
  /// which reads the file). "" = none; 0..4096 chars.
  std::string calibration_file;
  double heading_rate_hz = 10.0;  ///< Heading + Attitude publish rate [Hz], [0.1, 100]
  double health_rate_hz = 1.0;    ///< Health publish rate [Hz], [0.01, 10]
  /// Navigation publish rate [Hz] by device time, [0, 100]; 0 = not published (filter only).
  double navigation_rate_hz = 10.0;
  std::uint32_t domain_id = 0;  ///< DDS domain, [0, 232]
  NmeaConfig nmea;              ///< NMEA 0183 output (off by default)
  // DDS tether profile, ownership and the raw stream (docs/qos.md, docs/tether.md).
  /// Transport profile: default (CYCLONEDDS_URI as given) or tether (the shipped tether
  /// profile, packaging/cyclonedds-tether.xml, ahead of CYCLONEDDS_URI).
  DdsProfile dds_profile = DdsProfile::kDefault;
  Ownership ownership = Ownership::kShared;  ///< Heading/Attitude OWNERSHIP: shared or exclusive
  std::int32_t ownership_strength = 0;       ///< EXCLUSIVE: the strongest live writer wins, >= 0
  double imu_rate_hz = 0.0;                  ///< ImuSample rate [Hz], [0, 1000]; 0 = not published
  /// Attitude rate [Hz], [0, 100]: 0 = with every Heading (default); else on its own
  /// device-time grid and on every state change. 1 on a 100 kbit/s tether (docs/tether.md).
  double attitude_rate_hz = 0.0;
  Ros2Config ros2;          ///< ROS 2 mirror (off by default)
  SecurityConfig security;  ///< DDS Security (off by default)
};

/// Loads and validates a YAML file (schema in docs/configuration.md). Keys not given keep the
/// defaults of Config. Unknown keys, wrong types and out-of-range values throw ConfigError.
[[nodiscard]] Config load_config(const std::string& path);

/// Same, from YAML text; `origin` names the text in messages (a file name).
[[nodiscard]] Config parse_config(const std::string& yaml_text, const std::string& origin);

/// Range checks on a Config assembled in code or after CLI overrides; throws ConfigError naming
/// the key as it is spelled in YAML, in the YAML key's unit (noise in datasheet units).
void validate(const Config& config);
/// Same; messages start with "<origin>: " (e.g. "command line").
void validate(const Config& config, const std::string& origin);

/// Sets one key from its YAML text, e.g. set_key(c, "alignment.window_s", "60") or
/// set_key(c, "bias.gyro_rad_s", "[1e-6, 0, 0]"): the same type and range checks as a file, for
/// `--set KEY=VALUE` style CLI overrides. Checks across keys (block_s <= window_s) are left to
/// validate(), to be called once after all overrides. @throws ConfigError naming origin and key.
void set_key(Config& config, const std::string& key, const std::string& yaml_value,
             const std::string& origin = "command line");

/// set_key() from "KEY=VALUE" (split at the first '='; spaces around KEY are ignored).
void apply_override(Config& config, const std::string& assignment,
                    const std::string& origin = "command line");

/// The configuration as commented YAML, every key present (e.g. to persist captured biases);
/// parse_config(to_yaml(c), ...) == c for any valid c whose noise values came from datasheet units.
[[nodiscard]] std::string to_yaml(const Config& config);

/// The default configuration as commented YAML (a starting file to print or copy; it is
/// what component/config/gyrocompass.example.yaml holds and docs/configuration.md lists).
/// parse_config(default_config_yaml(), ...) == Config{}.
[[nodiscard]] std::string default_config_yaml();

/// The FilterAligner settings of `config`: window_s, noise and calibration biases from
/// config.alignment, priors and lever arm from config.filter, aiding from config.aiding
/// (converted to SI units; the DVL mount to R_bd = Rz(yaw) Ry(pitch) Rx(roll)).
[[nodiscard]] estimator::FilterConfig filter_config(const Config& config);

/// The aligner that config.alignment_method selects, built from the config.
/// @throws std::invalid_argument like the aligners' constructors.
[[nodiscard]] estimator::Aligner make_aligner(const Config& config,
                                              const estimator::EarthModel& earth);

/// Field-by-field exact comparison (doubles compared with ==).
[[nodiscard]] bool operator==(const Config& a, const Config& b) noexcept;

}  // namespace gyrocompass::config
