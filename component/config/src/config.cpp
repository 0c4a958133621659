#include "gyrocompass/config/config.hpp"

#include <yaml-cpp/yaml.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <optional>
#include <string_view>
#include <system_error>
#include <vector>

#include "gyrocompass/common/units.hpp"
#include "schema_table.hpp"

namespace gyrocompass::config {
namespace {

using detail::Entry;
using detail::Kind;

constexpr std::size_t kMaxFileBytes = 1 << 20;

/// Where a value was written (0-based, as yaml-cpp counts); line < 0: unknown (CLI, code).
struct Location {
  int line = -1;
  int column = -1;
};

std::string where(Location loc) {
  if (loc.line < 0) return {};
  return " (line " + std::to_string(loc.line + 1) + ", column " + std::to_string(loc.column + 1) +
         ")";
}

[[noreturn]] void fail(const std::string& origin, const std::string& text, Location loc = {}) {
  throw ConfigError((origin.empty() ? std::string{} : origin + ": ") + text + where(loc));
}

std::string_view parent_of(std::string_view key) {
  const auto dot = key.rfind('.');
  return dot == std::string_view::npos ? std::string_view{} : key.substr(0, dot);
}

std::string_view leaf_of(std::string_view key) {
  const auto dot = key.rfind('.');
  return dot == std::string_view::npos ? key : key.substr(dot + 1);
}

std::string join(std::string_view prefix, std::string_view name) {
  return prefix.empty() ? std::string(name) : std::string(prefix) + "." + std::string(name);
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

/// Every path a file may use: leaf keys and sections.
std::vector<std::string_view> all_paths() {
  std::vector<std::string_view> paths;
  for (const auto& s : detail::sections()) paths.push_back(s.key);
  for (const auto& e : detail::entries()) paths.push_back(e.key);
  return paths;
}

bool is_section(std::string_view path) {
  return path.empty() || detail::find_section(path) != nullptr;
}

std::string unknown_key_message(std::string_view path) {
  // The section the key was given in; from the command line that may itself be misspelt, then
  // the nearest known ancestor lists the keys and whole paths are compared.
  std::string_view section = parent_of(path);
  const bool known_section = is_section(section);
  while (!is_section(section)) section = parent_of(section);
  const std::string leaf = lower(leaf_of(path));
  std::string suggestion;
  // 1. The same name in another section ("window_s" at the top level).
  for (const std::string_view p : all_paths()) {
    if (known_section && p != path && lower(leaf_of(p)) == leaf) {
      suggestion = p;
      break;
    }
  }
  // 2. A close spelling among the siblings, 3. then anywhere.
  auto closest = [&](bool siblings_only) {
    const std::string wanted = known_section ? leaf : lower(path);
    std::size_t best = std::max<std::size_t>(2, wanted.size() / 3) + 1;
    for (const std::string_view p : all_paths()) {
      if (siblings_only && parent_of(p) != section) continue;
      const std::size_t d = edit_distance(wanted, lower(known_section ? leaf_of(p) : p));
      if (d < best) {
        best = d;
        suggestion = p;
      }
    }
  };
  if (suggestion.empty() && known_section) closest(true);
  if (suggestion.empty()) closest(false);

  std::string text = "unknown key '" + std::string(path) + "' (";
  if (!suggestion.empty()) text += "did you mean '" + suggestion + "'? ";
  text += section.empty() ? std::string("known top-level keys: ")
                          : "known keys in " + std::string(section) + ": ";
  return text + detail::child_names(section) + ")";
}

std::string kind_of(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Null:
      return "no value";
    case YAML::NodeType::Scalar:
      return "a single value";
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Map:
      return "a map";
    case YAML::NodeType::Undefined:
      break;
  }
  return "nothing";
}

/// A plain (unquoted, untagged or tagged !!int / !!float) scalar may be a number.
bool is_plain(const YAML::Node& n) {
  const std::string& tag = n.Tag();
  return tag == "?" || tag == "tag:yaml.org,2002:float" || tag == "tag:yaml.org,2002:int";
}

enum class Parsed : std::uint8_t { kOk, kNotANumber, kNotFinite, kOverflow };

Parsed parse_double(std::string_view s, double& out) {
  const std::string l = lower(s);
  if (l == ".inf" || l == "+.inf" || l == "-.inf" || l == ".nan") return Parsed::kNotFinite;
  std::string_view digits = s;
  const bool plus = !digits.empty() && digits.front() == '+';
  if (plus) digits.remove_prefix(1);
  if (digits.empty() || (plus && (digits.front() == '+' || digits.front() == '-'))) {
    return Parsed::kNotANumber;
  }
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), out);
  if (end != digits.data() + digits.size()) return Parsed::kNotANumber;
  if (ec == std::errc::result_out_of_range) {
    // Too small for a double (-> 0 or a denormal, maybe in range) or too large (-> inf, out of
    // every range): decided in long double, locale-independent unlike strtod.
    long double wide = HUGE_VALL;
    std::from_chars(digits.data(), digits.data() + digits.size(), wide);
    out = static_cast<double>(wide);
    return std::isfinite(out) ? Parsed::kOk : Parsed::kOverflow;
  }
  if (ec != std::errc{}) return Parsed::kNotANumber;
  return std::isfinite(out) ? Parsed::kOk : Parsed::kNotFinite;
}

