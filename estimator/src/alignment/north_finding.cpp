#include "gyrocompass/estimator/alignment/north_finding.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

#include "gyrocompass/common/text.hpp"
#include "gyrocompass/common/units.hpp"

namespace gyrocompass::estimator {
namespace {

using common::kDegPerRad;
constexpr std::size_t kPromptCapacity = 96;

}  // namespace

const char* to_string(NorthFindingProcedure p) noexcept {
  switch (p) {
    case NorthFindingProcedure::kTwoPosition:
      return "two_position";
    case NorthFindingProcedure::kFourPosition:
      return "four_position";
    case NorthFindingProcedure::kMaytag:
      return "maytag";
  }
  return "two_position";
}

std::optional<NorthFindingProcedure> parse_north_finding_procedure(std::string_view text) noexcept {
  // Never throws in practice (a few bytes); a failed allocation reads as "no such name".
  std::string lower;
  try {
    lower = common::lower_case(text);
  } catch (...) {
    return std::nullopt;
  }
  for (auto p : {NorthFindingProcedure::kTwoPosition, NorthFindingProcedure::kFourPosition,
                 NorthFindingProcedure::kMaytag}) {
    if (lower == to_string(p)) return p;
  }
  return std::nullopt;
}

NorthFindingGuide::NorthFindingGuide(const NorthFindingPlan& plan) : plan_(plan) {
  if (!(plan.hold_s >= 10.0 && plan.hold_s <= 3600.0)) {
    char text[160];
    std::snprintf(text, sizeof text, "NorthFindingPlan: hold_s = %.10g s is outside [10, 3600] s",
                  plan.hold_s);
    throw std::invalid_argument(text);
  }
  if (!(plan.turn_tolerance_deg >= 1.0 && plan.turn_tolerance_deg <= 60.0)) {
    char text[160];
    std::snprintf(text, sizeof text,
                  "NorthFindingPlan: turn_tolerance_deg = %.10g deg is outside [1, 60] deg",
                  plan.turn_tolerance_deg);
    throw std::invalid_argument(text);
  }
  switch (plan.procedure) {
    case NorthFindingProcedure::kTwoPosition:
      turns_deg_ = {180.0};
      break;
    case NorthFindingProcedure::kFourPosition:
      turns_deg_ = {90.0, 90.0, 90.0};
      break;
    case NorthFindingProcedure::kMaytag:
      turns_deg_ = {180.0, -180.0, 180.0, -180.0, 180.0, -180.0};
      break;
  }
  prompt_.text.reserve(kPromptCapacity);
  prompt_.positions = static_cast<std::uint32_t>(turns_deg_.size() + 1);
}

void NorthFindingGuide::start(double heading_rad) noexcept {
  prompt_.active = true;
  prompt_.done = false;
  prompt_.position = 1;
  prompt_.progress = 0.0;
  prompt_.turn_deg = 0.0;
  holding_ = true;
  held_s_ = 0.0;
  total_held_s_ = 0.0;
  turn_start_heading_rad_ = heading_rad;
  last_t_s_ = -1.0;
  set_text();
}

void NorthFindingGuide::cancel() noexcept {
  prompt_.active = false;
  prompt_.done = false;
  prompt_.turn_deg = 0.0;
  prompt_.text.clear();
}

void NorthFindingGuide::update(BaseMotion motion, double heading_rad, double t_s) noexcept {
  if (!prompt_.active || prompt_.done) {
    last_t_s_ = t_s;
    return;
  }
  const double dt = last_t_s_ < 0.0 ? 0.0 : std::clamp(t_s - last_t_s_, 0.0, 1.0);
  last_t_s_ = t_s;
  const std::size_t index = prompt_.position - 1;
  if (holding_) {
    if (motion == BaseMotion::kStill) {
      held_s_ += dt;
      total_held_s_ += dt;
    }
    if (held_s_ >= plan_.hold_s) {
      if (index >= turns_deg_.size()) {
        prompt_.done = true;
      } else {
        holding_ = false;
        prompt_.turn_deg = turns_deg_[index];
        turn_start_heading_rad_ = heading_rad;
      }
    }
  } else {
    const double turned_deg =
        common::wrap_180_deg((heading_rad - turn_start_heading_rad_) * kDegPerRad);
    const double asked_deg = prompt_.turn_deg;
    // A 180 deg turn may be measured as -180: compare the wrapped difference.
    const double off_deg = std::abs(common::wrap_180_deg(turned_deg - asked_deg));
    if (off_deg <= plan_.turn_tolerance_deg && motion == BaseMotion::kStill) {
      holding_ = true;
      held_s_ = 0.0;
      prompt_.turn_deg = 0.0;
      ++prompt_.position;
    }
  }
  prompt_.progress =
      std::min(1.0, total_held_s_ / (plan_.hold_s * static_cast<double>(prompt_.positions)));
  set_text();
}

void NorthFindingGuide::set_text() noexcept {
  char text[kPromptCapacity];
  if (prompt_.done) {
    std::snprintf(text, sizeof text, "done: north found (%u positions)", prompt_.positions);
  } else if (!holding_) {
    std::snprintf(text, sizeof text, "turn %.0f deg to the %s, then hold still",
                  std::abs(prompt_.turn_deg), prompt_.turn_deg >= 0.0 ? "right" : "left");
  } else if (held_s_ <= 0.0) {
    std::snprintf(text, sizeof text, "hold still %.0f s (position %u of %u)", plan_.hold_s,
                  prompt_.position, prompt_.positions);
  } else {
    std::snprintf(text, sizeof text, "position %u of %u, %.0f %%: hold still %.0f s more",
                  prompt_.position, prompt_.positions, 100.0 * held_s_ / plan_.hold_s,
                  std::max(0.0, plan_.hold_s - held_s_));
  }
  prompt_.text.assign(text);
}

}  // namespace gyrocompass::estimator
