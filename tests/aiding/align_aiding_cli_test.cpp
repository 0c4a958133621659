// `gyrocompass align --velocity --depth --navigation` end to end: `simulate` writes a
// travelling trajectory with its DVL, depth and truth CSVs; align replays the aiding files into
// the filter; the navigation CSV is compared with the truth's position from the start, within
// the reported sigma and an absolute bound, and the aiding counters add up.

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "support/child_process.hpp"

namespace gyrocompass {
namespace {

using test::ProcessResult;

const std::string kExe = GYROCOMPASS_EXE;

ProcessResult gyrocompass(std::vector<std::string> args) {
  args.insert(args.begin(), kExe);
  return test::run_process(args, std::chrono::seconds(300));
}

/// A CSV with a header: one map column name -> value per row.
std::vector<std::map<std::string, std::string>> read_csv(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::map<std::string, std::string>> rows;
  std::string line;
  std::vector<std::string> header;
  const auto split = [](const std::string& text) {
    std::vector<std::string> fields;
    std::stringstream ss(text);
    for (std::string f; std::getline(ss, f, ',');) fields.push_back(f);
    return fields;
  };
  if (!std::getline(in, line)) return rows;
  header = split(line);
  while (std::getline(in, line)) {
    const std::vector<std::string> fields = split(line);
    std::map<std::string, std::string> row;
    for (std::size_t i = 0; i < header.size() && i < fields.size(); ++i) row[header[i]] = fields[i];
    rows.push_back(row);
  }
  return rows;
}

double num(const std::map<std::string, std::string>& row, const std::string& key) {
  const auto it = row.find(key);
  if (it == row.end()) {
    ADD_FAILURE() << "no column " << key;
    return std::nan("");
  }
  return std::stod(it->second);
}

class AlignAiding : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test::make_temp_dir("align-aiding"); }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  /// Simulates the survey: still 60 s (the gyrocompass), speed up to 1 m/s, a 90 deg turn, a
  /// 5 m dive, a DVL dropout and outliers; 200 Hz increments, 240 s.
  void simulate() {
    std::ofstream(path("survey.yaml"))
        << "heading_deg: 30\n"
           "speed_changes: [{start_s: 60, duration_s: 10, delta_m_s: 1.0}]\n"
           "depth_changes: [{start_s: 100, duration_s: 60, delta_m: 5}]\n"
           "dvl:\n"
           "  rate_hz: 5\n"
           "  noise_m_s: 0.01\n"
           "  mount_rpy_deg: [0, 0, 45]\n"
           "  lever_arm_m: [0.3, 0, 0.6]\n"
           "  dropouts: [{start_s: 120, duration_s: 5}]\n"
           "  outlier_fraction: 0.01\n"
           "depth_sensor: {rate_hz: 10, noise_m: 0.01}\n";
    const ProcessResult sim = gyrocompass({"simulate",      "--out",
                                           path("imu.csv"), "--format",
                                           "csv",           "--increments",
                                           "--rate",        "200",
                                           "--duration",    "240",
                                           "--lat",         "49",
                                           "--height",      "-40",
                                           "--seed",        "12",
                                           "--trajectory",  path("survey.yaml"),
                                           "--turn",        "150,20,90",
                                           "--truth",       path("truth.csv"),
                                           "--dvl",         path("dvl.csv"),
                                           "--depth",       path("depth.csv")});
    ASSERT_EQ(sim.exit_code, 0) << sim.err;
  }
  std::string source() const {
    return "file://" + path("imu.csv") + "?format=csv&rate=200&rotfmt=delta";
  }
  std::filesystem::path dir_;
};