/// How a value is shown in messages: numbers as written, anything else quoted or in flow style.
std::string render(const YAML::Node& n) {
  if (n.IsScalar()) {
    double unused = 0.0;
    if (is_plain(n) && parse_double(n.Scalar(), unused) != Parsed::kNotANumber) return n.Scalar();
    return detail::quote(n.Scalar());
  }
  YAML::Emitter out;
  out << YAML::Flow << n;
  std::string text = out.c_str();
  if (text.size() > 60) text = text.substr(0, 57) + "...";
  return text;
}

/// "a number in [-89, 89] deg" (for a vector: the range of one element).
std::string a_number(const Entry& e) {
  return std::string(e.kind == Kind::kInteger ? "an integer" : "a number") + " in " +
         bounds_text(e.bounds) + (e.unit.empty() ? "" : " " + std::string(e.unit));
}

std::string expected(const Entry& e) {
  switch (e.kind) {
    case Kind::kString:
      return "expected a string of " + detail::range_text(e, false);
    case Kind::kVector3:
      return "expected a list of 3 numbers, " + detail::range_text(e, true);
    case Kind::kStringList:
      return "expected a list of strings, " + detail::range_text(e, false);
    case Kind::kNumber:
    case Kind::kInteger:
      return "expected " + a_number(e);
  }
  return {};
}

class Parser {
 public:
  Parser(std::string origin, bool with_location, Config initial)
      : origin_(std::move(origin)), with_location_(with_location), config_(std::move(initial)) {}

  void document(const YAML::Node& doc) {
    if (doc.IsNull()) return;  // empty file or only comments: all defaults
    if (!doc.IsMap()) {
      fail(origin_,
           "expected a map of keys at the top level, got " + kind_of(doc) +
               " (known top-level keys: " + detail::child_names("") + ")",
           at(doc));
    }
    walk(doc, "");
    check_constraints();
  }

