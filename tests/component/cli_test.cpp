// The gyrocompass executable as a user runs it: help, bad input, and offline alignment of a
// recording written by `gyrocompass simulate` at test time.

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "support/child_process.hpp"
#include "support/dds_test_config.hpp"

namespace gyrocompass {
namespace {

using test::line_count;
using test::ProcessResult;

const std::string kExe = GYROCOMPASS_EXE;

ProcessResult gyrocompass(std::vector<std::string> args) {
  args.insert(args.begin(), kExe);
  return test::run_process(args, std::chrono::seconds(60));
}

/// Bad input: a non-zero exit and exactly one line "gyrocompass: error: ..." on stderr.
void expect_one_line_error(const ProcessResult& r, int exit_code, const std::string& needle) {
  EXPECT_EQ(r.exit_code, exit_code) << r.err;
  EXPECT_EQ(line_count(r.err), 1U) << r.err;
  EXPECT_EQ(r.err.rfind("gyrocompass: error: ", 0), 0U) << r.err;
  EXPECT_NE(r.err.find(needle), std::string::npos) << "expected '" << needle << "' in: " << r.err;
}

class CliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    test::use_loopback_dds_config();
    dir_ = test::make_temp_dir("cli");
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  std::filesystem::path dir_;
};

// --- help ---------------------------------------------------------------------------------

TEST(CliHelp, TopLevelListsTheSubcommands) {
  const ProcessResult r = gyrocompass({"--help"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  for (const char* sub : {"run", "align", "echo", "simulate"}) {
    EXPECT_NE(r.out.find(sub), std::string::npos) << sub << "\n" << r.out;
  }
}

class CliSubcommandHelp : public ::testing::TestWithParam<std::pair<const char*, const char*>> {};

TEST_P(CliSubcommandHelp, ShowsItsOptions) {
  const auto [sub, option] = GetParam();
  const ProcessResult r = gyrocompass({sub, "--help"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find(option), std::string::npos) << r.out;
  EXPECT_TRUE(r.err.empty()) << r.err;
}

INSTANTIATE_TEST_SUITE_P(
    AllSubcommands, CliSubcommandHelp,
    ::testing::Values(std::make_pair("run", "--sensor-id"), std::make_pair("run", "--domain"),
                      std::make_pair("align", "--json"), std::make_pair("align", "--window"),
                      std::make_pair("echo", "--topic"), std::make_pair("echo", "--timeout"),
                      std::make_pair("simulate", "--out"), std::make_pair("simulate", "--arw")),
    [](const auto& param_info) {
      std::string name = std::string(param_info.param.first) + "_" + (param_info.param.second + 2);
      for (char& c : name) {
        if (c == '-') c = '_';
      }
      return name;
    });

// --- usage errors (exit 2) ------------------------------------------------------------------

TEST(CliUsage, NoSubcommand) { expect_one_line_error(gyrocompass({}), 2, "subcommand"); }

TEST(CliUsage, UnknownOption) {
  expect_one_line_error(gyrocompass({"run", "--bogus"}), 2, "--bogus");
}

TEST(CliUsage, AlignNeedsASource) { expect_one_line_error(gyrocompass({"align"}), 2, "--source"); }

TEST(CliUsage, NonNumericLatitude) {
  expect_one_line_error(gyrocompass({"align", "--source", "file:///x.kvh", "--lat", "north"}), 2,
                        "--lat");
}

TEST(CliUsage, UnknownEchoTopic) {
  expect_one_line_error(gyrocompass({"echo", "--topic", "Position"}), 2, "Position");
}

TEST(CliUsage, UnknownEchoFieldListsTheTopicsFields) {
  const ProcessResult r =
      gyrocompass({"echo", "--topic", "heading", "--fields", "heading_deg,bogus"});
  expect_one_line_error(r, 2, "unknown field(s) bogus of Heading; allowed: ");
  EXPECT_NE(r.err.find("heading_std_rad"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("sensor_id"), std::string::npos) << r.err;
}

TEST(CliUsage, UnknownEchoFormat) {
  expect_one_line_error(gyrocompass({"echo", "--format", "xml"}), 2, "xml");
}

TEST(CliUsage, MonitorRefreshOutOfRange) {
  expect_one_line_error(gyrocompass({"monitor", "--refresh", "0"}), 2, "--refresh");
}

TEST(CliUsage, NegativeEchoMaxAge) {
  expect_one_line_error(gyrocompass({"echo", "--max-age-ms", "-5"}), 2, "--max-age-ms");
}

TEST(CliUsage, SimulateNeedsAnOutputFile) {
  expect_one_line_error(gyrocompass({"simulate"}), 2, "--out");
}

// --- runtime errors (exit 1) ----------------------------------------------------------------

TEST_F(CliTest, UnknownSchemeListsTheKnownOnes) {
  expect_one_line_error(gyrocompass({"align", "--source", "xyz://a"}), 1, "file, sim");
  expect_one_line_error(gyrocompass({"run", "--source", "xyz://a", "--domain",
                                     std::to_string(gyrocompass::test::domains::kCliBadSource)}),
                        1, "file, sim");
}

TEST_F(CliTest, MissingFileIsNamed) {
  const std::string missing = path("no-such-recording.kvh");
  expect_one_line_error(gyrocompass({"align", "--source", "file://" + missing}), 1, missing);
  expect_one_line_error(gyrocompass({"run", "--source", "file://" + missing, "--domain",
                                     std::to_string(gyrocompass::test::domains::kCliBadSource)}),
                        1, missing);
}

TEST_F(CliTest, UnreadableFileIsAnError) {
  // A directory cannot be played back.
  expect_one_line_error(gyrocompass({"align", "--source", "file://" + dir_.string()}), 1,
                        dir_.string());
}

TEST_F(CliTest, GarbageFileSaysNothingDecodedWithTheCounters) {
  const std::string garbage = path("garbage.kvh");
  {
    std::mt19937 rng(1234);
    std::ofstream out(garbage, std::ios::binary);
    for (int i = 0; i < 64 * 1024; ++i) out.put(static_cast<char>(rng() & 0xFF));
  }
  const ProcessResult r = gyrocompass({"align", "--source", "file://" + garbage});
  expect_one_line_error(r, 1, "no IMU samples decoded");
  EXPECT_NE(r.err.find(garbage), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("bytes_discarded="), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("frames_ok=0"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

TEST_F(CliTest, GarbageFileMakesRunFailToo) {
  const std::string garbage = path("garbage.kvh");
  {
    std::ofstream out(garbage, std::ios::binary);
    for (int i = 0; i < 4096; ++i) out.put(static_cast<char>(i * 7));
  }
  const ProcessResult r = gyrocompass({"run", "--source", "file://" + garbage, "--domain",
                                       std::to_string(gyrocompass::test::domains::kCliGarbage)});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  // run logs while it works; the error is one line of its own, the last one.
  const auto pos = r.err.find("gyrocompass: error: no IMU samples decoded");
  ASSERT_NE(pos, std::string::npos) << r.err;
  EXPECT_EQ(line_count(r.err.substr(pos)), 1U) << r.err;
}

TEST_F(CliTest, EmptyFileIsAnError) {
  const std::string empty = path("empty.kvh");
  std::ofstream(empty).close();
  expect_one_line_error(gyrocompass({"align", "--source", "file://" + empty}), 1,
                        "no IMU samples decoded");
}

TEST_F(CliTest, BadConfigNamesTheKey) {
  const std::string config = path("bad.yaml");
  std::ofstream(config) << "position:\n  latitude_deg: 95\n";
  expect_one_line_error(
      gyrocompass({"align", "--source", "file:///unused.kvh", "--config", config}), 1,
      "latitude_deg");
}

TEST_F(CliTest, MalformedConfigIsAnError) {
  const std::string config = path("malformed.yaml");
  std::ofstream(config) << "position: [unclosed\n";
  expect_one_line_error(gyrocompass({"run", "--config", config}), 1, config);
}

TEST_F(CliTest, MissingConfigFileIsNamed) {
  const std::string config = path("missing.yaml");
  expect_one_line_error(gyrocompass({"run", "--config", config}), 1, config);
}

TEST_F(CliTest, OutOfRangeOverrideIsRejectedAfterTheOverrides) {
  expect_one_line_error(gyrocompass({"run", "--lat", "95"}), 1, "latitude");
  expect_one_line_error(gyrocompass({"run", "--domain", "300"}), 1, "domain");
  expect_one_line_error(gyrocompass({"align", "--source", "sim://", "--window", "0"}), 1, "window");
}

TEST_F(CliTest, BadSimulatorOptionIsNamed) {
  expect_one_line_error(gyrocompass({"align", "--source", "sim://?headng=3"}), 1, "headng");
  expect_one_line_error(gyrocompass({"simulate", "--out", path("x.kvh"), "--pitch", "100"}), 1,
                        "pitch");
}

TEST_F(CliTest, ColouredNoiseFlagsAreCheckedByName) {
  expect_one_line_error(
      gyrocompass({"simulate", "--out", path("x.kvh"), "--gyro-bias-instability", "200"}), 2,
      "--gyro-bias-instability: invalid value '200': expected a number in [0, 100] deg/h");
  expect_one_line_error(
      gyrocompass({"simulate", "--out", path("x.kvh"), "--poses", "level4", "--gyro-rrw", "1"}), 1,
      "coloured noise (gyro_rrw_deg_h_sqrt_h = 1) cannot be combined with poses");
}

TEST_F(CliTest, EchoTopicIsCaseInsensitive) {
  const ProcessResult r =
      gyrocompass({"echo", "--topic", "hEaLtH", "--domain",
                   std::to_string(gyrocompass::test::domains::kCliEmpty), "--timeout", "1"});
  expect_one_line_error(r, 1, "no sample on topic gyrocompass/Health");
}

TEST_F(CliTest, MonitorForADurationPrintsItsScreen) {
  const ProcessResult r =
      gyrocompass({"monitor", "--domain", std::to_string(gyrocompass::test::domains::kCliEmpty),
                   "--duration", "1.2"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(
      r.out.find("gyrocompass monitor: DDS domain " +
                 std::to_string(gyrocompass::test::domains::kCliEmpty) + ", 0 gyrocompass(es)"),
      std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("SENSOR_ID"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find('\x1b'), std::string::npos) << "no ANSI codes when not a terminal";
}

TEST_F(CliTest, EchoTimesOutWhenNothingArrives) {
  const ProcessResult r =
      gyrocompass({"echo", "--topic", "Heading", "--domain",
                   std::to_string(gyrocompass::test::domains::kCliEmpty), "--timeout", "1"});
  expect_one_line_error(r, 1, "no sample");
  EXPECT_TRUE(r.out.empty()) << r.out;
}

// --- offline alignment of a simulated recording -------------------------------------------

struct Truth {
  double heading_deg = 123.4;
  double pitch_deg = 5.0;
  double roll_deg = -3.0;
  double latitude_deg = 49.0;
};

double heading_error_deg(double a_deg, double b_deg) {
  double d = std::fmod(a_deg - b_deg + 540.0, 360.0) - 180.0;
  return std::abs(d);
}

TEST_F(CliTest, AlignJsonOnASimulatedRecordingMatchesTheTruth) {
  // GIVEN a 30 s static recording at 49 deg N, heading 123.4, pitch 5, roll -3
  const Truth truth;
  const std::string recording = path("static.kvh");
  const ProcessResult sim = gyrocompass({"simulate", "--out", recording, "--format", "kvh",
                                         "--heading", "123.4", "--pitch", "5", "--roll", "-3",
                                         "--lat", "49", "--seed", "42", "--duration", "30"});
  ASSERT_EQ(sim.exit_code, 0) << sim.err;
  ASSERT_TRUE(std::filesystem::exists(recording));
  // WHEN aligned offline with --json
  const ProcessResult r = gyrocompass(
      {"align", "--source", "file://" + recording, "--method", "triad", "--lat", "49", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // THEN stdout is exactly one JSON object
  EXPECT_EQ(line_count(r.out), 1U) << r.out;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_TRUE(j.is_object());
  EXPECT_EQ(j.at("state"), "ALIGNED");
  EXPECT_EQ(j.at("samples").get<std::uint64_t>(), 30000U);
  EXPECT_DOUBLE_EQ(j.at("window_s").get<double>(), 30.0);
  EXPECT_NEAR(j.at("averaging_s").get<double>(), 30.0, 1e-6);
  EXPECT_DOUBLE_EQ(j.at("latitude_deg").get<double>(), 49.0);
  EXPECT_EQ(j.at("motion_restarts").get<int>(), 0);
  // sigma is the white-noise floor of a KVH 1750 at 49 deg after 30 s: ~0.76 deg
  const double sigma_deg = j.at("heading_std_deg").get<double>();
  EXPECT_NEAR(sigma_deg, 0.76, 0.03);
  EXPECT_LT(heading_error_deg(j.at("heading_deg").get<double>(), truth.heading_deg),
            3.0 * sigma_deg);
  EXPECT_NEAR(j.at("pitch_deg").get<double>(), truth.pitch_deg, 0.05);
  EXPECT_NEAR(j.at("roll_deg").get<double>(), truth.roll_deg, 0.05);
  EXPECT_GT(j.at("pitch_std_deg").get<double>(), 0.0);
  EXPECT_GT(j.at("roll_std_deg").get<double>(), 0.0);
  const nlohmann::json& health = j.at("source_health");
  EXPECT_EQ(health.at("frames_ok").get<std::uint64_t>(), 30000U);
  EXPECT_EQ(health.at("crc_errors").get<std::uint64_t>(), 0U);
}

TEST_F(CliTest, AlignWithoutJsonPrintsAReadableSummary) {
  const std::string recording = path("static.csv");
  ASSERT_EQ(gyrocompass({"simulate", "--out", recording, "--heading", "200", "--duration", "5"})
                .exit_code,
            0);
  const ProcessResult r =
      gyrocompass({"align", "--source", "file://" + recording, "--window", "5"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("ALIGNED"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("heading"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("csv"), std::string::npos) << r.out;  // the source description
}

TEST_F(CliTest, SimulateWritesTheDvlDepthAndTruthOfATravellingTrajectory) {
  const std::string yaml = path("survey.yaml");
  std::ofstream(yaml) << "heading_deg: 45\n"
                         "speed_changes: [{start_s: 0, duration_s: 5, delta_m_s: 1}]\n"
                         "depth_changes: [{start_s: 2, duration_s: 6, delta_m: 3}]\n"
                         "current_m_s: [0.1, 0, 0]\n"
                         "dvl: {rate_hz: 4, dropouts: [{start_s: 5, duration_s: 1}]}\n"
                         "depth_sensor: {rate_hz: 2, noise_m: 0}\n";
  const std::string dvl = path("dvl.csv");
  const std::string depth = path("depth.csv");
  const std::string truth = path("truth.csv");
  const ProcessResult r = gyrocompass({"simulate", "--out", path("imu.csv"), "--duration", "10",
                                       "--trajectory", yaml, "--height", "-20", "--turn", "6,2,30",
                                       "--dvl", dvl, "--depth", depth, "--truth", truth});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto lines = [](const std::string& file) {
    std::ifstream in(file);
    std::vector<std::string> out;
    for (std::string line; std::getline(in, line);) out.push_back(line);
    return out;
  };
  const std::vector<std::string> d = lines(dvl);
  ASSERT_EQ(d.size(), 42U);  // header + pings 0 .. 10 s at 4 Hz
  EXPECT_EQ(d[0], "t_s,vx_m_s,vy_m_s,vz_m_s,sigma_m_s,valid");
  EXPECT_EQ(d[21].substr(0, 13), "5.000000,nan,");  // the scheduled dropout
  EXPECT_EQ(d[25].back(), '1');
  const std::vector<std::string> z = lines(depth);
  ASSERT_EQ(z.size(), 22U);
  EXPECT_EQ(z[0], "t_s,depth_m,sigma_m");
  EXPECT_EQ(z[1], "0.000000,20.000000,0.000000");
  EXPECT_EQ(z.back(), "10.000000,23.000000,0.000000");  // the 3 m dive
  const std::vector<std::string> t = lines(truth);
  ASSERT_EQ(t.size(), 102U);
  EXPECT_NE(t[0].find(",v_north_m_s,v_east_m_s,v_down_m_s,north_from_start_m,"), std::string::npos);
}

TEST_F(CliTest, SimulateRejectsABadDvlSettingNamingTheKey) {
  const std::string yaml = path("bad.yaml");
  std::ofstream(yaml) << "dvl: {noise_m_s: 2}\n";
  expect_one_line_error(gyrocompass({"simulate", "--out", path("x.csv"), "--duration", "1",
                                     "--trajectory", yaml, "--dvl", path("dvl.csv")}),
                        1, "dvl.noise_m_s = 2: expected [0, 1] m/s");
}

TEST_F(CliTest, AlignOfAShortRecordingSaysItIsNotAligned) {
  const std::string recording = path("short.kvh");
  ASSERT_EQ(gyrocompass({"simulate", "--out", recording, "--duration", "3"}).exit_code, 0);
  const ProcessResult r = gyrocompass({"align", "--source", "file://" + recording, "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("state"), "COLLECTING");
  EXPECT_NEAR(j.at("progress").get<double>(), 0.1, 0.01);
}

// --- alignment method, time series, plot (issue 11) ---------------------------------------

TEST(CliUsage, UnknownMethodNamesTheValueAndTheAllowedSet) {
  for (const char* command : {"align", "run"}) {
    const ProcessResult r = gyrocompass({command, "--source", "sim://", "--method", "kalman"});
    expect_one_line_error(r, 2, "'kalman' is not an alignment method; allowed: triad, filter");
  }
}

TEST_F(CliTest, AlignMethodIsCaseInsensitiveAndReported) {
  const std::string recording = path("still.kvh");
  ASSERT_EQ(gyrocompass({"simulate", "--out", recording, "--format", "kvh", "--duration", "10"})
                .exit_code,
            0);
  const ProcessResult r = gyrocompass({"align", "--source", "file://" + recording, "--method",
                                       "FILTER", "--window", "5", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("method"), "filter");
  EXPECT_EQ(j.at("gyro_bias_deg_h").size(), 3U);
  EXPECT_EQ(j.at("gyro_bias_std_deg_h").size(), 3U);
  EXPECT_EQ(j.at("accel_bias_mg").size(), 3U);
  EXPECT_EQ(j.at("motion"), "still");
  const ProcessResult triad = gyrocompass(
      {"align", "--source", "file://" + recording, "--method", "Triad", "--window", "5", "--json"});
  ASSERT_EQ(triad.exit_code, 0) << triad.err;
  const nlohmann::json t = nlohmann::json::parse(triad.out);
  EXPECT_EQ(t.at("method"), "triad");
  EXPECT_FALSE(t.contains("gyro_bias_deg_h"));
  const ProcessResult text = gyrocompass({"align", "--source", "file://" + recording, "--set",
                                          "alignment.method=filter", "--window", "5"});
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("method     filter"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("gyro bias"), std::string::npos) << text.out;
}

/// The sway of issue 11 on a recording written at test time, with its truth CSV.
class CliSwayTest : public CliTest {
 protected:
  void SetUp() override {
    CliTest::SetUp();
    recording_ = path("sway.kvh");
    truth_ = path("truth.csv");
    const ProcessResult sim = gyrocompass({"simulate",     "--out",       recording_,
                                           "--format",     "kvh",         "--heading",
                                           "63",           "--lat",       "49",
                                           "--seed",       "7",           "--duration",
                                           "90",           "--sway-roll", "2,7",
                                           "--sway-pitch", "1,9",         "--heave",
                                           "0.3,6",        "--lever-arm", "0.4,0.3,-0.98",
                                           "--truth",      truth_});
    ASSERT_EQ(sim.exit_code, 0) << sim.err;
  }
  std::string recording_;
  std::string truth_;
};

TEST_F(CliSwayTest, FilterAlignsWithin3SigmaOfTheTruthWhileTriadDoesNot) {
  const ProcessResult f = gyrocompass(
      {"align", "--source", "file://" + recording_, "--lat", "49", "--method", "filter", "--json"});
  ASSERT_EQ(f.exit_code, 0) << f.err;
  const nlohmann::json j = nlohmann::json::parse(f.out);
  ASSERT_EQ(j.at("state"), "ALIGNED") << f.out;
  const double sigma_deg = j.at("heading_std_deg").get<double>();
  EXPECT_LT(heading_error_deg(j.at("heading_deg").get<double>(), 63.0), 3.0 * sigma_deg) << f.out;
  EXPECT_EQ(j.at("motion"), "swaying");

  const ProcessResult t = gyrocompass(
      {"align", "--source", "file://" + recording_, "--lat", "49", "--method", "triad", "--json"});
  ASSERT_EQ(t.exit_code, 0) << t.err;
  EXPECT_NE(nlohmann::json::parse(t.out).at("state"), "ALIGNED") << t.out;
}

TEST_F(CliSwayTest, EveryPrintsOneLinePerPeriodThenTheResult) {
  const ProcessResult r = gyrocompass(
      {"align", "--source", "file://" + recording_, "--method", "filter", "--every", "10"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // t = 10, 20, ..., 80 s of device time (the last sample is at 89.999 s), then the result.
  std::vector<nlohmann::json> lines;
  std::istringstream in(r.out);
  for (std::string line; std::getline(in, line);) lines.push_back(nlohmann::json::parse(line));
  ASSERT_EQ(lines.size(), 9U) << r.out;
  for (std::size_t i = 0; i + 1 < lines.size(); ++i) {
    const nlohmann::json& l = lines[i];
    EXPECT_DOUBLE_EQ(l.at("t_s").get<double>(), 10.0 * static_cast<double>(i + 1));
    for (const char* key : {"state", "heading_deg", "heading_std_deg", "pitch_deg", "roll_deg",
                            "gyro_bias_deg_h", "gyro_bias_std_deg_h", "motion"}) {
      EXPECT_TRUE(l.contains(key)) << key << " in " << l.dump();
    }
    EXPECT_EQ(l.at("gyro_bias_deg_h").size(), 3U);
  }
  EXPECT_TRUE(lines.back().contains("source_health"));  // the final object as with --json
  EXPECT_EQ(lines.back().at("method"), "filter");
}

TEST_F(CliSwayTest, PlotWritesAPngWithTheTruth) {
  const std::string png = path("heading.png");
  const ProcessResult r = gyrocompass({"align", "--source", "file://" + recording_, "--method",
                                       "filter", "--plot", png, "--truth", truth_});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ASSERT_TRUE(std::filesystem::exists(png));
  EXPECT_GT(std::filesystem::file_size(png), 1000U);
  std::ifstream in(png, std::ios::binary);
  char magic[4] = {};
  in.read(magic, 4);
  EXPECT_EQ(std::string(magic + 1, 3), "PNG");
}

// --- align on a live source (issue 13, item 2) ---------------------------------------------

TEST_F(CliTest, AlignOnALiveSourceReturnsOnceAlignedWithProgressOnStderr) {
  // GIVEN the simulator in real time, without an end (duration=0)
  const auto start = std::chrono::steady_clock::now();
  const ProcessResult r =
      gyrocompass({"align", "--source", "sim://?speed=realtime&duration=0&heading=10", "--method",
                   "triad", "--window", "3", "--json"});
  const auto waited = std::chrono::steady_clock::now() - start;
  // THEN it prints the result and exits 0 once ALIGNED, long before the 60 s test timeout
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_LT(waited, std::chrono::seconds(40));
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("state"), "ALIGNED");
  EXPECT_EQ(j.at("end"), "aligned");
  EXPECT_LT(heading_error_deg(j.at("heading_deg").get<double>(), 10.0),
            3.0 * j.at("heading_std_deg").get<double>());
  EXPECT_NE(r.err.find("align: 1 s, COLLECTING"), std::string::npos) << r.err;
}

TEST_F(CliTest, AlignOnALiveSourceStopsAfterTheDurationWithTheStateItReached) {
  const ProcessResult r = gyrocompass({"align", "--source", "sim://?speed=realtime&duration=0",
                                       "--window", "30", "--duration", "2", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("state"), "COLLECTING");
  EXPECT_EQ(j.at("end"), "duration");
  EXPECT_NEAR(j.at("duration_s").get<double>(), 2.0, 0.01);
}

TEST_F(CliTest, AlignOfAFileStillPlaysToItsEnd) {
  const std::string recording = path("still10.kvh");
  ASSERT_EQ(gyrocompass({"simulate", "--out", recording, "--format", "kvh", "--duration", "10"})
                .exit_code,
            0);
  const ProcessResult r = gyrocompass(
      {"align", "--source", "file://" + recording, "--method", "triad", "--window", "3", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("end"), "end of stream");
  EXPECT_EQ(j.at("samples_read").get<std::uint64_t>(), 10000U);
}

TEST_F(CliTest, TruthWithoutPlotIsAUsageError) {
  expect_one_line_error(gyrocompass({"align", "--source", "sim://", "--truth", path("t.csv")}), 2,
                        "--plot");
}

}  // namespace
}  // namespace gyrocompass
