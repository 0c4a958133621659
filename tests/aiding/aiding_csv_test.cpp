// The aiding readers of `align --velocity / --depth` (component/tools aiding_csv.hpp) on files
// written at test time: the simulator's formats, free column order, per-axis sigmas, and every
// refusal naming the file, line, column, value and what is allowed. The replay's merge by time.

#include "gyrocompass/tools/aiding_csv.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <string>

#include "gyrocompass/estimator/alignment/aligner.hpp"
#include "gyrocompass/tools/aiding_replay.hpp"
#include "support/child_process.hpp"

namespace gyrocompass {
namespace {

using tools::AidingCsvError;
using tools::DepthCsvReader;
using tools::DvlCsvReader;

class AidingCsv : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test::make_temp_dir("aiding-csv"); }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) const {
    const std::string path = (dir_ / name).string();
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }
  std::filesystem::path dir_;
};

/// The message of the AidingCsvError that reading every row of `path` throws ("" if none).
template <typename Reader>
std::string error_of(const std::string& path) {
  try {
    Reader reader(path);
    while (reader.next()) {
    }
  } catch (const AidingCsvError& e) {
    return e.what();
  }
  return "";
}

void expect_contains(const std::string& text, const std::string& needle) {
  EXPECT_NE(text.find(needle), std::string::npos) << "expected '" << needle << "' in: " << text;
}

TEST_F(AidingCsv, ReadsTheSimulatorsDvlFormatWithADropout) {
  const std::string path = write("dvl.csv",
                                 "t_s,vx_m_s,vy_m_s,vz_m_s,sigma_m_s,valid\n"
                                 "0.000000,1.000000,-0.500000,0.010000,0.010000,1\n"
                                 "0.200000,nan,nan,nan,0.010000,0\n"
                                 "0.400000,1.100000,-0.400000,0.020000,0.010000,1\n");
  DvlCsvReader reader(path);
  const auto a = reader.next();
  ASSERT_TRUE(a);
  EXPECT_EQ(a->line, 2U);
  EXPECT_DOUBLE_EQ(a->t_s, 0.0);
  EXPECT_TRUE(a->valid);
  EXPECT_DOUBLE_EQ(a->velocity_d_m_s.y(), -0.5);
  EXPECT_EQ(a->sigma_m_s, Eigen::Vector3d::Constant(0.01));
  const auto b = reader.next();
  ASSERT_TRUE(b);
  EXPECT_FALSE(b->valid);
  EXPECT_TRUE(std::isnan(b->velocity_d_m_s.x()));
  const auto c = reader.next();
  ASSERT_TRUE(c);
  EXPECT_DOUBLE_EQ(c->t_s, 0.4);
  EXPECT_DOUBLE_EQ(c->velocity_d_m_s.x(), 1.1);
  EXPECT_FALSE(reader.next());
}

TEST_F(AidingCsv, FindsColumnsByNameTakesPerAxisSigmasAndIgnoresExtraColumns) {
  // CRLF line ends, spaces, a blank line, columns shuffled, no valid column (all valid).
  const std::string path = write("dvl.csv",
                                 "sigma_z_m_s, quality ,vz_m_s,t_s,vy_m_s,sigma_x_m_s,vx_m_s,"
                                 "sigma_y_m_s\r\n"
                                 "0.03,87,0.3,10.5,0.2,0.01,0.1,0.02\r\n"
                                 "\r\n"
                                 "0.03, 90 ,0.3, 10.7 ,0.2,0.01,0.1,0.02\r\n");
  DvlCsvReader reader(path);
  const auto a = reader.next();
  ASSERT_TRUE(a);
  EXPECT_TRUE(a->valid);
  EXPECT_DOUBLE_EQ(a->t_s, 10.5);
  EXPECT_EQ(a->velocity_d_m_s, Eigen::Vector3d(0.1, 0.2, 0.3));
  EXPECT_EQ(a->sigma_m_s, Eigen::Vector3d(0.01, 0.02, 0.03));
  const auto b = reader.next();
  ASSERT_TRUE(b);
  EXPECT_EQ(b->line, 4U);
  EXPECT_DOUBLE_EQ(b->t_s, 10.7);
  EXPECT_FALSE(reader.next());
}

TEST_F(AidingCsv, AnInvalidRowMayHaveNanAndAZeroSigma) {
  const std::string path = write("dvl.csv",
                                 "t_s,vx_m_s,vy_m_s,vz_m_s,sigma_m_s,valid\n"
                                 "1,nan,nan,nan,0,0\n");
  EXPECT_EQ(error_of<DvlCsvReader>(path), "");
}

struct BadDvl {
  const char* name;
  const char* text;
  const char* needle;
};

