// Fuzzes the validation of the DDS inputs of `gyrocompass run` (Command and Position samples as
// a foreign writer could send them: any kind string, NaN, infinities, huge or null strings):
// validation never throws anything but bad_alloc, an accepted input is in range and finite, a
// refused one has a short printable reason (it goes into Health and the log).
#include <fuzzer/FuzzedDataProvider.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "gyrocompass/component/input_validation.hpp"

namespace component = gyrocompass::component;

namespace {

// A double from the input that is often one of the interesting values.
double pick_double(FuzzedDataProvider& in) {
  static constexpr double kSpecial[] = {0.0,    -0.0,    89.0,     -89.0,    89.0000001, 180.0,
                                        -180.0, 20000.0, -12000.0, 1e308,    -1e308,     10.0,
                                        3600.0, NAN,     INFINITY, -INFINITY};
  if (in.ConsumeBool()) return kSpecial[in.ConsumeIntegralInRange<std::size_t>(0, 15)];
  return in.ConsumeFloatingPoint<double>();
}

void check_position(const component::PositionFix& p) {
  if (!(std::isfinite(p.latitude_deg) && std::abs(p.latitude_deg) <= 89.0)) std::abort();
  if (!(std::isfinite(p.longitude_deg) && std::abs(p.longitude_deg) <= 180.0)) std::abort();
  if (!(std::isfinite(p.height_m) && p.height_m >= -12000.0 && p.height_m <= 20000.0)) {
    std::abort();
  }
}

void check_reason(const std::string& reason) {
  // Field, value and range: short, whatever the input strings were.
  if (reason.empty() || reason.size() > 400) std::abort();
  for (const char c : reason) {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider in(data, size);
  static constexpr const char* kKinds[] = {"start_alignment", "start_calibration", "set_position",
                                           "start_north_finding"};
  std::string kind = in.ConsumeBool() ? kKinds[in.ConsumeIntegralInRange<int>(0, 3)]
                                      : in.ConsumeRandomLengthString(512);
  std::string issuer = in.ConsumeRandomLengthString(256);
  std::string procedure = in.ConsumeRandomLengthString(64);
  std::string source = in.ConsumeRandomLengthString(256);
  gyrocompass_Command command{};
  command.sensor_id = const_cast<char*>("*");
  command.command_seq = in.ConsumeIntegral<std::uint32_t>();
  command.kind = in.ConsumeBool() ? kind.data() : nullptr;
  command.latitude_deg = pick_double(in);
  command.longitude_deg = pick_double(in);
  command.height_m = pick_double(in);
  command.poses = in.ConsumeIntegral<std::uint32_t>();
  command.issuer = in.ConsumeBool() ? issuer.data() : nullptr;
  command.procedure = in.ConsumeBool() ? procedure.data() : nullptr;
  command.hold_s = pick_double(in);
  const auto c = component::validate_command(command);
  if (c.ok) {
    if (!c.reason.empty()) std::abort();
    switch (c.value.kind) {
      case component::CommandKind::kSetPosition:
        check_position(c.value.position);
        break;
      case component::CommandKind::kStartCalibration:
        if (c.value.poses < component::kMinCampaignPoses ||
            c.value.poses > component::kMaxCampaignPoses) {
          std::abort();
        }
        break;
      case component::CommandKind::kStartNorthFinding:
        if (!(c.value.hold_s >= component::kMinNorthFindingHoldS &&
              c.value.hold_s <= component::kMaxNorthFindingHoldS)) {
          std::abort();
        }
        break;
      case component::CommandKind::kStartAlignment:
        break;
    }
  } else {
    check_reason(c.reason);
  }

  gyrocompass_Position position{};
  position.sensor_id = const_cast<char*>("*");
  position.latitude_deg = pick_double(in);
  position.longitude_deg = pick_double(in);
  position.height_m = pick_double(in);
  position.source = in.ConsumeBool() ? source.data() : nullptr;
  const auto p = component::validate_position(position);
  if (p.ok) {
    check_position(p.value);
  } else {
    check_reason(p.reason);
  }
  (void)component::addressed_to(in.ConsumeBool() ? kind.c_str() : nullptr, issuer);
  return 0;
}
