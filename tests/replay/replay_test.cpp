// Golden replay: fixed simulated recordings (seeded, written at test time by `gyrocompass
// simulate`) must give the checked-in expected_align.json, expected_align.txt and
// expected_calibrate.json.
//
// Tolerances: strings, booleans, nulls and integers are exact; a floating-point field may differ
// by 1e-9 absolute plus 1e-9 relative (compiler and optimisation level only, never behaviour).
// The "source" field names the recording; its temp dir is removed before the comparison.
// The text report (`align` without --json) of the same recording must equal expected_align.txt
// exactly, with the temp dir removed from the path.
// Set GYROCOMPASS_REPLAY_UPDATE=1 to rewrite the expected files instead of comparing.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "support/child_process.hpp"

namespace gyrocompass {
namespace {

constexpr double kAbsTolerance = 1e-9;
constexpr double kRelTolerance = 1e-9;

test::ProcessResult gyrocompass(std::vector<std::string> args) {
  args.insert(args.begin(), GYROCOMPASS_EXE);
  return test::run_process(args, std::chrono::seconds(120));
}

/// Appends one line per difference between `actual` and `expected` below `where`.
void compare(const nlohmann::json& actual, const nlohmann::json& expected, const std::string& where,
             std::vector<std::string>& diffs) {
  if (expected.is_number_float() || (expected.is_number() && actual.is_number_float())) {
    if (!actual.is_number()) {
      diffs.push_back(where + ": expected " + expected.dump() + ", got " + actual.dump());
      return;
    }
    const double a = actual.get<double>();
    const double e = expected.get<double>();
    if (std::fabs(a - e) > kAbsTolerance + kRelTolerance * std::fabs(e)) {
      diffs.push_back(where + ": expected " + expected.dump() + ", got " + actual.dump());
    }
    return;
  }
  if (expected.is_object()) {
    if (!actual.is_object()) {
      diffs.push_back(where + ": expected an object, got " + actual.dump());
      return;
    }
    for (const auto& [key, value] : expected.items()) {
      if (!actual.contains(key)) {
        diffs.push_back(where + "." + key + ": missing");
      } else {
        compare(actual.at(key), value, where + "." + key, diffs);
      }
    }
    for (const auto& [key, value] : actual.items()) {
      if (!expected.contains(key)) diffs.push_back(where + "." + key + ": not expected");
    }
    return;
  }
  if (actual != expected) {
    diffs.push_back(where + ": expected " + expected.dump() + ", got " + actual.dump());
  }
}

bool updating() {
  const char* update = std::getenv("GYROCOMPASS_REPLAY_UPDATE");
  return update != nullptr && std::string(update) == "1";
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in) << "cannot read " << path;
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// `text` with every occurrence of `what` removed.
std::string without(std::string text, const std::string& what) {
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at)) {
    text.erase(at, what.size());
  }
  return text;
}

class ReplayTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::make_temp_dir("replay");
    recording_ = (dir_ / "golden.kvh").string();
    const test::ProcessResult sim = gyrocompass(
        {"simulate", "--out",  recording_, "--format",   "kvh",   "--heading", "123.4",
         "--pitch",  "4.5",    "--roll",   "-2.5",       "--lat", "49",        "--height",
         "-30",      "--seed", "20261218", "--duration", "12",    "--rate",    "1000"});
    ASSERT_EQ(sim.exit_code, 0) << sim.err;
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  /// `gyrocompass align` of the recording with `extra` arguments; the temp dir removed.
  std::string align(const std::vector<std::string>& extra) {
    std::vector<std::string> args = {"align", "--source", "file://" + recording_,
                                     "--lat", "49",       "--height",
                                     "-30",   "--window", "10"};
    args.insert(args.end(), extra.begin(), extra.end());
    // The triad goldens stay pinned to triad whatever the default method is.
    if (std::find(extra.begin(), extra.end(), "--method") == extra.end()) {
      args.insert(args.end(), {"--method", "triad"});
    }
    const test::ProcessResult r = gyrocompass(args);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return without(r.out, dir_.string());
  }
  std::filesystem::path dir_;
  std::string recording_;
};