  /// One value for a known key (file or CLI).
  void leaf(const Entry& e, const YAML::Node& value, Location key_loc) {
    const std::string key(e.key);
    const Location loc = value.IsNull() ? key_loc : at(value);
    if (value.IsNull()) fail(origin_, key + ": " + expected(e) + ", got no value", loc);
    switch (e.kind) {
      case Kind::kString: {
        if (!value.IsScalar()) {
          fail(origin_,
               key + " = " + render(value) + ": " + expected(e) + ", got " + kind_of(value), loc);
        }
        if (auto why = detail::check_string(e, value.Scalar())) {
          fail(origin_, key + " = " + detail::quote(value.Scalar()) + ": " + *why, loc);
        }
        e.set_string(config_, value.Scalar());
        return;
      }
      case Kind::kNumber:
      case Kind::kInteger:
        e.set_number(config_, number(e, key, value));
        return;
      case Kind::kVector3: {
        if (!value.IsSequence() || value.size() != 3) {
          const std::string got =
              value.IsSequence() ? std::to_string(value.size()) + " items" : kind_of(value);
          fail(origin_, key + " = " + render(value) + ": " + expected(e) + ", got " + got, loc);
        }
        Eigen::Vector3d v;
        for (std::size_t i = 0; i < 3; ++i) {
          const YAML::Node element = value[i];
          v[static_cast<Eigen::Index>(i)] = number(e, key + "[" + std::to_string(i) + "]", element);
        }
        e.set_vector(config_, v);
        return;
      }
      case Kind::kStringList: {
        // A YAML list ([hdt, ths]) or, from the command line, one scalar "hdt,ths".
        std::vector<std::string> items;
        if (value.IsScalar()) {
          items = detail::split_list(value.Scalar());
        } else if (value.IsSequence()) {
          for (const YAML::Node& item : value) {
            if (!item.IsScalar()) {
              fail(origin_,
                   key + " = " + render(value) + ": " + expected(e) + ", got an item that is " +
                       kind_of(item),
                   loc);
            }
            items.push_back(item.Scalar());
          }
        } else {
          fail(origin_,
               key + " = " + render(value) + ": " + expected(e) + ", got " + kind_of(value), loc);
        }
        if (auto why = detail::check_list(e, items)) {
          fail(origin_, key + " = " + render(value) + ": " + *why, loc);
        }
        std::string joined;
        for (const std::string& item : items) joined += (joined.empty() ? "" : ",") + item;
        e.set_string(config_, joined);
        return;
      }
    }
  }

  [[nodiscard]] const Config& config() const { return config_; }

  /// Checks across keys (block_s <= window_s), at the location of the key given last.
  void check_constraints() const {
    for (const Entry& e : detail::entries()) {
      if (e.at_most_key.empty()) continue;
      const Entry& other = *detail::find_entry(e.at_most_key);
      if (e.get_number(config_) <= other.get_number(config_)) continue;
      Location loc;
      if (const auto it = values_.find(std::string(e.key)); it != values_.end()) {
        loc = it->second;
      } else if (const auto it2 = values_.find(std::string(other.key)); it2 != values_.end()) {
        loc = it2->second;
      }
      fail(origin_,
           std::string(e.key) + " = " + detail::value_display(e, config_) + ": must be <= " +
               std::string(other.key) + " (" + detail::value_display(other, config_) +
               (other.unit.empty() ? "" : " " + std::string(other.unit)) + ")",
           loc);
    }
  }

 private:
  Location at(const YAML::Node& n) const {
    if (!with_location_) return {};
    const YAML::Mark m = n.Mark();
    if (m.is_null()) return {};
    return {m.line, m.column};
  }

  void walk(const YAML::Node& map, const std::string& prefix) {
    for (const auto& kv : map) {
      const YAML::Node& k = kv.first;
      const YAML::Node& value = kv.second;
      if (!k.IsScalar()) {
        fail(origin_,
             (prefix.empty() ? std::string("top level") : prefix) + ": a key must be a name, got " +
                 kind_of(k) + " " + render(k),
             at(k));
      }
      const std::string& name = k.Scalar();
      const std::string path = join(prefix, name);
      if (name.find('.') != std::string::npos &&
          (detail::find_entry(path) != nullptr || detail::find_section(path) != nullptr)) {
        fail(origin_,
             "key '" + name + "': dotted keys are for the command line; in a file nest them (" +
                 std::string(parent_of(path)) + ": then " + std::string(leaf_of(path)) +
                 ": indented below it)",
             at(k));
      }
      if (const auto it = seen_.find(path); it != seen_.end()) {
        fail(origin_,
             "duplicate key '" + path + "' (first given at line " +
                 std::to_string(it->second.line + 1) + ")",
             at(k));
      }
      seen_.emplace(path, at(k));
      if (const Entry* e = detail::find_entry(path)) {
        leaf(*e, value, at(k));
        values_.emplace(path, value.IsNull() ? at(k) : at(value));
      } else if (detail::find_section(path) != nullptr) {
        if (value.IsNull()) continue;  // a section with every key commented out
        if (!value.IsMap()) {
          std::string text = path + " = " + render(value);
          text += ": expected a map of keys (known keys in " + path + ": ";
          text += detail::child_names(path) + "), got " + kind_of(value);
          fail(origin_, text, at(value));
        }
        walk(value, path);
      } else {
        fail(origin_, unknown_key_message(path), at(k));
      }
    }
  }

