#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <initializer_list>
#include <string>

#include "gyrocompass/hal/sim/trajectory_options.hpp"
#include "gyrocompass/hal/source_error.hpp"

namespace gyrocompass::hal::sim {
namespace {

/// Reads one YAML file, every error naming the file and the key path.
class Reader {
 public:
  explicit Reader(std::string path) : path_(std::move(path)) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw SourceError("trajectory file '" + path_ + "': " + what);
  }

  void check_keys(const YAML::Node& node, const std::string& at,
                  std::initializer_list<const char*> allowed) const {
    if (!node.IsMap())
      fail((at.empty() ? std::string("the document") : "'" + at + "'") + " must be a mapping");
    for (const auto& entry : node) {
      const std::string key = entry.first.as<std::string>();
      if (std::none_of(allowed.begin(), allowed.end(), [&](const char* a) { return key == a; })) {
        std::string list;
        for (const char* a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
        fail("unknown key '" + (at.empty() ? key : at + "." + key) + "' (allowed: " + list + ")");
      }
    }
  }

  void number(const YAML::Node& node, const char* key, const std::string& at, double& out) const {
    const YAML::Node value = node[key];
    if (!value) return;
    try {
      out = value.as<double>();
    } catch (const YAML::Exception&) {
      fail("'" + at + key + "' must be a number");
    }
  }

 private:
  std::string path_;
};

}  // namespace

Trajectory load_trajectory_yaml(const std::string& path) {
  const Reader reader(path);
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    reader.fail("cannot be read");
  } catch (const YAML::Exception& e) {
    reader.fail(std::string("not valid YAML: ") + e.what());
  }
  Trajectory t;
  if (!root || root.IsNull()) return t;
  reader.check_keys(
      root, "",
      {"heading_deg", "pitch_deg", "roll_deg", "sway", "maneuvers", "translation", "lever_arm_m"});
  reader.number(root, "heading_deg", "", t.heading_deg);
  reader.number(root, "pitch_deg", "", t.pitch_deg);
  reader.number(root, "roll_deg", "", t.roll_deg);
  if (const YAML::Node sway = root["sway"]) {
    reader.check_keys(sway, "sway", {"roll", "pitch", "yaw"});
    for (auto [name, axis] :
         {std::pair{"roll", &t.roll}, std::pair{"pitch", &t.pitch}, std::pair{"yaw", &t.yaw}}) {
      if (const YAML::Node n = sway[name]) {
        const std::string at = std::string("sway.") + name;
        reader.check_keys(n, at, {"amplitude_deg", "period_s", "phase_deg"});
        reader.number(n, "amplitude_deg", at + ".", axis->amplitude_deg);
        reader.number(n, "period_s", at + ".", axis->period_s);
        reader.number(n, "phase_deg", at + ".", axis->phase_deg);
      }
    }
  }
  if (const YAML::Node list = root["maneuvers"]) {
    if (!list.IsSequence()) reader.fail("'maneuvers' must be a list");
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string at = "maneuvers[" + std::to_string(i) + "]";
      const YAML::Node n = list[i];
      reader.check_keys(n, at, {"start_s", "duration_s", "heading_deg", "pitch_deg", "roll_deg"});
      Maneuver m;
      reader.number(n, "start_s", at + ".", m.start_s);
      reader.number(n, "duration_s", at + ".", m.duration_s);
      reader.number(n, "heading_deg", at + ".", m.heading_deg);
      reader.number(n, "pitch_deg", at + ".", m.pitch_deg);
      reader.number(n, "roll_deg", at + ".", m.roll_deg);
      t.maneuvers.push_back(m);
    }
  }
  if (const YAML::Node tr = root["translation"]) {
    reader.check_keys(tr, "translation", {"north", "east", "down"});
    for (auto [name, axis] :
         {std::pair{"north", &t.north}, std::pair{"east", &t.east}, std::pair{"down", &t.down}}) {
      if (const YAML::Node n = tr[name]) {
        const std::string at = std::string("translation.") + name;
        reader.check_keys(n, at, {"amplitude_m", "period_s", "phase_deg"});
        reader.number(n, "amplitude_m", at + ".", axis->amplitude_m);
        reader.number(n, "period_s", at + ".", axis->period_s);
        reader.number(n, "phase_deg", at + ".", axis->phase_deg);
      }
    }
  }
  if (const YAML::Node arm = root["lever_arm_m"]) {
    if (!arm.IsSequence() || arm.size() != 3) reader.fail("'lever_arm_m' must be [x, y, z]");
    for (std::size_t i = 0; i < 3; ++i) {
      try {
        t.lever_arm_b_m[static_cast<int>(i)] = arm[i].as<double>();
      } catch (const YAML::Exception&) {
        reader.fail("'lever_arm_m[" + std::to_string(i) + "]' must be a number");
      }
    }
  }
  try {
    validate(t);
  } catch (const SourceError& e) {
    reader.fail(e.what());
  }
  return t;
}

}  // namespace gyrocompass::hal::sim
