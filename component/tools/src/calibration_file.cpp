#include "gyrocompass/tools/calibration_file.hpp"

#include <yaml-cpp/yaml.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "gyrocompass/common/atomic_file.hpp"
#include "gyrocompass/config/schema.hpp"
#include "gyrocompass/estimator/noise_model.hpp"

namespace gyrocompass::tools {
namespace {

// The biases replace the config's bias.* keys (apply_calibration), so they are checked against
// those keys' bounds by the config's schema; the other bounds belong to this file alone.
constexpr config::Bounds symmetric(double limit) { return {.min = -limit, .max = limit}; }
constexpr config::Bounds kLatitudeBounds = symmetric(90.0);
constexpr config::Bounds kGyroBiasStdBounds = symmetric(1.0);
constexpr config::Bounds kAccelBiasStdBounds = symmetric(10.0);
constexpr config::Bounds kAccelMatrixBounds = symmetric(2.0);

std::string number(double x) {
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", x);
  return text;
}

std::string vector_text(const Eigen::Vector3d& v) {
  return "[" + number(v[0]) + ", " + number(v[1]) + ", " + number(v[2]) + "]";
}

// A YAML double-quoted scalar that reads back as `s`: quotes and backslashes escaped, and
// control characters as escapes (a raw line break inside quotes would be folded into a space).
std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (c == '\r') {
      out += "\\r";
    } else if (u < 0x20 || u == 0x7f) {
      static constexpr char kHex[] = "0123456789abcdef";
      out += "\\x";
      out += kHex[u >> 4];
      out += kHex[u & 0xf];
    } else {
      out += c;
    }
  }
  return out + "\"";
}

[[noreturn]] void fail(const std::string& origin, const std::string& text,
                       const YAML::Node* node = nullptr) {
  std::string where;
  if (node != nullptr && node->Mark().line >= 0) {
    where = " (line " + std::to_string(node->Mark().line + 1) + ", column " +
            std::to_string(node->Mark().column + 1) + ")";
  }
  throw CalibrationFileError(origin + ": " + text + where);
}

// A mapping key as text; a YAML complex key ("? [a, b]: ...") is not a name (found by fuzzing:
// as<std::string>() on it threw YAML::BadConversion past the CalibrationFileError contract).
std::string key_name(const std::string& origin, const YAML::Node& key) {
  if (!key.IsScalar()) fail(origin, "keys must be plain names, not lists or maps", &key);
  return key.Scalar();
}

double read_number(const std::string& origin, const std::string& key, const YAML::Node& node) {
  if (!node.IsScalar()) fail(origin, "calibration." + key + ": expected a number", &node);
  try {
    const double v = node.as<double>();
    if (!std::isfinite(v)) fail(origin, "calibration." + key + ": not a finite number", &node);
    return v;
  } catch (const YAML::Exception&) {
    fail(origin, "calibration." + key + " = '" + node.Scalar() + "': expected a number", &node);
  }
}

Eigen::Vector3d read_vector(const std::string& origin, const std::string& key,
                            const YAML::Node& node, const config::Bounds& bounds) {
  if (!node.IsSequence() || node.size() != 3) {
    fail(origin, "calibration." + key + ": expected a list of 3 numbers [x, y, z]", &node);
  }
  Eigen::Vector3d v;
  for (std::size_t i = 0; i < 3; ++i) {
    const double x = read_number(origin, key, node[i]);
    if (const auto why = config::check_bounds(bounds, x)) {
      fail(origin,
           "calibration." + key + "[" + std::to_string(i) + "] = " + number(x) + ": " + *why,
           &node);
    }
    v[static_cast<Eigen::Index>(i)] = x;
  }
  return v;
}

double arw_deg_sqrt_h(double rad_sqrt_s) {
  return rad_sqrt_s / estimator::NoiseModel::from_datasheet(1.0, 1.0).gyro_arw_rad_sqrt_s;
}
double noise_mg_sqrt_hz(double m_s_sqrt_s) {
  return m_s_sqrt_s / estimator::NoiseModel::from_datasheet(1.0, 1.0).accel_vrw_m_s_sqrt_s;
}

}  // namespace

CalibrationFile calibration_file_from(const estimator::CalibrationResult& r,
                                      const std::string& source, double latitude_deg,
                                      double height_m) {
  CalibrationFile f;
  f.method = std::string("multi-position ") + estimator::to_string(r.method);
  f.accel_model = estimator::to_string(r.accel_model);
  f.source = source;
  f.latitude_deg = latitude_deg;
  f.height_m = height_m;
  f.poses = static_cast<std::uint32_t>(r.poses);
  f.gyro_bias_rad_s = r.gyro_bias_rad_s;
  f.gyro_bias_std_rad_s = r.gyro_bias_std_rad_s;
  f.accel_bias_m_s2 = r.accel_bias_m_s2;
  f.accel_bias_std_m_s2 = r.accel_bias_std_m_s2;
  f.accel_matrix = r.accel_matrix;
  f.gyro_residual_rms_rad_s = r.gyro_residual_rms_rad_s;
  f.accel_residual_rms_m_s2 = r.accel_residual_rms_m_s2;
  if (r.noise_measured) {
    f.gyro_arw_deg_sqrt_h = arw_deg_sqrt_h(r.gyro_density_rad_sqrt_s);
    f.accel_noise_mg_sqrt_hz = noise_mg_sqrt_hz(r.accel_density_m_s_sqrt_s);
  }
  char stamp[32];
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  std::strftime(stamp, sizeof stamp, "%Y-%m-%dT%H:%M:%SZ", &utc);
  f.created_utc = stamp;
  return f;
}