  double number(const Entry& e, const std::string& key, const YAML::Node& n) const {
    const Location loc = at(n);
    const std::string shown = render(n);
    const std::string want = "expected " + a_number(e);
    if (!n.IsScalar()) {
      fail(origin_, key + (n.IsNull() ? "" : " = " + shown) + ": " + want + ", got " + kind_of(n),
           loc);
    }
    if (!is_plain(n)) {
      const bool quoted = n.Tag() == "!" || n.Tag() == "tag:yaml.org,2002:str";
      fail(origin_,
           key + " = " + shown + ": " + want +
               (quoted ? ", got a quoted string" : ", got a value tagged '" + n.Tag() + "'"),
           loc);
    }
    const std::string& text = n.Scalar();
    double x = 0.0;
    switch (parse_double(text, x)) {
      case Parsed::kOk:
        break;
      case Parsed::kNotANumber:
        fail(origin_, key + " = " + shown + ": " + want, loc);
      case Parsed::kNotFinite:
        fail(origin_, key + " = " + shown + ": " + want + ", got a non-finite number", loc);
      case Parsed::kOverflow:
        fail(origin_, key + " = " + shown + ": " + *detail::check_number(e, x), loc);
    }
    if (e.kind == Kind::kInteger) {
      const bool digits_only =
          text.find_first_not_of("0123456789", text[0] == '-' || text[0] == '+' ? 1 : 0) ==
          std::string::npos;
      if (!digits_only) {
        fail(origin_,
             key + " = " + shown + ": " + want +
                 (x == std::floor(x) ? " (written without a decimal point or exponent)"
                                     : ", got a fraction"),
             loc);
      }
    }
    if (auto why = detail::check_number(e, x))
      fail(origin_, key + " = " + shown + ": " + *why, loc);
    return x;
  }

  std::string origin_;
  bool with_location_;
  Config config_;
  std::map<std::string, Location> seen_;    // every key given, at its key
  std::map<std::string, Location> values_;  // every leaf given, at its value
};

}  // namespace

Config parse_config(const std::string& yaml_text, const std::string& origin) {
  std::vector<YAML::Node> docs;
  try {
    docs = YAML::LoadAll(yaml_text);
  } catch (const YAML::Exception& e) {
    Location loc;
    if (!e.mark.is_null()) loc = {e.mark.line, e.mark.column};
    std::string text = "YAML syntax error";
    if (loc.line >= 0) {
      text +=
          " at line " + std::to_string(loc.line + 1) + ", column " + std::to_string(loc.column + 1);
    }
    fail(origin, text + ": " + e.msg);
  }
  if (docs.size() > 1) {
    const YAML::Mark m = docs[1].Mark();
    fail(origin,
         std::to_string(docs.size()) + " YAML documents, expected one" +
             (m.is_null() ? std::string{}
                          : " (the second starts at line " + std::to_string(m.line + 1) + ")"));
  }
  Parser parser(origin, true, Config{});
  if (!docs.empty()) parser.document(docs.front());
  return parser.config();
}

Config load_config(const std::string& path) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"),
                                                       &std::fclose);
  if (!file) {
    const int err = errno;
    fail(path, "cannot open: " + std::generic_category().message(err));
  }
  std::string text;
  std::vector<char> buf(std::size_t{64} * 1024);
  std::size_t n = 0;
  while ((n = std::fread(buf.data(), 1, buf.size(), file.get())) > 0) {
    text.append(buf.data(), n);
    if (text.size() > kMaxFileBytes) {
      fail(path, "larger than " + std::to_string(kMaxFileBytes / 1024) +
                     " KiB: not a configuration file");
    }
  }
  if (std::ferror(file.get()) != 0) {
    const int err = errno;
    fail(path, "cannot read: " + std::generic_category().message(err));
  }
  return parse_config(text, path);
}

void validate(const Config& config) { validate(config, std::string{}); }

