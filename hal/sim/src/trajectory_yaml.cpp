#include <string>

#include "gyrocompass/hal/sim/trajectory_options.hpp"
#include "yaml_reader.hpp"

namespace gyrocompass::hal::sim {

Trajectory load_trajectory_yaml(const std::string& path) {
  const YamlReader reader(path);
  const YAML::Node root = reader.load();
  Trajectory t;
  if (!root || root.IsNull()) return t;
  reader.check_keys(
      root, "",
      {"heading_deg", "pitch_deg", "roll_deg", "sway", "maneuvers", "translation", "lever_arm_m",
       "speed_m_s", "speed_changes", "depth_changes", "current_m_s", "dvl", "depth_sensor"});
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
  reader.vector3(root, "lever_arm_m", "", t.lever_arm_b_m);
  reader.number(root, "speed_m_s", "", t.speed_m_s);
  const YAML::Node speeds = reader.list(root, "speed_changes", "");
  for (std::size_t i = 0; speeds && i < speeds.size(); ++i) {
    const std::string at = "speed_changes[" + std::to_string(i) + "]";
    reader.check_keys(speeds[i], at, {"start_s", "duration_s", "delta_m_s"});
    SpeedChange c;
    reader.number(speeds[i], "start_s", at + ".", c.start_s);
    reader.number(speeds[i], "duration_s", at + ".", c.duration_s);
    reader.number(speeds[i], "delta_m_s", at + ".", c.delta_m_s);
    t.speed_changes.push_back(c);
  }
  const YAML::Node depths = reader.list(root, "depth_changes", "");
  for (std::size_t i = 0; depths && i < depths.size(); ++i) {
    const std::string at = "depth_changes[" + std::to_string(i) + "]";
    reader.check_keys(depths[i], at, {"start_s", "duration_s", "delta_m"});
    DepthChange c;
    reader.number(depths[i], "start_s", at + ".", c.start_s);
    reader.number(depths[i], "duration_s", at + ".", c.duration_s);
    reader.number(depths[i], "delta_m", at + ".", c.delta_m);
    t.depth_changes.push_back(c);
  }
  reader.vector3(root, "current_m_s", "", t.current_n_m_s);
  // dvl and depth_sensor: load_aiding_yaml().
  try {
    validate(t);
  } catch (const SourceError& e) {
    reader.fail(e.what());
  }
  return t;
}

}  // namespace gyrocompass::hal::sim