std::string to_yaml(const CalibrationFile& f) {
  std::ostringstream out;
  out << "# gyrocompass sensor calibration (written by `gyrocompass calibrate`).\n"
         "# Body frame = the IMU case axes; SI units. `gyrocompass align|run --calibration FILE`\n"
         "# subtracts the biases from every sample. See docs/calibration.md.\n"
         "calibration:\n";
  out << "  method: " << quoted(f.method) << "\n";
  out << "  accel_model: " << quoted(f.accel_model) << "        # bias | scale_misalignment\n";
  out << "  source: " << quoted(f.source) << "\n";
  out << "  created_utc: " << quoted(f.created_utc) << "\n";
  out << "  latitude_deg: " << number(f.latitude_deg) << "\n";
  out << "  height_m: " << number(f.height_m) << "\n";
  out << "  poses: " << f.poses << "\n";
  out << "  gyro_bias_rad_s: " << vector_text(f.gyro_bias_rad_s) << "       # x, y, z\n";
  out << "  gyro_bias_std_rad_s: " << vector_text(f.gyro_bias_std_rad_s) << "   # 1-sigma\n";
  out << "  accel_bias_m_s2: " << vector_text(f.accel_bias_m_s2) << "\n";
  out << "  accel_bias_std_m_s2: " << vector_text(f.accel_bias_std_m_s2) << "\n";
  out << "  # corrected accel = accel_matrix * (raw - accel_bias_m_s2)\n";
  out << "  accel_matrix:\n";
  for (int i = 0; i < 3; ++i) {
    out << "    - " << vector_text(f.accel_matrix.row(i).transpose()) << "\n";
  }
  out << "  gyro_residual_rms_rad_s: " << number(f.gyro_residual_rms_rad_s) << "\n";
  out << "  accel_residual_rms_m_s2: " << number(f.accel_residual_rms_m_s2) << "\n";
  out << "  # white noise measured inside the poses (the config's noise.* keys; 0 = not "
         "measured)\n";
  out << "  gyro_arw_deg_sqrt_h: " << number(f.gyro_arw_deg_sqrt_h) << "\n";
  out << "  accel_noise_mg_sqrt_hz: " << number(f.accel_noise_mg_sqrt_hz) << "\n";
  return out.str();
}