void validate(const Config& config, const std::string& origin) {
  for (const Entry& e : detail::entries()) {
    const std::string key(e.key);
    std::optional<std::string> why;
    switch (e.kind) {
      case Kind::kString:
        why = detail::check_string(e, e.get_string(config));
        break;
      case Kind::kNumber:
      case Kind::kInteger:
        why = detail::check_number(e, e.get_number(config));
        break;
      case Kind::kVector3: {
        const Eigen::Vector3d v = e.get_vector(config);
        for (Eigen::Index i = 0; i < 3; ++i) {
          if (auto bad = detail::check_number(e, v[i])) {
            fail(origin, key + "[" + std::to_string(i) + "] = " + detail::format_number(v[i]) +
                             ": " + *bad);
          }
        }
        break;
      }
      case Kind::kStringList:
        why = detail::check_list(e, detail::split_list(e.get_string(config)));
        break;
    }
    if (why) fail(origin, key + " = " + detail::value_display(e, config) + ": " + *why);
  }
  Parser(origin, false, config).check_constraints();
}

void set_key(Config& config, const std::string& key, const std::string& yaml_value,
             const std::string& origin) {
  const Entry* e = detail::find_entry(key);
  if (e == nullptr) {
    if (detail::find_section(key) != nullptr) {
      fail(origin, "'" + key + "' is a section, not a key (keys in " + key + ": " +
                       detail::child_names(key) + ")");
    }
    fail(origin, unknown_key_message(key));
  }
  Parser parser(origin, false, config);
  if (e->kind == Kind::kString) {
    // Taken verbatim: URIs such as sim://?heading=45&seed=3 need no YAML quoting on a shell.
    parser.leaf(*e, YAML::Node(yaml_value), {});
  } else {
    YAML::Node value;
    try {
      value = YAML::Load(yaml_value);
    } catch (const YAML::Exception& ex) {
      fail(origin, key + " = " + detail::quote(yaml_value) + ": not a YAML value (" + ex.msg +
                       "); " + expected(*e));
    }
    parser.leaf(*e, value, {});
  }
  config = parser.config();
}

void apply_override(Config& config, const std::string& assignment, const std::string& origin) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos) {
    fail(origin,
         "expected KEY=VALUE (e.g. alignment.window_s=60), got " + detail::quote(assignment));
  }
  std::string key = assignment.substr(0, eq);
  const auto first = key.find_first_not_of(" \t");
  const auto last = key.find_last_not_of(" \t");
  key = first == std::string::npos ? std::string{} : key.substr(first, last - first + 1);
  set_key(config, key, assignment.substr(eq + 1), origin);
}

estimator::FilterConfig filter_config(const Config& config) {
  estimator::FilterConfig f;
  f.window_s = config.alignment.window_s;
  f.gravity_tolerance = config.alignment.gravity_tolerance;
  f.noise = config.alignment.noise;
  f.gyro_bias_rad_s = config.alignment.gyro_bias_rad_s;
  f.accel_bias_m_s2 = config.alignment.accel_bias_m_s2;
  constexpr double kRadSPerDegH = common::kRadPerDeg / 3600.0;
  constexpr double kMs2PerMg = common::kStandardGravity_m_s2 * 1.0e-3;
  f.gyro_bias_prior_rad_s = config.filter.gyro_bias_prior_deg_h * kRadSPerDegH;
  f.accel_bias_prior_m_s2 = config.filter.accel_bias_prior_mg * kMs2PerMg;
  f.lever_arm_b_m = config.filter.lever_arm_m;
  f.lever_arm_prior_m = config.filter.lever_arm_sigma_m;
  const AidingSettings& a = config.aiding;
  const Eigen::Vector3d rpy_rad = a.dvl_mount_rpy_deg * common::kRadPerDeg;
  f.aiding.dvl_R_bd = (Eigen::AngleAxisd(rpy_rad.z(), Eigen::Vector3d::UnitZ()) *
                       Eigen::AngleAxisd(rpy_rad.y(), Eigen::Vector3d::UnitY()) *
                       Eigen::AngleAxisd(rpy_rad.x(), Eigen::Vector3d::UnitX()))
                          .toRotationMatrix();
  f.aiding.dvl_lever_arm_b_m = a.dvl_lever_arm_m;
  f.aiding.dvl_scale_sigma = a.dvl_scale_sigma;
  f.aiding.max_age_s = a.max_age_s;
  f.aiding.dvl_timeout_s = a.dvl_timeout_s;
  f.aiding.depth_lever_arm_b_m = a.depth_lever_arm_m;
  f.aiding.still_speed_m_s = a.still_speed_m_s;
  return f;
}

