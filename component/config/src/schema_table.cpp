#include "schema_table.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string_view>
#include <system_error>
#include <type_traits>

#include "gyrocompass/estimator/alignment/aligner.hpp"
#include "gyrocompass/estimator/noise_model.hpp"

namespace gyrocompass::config::detail {
namespace {

using estimator::NoiseModel;

bool sensor_id_char(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' ||
         c == '.' || c == '-';
}

// A ROS 2 namespace as one or more "/"-separated tokens of [A-Za-z0-9_] (no leading slash).
bool upper_case_letter(char c) { return c >= 'A' && c <= 'Z'; }

std::string join_list(const std::vector<std::string>& items) {
  std::string out;
  for (const std::string& item : items) {
    if (!out.empty()) out += ',';
    out += item;
  }
  return out;
}

bool ros_namespace_char(char c) { return sensor_id_char(c) && c != '.' && c != '-'; }
bool ros_namespace_or_slash_char(char c) { return ros_namespace_char(c) || c == '/'; }

// Noise is stored in SI units (NoiseModel) but configured in datasheet units. Setting goes through
// NoiseModel::from_datasheet; reading back divides by the SI value of one datasheet unit, so the
// conversion constants live in one place (the estimator).
double gyro_arw_deg_sqrt_h(const Config& c) {
  return c.alignment.noise.gyro_arw_rad_sqrt_s /
         NoiseModel::from_datasheet(1.0, 1.0).gyro_arw_rad_sqrt_s;
}
void set_gyro_arw_deg_sqrt_h(Config& c, double v) {
  c.alignment.noise.gyro_arw_rad_sqrt_s = NoiseModel::from_datasheet(v, 1.0).gyro_arw_rad_sqrt_s;
}
double accel_noise_mg_sqrt_hz(const Config& c) {
  return c.alignment.noise.accel_vrw_m_s_sqrt_s /
         NoiseModel::from_datasheet(1.0, 1.0).accel_vrw_m_s_sqrt_s;
}
void set_accel_noise_mg_sqrt_hz(Config& c, double v) {
  c.alignment.noise.accel_vrw_m_s_sqrt_s = NoiseModel::from_datasheet(1.0, v).accel_vrw_m_s_sqrt_s;
}

constexpr Bounds closed(double lo, double hi) { return {lo, hi, false, false}; }
constexpr Bounds left_open(double lo, double hi) { return {lo, hi, true, false}; }

// Accessor pairs for a plain member of Config; `member` is an expression on `c`.
#define GC_NUMBER(member)                                           \
  .get_number = [](const Config& c) -> double { return (member); }, \
  .set_number = [](Config& c, double v) { (member) = v; }
#define GC_VECTOR(member)                                                    \
  .get_vector = [](const Config& c) -> Eigen::Vector3d { return (member); }, \
  .set_vector = [](Config& c, const Eigen::Vector3d& v) { (member) = v; }

// The words of the enumerated keys (choices.hpp), indexed by the enum's value.
constexpr std::array<std::string_view, 2> kDdsProfiles = {"default", "tether"};
constexpr std::array<std::string_view, 2> kBooleans = {"false", "true"};
constexpr std::array<std::string_view, 2> kNmeaNotAligned = {"invalid", "silent"};
constexpr std::array<std::string_view, 5> kNmeaSentences = {"hdt", "ths", "phtro", "pgyro", "rot"};
constexpr std::array<std::string_view, 2> kOwnershipKinds = {"shared", "exclusive"};
constexpr std::array<std::string_view, 2> kAlignmentMethods = {"triad", "filter"};

template <typename Enum, std::size_t N>
std::string_view word_of(const std::array<std::string_view, N>& words, Enum value) noexcept {
  const auto i = static_cast<std::size_t>(value);
  return i < N ? words[i] : std::string_view{"?"};
}

template <typename Enum, std::size_t N>
std::optional<Enum> value_of(const std::array<std::string_view, N>& words,
                             std::string_view text) noexcept {
  for (std::size_t i = 0; i < N; ++i) {
    if (words[i] == text) return static_cast<Enum>(i);
  }
  return std::nullopt;
}

// Accessor pair of an enumerated key: `member` of `c` and its words. The choices were checked
// before set_string, so the parse cannot fail there.
#define GC_CHOICE(member, words)                                                             \
  .choices = (words),                                                                        \
  .get_string = [](const Config& c) { return std::string(word_of((words), (member))); },     \
  .set_string = [](Config& c, const std::string& v) {                                        \
    (member) = value_of<std::remove_cvref_t<decltype(member)>>((words), v).value_or(member); \
  }

// THE schema. Order = order in files and docs; keep the keys of a section together.
const std::array kEntries = {
    Entry{.key = "sensor_id",
          .kind = Kind::kString,
          .bounds = closed(1, 64),
          .description = "key of every published sample (the DDS instance key)",
          .charset = "A-Za-z0-9_.-",
          .char_ok = &sensor_id_char,
          .get_string = [](const Config& c) { return c.sensor_id; },
          .set_string = [](Config& c, const std::string& v) { c.sensor_id = v; }},
    Entry{.key = "source",
          .kind = Kind::kString,
          .bounds = closed(1, 1024),
          .description = "IMU source URI, parsed by the HAL (sim://, file:///run.kvh, ...)",
          .get_string = [](const Config& c) { return c.source; },
          .set_string = [](Config& c, const std::string& v) { c.source = v; }},
    Entry{.key = "position.latitude_deg",
          .bounds = closed(-89, 89),
          .unit = "deg",
          .description = "geodetic latitude (WGS84); north seeking degrades as sec(latitude)",
          GC_NUMBER(c.latitude_deg)},
    Entry{.key = "position.height_m",
          .bounds = closed(-12000, 20000),
          .unit = "m",
          .description = "height above the WGS84 ellipsoid",
          GC_NUMBER(c.height_m)},
    Entry{.key = "alignment.window_s",
          .bounds = closed(1, 3600),
          .unit = "s",
          .description = "averaging time until ALIGNED, then the length of the sliding window",
          GC_NUMBER(c.alignment.window_s)},
    Entry{.key = "alignment.block_s",
          .bounds = closed(0.01, 1),
          .unit = "s",
          .description = "block length of the motion check and the sliding window",
          GC_NUMBER(c.alignment.block_s),
          .at_most_key = "alignment.window_s"},
    Entry{.key = "alignment.motion_k_sigma",
          .bounds = closed(3, 100),
          .description = "a block mean this many predicted sigmas from the window mean is motion",
          GC_NUMBER(c.alignment.motion_k_sigma)},
    Entry{.key = "alignment.motion_gyro_floor_rad_s",
          .bounds = closed(0, 1),
          .unit = "rad/s",
          .description = "smallest gyro step called motion",
          GC_NUMBER(c.alignment.motion_gyro_floor_rad_s)},
    Entry{.key = "alignment.motion_accel_floor_m_s2",
          .bounds = closed(0, 10),
          .unit = "m/s^2",
          .description = "smallest accelerometer step called motion",
          GC_NUMBER(c.alignment.motion_accel_floor_m_s2)},
    Entry{.key = "alignment.gravity_tolerance",
          .bounds = left_open(0, 1),
          .description = "allowed relative difference of |mean accel| from normal gravity",
          GC_NUMBER(c.alignment.gravity_tolerance)},
    Entry{.key = "alignment.method",
          .kind = Kind::kString,
          .bounds = closed(1, 16),
          .description = "triad: static TRIAD over the window (still base only); filter: "
                         "bias-estimating Kalman filter, still or moving base, north finding",
          .choices = kAlignmentMethods,
          .get_string = [](const Config& c) -> std::string {
            return estimator::to_string(c.alignment_method);
          },
          .set_string =
              [](Config& c, const std::string& v) {
                // The choices were checked before; parse cannot fail here.
                c.alignment_method =
                    estimator::parse_alignment_method(v).value_or(c.alignment_method);
              }},
    Entry{.key = "alignment.gyro_bias_prior_deg_h",
          .bounds = closed(0, 36000),
          .unit = "deg/h",
          .description = "filter: 1-sigma gyro bias left after calibration (per axis)",
          GC_NUMBER(c.filter.gyro_bias_prior_deg_h)},
    Entry{.key = "alignment.accel_bias_prior_mg",
          .bounds = closed(0, 1000),
          .unit = "mg",
          .description = "filter: 1-sigma accelerometer bias left after calibration (per axis)",
          GC_NUMBER(c.filter.accel_bias_prior_mg)},
    Entry{.key = "alignment.lever_arm_m",
          .kind = Kind::kVector3,
          .bounds = closed(-100, 100),
          .unit = "m",
          .description = "filter: lever arm (x, y, z) from the centre of rotation to the IMU, "
                         "body axes",
          GC_VECTOR(c.filter.lever_arm_m)},
    Entry{.key = "alignment.lever_arm_sigma_m",
          .bounds = closed(0, 100),
          .unit = "m",
          .description = "filter: 1-sigma uncertainty of the lever arm per axis; 0 = known",
          GC_NUMBER(c.filter.lever_arm_sigma_m)},
    Entry{.key = "aiding.max_age_s",
          .bounds = left_open(0, 5),
          .unit = "s",
          .description = "filter: a Velocity or Depth older than this when a filter block closes "
                         "is not used",
          GC_NUMBER(c.aiding.max_age_s)},
    Entry{.key = "aiding.still_speed_m_s",
          .bounds = closed(0, 1),
          .unit = "m/s",
          .description = "filter: a DVL ping slower than this (and 3 sigma) lets a still-looking "
                         "block hold zero velocity",
          GC_NUMBER(c.aiding.still_speed_m_s)},
    Entry{.key = "aiding.dvl.mount_rpy_deg",
          .kind = Kind::kVector3,
          .bounds = closed(-180, 180),
          .unit = "deg",
          .description = "DVL mount: ZYX angles (roll, pitch, yaw) of the DVL frame in the body "
                         "frame, R_bd = Rz(yaw) Ry(pitch) Rx(roll), v_body = R_bd v_dvl",
          GC_VECTOR(c.aiding.dvl_mount_rpy_deg)},
    Entry{.key = "aiding.dvl.lever_arm_m",
          .kind = Kind::kVector3,
          .bounds = closed(-100, 100),
          .unit = "m",
          .description = "lever arm (x, y, z) from the IMU to the DVL, body axes",
          GC_VECTOR(c.aiding.dvl_lever_arm_m)},
    Entry{.key = "aiding.dvl.scale_sigma",
          .bounds = closed(0, 0.1),
          .description = "1-sigma DVL scale error; grows the position sigma with the distance "
                         "travelled",
          GC_NUMBER(c.aiding.dvl_scale_sigma)},
    Entry{.key = "aiding.dvl.timeout_s",
          .bounds = left_open(0, 600),
          .unit = "s",
          .description = "no DVL ping (or depth) used for this long: Navigation is unaided again",
          GC_NUMBER(c.aiding.dvl_timeout_s)},
    Entry{.key = "aiding.depth.lever_arm_m",
          .kind = Kind::kVector3,
          .bounds = closed(-100, 100),
          .unit = "m",
          .description = "lever arm (x, y, z) from the IMU to the depth sensor, body axes",
          GC_VECTOR(c.aiding.depth_lever_arm_m)},
    Entry{.key = "noise.gyro_arw_deg_sqrt_h",
          .bounds = left_open(0, 10),
          .unit = "deg/sqrt(h)",
          .description = "gyro angle random walk (datasheet units; stored in rad/sqrt(s))",
          .get_number = &gyro_arw_deg_sqrt_h,
          .set_number = &set_gyro_arw_deg_sqrt_h},
    Entry{.key = "noise.accel_noise_mg_sqrt_hz",
          .bounds = left_open(0, 100),
          .unit = "mg/sqrt(Hz)",
          .description = "accelerometer noise density (datasheet units; stored in m/s^2/sqrt(Hz))",
          .get_number = &accel_noise_mg_sqrt_hz,
          .set_number = &set_accel_noise_mg_sqrt_hz},
    Entry{.key = "bias.gyro_rad_s",
          .kind = Kind::kVector3,
          .bounds = closed(-0.01, 0.01),
          .unit = "rad/s",
          .description = "gyro bias (x, y, z), subtracted from every sample",
          GC_VECTOR(c.alignment.gyro_bias_rad_s)},
    Entry{.key = "bias.accel_m_s2",
          .kind = Kind::kVector3,
          .bounds = closed(-1, 1),
          .unit = "m/s^2",
          .description = "accelerometer bias (x, y, z), subtracted from every sample",
          GC_VECTOR(c.alignment.accel_bias_m_s2)},
    Entry{.key = "bias.calibration_file",
          .kind = Kind::kString,
          .bounds = closed(0, 4096),
          .description = "calibration YAML (gyrocompass calibrate --out) whose biases replace "
                         "bias.gyro_rad_s and bias.accel_m_s2; \"\" = none",
          .get_string = [](const Config& c) { return c.calibration_file; },
          .set_string = [](Config& c, const std::string& v) { c.calibration_file = v; }},
    Entry{.key = "publish.heading_rate_hz",
          .bounds = closed(0.1, 100),
          .unit = "Hz",
          .description = "Heading and Attitude publish rate",
          GC_NUMBER(c.heading_rate_hz)},
    Entry{.key = "publish.health_rate_hz",
          .bounds = closed(0.01, 10),
          .unit = "Hz",
          .description = "Health publish rate",
          GC_NUMBER(c.health_rate_hz)},
    Entry{.key = "publish.navigation_rate_hz",
          .bounds = closed(0, 100),
          .unit = "Hz",
          .description = "Navigation rate (device time) while the filter runs; 0 = not published; "
                         "1 on a slow tether (docs/tether.md)",
          GC_NUMBER(c.navigation_rate_hz)},
    Entry{.key = "publish.attitude_rate_hz",
          .bounds = closed(0, 100),
          .unit = "Hz",
          .description = "Attitude rate (device time), plus every state change; 0 = with every "
                         "Heading; 1 on a slow tether (docs/tether.md)",
          GC_NUMBER(c.attitude_rate_hz)},
    Entry{.key = "publish.imu_rate_hz",
          .bounds = closed(0, 1000),
          .unit = "Hz",
          .description = "raw ImuSample rate, decimated on the writer by device time, in the "
                         "onboard partition; 0 = not published",
          GC_NUMBER(c.imu_rate_hz)},
    Entry{.key = "dds.domain_id",
          .kind = Kind::kInteger,
          .bounds = closed(0, 232),
          .description = "DDS domain",
          .get_number = [](const Config& c) -> double { return c.domain_id; },
          .set_number = [](Config& c, double v) { c.domain_id = static_cast<std::uint32_t>(v); }},
    Entry{.key = "dds.profile",
          .kind = Kind::kString,
          .bounds = closed(1, 16),
          .description = "transport profile: default (CYCLONEDDS_URI as given) or tether (the "
                         "shipped tether profile ahead of CYCLONEDDS_URI, docs/tether.md)",
          GC_CHOICE(c.dds_profile, kDdsProfiles)},
    Entry{.key = "dds.ownership",
          .kind = Kind::kString,
          .bounds = closed(1, 16),
          .description = "Heading/Attitude ownership: shared, or exclusive for redundant "
                         "gyrocompasses (readers must ask for the same, docs/qos.md)",
          GC_CHOICE(c.ownership, kOwnershipKinds)},
    Entry{.key = "dds.ownership_strength",
          .kind = Kind::kInteger,
          .bounds = closed(0, 2147483647),
          .description = "exclusive ownership: readers follow the strongest live writer",
          .get_number = [](const Config& c) -> double { return c.ownership_strength; },
          .set_number = [](Config& c,
                           double v) { c.ownership_strength = static_cast<std::int32_t>(v); }},
    Entry{.key = "nmea.enabled",
          .kind = Kind::kString,
          .bounds = closed(4, 5),
          .description = "send NMEA 0183 sentences (nmea.sentences) to nmea.destination",
          .choices = kBooleans,
          .get_string = [](const Config& c) -> std::string {
            return c.nmea.enabled ? "true" : "false";
          },
          .set_string = [](Config& c, const std::string& v) { c.nmea.enabled = v == "true"; }},
    Entry{.key = "nmea.destination",
          .kind = Kind::kString,
          .bounds = closed(1, 1024),
          .description = "udp://HOST:PORT (one datagram per sentence) or "
                         "serial:///dev/ttyX?baud=4800 (4800..115200 baud, 8N1)",
          .get_string = [](const Config& c) { return c.nmea.destination; },
          .set_string = [](Config& c, const std::string& v) { c.nmea.destination = v; }},
    Entry{.key = "nmea.rate_hz",
          .bounds = left_open(0, 100),
          .unit = "Hz",
          .description = "sentence groups per second of device time",
          GC_NUMBER(c.nmea.rate_hz)},
    Entry{.key = "nmea.when_not_aligned",
          .kind = Kind::kString,
          .bounds = closed(1, 16),
          .description = "before ALIGNED: invalid sends HDT with an empty heading, silent leaves "
                         "HDT (and PHTRO without attitude) out",
          GC_CHOICE(c.nmea.when_not_aligned, kNmeaNotAligned)},
    Entry{.key = "nmea.talker",
          .kind = Kind::kString,
          .bounds = closed(2, 2),
          .description = "talker id of HDT and THS (HE gyro, IN integrated navigation, HC, GP, "
                         "...); gpsd 3.22 drops HE, reads IN and HC (docs/nmea.md)",
          .charset = "A-Z",
          .char_ok = &upper_case_letter,
          .get_string = [](const Config& c) { return c.nmea.talker; },
          .set_string = [](Config& c, const std::string& v) { c.nmea.talker = v; }},
    Entry{.key = "nmea.sentences",
          .kind = Kind::kStringList,
          .bounds = closed(1, 5),
          .description = "the sentences of one group, in the order sent: hdt (true heading), ths "
                         "(true heading and mode), phtro (pitch, roll), pgyro (status), rot "
                         "(rate of turn)",
          .choices = kNmeaSentences,
          .get_string = [](const Config& c) { return join_list(c.nmea.sentences); },
          .set_string = [](Config& c, const std::string& v) { c.nmea.sentences = split_list(v); }},
    Entry{.key = "ros2.enabled",
          .kind = Kind::kString,
          .bounds = closed(4, 5),
          .description = "publish the ROS 2 mirror: sensor_msgs/Imu on rt/<namespace>/imu/data, "
                         "std_msgs/Float64 on rt/<namespace>/heading and (filter) "
                         "nav_msgs/Odometry on rt/<namespace>/odom (docs/interop.md)",
          .choices = kBooleans,
          .get_string = [](const Config& c) -> std::string {
            return c.ros2.enabled ? "true" : "false";
          },
          .set_string = [](Config& c, const std::string& v) { c.ros2.enabled = v == "true"; }},
    Entry{.key = "ros2.namespace",
          .kind = Kind::kString,
          .bounds = closed(1, 64),
          .description = "ROS 2 namespace of the mirror topics, without leading slash",
          .charset = "A-Za-z0-9_/",
          .char_ok = &ros_namespace_or_slash_char,
          .get_string = [](const Config& c) { return c.ros2.ros_namespace; },
          .set_string = [](Config& c, const std::string& v) { c.ros2.ros_namespace = v; }},
    Entry{.key = "security.enabled",
          .kind = Kind::kString,
          .bounds = closed(4, 5),
          .description = "run with DDS Security (Cyclone plugins); needs every security file "
                         "below (scripts/make-security.sh, docs/security.md)",
          .choices = kBooleans,
          .get_string = [](const Config& c) -> std::string {
            return c.security.enabled ? "true" : "false";
          },
          .set_string = [](Config& c, const std::string& v) { c.security.enabled = v == "true"; }},
    Entry{.key = "security.identity_ca",
          .kind = Kind::kString,
          .bounds = closed(0, 4096),
          .description = "identity CA certificate (PEM); file path, \"\" = none",
          .get_string = [](const Config& c) { return c.security.identity_ca; },
          .set_string = [](Config& c, const std::string& v) { c.security.identity_ca = v; }},
    Entry{
        .key = "security.identity_certificate",
        .kind = Kind::kString,
        .bounds = closed(0, 4096),
        .description = "this participant's certificate (PEM), signed by the identity CA; file "
                       "path, \"\" = none",
        .get_string = [](const Config& c) { return c.security.identity_certificate; },
        .set_string = [](Config& c, const std::string& v) { c.security.identity_certificate = v; }},
    Entry{.key = "security.private_key",
          .kind = Kind::kString,
          .bounds = closed(0, 4096),
          .description = "this participant's private key (PEM); file path, \"\" = none",
          .get_string = [](const Config& c) { return c.security.private_key; },
          .set_string = [](Config& c, const std::string& v) { c.security.private_key = v; }},
    Entry{.key = "security.permissions_ca",
          .kind = Kind::kString,
          .bounds = closed(0, 4096),
          .description = "permissions CA certificate (PEM); file path, \"\" = none",
          .get_string = [](const Config& c) { return c.security.permissions_ca; },
          .set_string = [](Config& c, const std::string& v) { c.security.permissions_ca = v; }},
    Entry{.key = "security.governance",
          .kind = Kind::kString,
          .bounds = closed(0, 4096),
          .description =
              "governance XML signed by the permissions CA (S/MIME); file path, \"\" = none",
          .get_string = [](const Config& c) { return c.security.governance; },
          .set_string = [](Config& c, const std::string& v) { c.security.governance = v; }},
    Entry{.key = "security.permissions",
          .kind = Kind::kString,
          .bounds = closed(0, 4096),
          .description =
              "permissions XML signed by the permissions CA (S/MIME); file path, \"\" = none",
          .get_string = [](const Config& c) { return c.security.permissions; },
          .set_string = [](Config& c, const std::string& v) { c.security.permissions = v; }},
};

#undef GC_NUMBER
#undef GC_VECTOR
#undef GC_CHOICE

const std::array kSections = {
    Section{"position", "where the IMU is"},
    Section{"alignment", "north seeking: method, averaging window, motion check, filter priors"},
    Section{"aiding", "filter aiding by the Velocity (DVL) and Depth inputs: mounting and trust"},
    Section{"aiding.dvl", "Doppler velocity log: mount rotation, lever arm, scale, timeout"},
    Section{"aiding.depth", "pressure depth sensor"},
    Section{"noise", "IMU white noise, in datasheet units (KVH 1750 defaults)"},
    Section{"bias", "sensor biases, e.g. captured at start-up and persisted"},
    Section{"publish", "DDS publish rates"},
    Section{"dds", "DDS participant: domain, transport profile, ownership"},
    Section{"nmea", "NMEA 0183 output to a serial port or UDP (docs/nmea.md)"},
    Section{"ros2", "ROS 2 mirror topics (docs/interop.md)"},
    Section{"security", "DDS Security (docs/security.md)"},
};

std::string_view parent_of(std::string_view key) {
  const auto dot = key.rfind('.');
  return dot == std::string_view::npos ? std::string_view{} : key.substr(0, dot);
}

std::string_view leaf_of(std::string_view key) {
  const auto dot = key.rfind('.');
  return dot == std::string_view::npos ? key : key.substr(dot + 1);
}

// "%.*g" output made tidy: "2e-05" -> "2e-5", "1e+20" -> "1e+20".
std::string tidy_exponent(std::string s) {
  const auto e = s.find('e');
  if (e == std::string::npos) return s;
  std::size_t digits = e + 1;
  if (digits < s.size() && (s[digits] == '+' || s[digits] == '-')) ++digits;
  std::size_t first = digits;
  while (first + 1 < s.size() && s[first] == '0') ++first;
  s.erase(digits, first - digits);
  return s;
}

std::string with_precision(double x, int precision) {
  std::array<char, 64> buf{};
  const int n = std::snprintf(buf.data(), buf.size(), "%.*g", precision, x);
  return tidy_exponent(std::string(buf.data(), static_cast<std::size_t>(n)));
}

double read_back(const std::string& s) {
  double v = 0.0;
  std::from_chars(s.data(), s.data() + s.size(), v);
  return v;
}

// Shortest text t with get(set(config, t)) == get(config).
std::string shortest_for(const Entry& e, const Config& config) {
  const double x = e.get_number(config);
  if (!std::isfinite(x)) return format_number(x);
  for (int p = 1; p <= 17; ++p) {
    const double candidate = read_back(with_precision(x, p));
    Config copy = config;
    e.set_number(copy, candidate);
    if (e.get_number(copy) == x) return format_number(candidate);  // "30", not "3e+1"
  }
  return format_number(x);
}

// "49" -> "49.0", "2e-5" -> "2.0e-5"; "0.5", "inf", "nan" unchanged.
std::string add_point(std::string s) {
  if (s.find('.') != std::string::npos || s.find_first_of("in") != std::string::npos) return s;
  const auto e = s.find('e');
  return e == std::string::npos ? s + ".0" : s.insert(e, ".0");
}

}  // namespace

std::span<const Entry> entries() { return kEntries; }
std::span<const Section> sections() { return kSections; }

const Entry* find_entry(std::string_view key) {
  for (const Entry& e : kEntries) {
    if (e.key == key) return &e;
  }
  return nullptr;
}

const Section* find_section(std::string_view key) {
  for (const Section& s : kSections) {
    if (s.key == key) return &s;
  }
  return nullptr;
}

std::string child_names(std::string_view section) {
  std::string out;
  auto add = [&out](std::string_view name) {
    if (!out.empty()) out += ", ";
    out += name;
  };
  // Children in file order: leaf keys and sub-sections, each once.
  std::string_view last;
  for (const Entry& e : kEntries) {
    std::string_view path = e.key;
    // Walk up until the direct child of `section`.
    while (parent_of(path) != section && !parent_of(path).empty()) path = parent_of(path);
    if (parent_of(path) != section) continue;
    const std::string_view name = leaf_of(path);
    if (name != last) add(name);
    last = name;
  }
  return out;
}

std::string type_name(const Entry& e) {
  switch (e.kind) {
    case Kind::kString:
      return "string";
    case Kind::kNumber:
      return "number";
    case Kind::kInteger:
      return "integer";
    case Kind::kVector3:
      return "list of 3 numbers";
    case Kind::kStringList:
      return "list of strings";
  }
  return "?";
}

std::string range_text(const Entry& e, bool with_unit) {
  std::string r;
  switch (e.kind) {
    case Kind::kString:
      if (!e.choices.empty()) {
        r = "one of";
        for (std::size_t i = 0; i < e.choices.size(); ++i) {
          r += (i == 0 ? " " : ", ");
          r += e.choices[i];
        }
        return r;
      }
      r = format_number(e.bounds.min) + ".." + format_number(e.bounds.max) + " chars";
      if (!e.charset.empty()) r += " of [" + std::string(e.charset) + "]";
      return r;
    case Kind::kVector3:
      r = "each in " + bounds_text(e.bounds);
      break;
    case Kind::kStringList:
      r = format_number(e.bounds.min) + ".." + format_number(e.bounds.max) + " of";
      for (std::size_t i = 0; i < e.choices.size(); ++i) {
        r += (i == 0 ? " " : ", ");
        r += e.choices[i];
      }
      return r + ", no repeats";
    case Kind::kNumber:
    case Kind::kInteger:
      r = bounds_text(e.bounds);
      break;
  }
  if (with_unit && !e.unit.empty()) r += " " + std::string(e.unit);
  if (!e.at_most_key.empty()) r += ", <= " + std::string(e.at_most_key);
  return r;
}

std::string format_number(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  std::array<char, 64> buf{};
  const auto [end, ec] = std::to_chars(buf.data(), buf.data() + buf.size(), x);
  if (ec != std::errc{}) return with_precision(x, 17);
  return tidy_exponent(std::string(buf.data(), end));
}

std::string format_yaml_float(double x) { return add_point(format_number(x)); }

std::string quote(std::string_view s) {
  std::string out = "\"";
  for (const char c : s) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      case '\r':
        out += "\\r";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
          std::array<char, 8> buf{};
          std::snprintf(buf.data(), buf.size(), "\\x%02x", static_cast<unsigned char>(c));
          out += buf.data();
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

std::string value_yaml(const Entry& e, const Config& config) {
  switch (e.kind) {
    case Kind::kString:
      return quote(e.get_string(config));
    case Kind::kInteger:
      return format_number(e.get_number(config));
    case Kind::kNumber:
      return add_point(shortest_for(e, config));
    case Kind::kVector3: {
      const Eigen::Vector3d v = e.get_vector(config);
      return "[" + format_yaml_float(v.x()) + ", " + format_yaml_float(v.y()) + ", " +
             format_yaml_float(v.z()) + "]";
    }
    case Kind::kStringList: {
      std::string out = "[";
      for (const std::string& item : split_list(e.get_string(config))) {
        out += out.size() > 1 ? ", " : "";
        out += item;
      }
      return out + "]";
    }
  }
  return {};
}

std::string value_display(const Entry& e, const Config& config) {
  switch (e.kind) {
    case Kind::kNumber:
      return shortest_for(e, config);
    case Kind::kVector3: {
      const Eigen::Vector3d v = e.get_vector(config);
      return "[" + format_number(v.x()) + ", " + format_number(v.y()) + ", " +
             format_number(v.z()) + "]";
    }
    case Kind::kString:
    case Kind::kInteger:
    case Kind::kStringList:
      return value_yaml(e, config);
  }
  return {};
}

std::optional<std::string> check_number(const Entry& e, double x) {
  return check_bounds(e.bounds, x, e.unit);
}

std::vector<std::string> split_list(std::string_view joined) {
  std::vector<std::string> items;
  while (!joined.empty()) {
    const std::size_t comma = joined.find(',');
    std::string_view item = joined.substr(0, comma);
    while (!item.empty() && item.front() == ' ') item.remove_prefix(1);
    while (!item.empty() && item.back() == ' ') item.remove_suffix(1);
    items.emplace_back(item);
    if (comma == std::string_view::npos) break;
    joined.remove_prefix(comma + 1);
  }
  return items;
}

std::optional<std::string> check_list(const Entry& e, const std::vector<std::string>& items) {
  const std::string allowed = "allowed " + range_text(e, false);
  const auto count = static_cast<double>(items.size());
  if (count < e.bounds.min || count > e.bounds.max) {
    return std::to_string(items.size()) + " items, " + allowed;
  }
  for (std::size_t i = 0; i < items.size(); ++i) {
    bool known = false;
    for (const std::string_view choice : e.choices) known = known || items[i] == choice;
    if (!known) return quote(items[i]) + " not allowed, " + allowed;
    for (std::size_t j = 0; j < i; ++j) {
      if (items[j] == items[i]) return quote(items[i]) + " given twice, " + allowed;
    }
  }
  return std::nullopt;
}

std::optional<std::string> check_string(const Entry& e, const std::string& s) {
  if (!e.choices.empty()) {
    for (const std::string_view choice : e.choices) {
      if (s == choice) return std::nullopt;
    }
    return "not allowed, allowed " + range_text(e, false);
  }
  const auto length = static_cast<double>(s.size());
  const std::string allowed = "allowed " + range_text(e, false);
  if (s.empty() && e.bounds.min > 0) return "empty, " + allowed;
  if (length < e.bounds.min || length > e.bounds.max) {
    return std::string(length < e.bounds.min ? "too short" : "too long") + " (" +
           std::to_string(s.size()) + " chars), " + allowed;
  }
  if (e.char_ok != nullptr) {
    for (const char c : s) {
      if (!e.char_ok(c)) {
        std::string shown = quote(std::string_view(&c, 1));
        shown.front() = '\'';
        shown.back() = '\'';
        std::string text = "character ";
        text += shown;
        text += " not allowed, ";
        text += allowed;
        return text;
      }
    }
  }
  return std::nullopt;
}

}  // namespace gyrocompass::config::detail

namespace gyrocompass::config {

std::string bounds_text(const Bounds& bounds) {
  return std::string(bounds.min_open ? "(" : "[") + detail::format_number(bounds.min) + ", " +
         detail::format_number(bounds.max) + (bounds.max_open ? ")" : "]");
}

std::optional<std::string> check_bounds(const Bounds& bounds, double x, std::string_view unit) {
  const bool above_min = bounds.min_open ? x > bounds.min : x >= bounds.min;
  const bool below_max = bounds.max_open ? x < bounds.max : x <= bounds.max;
  if (above_min && below_max) return std::nullopt;  // false for NaN
  std::string allowed = bounds_text(bounds);
  if (!unit.empty()) allowed += " " + std::string(unit);
  return "out of range, allowed " + allowed;
}

std::string_view to_string(DdsProfile profile) noexcept {
  return detail::word_of(detail::kDdsProfiles, profile);
}
std::string_view to_string(Ownership ownership) noexcept {
  return detail::word_of(detail::kOwnershipKinds, ownership);
}
std::string_view to_string(NmeaNotAligned policy) noexcept {
  return detail::word_of(detail::kNmeaNotAligned, policy);
}

std::optional<DdsProfile> parse_dds_profile(std::string_view text) noexcept {
  return detail::value_of<DdsProfile>(detail::kDdsProfiles, text);
}
std::optional<Ownership> parse_ownership(std::string_view text) noexcept {
  return detail::value_of<Ownership>(detail::kOwnershipKinds, text);
}
std::optional<NmeaNotAligned> parse_nmea_not_aligned(std::string_view text) noexcept {
  return detail::value_of<NmeaNotAligned>(detail::kNmeaNotAligned, text);
}

}  // namespace gyrocompass::config
