#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gyrocompass/estimator/alignment/filter_aligner.hpp"

namespace gyrocompass::estimator {

/// Multi-position north-finding procedures: still holds separated by yaw turns, which make the
/// horizontal gyro biases observable (FilterAligner does the estimation; this only guides).
enum class NorthFindingProcedure : std::uint8_t {
  kTwoPosition = 0,   ///< hold, turn 180 deg, hold
  kFourPosition = 1,  ///< hold, then three times: turn 90 deg, hold
  kMaytag = 2,        ///< hold, then three times back and forth: turn +180, hold, -180, hold
};
/// "two_position", "four_position", "maytag".
[[nodiscard]] const char* to_string(NorthFindingProcedure p) noexcept;
/// Parses the names above (case-insensitive); nullopt otherwise.
[[nodiscard]] std::optional<NorthFindingProcedure> parse_north_finding_procedure(
    std::string_view text) noexcept;

/// Settings of a guided procedure; validated by NorthFindingGuide's constructor.
struct NorthFindingPlan {
  NorthFindingProcedure procedure = NorthFindingProcedure::kTwoPosition;
  double hold_s = 150.0;             ///< still time per position [s], [10, 3600]
  double turn_tolerance_deg = 20.0;  ///< a turn counts when within this of its angle, [1, 60]
};

/// What the operator should do now, and how far the procedure is.
struct NorthFindingPrompt {
  bool active = false;          ///< a procedure is running
  bool done = false;            ///< every position held: the heading is the procedure's result
  std::uint32_t position = 0;   ///< 1-based position being held or turned into
  std::uint32_t positions = 0;  ///< positions of the procedure
  double progress = 0.0;        ///< [0, 1] over the whole procedure's still time
  double turn_deg = 0.0;        ///< the turn asked for now (positive = clockwise), 0 when holding
  /// One line for a pilot: "hold still 150 s", "turn 180 deg to the right",
  /// "position 2 of 2, 40 %", "done: north found" or why it waits.
  std::string text;
};

/// Guides a pilot through a procedure by watching the filter: still time counts while the
/// filter sees the base still, a turn counts when the heading has changed by the asked angle
/// (within the tolerance) and the base is still again. update() never throws; the prompt text
/// is rebuilt into a string whose capacity is reserved up front.
class NorthFindingGuide {
 public:
  /// @throws std::invalid_argument naming the field and the range.
  explicit NorthFindingGuide(const NorthFindingPlan& plan);

  /// Starts the procedure at the current heading [rad] (call after FilterAligner::restart() or
  /// with a running filter).
  void start(double heading_rad) noexcept;
  void cancel() noexcept;
  /// Feeds the filter's state after a block: its motion, heading [rad] and data time [s].
  void update(BaseMotion motion, double heading_rad, double t_s) noexcept;
  [[nodiscard]] const NorthFindingPrompt& prompt() const noexcept { return prompt_; }
  [[nodiscard]] const NorthFindingPlan& plan() const noexcept { return plan_; }

 private:
  void set_text() noexcept;

  NorthFindingPlan plan_;
  std::vector<double> turns_deg_;  // the turn before positions 2..n
  NorthFindingPrompt prompt_;
  bool holding_ = true;  // holding (true) or turning into the next position
  double held_s_ = 0.0;  // still time of the current position
  double total_held_s_ = 0.0;
  double turn_start_heading_rad_ = 0.0;
  double last_t_s_ = -1.0;
};

}  // namespace gyrocompass::estimator
