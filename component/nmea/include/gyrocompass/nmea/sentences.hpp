#pragma once

// NMEA 0183 sentences of the gyrocompass (docs/nmea.md). Pure functions: no I/O, no state.
// Every sentence is "$<body>*<hh>\r\n", hh = the XOR of the bytes of <body> in two upper-case hex
// digits; at most 82 characters including "$" and "\r\n".

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace gyrocompass::nmea {

/// Longest sentence NMEA 0183 allows, "$" to "\n" inclusive.
inline constexpr std::size_t kMaxSentenceLength = 82;

/// XOR of every byte of `body` (the characters between "$" and "*").
[[nodiscard]] std::uint8_t checksum(std::string_view body) noexcept;

/// "$" + body + "*" + checksum in two upper-case hex digits + "\r\n".
[[nodiscard]] std::string sentence(std::string_view body);

/// True heading: "$HEHDT,123.45,T*hh"; nullopt heading (not valid) gives an empty field
/// "$HEHDT,,T*hh". The heading is wrapped to [0, 360) after rounding to 0.01 deg.
/// @param talker two-character talker id ("HE": north-seeking gyro)
[[nodiscard]] std::string hdt(std::optional<double> heading_deg, std::string_view talker = "HE");

/// Mode indicator of THS (IEC 61162-1 ed. 4, 8.3.97): A autonomous, E estimated (dead
/// reckoning), M manual input, S simulator, V data not valid.
enum class ThsMode : char {
  kAutonomous = 'A',
  kEstimated = 'E',
  kManual = 'M',
  kSimulator = 'S',
  kNotValid = 'V',
};

/// True heading and status: "$HETHS,123.45,A*hh"; nullopt heading gives "$HETHS,,V*hh" whatever
/// `mode` says (no heading is never valid). Heading rounded and wrapped as in hdt().
[[nodiscard]] std::string ths(std::optional<double> heading_deg, ThsMode mode,
                              std::string_view talker = "HE");

/// Rate of turn: "$HEROT,-12.3,A*hh" [deg/min], negative = bow turns to port, 0.1 deg/min;
/// nullopt (or not finite) gives "$HEROT,,V*hh".
[[nodiscard]] std::string rot(std::optional<double> rate_deg_min, std::string_view talker = "HE");

/// True when `talker` is two upper-case letters A-Z.
[[nodiscard]] bool valid_talker(std::string_view talker) noexcept;

/// Pitch and roll, Octans style: "$PHTRO,<|pitch|>,<M|P>,<|roll|>,<B|T>*hh", 0.01 deg.
/// M = bow (body x) up, P = bow down; B = port down (starboard up), T = port up (starboard
/// down). With the project's conventions (pitch positive nose up, roll positive starboard down)
/// pitch >= 0 is M and roll >= 0 is T. nullopt gives "$PHTRO,,,,*hh" (attitude not valid).
struct PitchRoll {
  double pitch_deg = 0.0;
  double roll_deg = 0.0;
};
[[nodiscard]] std::string phtro(std::optional<PitchRoll> attitude);

/// Status: "$PGYRO,<state>,<A|V>,<heading sigma deg>,<progress %>,<motion restarts>*hh".
/// state: WAITING | COLLECTING | ALIGNED | MOTION_DETECTED | FAULT | NAVIGATING; A = heading
/// valid (ALIGNED, NAVIGATING), V = not; sigma with 0.01 deg (empty when unknown), progress 0..100
/// rounded to whole percent.
struct Status {
  std::string_view state = "WAITING";
  bool heading_valid = false;
  std::optional<double> heading_std_deg;
  double progress = 0.0;  ///< [0, 1]
  std::uint32_t motion_restarts = 0;
};
[[nodiscard]] std::string pgyro(const Status& status);

}  // namespace gyrocompass::nmea