void PrintTo(const BadDvl& bad, std::ostream* os) { *os << bad.name; }

class AidingCsvBadDvl : public AidingCsv, public ::testing::WithParamInterface<BadDvl> {};

TEST_P(AidingCsvBadDvl, IsRefusedNamingLineColumnValueAndWhatIsAllowed) {
  const BadDvl& bad = GetParam();
  const std::string path = write("bad.csv", bad.text);
  const std::string error = error_of<DvlCsvReader>(path);
  expect_contains(error, "DVL file '" + path + "'");
  expect_contains(error, bad.needle);
}

INSTANTIATE_TEST_SUITE_P(
    Refusals, AidingCsvBadDvl,
    ::testing::Values(
        BadDvl{"Empty", "", "empty, expected a header line"},
        BadDvl{"MissingColumn", "t_s,vx_m_s,vy_m_s,sigma_m_s,valid\n1,0,0,0.1,1\n",
               "line 1: no column vz_m_s in the header 't_s,vx_m_s,vy_m_s,sigma_m_s,valid'"},
        BadDvl{"NoSigma", "t_s,vx_m_s,vy_m_s,vz_m_s\n", "no column sigma_m_s"},
        BadDvl{"PartOfThePerAxisSigmas", "t_s,vx_m_s,vy_m_s,vz_m_s,sigma_x_m_s,sigma_y_m_s\n",
               "no column sigma_z_m_s"},
        BadDvl{"TimeGoesBack",
               "t_s,vx_m_s,vy_m_s,vz_m_s,sigma_m_s,valid\n1,0,0,0,0.1,1\n2,0,0,0,0.1,1\n"
               "1.5,0,0,0,0.1,1\n",
               "line 4: column t_s = '1.5': expected a time after the previous row's 2 s"},
        BadDvl{"TimeRepeats",
               "t_s,vx_m_s,vy_m_s,vz_m_s,sigma_m_s,valid\n1,0,0,0,0.1,1\n1,0,0,0,0.1,1\n",
               "line 3: column t_s = '1': expected a time after"},
        BadDvl{"NanTime", "t_s,vx_m_s,vy_m_s,vz_m_s,sigma_m_s,valid\nnan,0,0,0,0.1,1\n",
               "line 2: column t_s = 'nan': expected a finite time [s]"},
        BadDvl{"NotANumber", "t_s,vx_m_s,vy_m_s,vz_m_s,sigma_m_s,valid\n1,1.2x,0,0,0.1,1\n",
               "line 2: column vx_m_s = '1.2x': expected a number"},
        BadDvl{"EmptyField", "t_s,vx_m_s,vy_m_s,vz_m_s,sigma_m_s,valid\n1,,0,0,0.1,1\n",
               "line 2: column vx_m_s = '': expected a number"},
        BadDvl{"ZeroSigmaOnAValidRow", "t_s,vx_m_s,vy_m_s,vz_m_s,sigma_m_s,valid\n1,0,0,0,0,1\n",
               "line 2: column sigma_m_s = '0': expected a finite sigma > 0 [m/s] on a valid "
               "row"},
        BadDvl{"NegativePerAxisSigma",
               "t_s,vx_m_s,vy_m_s,vz_m_s,sigma_x_m_s,sigma_y_m_s,sigma_z_m_s\n"
               "1,0,0,0,0.1,-0.1,0.1\n",
               "column sigma_y_m_s = '-0.1': expected a finite sigma > 0"},
        BadDvl{"NanVelocityOnAValidRow",
               "t_s,vx_m_s,vy_m_s,vz_m_s,sigma_m_s,valid\n1,0,nan,0,0.1,1\n",
               "column vy_m_s = 'nan': expected a finite number [m/s] on a valid row"},
        BadDvl{"ValidIsNotAFlag", "t_s,vx_m_s,vy_m_s,vz_m_s,sigma_m_s,valid\n1,0,0,0,0.1,yes\n",
               "column valid = 'yes': expected 1 (valid) or 0 (not valid)"},
        BadDvl{"TooFewFields", "t_s,vx_m_s,vy_m_s,vz_m_s,sigma_m_s,valid\n1,0,0,0,0.1\n",
               "line 2: 5 fields, the header has 6"}),
    [](const auto& param_info) { return std::string(param_info.param.name); });

TEST_F(AidingCsv, AMissingFileIsNamed) {
  const std::string path = (dir_ / "absent.csv").string();
  expect_contains(error_of<DvlCsvReader>(path), "DVL file '" + path + "': cannot open it");
}