TEST_F(ReplayTest, AlignTextMatchesTheGoldenFile) {
  const std::string actual = align({});
  if (updating()) {
    std::ofstream(GYROCOMPASS_REPLAY_EXPECTED_TEXT) << actual;
    GTEST_SKIP() << "wrote " << GYROCOMPASS_REPLAY_EXPECTED_TEXT;
  }
  EXPECT_EQ(actual, read_text(GYROCOMPASS_REPLAY_EXPECTED_TEXT));
}

TEST_F(ReplayTest, AlignFilterJsonMatchesTheGoldenFile) {
  const nlohmann::json actual = nlohmann::json::parse(align({"--method", "filter", "--json"}));
  if (updating()) {
    std::ofstream(GYROCOMPASS_REPLAY_EXPECTED_FILTER) << actual.dump(2) << '\n';
    GTEST_SKIP() << "wrote " << GYROCOMPASS_REPLAY_EXPECTED_FILTER;
  }
  const nlohmann::json expected =
      nlohmann::json::parse(read_text(GYROCOMPASS_REPLAY_EXPECTED_FILTER));
  std::vector<std::string> diffs;
  compare(actual, expected, "align", diffs);
  std::string report;
  for (const std::string& d : diffs) report += d + '\n';
  EXPECT_TRUE(diffs.empty()) << report << "actual output:\n" << actual.dump(2);
}

TEST_F(ReplayTest, AlignJsonMatchesTheGoldenFile) {
  const nlohmann::json actual = nlohmann::json::parse(align({"--json"}));
  if (updating()) {
    std::ofstream(GYROCOMPASS_REPLAY_EXPECTED) << actual.dump(2) << '\n';
    GTEST_SKIP() << "wrote " << GYROCOMPASS_REPLAY_EXPECTED;
  }
  const nlohmann::json expected = nlohmann::json::parse(read_text(GYROCOMPASS_REPLAY_EXPECTED));

  std::vector<std::string> diffs;
  compare(actual, expected, "align", diffs);
  std::string report;
  for (const std::string& d : diffs) report += d + '\n';
  EXPECT_TRUE(diffs.empty()) << report << "actual output:\n" << actual.dump(2);
}

// The static detector and the bias calibration: 12 poses, `calibrate --json`.
TEST(CalibrateReplay, CalibrateJsonMatchesTheGoldenFile) {
  const test::ScopedTempDir scoped("replay-cal");
  const std::filesystem::path& dir = scoped.path();
  const std::string recording = (dir / "cal12.kvh").string();
  const test::ProcessResult sim = gyrocompass(
      {"simulate", "--out", recording, "--poses", "cal12", "--hold", "12", "--transition", "2",
       "--seed", "99", "--gyro-bias", "0.5", "--accel-bias", "1", "--lat", "49"});
  ASSERT_EQ(sim.exit_code, 0) << sim.err;
  const test::ProcessResult r = gyrocompass(
      {"calibrate", "--source", "file://" + recording, "--lat", "49", "--json", "--min-pose", "5"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json actual = nlohmann::json::parse(without(r.out, dir.string()));
  if (updating()) {
    std::ofstream(GYROCOMPASS_REPLAY_EXPECTED_CALIBRATE) << actual.dump(2) << '\n';
    GTEST_SKIP() << "wrote " << GYROCOMPASS_REPLAY_EXPECTED_CALIBRATE;
  }
  const nlohmann::json expected =
      nlohmann::json::parse(read_text(GYROCOMPASS_REPLAY_EXPECTED_CALIBRATE));
  std::vector<std::string> diffs;
  compare(actual, expected, "calibrate", diffs);
  std::string report;
  for (const std::string& d : diffs) report += d + '\n';
  EXPECT_TRUE(diffs.empty()) << report << "actual output:\n" << actual.dump(2);
}

}  // namespace
}  // namespace gyrocompass
