#include "gyrocompass/hal/sim/sim_pose.hpp"

#include <string>

#include "gyrocompass/hal/option_values.hpp"
#include "gyrocompass/hal/sim/sim_config.hpp"
#include "gyrocompass/hal/source_error.hpp"

namespace gyrocompass::hal::sim {
namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

}  // namespace

std::vector<SimPose> calibration_poses_12(double hold_s, double transition_s) {
  // heading, pitch, roll [deg]: which body axis points up is noted on the right.
  struct Euler {
    double heading, pitch, roll;
  };
  constexpr Euler kPoses[] = {
      {0.0, 0.0, 0.0},      // -z up (level, z down)
      {100.0, 0.0, 180.0},  // +z up (upside down)
      {200.0, 0.0, 90.0},   // -y up (right side down)
      {300.0, 0.0, -90.0},  // +y up
      {45.0, 90.0, 0.0},    // +x up (nose up)
      {135.0, -90.0, 0.0},  // -x up
      {30.0, 45.0, 45.0},   // oblique tilts
      {160.0, -45.0, 45.0}, {230.0, 40.0, -135.0}, {330.0, -30.0, 120.0},
      {75.0, 20.0, -60.0},  {265.0, -60.0, 150.0},
  };
  std::vector<SimPose> poses;
  for (const Euler& e : kPoses) poses.push_back({e.heading, e.pitch, e.roll, hold_s, transition_s});
  return poses;
}

std::vector<SimPose> named_poses(std::string_view name, double hold_s, double transition_s) {
  if (name == "cal12") return calibration_poses_12(hold_s, transition_s);
  if (name == "level4") {
    std::vector<SimPose> poses;
    for (const double heading : {0.0, 90.0, 180.0, 270.0}) {
      poses.push_back({heading, 0.0, 0.0, hold_s, transition_s});
    }
    return poses;
  }
  throw SourceError("unknown pose set '" + std::string(name) + "'; known sets: cal12, level4");
}

std::vector<SimPose> parse_pose_list(std::string_view text, double hold_s, double transition_s) {
  const std::string_view whole = trim(text);
  if (whole.empty())
    throw SourceError(
        "empty pose list: give a set name (cal12, level4) or "
        "'heading,pitch,roll[,hold_s[,transition_s]];...'");
  if (whole.find(',') == std::string_view::npos) return named_poses(whole, hold_s, transition_s);
  std::vector<SimPose> poses;
  std::string_view rest = whole;
  while (!rest.empty()) {
    const auto semicolon = rest.find(';');
    const std::string_view entry = trim(rest.substr(0, semicolon));
    rest = semicolon == std::string_view::npos ? std::string_view{} : rest.substr(semicolon + 1);
    if (entry.empty()) continue;
    const std::string name = "pose " + std::to_string(poses.size() + 1);
    std::vector<std::string_view> fields;
    std::string_view f = entry;
    while (true) {
      const auto comma = f.find(',');
      fields.push_back(trim(f.substr(0, comma)));
      if (comma == std::string_view::npos) break;
      f = f.substr(comma + 1);
    }
    if (fields.size() < 3 || fields.size() > 5) {
      throw SourceError(name + " '" + std::string(entry) +
                        "': expected heading,pitch,roll[,hold_s[,transition_s]]");
    }
    SimPose pose{0.0, 0.0, 0.0, hold_s, transition_s};
    pose.heading_deg = parse_number_option(name + " heading", fields[0], kHeadingRange);
    pose.pitch_deg = parse_number_option(name + " pitch", fields[1], kPitchRange);
    pose.roll_deg = parse_number_option(name + " roll", fields[2], kRollRange);
    if (fields.size() > 3) pose.hold_s = parse_number_option(name + " hold", fields[3], kHoldRange);
    if (fields.size() > 4) {
      pose.transition_s = parse_number_option(name + " transition", fields[4], kTransitionRange);
    }
    poses.push_back(pose);
  }
  if (poses.empty()) throw SourceError("pose list '" + std::string(whole) + "' holds no pose");
  return poses;
}

}  // namespace gyrocompass::hal::sim