CalibrationFile parse_calibration(const std::string& yaml_text, const std::string& origin) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::ParserException& e) {
    throw CalibrationFileError(origin + ": not valid YAML: " + e.msg + " (line " +
                               std::to_string(e.mark.line + 1) + ", column " +
                               std::to_string(e.mark.column + 1) + ")");
  }
  if (!root.IsMap() || !root["calibration"]) {
    fail(origin,
         "expected a top-level 'calibration:' map (is this a gyrocompass calibration "
         "file? `gyrocompass calibrate --out FILE` writes one)");
  }
  for (const auto& item : root) {
    const std::string key = key_name(origin, item.first);
    if (key != "calibration") fail(origin, "unknown top-level key '" + key + "'", &item.first);
  }
  const YAML::Node c = root["calibration"];
  if (!c.IsMap()) fail(origin, "'calibration' must be a map", &c);
  static const std::set<std::string> kKeys{"method",
                                           "accel_model",
                                           "source",
                                           "created_utc",
                                           "latitude_deg",
                                           "height_m",
                                           "poses",
                                           "gyro_bias_rad_s",
                                           "gyro_bias_std_rad_s",
                                           "accel_bias_m_s2",
                                           "accel_bias_std_m_s2",
                                           "accel_matrix",
                                           "gyro_residual_rms_rad_s",
                                           "accel_residual_rms_m_s2",
                                           "gyro_arw_deg_sqrt_h",
                                           "accel_noise_mg_sqrt_hz"};
  for (const auto& item : c) {
    const std::string key = key_name(origin, item.first);
    if (!kKeys.count(key)) {
      std::string list;
      for (const auto& k : kKeys) list += (list.empty() ? "" : ", ") + k;
      fail(origin, "unknown key 'calibration." + key + "'; allowed: " + list, &item.first);
    }
  }
  for (const char* required : {"gyro_bias_rad_s", "accel_bias_m_s2"}) {
    if (!c[required]) fail(origin, std::string("missing key 'calibration.") + required + "'");
  }
  CalibrationFile f;
  const auto text = [&](const char* key, std::string& out) {
    if (!c[key]) return;
    if (!c[key].IsScalar()) fail(origin, std::string("calibration.") + key + ": expected text", &c);
    out = c[key].Scalar();
  };
  const auto num = [&](const char* key, double& out) {
    if (c[key]) out = read_number(origin, key, c[key]);
  };
  text("method", f.method);
  text("accel_model", f.accel_model);
  if (f.accel_model != "bias" && f.accel_model != "scale_misalignment") {
    const YAML::Node node = c["accel_model"];
    fail(origin,
         "calibration.accel_model = '" + f.accel_model + "': allowed bias, scale_misalignment",
         &node);
  }
  text("source", f.source);
  text("created_utc", f.created_utc);
  num("latitude_deg", f.latitude_deg);
  if (const auto why = config::check_bounds(kLatitudeBounds, f.latitude_deg)) {
    fail(origin, "calibration.latitude_deg = " + number(f.latitude_deg) + ": " + *why);
  }
  num("height_m", f.height_m);
  if (c["poses"]) {
    const double poses = read_number(origin, "poses", c["poses"]);
    if (poses < 0 || poses > 1e6 || poses != std::floor(poses)) {
      fail(origin, "calibration.poses = " + number(poses) + ": expected a count [0, 1e6]");
    }
    f.poses = static_cast<std::uint32_t>(poses);
  }
  f.gyro_bias_rad_s = read_vector(origin, "gyro_bias_rad_s", c["gyro_bias_rad_s"],
                                  config::key_bounds("bias.gyro_rad_s"));
  f.accel_bias_m_s2 = read_vector(origin, "accel_bias_m_s2", c["accel_bias_m_s2"],
                                  config::key_bounds("bias.accel_m_s2"));
  if (c["gyro_bias_std_rad_s"]) {
    f.gyro_bias_std_rad_s =
        read_vector(origin, "gyro_bias_std_rad_s", c["gyro_bias_std_rad_s"], kGyroBiasStdBounds);
  }
  if (c["accel_bias_std_m_s2"]) {
    f.accel_bias_std_m_s2 =
        read_vector(origin, "accel_bias_std_m_s2", c["accel_bias_std_m_s2"], kAccelBiasStdBounds);
  }
  if (const YAML::Node m = c["accel_matrix"]) {
    if (!m.IsSequence() || m.size() != 3) {
      fail(origin, "calibration.accel_matrix: expected 3 rows of 3 numbers", &m);
    }
    for (std::size_t i = 0; i < 3; ++i) {
      f.accel_matrix.row(static_cast<Eigen::Index>(i)) =
          read_vector(origin, "accel_matrix", m[i], kAccelMatrixBounds).transpose();
    }
  }
  num("gyro_residual_rms_rad_s", f.gyro_residual_rms_rad_s);
  num("accel_residual_rms_m_s2", f.accel_residual_rms_m_s2);
  num("gyro_arw_deg_sqrt_h", f.gyro_arw_deg_sqrt_h);
  num("accel_noise_mg_sqrt_hz", f.accel_noise_mg_sqrt_hz);
  return f;
}

CalibrationFile load_calibration(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw CalibrationFileError("cannot read calibration file '" + path + "'");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_calibration(text.str(), path);
}

void save_calibration(const CalibrationFile& file, const std::string& path) {
  // Atomic (temporary file, fsync, rename): a crash or kill -9 leaves the old file or the new.
  try {
    common::write_file_atomically(path, to_yaml(file));
  } catch (const common::AtomicFileError& e) {
    throw CalibrationFileError("cannot write calibration file: " + std::string(e.what()));
  }
}

void apply_calibration(const CalibrationFile& file, config::Config& config) {
  config.alignment.gyro_bias_rad_s = file.gyro_bias_rad_s;
  config.alignment.accel_bias_m_s2 = file.accel_bias_m_s2;
}

bool operator==(const CalibrationFile& a, const CalibrationFile& b) noexcept {
  return a.method == b.method && a.accel_model == b.accel_model && a.source == b.source &&
         a.created_utc == b.created_utc && a.latitude_deg == b.latitude_deg &&
         a.height_m == b.height_m && a.poses == b.poses && a.gyro_bias_rad_s == b.gyro_bias_rad_s &&
         a.gyro_bias_std_rad_s == b.gyro_bias_std_rad_s && a.accel_bias_m_s2 == b.accel_bias_m_s2 &&
         a.accel_bias_std_m_s2 == b.accel_bias_std_m_s2 && a.accel_matrix == b.accel_matrix &&
         a.gyro_residual_rms_rad_s == b.gyro_residual_rms_rad_s &&
         a.accel_residual_rms_m_s2 == b.accel_residual_rms_m_s2 &&
         a.gyro_arw_deg_sqrt_h == b.gyro_arw_deg_sqrt_h &&
         a.accel_noise_mg_sqrt_hz == b.accel_noise_mg_sqrt_hz;
}

}  // namespace gyrocompass::tools