TEST_F(AidingCsv, ReadsTheDepthFormatWithAndWithoutValid) {
  DepthCsvReader plain(write("depth.csv", "t_s,depth_m,sigma_m\n0.0,20.5,0.01\n0.1,20.6,0.01\n"));
  const auto a = plain.next();
  ASSERT_TRUE(a);
  EXPECT_TRUE(a->valid);
  EXPECT_DOUBLE_EQ(a->depth_m, 20.5);
  EXPECT_DOUBLE_EQ(a->sigma_m, 0.01);
  ASSERT_TRUE(plain.next());
  EXPECT_FALSE(plain.next());

  DepthCsvReader flagged(
      write("depth2.csv", "valid,sigma_m,depth_m,t_s\n0,nan,nan,3\n1,0.1,7,4\n"));
  const auto b = flagged.next();
  ASSERT_TRUE(b);
  EXPECT_FALSE(b->valid);
  const auto c = flagged.next();
  ASSERT_TRUE(c);
  EXPECT_TRUE(c->valid);
  EXPECT_DOUBLE_EQ(c->depth_m, 7.0);
  EXPECT_DOUBLE_EQ(c->t_s, 4.0);
}

TEST_F(AidingCsv, BadDepthRowsAreRefused) {
  const std::string no_sigma = write("a.csv", "t_s,depth_m\n0,1\n");
  expect_contains(error_of<DepthCsvReader>(no_sigma),
                  "depth file '" + no_sigma + "' line 1: no column sigma_m");
  const std::string zero_sigma = write("b.csv", "t_s,depth_m,sigma_m\n0,1,0.1\n1,1,0\n");
  expect_contains(error_of<DepthCsvReader>(zero_sigma),
                  "line 3: column sigma_m = '0': expected a finite sigma > 0 [m] on a valid row");
  const std::string back = write("c.csv", "t_s,depth_m,sigma_m\n5,1,0.1\n4,1,0.1\n");
  expect_contains(error_of<DepthCsvReader>(back),
                  "line 3: column t_s = '4': expected a time after the previous row's 5 s");
  const std::string inf_depth = write("d.csv", "t_s,depth_m,sigma_m\n5,inf,0.1\n");
  expect_contains(error_of<DepthCsvReader>(inf_depth), "column depth_m = 'inf': expected a finite");
}

TEST_F(AidingCsv, ReplayHandsEachRowOnceTheImuTimeReachesIt) {
  // GIVEN pings at 0, 0.2, 0.4 s and depths at 0.1, 0.3 s on the simulator's time base, and
  // the first IMU sample at 0.005 s (200 Hz: it ends the first interval)
  const std::string dvl = write("dvl.csv",
                                "t_s,vx_m_s,vy_m_s,vz_m_s,sigma_m_s,valid\n"
                                "0,0,0,0,0.01,1\n0.2,nan,nan,nan,0.01,0\n0.4,0,0,0,0.01,1\n");
  const std::string depth = write("depth.csv", "t_s,depth_m,sigma_m\n0.1,5,0.01\n0.3,5,0.01\n");
  tools::AidingReplay replay(dvl, depth, 0.005);
  estimator::Aligner aligner(estimator::FilterConfig{}, estimator::EarthModel(49.0, 0.0));
  EXPECT_DOUBLE_EQ(replay.aiding_time_s(195'000'000), 0.2);
  // WHEN the IMU time goes to 0 (t = 0.005 s), 0.195 s (t = 0.2), 0.3 s (t = 0.305)
  replay.feed_until(0, aligner);
  EXPECT_EQ(replay.velocity_counters().handed, 1U);  // the ping at t = 0 (before the sample)
  EXPECT_EQ(replay.depth_counters().handed, 0U);
  replay.feed_until(194'999'999, aligner);
  EXPECT_EQ(replay.velocity_counters().handed, 1U);
  replay.feed_until(195'000'000, aligner);
  EXPECT_EQ(replay.velocity_counters().handed, 2U);
  EXPECT_EQ(replay.depth_counters().handed, 1U);
  replay.feed_until(300'000'000, aligner);
  EXPECT_EQ(replay.depth_counters().handed, 2U);
  // THEN what the aligner received is what was handed, and the rest is after the end
  replay.finish();
  EXPECT_EQ(replay.velocity_counters().rows, 3U);
  EXPECT_EQ(replay.velocity_counters().handed, 2U);
  EXPECT_EQ(replay.velocity_counters().after_end, 1U);
  EXPECT_EQ(replay.depth_counters().after_end, 0U);
  ASSERT_NE(aligner.navigation(), nullptr);
  EXPECT_EQ(aligner.navigation()->velocity.received, 2U);
  EXPECT_EQ(aligner.navigation()->velocity.invalid, 1U);
  EXPECT_EQ(aligner.navigation()->depth.received, 2U);
}

}  // namespace
}  // namespace gyrocompass
