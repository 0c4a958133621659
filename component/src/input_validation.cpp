#include "gyrocompass/component/input_validation.hpp"

#include <spdlog/fmt/fmt.h>

#include <cmath>

namespace gyrocompass::component {

namespace {

constexpr double kMaxLatitudeDeg = 89.0;  // as the config's position.latitude_deg
constexpr double kMaxLongitudeDeg = 180.0;
constexpr double kMinHeightM = -12000.0;  // as the config's position.height_m
constexpr double kMaxHeightM = 20000.0;

constexpr const char* kStartAlignment = "start_alignment";
constexpr const char* kStartCalibration = "start_calibration";
constexpr const char* kSetPosition = "set_position";
constexpr const char* kStartNorthFinding = "start_north_finding";

std::string_view view_of(const char* s) noexcept {
  return s == nullptr ? std::string_view{} : std::string_view(s);
}

// At most 64 characters, control characters as '?': safe to log and to put in Health.
std::string printable(std::string_view s) {
  std::string shown(s.substr(0, 64));
  for (char& c : shown) {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';
  }
  return shown;
}

}  // namespace

std::string input_label(const char* s) { return std::string(view_of(s).substr(0, 256)); }

std::string check_range(const char* field, double x, double lo, double hi, const char* unit) {
  if (std::isfinite(x) && x >= lo && x <= hi) return {};
  return fmt::format("{} = {}: {}, allowed [{}, {}] {}", field, x,
                     std::isfinite(x) ? "out of range" : "not a finite number", lo, hi, unit);
}

const char* to_string(CommandKind kind) noexcept {
  switch (kind) {
    case CommandKind::kStartAlignment:
      return kStartAlignment;
    case CommandKind::kStartCalibration:
      return kStartCalibration;
    case CommandKind::kSetPosition:
      return kSetPosition;
    case CommandKind::kStartNorthFinding:
      return kStartNorthFinding;
  }
  return "?";
}

bool addressed_to(const char* sensor_id, std::string_view own) noexcept {
  if (sensor_id == nullptr) return false;
  const std::string_view id(sensor_id);
  return id == own || id == "*";
}

Validated<PositionFix> validate_position_fix(const PositionFix& fix) {
  Validated<PositionFix> out;
  for (const std::string& why :
       {check_range("latitude_deg", fix.latitude_deg, -kMaxLatitudeDeg, kMaxLatitudeDeg, "deg"),
        check_range("longitude_deg", fix.longitude_deg, -kMaxLongitudeDeg, kMaxLongitudeDeg, "deg"),
        check_range("height_m", fix.height_m, kMinHeightM, kMaxHeightM, "m")}) {
    if (!why.empty()) {
      out.reason = why;
      return out;
    }
  }
  out.ok = true;
  out.value = fix;
  return out;
}

Validated<PositionFix> validate_position(const gyrocompass_Position& msg) {
  return validate_position_fix(PositionFix{.latitude_deg = msg.latitude_deg,
                                           .longitude_deg = msg.longitude_deg,
                                           .height_m = msg.height_m,
                                           .source = input_label(msg.source)});
}

Validated<CommandRequest> validate_command(const gyrocompass_Command& msg) {
  Validated<CommandRequest> out;
  CommandRequest& request = out.value;
  request.sequence = msg.command_seq;
  request.issuer = input_label(msg.issuer);
  const std::string_view kind = view_of(msg.kind);
  if (kind == kStartAlignment) {
    request.kind = CommandKind::kStartAlignment;
  } else if (kind == kStartCalibration) {
    request.kind = CommandKind::kStartCalibration;
    if (msg.poses != 0 && (msg.poses < kMinCampaignPoses || msg.poses > kMaxCampaignPoses)) {
      out.reason =
          fmt::format("start_calibration: poses = {}: allowed 0 (default {}) or [{}, {}]",
                      msg.poses, kDefaultCampaignPoses, kMinCampaignPoses, kMaxCampaignPoses);
      return out;
    }
    request.poses = msg.poses == 0 ? kDefaultCampaignPoses : msg.poses;
  } else if (kind == kSetPosition) {
    request.kind = CommandKind::kSetPosition;
    const Validated<PositionFix> fix =
        validate_position_fix(PositionFix{.latitude_deg = msg.latitude_deg,
                                          .longitude_deg = msg.longitude_deg,
                                          .height_m = msg.height_m,
                                          .source = request.issuer});
    if (!fix.ok) {
      out.reason = "set_position: " + fix.reason;
      return out;
    }
    request.position = fix.value;
  } else if (kind == kStartNorthFinding) {
    request.kind = CommandKind::kStartNorthFinding;
    const std::string_view procedure = view_of(msg.procedure);
    const auto parsed = estimator::parse_north_finding_procedure(procedure);
    if (!parsed) {
      out.reason = fmt::format(
          "start_north_finding: procedure = \"{}\": allowed two_position, four_position, maytag",
          printable(procedure));
      return out;
    }
    request.procedure = *parsed;
    if (msg.hold_s != 0.0) {
      const std::string why = check_range("hold_s", msg.hold_s, kMinNorthFindingHoldS,
                                          kMaxNorthFindingHoldS, "s (0 = default 150 s)");
      if (!why.empty()) {
        out.reason = "start_north_finding: " + why;
        return out;
      }
    }
    request.hold_s = msg.hold_s == 0.0 ? kDefaultNorthFindingHoldS : msg.hold_s;
  } else {
    out.reason = fmt::format("unknown command kind \"{}\", known: {}, {}, {}, {}", printable(kind),
                             kStartAlignment, kStartCalibration, kSetPosition, kStartNorthFinding);
    return out;
  }
  out.ok = true;
  return out;
}

}  // namespace gyrocompass::component
