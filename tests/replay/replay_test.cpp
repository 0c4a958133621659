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
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "support/child_process.hpp"
#include "support/dds_domains.hpp"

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

// `gyrocompass run` of the same recording (the default method, filter) with `echo` readers of
// Heading and Attitude: every sample at a whole second of device time must equal
// expected_run_echo.json field by field. The recording plays at 3 x real time, so the DDS path
// is the one a vehicle sees. The readers start first, but the writers may publish before
// discovery matched them: samples missed at the start are allowed, none after the first one
// received, and the second half of the run (6 s ..) must be there. The stamp is wall clock and
// is not compared; its step between samples must equal the device time step (the stamp follows
// device time, never arrival). Attitude has no sample count: its key is its stamp mapped back to
// device time through a Heading sample of the same run.
class RunEchoReplay : public ReplayTest {
 protected:
  static constexpr std::int64_t kNsPerSample = 1'000'000;  // 1 kHz recording
  static constexpr std::int64_t kLastSample = 12'000;      // 12 s
  static constexpr std::int64_t kKeptEvery = 1'000;        // one sample per second in the file
  static constexpr std::int64_t kRequiredFrom = 6'000;     // the second half must all arrive

  static std::int64_t stamp_ns(const nlohmann::json& sample) {
    return sample.at("stamp").at("sec").get<std::int64_t>() * 1'000'000'000 +
           sample.at("stamp").at("nanosec").get<std::int64_t>();
  }
  static std::vector<nlohmann::json> lines(const std::string& text) {
    std::vector<nlohmann::json> out;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) {
      if (!line.empty()) out.push_back(nlohmann::json::parse(line));
    }
    return out;
  }
};

TEST_F(RunEchoReplay, HeadingAndAttitudeMatchTheGoldenFile) {
  const std::string domain = std::to_string(test::domains::kReplayRunEcho);
  const std::vector<std::string> echo = {GYROCOMPASS_EXE, "echo", "--domain", domain, "--topic"};
  std::vector<std::string> echo_heading = echo;
  echo_heading.emplace_back("Heading");
  std::vector<std::string> echo_attitude = echo;
  echo_attitude.emplace_back("Attitude");
  test::ChildProcess heading_reader(echo_heading);
  test::ChildProcess attitude_reader(echo_attitude);
  const test::ProcessResult run =
      gyrocompass({"run", "--domain", domain, "--source", "file://" + recording_ + "?speed=3",
                   "--lat", "49", "--height", "-30", "--window", "10"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  // The last sample is on its way to the readers when `run` ends: wait for it (a condition, not
  // a sleep), then stop them.
  const std::string last = "\"samples\":" + std::to_string(kLastSample);
  for (int i = 0; i < 300 && heading_reader.stdout_text().find(last) == std::string::npos; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  for (test::ChildProcess* reader : {&heading_reader, &attitude_reader}) {
    reader->send_signal(SIGINT);
    const std::optional<int> code = reader->wait_for(std::chrono::seconds(30));
    ASSERT_TRUE(code.has_value());
    EXPECT_EQ(*code, 0) << reader->stderr_text();
  }
  const std::vector<nlohmann::json> headings = lines(heading_reader.stdout_text());
  const std::vector<nlohmann::json> attitudes = lines(attitude_reader.stdout_text());
  ASSERT_FALSE(headings.empty()) << run.err;
  ASSERT_FALSE(attitudes.empty()) << run.err;

  // Device time of a stamp: the offset stamp - t of this run, from the last Heading.
  const std::int64_t offset_ns =
      stamp_ns(headings.back()) - headings.back().at("samples").get<std::int64_t>() * kNsPerSample;
  std::vector<std::string> diffs;
  nlohmann::json actual = {{"Heading", nlohmann::json::array()},
                           {"Attitude", nlohmann::json::array()}};
  const auto keep = [&](const std::vector<nlohmann::json>& samples, const std::string& topic) {
    std::int64_t previous = -1;
    for (nlohmann::json sample : samples) {
      const std::int64_t stamp = stamp_ns(sample);
      const std::int64_t key = (stamp - offset_ns + kNsPerSample / 2) / kNsPerSample;
      if (std::llabs(stamp - offset_ns - key * kNsPerSample) > 1000) {
        diffs.push_back(topic + " stamp " + std::to_string(stamp) + " is not on device time");
      }
      // The start announcement at the first IMU sample (samples 0, before the first block) is
      // not on the 10 Hz grid; a reader that matched early sees it, a later one does not.
      if (key < 100) continue;
      if (sample.contains("samples") && sample.at("samples").get<std::int64_t>() != key) {
        diffs.push_back(topic + " stamp of sample " + sample.at("samples").dump() + " maps to " +
                        std::to_string(key));
      }
      if (key == previous) continue;  // the end of the stream publishes the final sample again
      if (previous >= 0 && key != previous + 100) {
        diffs.push_back(topic + ": after sample " + std::to_string(previous) + " came " +
                        std::to_string(key) + " (one every 100 expected)");
      }
      previous = key;
      if (key % kKeptEvery != 0) continue;
      sample.erase("stamp");
      sample["device_sample"] = key;
      actual[topic].push_back(sample);
    }
  };
  keep(headings, "Heading");
  keep(attitudes, "Attitude");
  if (updating()) {
    std::ofstream(GYROCOMPASS_REPLAY_EXPECTED_RUN_ECHO) << actual.dump(2) << '\n';
    GTEST_SKIP() << "wrote " << GYROCOMPASS_REPLAY_EXPECTED_RUN_ECHO;
  }
  const nlohmann::json expected =
      nlohmann::json::parse(read_text(GYROCOMPASS_REPLAY_EXPECTED_RUN_ECHO));
  for (const std::string topic : {"Heading", "Attitude"}) {
    std::map<std::int64_t, const nlohmann::json*> by_key;
    for (const nlohmann::json& sample : actual.at(topic)) {
      by_key[sample.at("device_sample").get<std::int64_t>()] = &sample;
    }
    for (const nlohmann::json& want : expected.at(topic)) {
      const std::int64_t key = want.at("device_sample").get<std::int64_t>();
      const auto got = by_key.find(key);
      if (got == by_key.end()) {
        if (key >= kRequiredFrom)
          diffs.push_back(topic + " sample " + std::to_string(key) + ": missing");
        continue;
      }
      compare(*got->second, want, topic + "[" + std::to_string(key) + "]", diffs);
      by_key.erase(got);
    }
    for (const auto& [key, sample] : by_key) {
      diffs.push_back(topic + " sample " + std::to_string(key) + ": not expected");
    }
  }
  std::string report;
  for (const std::string& d : diffs) report += d + '\n';
  EXPECT_TRUE(diffs.empty()) << report << "run:\n" << run.err;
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
