#pragma once

#include <string_view>
#include <vector>

namespace gyrocompass::hal::sim {

/// One static orientation of a multi-pose recording (a calibration campaign): the IMU rotates
/// into it from the previous pose over transition_s, then holds still for hold_s.
/// Attitude: ZYX Euler angles of the body (IMU case axes) in NED, as in SimConfig.
struct SimPose {
  double heading_deg = 0.0;   ///< [deg], [-360, 360], clockwise from true north
  double pitch_deg = 0.0;     ///< [deg], [-90, 90], nose (x) up positive
  double roll_deg = 0.0;      ///< [deg], [-180, 180], right side (y) down positive
  double hold_s = 60.0;       ///< time held still [s], (0, 1e6]
  double transition_s = 5.0;  ///< rotation from the previous pose into this one [s], [0, 3600];
                              ///< ignored for the first pose (the recording starts still)
};

/// Twelve orientations for a multi-position calibration (Tedaldi et al. recommend >= 12): each
/// body axis once up and once down, plus six oblique tilts, with headings spread over the
/// circle so that the earth rate, too, falls along many body directions. Every pose gets
/// `hold_s` and `transition_s`.
[[nodiscard]] std::vector<SimPose> calibration_poses_12(double hold_s = 60.0,
                                                        double transition_s = 5.0);

/// Named pose sets: "cal12" (calibration_poses_12) and "level4" (level, headings 0, 90, 180,
/// 270: gravity always along body z, so an accelerometer calibration is unobservable; for tests
/// and demonstrations). Throws SourceError for another name, listing the known ones.
[[nodiscard]] std::vector<SimPose> named_poses(std::string_view name, double hold_s,
                                               double transition_s);

/// Parses a pose list: a preset name (see named_poses) or entries separated by ';', each
/// "heading,pitch,roll[,hold_s[,transition_s]]" in degrees and seconds, missing times taken
/// from `hold_s` and `transition_s`. Values are range-checked as in validate(SimConfig).
/// Throws SourceError naming the entry and what is wrong.
[[nodiscard]] std::vector<SimPose> parse_pose_list(std::string_view text, double hold_s,
                                                   double transition_s);

}  // namespace gyrocompass::hal::sim