TEST_F(AlignAiding, DvlAndDepthAidedNavigationFollowsTheTruth) {
  ASSERT_NO_FATAL_FAILURE(simulate());
  const ProcessResult r = gyrocompass(
      {"align", "--source", source(), "--lat", "49", "--height", "-40", "--json", "--velocity",
       path("dvl.csv"), "--depth", path("depth.csv"), "--navigation", path("nav.csv"),
       "--dvl-mount-rpy-deg", "0,0,45", "--dvl-lever-arm-m", "0.3,0,0.6"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_TRUE(j.contains("navigation")) << j.dump(2);
  const nlohmann::json& nav = j.at("navigation");

  // The counters add up: each row was handed once, and each received one was used, rejected,
  // invalid or stale (the newest of each may still wait for its block at the end).
  const auto dvl_rows = read_csv(path("dvl.csv"));
  const auto depth_rows = read_csv(path("depth.csv"));
  std::uint64_t dvl_invalid_rows = 0;
  for (const auto& row : dvl_rows) dvl_invalid_rows += row.at("valid") == "0" ? 1 : 0;
  EXPECT_GE(dvl_invalid_rows, 25U);  // the 5 s dropout at 5 Hz
  for (const char* input : {"velocity", "depth"}) {
    SCOPED_TRACE(input);
    const nlohmann::json& c = nav.at(input);
    const auto received = c.at("received").get<std::uint64_t>();
    const auto accounted =
        c.at("used").get<std::uint64_t>() + c.at("rejected").get<std::uint64_t>() +
        c.at("invalid").get<std::uint64_t>() + c.at("stale").get<std::uint64_t>();
    EXPECT_EQ(received, c.at("handed").get<std::uint64_t>());
    EXPECT_EQ(c.at("file_rows").get<std::uint64_t>(),
              std::string(input) == "velocity" ? dvl_rows.size() : depth_rows.size());
    EXPECT_EQ(received + c.at("after_end").get<std::uint64_t>(),
              c.at("file_rows").get<std::uint64_t>());
    EXPECT_LE(accounted, received);
    EXPECT_GE(accounted + 1, received);
    EXPECT_GT(c.at("used").get<std::uint64_t>(), received / 2);
  }
  EXPECT_EQ(nav.at("velocity").at("invalid").get<std::uint64_t>(), dvl_invalid_rows);
  // 1 % of the valid pings are 0.5 m/s outliers (50 sigma): the gate catches some of them
  EXPECT_GT(nav.at("velocity").at("rejected").get<std::uint64_t>(), 0U);
  EXPECT_TRUE(nav.at("valid").get<bool>());
  EXPECT_TRUE(nav.at("velocity_aided").get<bool>());

  // The navigation CSV: one row a second, positions against the truth's from the start and
  // velocities against its NED velocity.
  const auto rows = read_csv(path("nav.csv"));
  ASSERT_GE(rows.size(), 230U);
  ASSERT_LE(rows.size(), 245U);
  const auto truth = read_csv(path("truth.csv"));  // 10 Hz from t = 0
  ASSERT_GE(truth.size(), 2400U);
  std::size_t compared = 0;
  double worst_m = 0.0;
  for (const auto& row : rows) {
    if (row.at("valid") != "1") continue;
    const double t_s = num(row, "t_s");
    const auto k = static_cast<std::size_t>(std::llround(t_s * 10.0));
    ASSERT_LT(k, truth.size());
    const auto& at = truth[k];
    // t_s of the navigation is on the simulator's time base: the truth row k is at k / 10 s; a
    // 50 ms difference moves the vehicle 5 cm at 1 m/s, inside the bound below.
    ASSERT_NEAR(num(at, "t_s"), t_s, 0.051);
    const char* axes[3][3] = {{"north_m", "north_std_m", "north_from_start_m"},
                              {"east_m", "east_std_m", "east_from_start_m"},
                              {"down_m", "down_std_m", "down_from_start_m"}};
    for (const auto& axis : axes) {
      const double error_m = std::abs(num(row, axis[0]) - num(at, axis[2]));
      const double sigma_m = num(row, axis[1]);
      EXPECT_GT(sigma_m, 0.0) << axis[1] << " at " << t_s << " s";
      EXPECT_LT(sigma_m, 10.0) << axis[1] << " at " << t_s << " s";
      // within 4 sigma of the reported uncertainty (plus 5 cm for the time grid), and sane
      EXPECT_LT(error_m, 4.0 * sigma_m + 0.05) << axis[0] << " at " << t_s << " s";
      EXPECT_LT(error_m, 5.0) << axis[0] << " at " << t_s << " s";
      worst_m = std::max(worst_m, error_m);
    }
    const char* velocity_axes[3][2] = {{"v_north_m_s", "v_north_std_m_s"},
                                       {"v_east_m_s", "v_east_std_m_s"},
                                       {"v_down_m_s", "v_down_std_m_s"}};
    for (const auto& axis : velocity_axes) {
      const double error_m_s = std::abs(num(row, axis[0]) - num(at, axis[0]));
      // 4 sigma plus 2 cm/s for the time grid (0.1 m/s^2 at most over 50 ms)
      EXPECT_LT(error_m_s, 4.0 * num(row, axis[1]) + 0.02) << axis[0] << " at " << t_s << " s";
    }
    ++compared;
  }
  EXPECT_GE(compared, 150U);  // the fine filter runs over most of the 240 s
  RecordProperty("worst_position_error_m", std::to_string(worst_m));
  // The distance: ~1 m/s from 65 s to the end.
  const double distance_m = nav.at("distance_m").get<double>();
  EXPECT_NEAR(distance_m, 175.0, 10.0);
}

TEST_F(AlignAiding, TheTriadMethodRefusesAidingData) {
  std::ofstream(path("dvl.csv")) << "t_s,vx_m_s,vy_m_s,vz_m_s,sigma_m_s,valid\n";
  const ProcessResult r = gyrocompass({"align", "--source", "sim://?duration=1&speed=max",
                                       "--method", "triad", "--velocity", path("dvl.csv")});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("--velocity, --depth and --navigation need --method filter"),
            std::string::npos)
      << r.err;
}

TEST_F(AlignAiding, ABadAidingRowIsNamedWithItsFileAndLine) {
  std::ofstream(path("depth.csv")) << "t_s,depth_m,sigma_m\n0,10,0.01\n0.5,10,-1\n";
  const ProcessResult r = gyrocompass(
      {"align", "--source", "sim://?duration=2&speed=max", "--depth", path("depth.csv")});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("depth file '" + path("depth.csv") +
                       "' line 3: column sigma_m = '-1': expected a finite sigma > 0 [m] on a "
                       "valid row"),
            std::string::npos)
      << r.err;
}

