// NorthFindingGuide on a simulated pilot who follows a two-position and a four-position
// procedure: the prompts in order, the positions counted from the filter's view of the base,
// done at the end with the heading within its sigma.

#include "gyrocompass/estimator/alignment/north_finding.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "scenarios.hpp"

namespace gyrocompass::moving_base {
namespace {

using estimator::BaseMotion;
using estimator::EarthModel;
using estimator::FilterAligner;
using estimator::NorthFindingGuide;
using estimator::NorthFindingPlan;
using estimator::NorthFindingProcedure;

struct Trace {
  std::vector<std::string> texts;  // each distinct prompt kind in order
  bool done = false;
  double heading_error_deg = 0.0;
  double heading_std_deg = 0.0;
};

// The pilot holds `pilot_hold_s` per position and turns as the scenario says; the guide asks
// for `plan.hold_s`.
Trace follow(const Scenario& s, const NorthFindingPlan& plan) {
  FilterAligner filter(s.filter, EarthModel(s.lat_deg, 0.0));
  NorthFindingGuide guide(plan);
  Trace trace;
  bool started = false;
  run<FilterAligner>(s, filter, {}, [&](double t, const FilterAligner& f, const auto&) {
    const auto& sol = f.solution();
    if (!sol.attitude_valid) return;
    if (!started) {
      guide.start(sol.attitude.heading_rad);
      started = true;
    }
    guide.update(f.status().motion, sol.attitude.heading_rad, t);
    const std::string& text = guide.prompt().text;
    const std::string kind = text.substr(0, text.find(' '));
    if (trace.texts.empty() || trace.texts.back().substr(0, trace.texts.back().find(' ')) != kind) {
      trace.texts.push_back(text);
    }
  });
  trace.done = guide.prompt().done;
  const auto& sol = filter.solution();
  hal::sim::TrajectoryModel model(s.trajectory);
  trace.heading_error_deg = wrap_deg(sol.attitude.heading_rad / kDeg -
                                     model.at(static_cast<double>(sol.t_ns) * 1e-9).heading_deg);
  trace.heading_std_deg = sol.uncertainty.heading_std_rad / kDeg;
  return trace;
}

TEST(NorthFindingGuide, LeadsAPilotThroughTwoPositionsToNorth) {
  const Scenario s = two_position(2);  // 150 s, 180 deg in 20 s, 150 s; 1 deg/h bias
  NorthFindingPlan plan;
  plan.hold_s = 130.0;  // the coarse stage and the still test take a few seconds of the 150
  const Trace trace = follow(s, plan);
  ASSERT_GE(trace.texts.size(), 4U);
  EXPECT_EQ(trace.texts.front().rfind("hold still 130 s (position 1 of 2)", 0), 0U)
      << trace.texts.front();
  bool asked_turn = false;
  for (const auto& t : trace.texts)
    asked_turn = asked_turn || t == "turn 180 deg to the right, then hold still";
  EXPECT_TRUE(asked_turn);
  EXPECT_EQ(trace.texts.back(), "done: north found (2 positions)");
  EXPECT_TRUE(trace.done);
  EXPECT_LT(std::abs(trace.heading_error_deg), 3.5 * trace.heading_std_deg);
  EXPECT_LT(trace.heading_std_deg, 0.5);
}

TEST(NorthFindingGuide, FourPositionsAskForThreeQuarterTurns) {
  const Scenario s = four_position(1);
  NorthFindingPlan plan;
  plan.procedure = NorthFindingProcedure::kFourPosition;
  plan.hold_s = 130.0;
  const Trace trace = follow(s, plan);
  int turns = 0;
  for (const auto& t : trace.texts)
    turns += t == "turn 90 deg to the right, then hold still" ? 1 : 0;
  EXPECT_EQ(turns, 3);
  EXPECT_TRUE(trace.done);
}

TEST(NorthFindingGuide, AWrongTurnIsNotCountedAsThePosition) {
  // The pilot turns 90 deg where 180 are asked: the guide keeps asking.
  Scenario s = positions(3, "wrong-turn", 150.0, 20.0, {90.0});
  NorthFindingPlan plan;
  plan.hold_s = 130.0;
  const Trace trace = follow(s, plan);
  EXPECT_FALSE(trace.done);
  EXPECT_EQ(trace.texts.back(), "turn 180 deg to the right, then hold still");
}

TEST(NorthFindingGuide, NamesAndRangesAreChecked) {
  EXPECT_EQ(estimator::parse_north_finding_procedure("MAYTAG"), NorthFindingProcedure::kMaytag);
  EXPECT_EQ(estimator::parse_north_finding_procedure("two_position"),
            NorthFindingProcedure::kTwoPosition);
  EXPECT_FALSE(estimator::parse_north_finding_procedure("three_position").has_value());
  NorthFindingPlan plan;
  plan.hold_s = 5.0;
  try {
    NorthFindingGuide guide(plan);
    FAIL() << "hold_s 5 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("hold_s = 5 s is outside [10, 3600] s"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace gyrocompass::moving_base
