#pragma once

#include <gyrocompass.h>

#include <cstdint>
#include <string>
#include <string_view>

#include "gyrocompass/estimator/alignment/north_finding.hpp"

namespace gyrocompass::component {

// Validation of the input topics (Command, Position) of `gyrocompass run`: pure functions, no
// DDS, no logging. An input that fails gets a reason naming the field, the value and what is
// allowed; the component logs and counts it (Health.commands_rejected, positions_rejected).

/// A position as the component uses it (gravity, sigma model).
struct PositionFix {
  double latitude_deg = 0.0;   ///< geodetic [deg], [-89, 89]
  double longitude_deg = 0.0;  ///< [deg], [-180, 180] (logged only)
  double height_m = 0.0;       ///< above the WGS84 ellipsoid [m], [-12000, 20000]
  std::string source;          ///< who measured it (Position.source, Command.issuer)
};

/// Command.kind values.
enum class CommandKind : std::uint8_t {
  kStartAlignment,     ///< "start_alignment": drop the average and seek north again
  kStartCalibration,   ///< "start_calibration": a multi-position calibration campaign
  kSetPosition,        ///< "set_position": the command's position fields become the position
  kStartNorthFinding,  ///< "start_north_finding": a guided multi-position procedure (filter)
};
[[nodiscard]] const char* to_string(CommandKind kind) noexcept;

/// A command that passed validation.
struct CommandRequest {
  CommandKind kind = CommandKind::kStartAlignment;
  std::uint32_t sequence = 0;
  std::string issuer;
  PositionFix position;     ///< kSetPosition only
  std::uint32_t poses = 0;  ///< kStartCalibration: poses to collect (0 in: the default)
  /// kStartNorthFinding: the procedure and the still time per position [s] (0 in: the default).
  estimator::NorthFindingProcedure procedure = estimator::NorthFindingProcedure::kTwoPosition;
  double hold_s = 0.0;
};

/// Poses a campaign collects when Command.poses is 0, and the range of an explicit value.
inline constexpr std::uint32_t kDefaultCampaignPoses = 12;
inline constexpr std::uint32_t kMinCampaignPoses = 6;
inline constexpr std::uint32_t kMaxCampaignPoses = 100;

/// Still time per north-finding position when Command.hold_s is 0, and the range of a value [s].
inline constexpr double kDefaultNorthFindingHoldS = 150.0;
inline constexpr double kMinNorthFindingHoldS = 10.0;
inline constexpr double kMaxNorthFindingHoldS = 3600.0;

/// Result of a validation: `ok` with the value, or the reason it was refused.
template <typename T>
struct Validated {
  bool ok = false;
  std::string reason;  ///< empty when ok
  T value{};
};

/// True when an input keyed `sensor_id` (may be null) is meant for the component `own`: the
/// same id, or "*" (every gyrocompass on the domain). Others are ignored, not counted.
[[nodiscard]] bool addressed_to(const char* sensor_id, std::string_view own) noexcept;

/// A name that is only logged (Command.issuer, Position.source; may be null): at most 256
/// characters, so that a huge string from a foreign writer costs no more than a normal one.
[[nodiscard]] std::string input_label(const char* s);

/// "" when x is finite and in [lo, hi], else why not: "<field> = <x>: out of range, allowed
/// [lo, hi] <unit>" (or "not a finite number").
[[nodiscard]] std::string check_range(const char* field, double x, double lo, double hi,
                                      const char* unit);

/// Latitude [-89, 89] deg, longitude [-180, 180] deg, height [-12000, 20000] m, all finite.
[[nodiscard]] Validated<PositionFix> validate_position_fix(const PositionFix& fix);
/// A Position sample (its strings may be null).
[[nodiscard]] Validated<PositionFix> validate_position(const gyrocompass_Position& msg);
/// A Command sample: a known kind, and for set_position a valid position, for
/// start_calibration poses 0 or in [6, 100], for start_north_finding a known procedure and
/// hold_s 0 or in [10, 3600]. The fields of other kinds are ignored.
[[nodiscard]] Validated<CommandRequest> validate_command(const gyrocompass_Command& msg);

}  // namespace gyrocompass::component