TEST_F(AlignAiding, TheTextSummaryShowsTheNavigationAndTheCounters) {
  // GIVEN a still simulated IMU (50 s, 100 Hz) and a depth log of 10 m at 1 Hz on its time base
  std::ofstream depth(path("depth.csv"));
  depth << "t_s,depth_m,sigma_m,valid\n";
  for (int k = 0; k <= 60; ++k)
    depth << k << ",10," << (k == 3 ? "nan" : "0.05") << ',' << (k == 3 ? 0 : 1) << "\n";
  depth.close();
  // WHEN aligned with the depth log (10 rows after the end of the IMU data)
  const ProcessResult r =
      gyrocompass({"align", "--source", "sim://?duration=50&rate=100&speed=max", "--depth",
                   path("depth.csv"), "--depth-lever-arm-m", "0,0,0.5"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // THEN the summary has the navigation line and the counters of both inputs
  EXPECT_NE(r.out.find("navigation "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("depth      received 51, used "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(", invalid 1, "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("(61 rows, 10 after the IMU data)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("velocity   received 0, used 0"), std::string::npos) << r.out;
}

TEST_F(AlignAiding, AMountNeedsThreeAngles) {
  const ProcessResult r = gyrocompass(
      {"align", "--source", "sim://?duration=1&speed=max", "--dvl-mount-rpy-deg", "1,2"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("--dvl-mount-rpy-deg"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace gyrocompass