estimator::Aligner make_aligner(const Config& config, const estimator::EarthModel& earth) {
  if (config.alignment_method == estimator::AlignmentMethod::kFilter) {
    return estimator::Aligner(filter_config(config), earth);
  }
  return estimator::Aligner(config.alignment, earth);
}

bool operator==(const Config& a, const Config& b) noexcept {
  const estimator::AlignerConfig& x = a.alignment;
  const estimator::AlignerConfig& y = b.alignment;
  return a.sensor_id == b.sensor_id && a.source == b.source && a.latitude_deg == b.latitude_deg &&
         a.height_m == b.height_m && x.window_s == y.window_s && x.block_s == y.block_s &&
         x.motion_k_sigma == y.motion_k_sigma &&
         x.motion_gyro_floor_rad_s == y.motion_gyro_floor_rad_s &&
         x.motion_accel_floor_m_s2 == y.motion_accel_floor_m_s2 &&
         x.gravity_tolerance == y.gravity_tolerance &&
         x.noise.gyro_arw_rad_sqrt_s == y.noise.gyro_arw_rad_sqrt_s &&
         x.noise.accel_vrw_m_s_sqrt_s == y.noise.accel_vrw_m_s_sqrt_s &&
         x.gyro_bias_rad_s == y.gyro_bias_rad_s && x.accel_bias_m_s2 == y.accel_bias_m_s2 &&
         a.alignment_method == b.alignment_method &&
         a.filter.gyro_bias_prior_deg_h == b.filter.gyro_bias_prior_deg_h &&
         a.filter.accel_bias_prior_mg == b.filter.accel_bias_prior_mg &&
         a.filter.lever_arm_m == b.filter.lever_arm_m &&
         a.filter.lever_arm_sigma_m == b.filter.lever_arm_sigma_m &&
         a.aiding.dvl_mount_rpy_deg == b.aiding.dvl_mount_rpy_deg &&
         a.aiding.dvl_lever_arm_m == b.aiding.dvl_lever_arm_m &&
         a.aiding.dvl_scale_sigma == b.aiding.dvl_scale_sigma &&
         a.aiding.dvl_timeout_s == b.aiding.dvl_timeout_s &&
         a.aiding.depth_lever_arm_m == b.aiding.depth_lever_arm_m &&
         a.aiding.max_age_s == b.aiding.max_age_s &&
         a.aiding.still_speed_m_s == b.aiding.still_speed_m_s &&
         a.navigation_rate_hz == b.navigation_rate_hz && a.calibration_file == b.calibration_file &&
         a.heading_rate_hz == b.heading_rate_hz && a.health_rate_hz == b.health_rate_hz &&
         a.domain_id == b.domain_id && a.dds_profile == b.dds_profile &&
         a.ownership == b.ownership && a.ownership_strength == b.ownership_strength &&
         a.imu_rate_hz == b.imu_rate_hz && a.attitude_rate_hz == b.attitude_rate_hz &&
         a.nmea.enabled == b.nmea.enabled && a.nmea.destination == b.nmea.destination &&
         a.nmea.rate_hz == b.nmea.rate_hz && a.nmea.when_not_aligned == b.nmea.when_not_aligned &&
         a.nmea.talker == b.nmea.talker && a.nmea.sentences == b.nmea.sentences &&
         a.ros2.enabled == b.ros2.enabled && a.ros2.ros_namespace == b.ros2.ros_namespace &&
         a.security.enabled == b.security.enabled &&
         a.security.identity_ca == b.security.identity_ca &&
         a.security.identity_certificate == b.security.identity_certificate &&
         a.security.private_key == b.security.private_key &&
         a.security.permissions_ca == b.security.permissions_ca &&
         a.security.governance == b.security.governance &&
         a.security.permissions == b.security.permissions;
}

}  // namespace gyrocompass::config
