#include "gyrocompass/hal/csv_file_source.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <string>

#include "gyrocompass/hal/source_error.hpp"
#include "temp_dir.hpp"

namespace gyrocompass::hal {
namespace {

using std::chrono::milliseconds;

std::vector<ImuSample> read_all(ImuSource& source) {
  std::vector<ImuSample> samples;
  ImuSample sample;
  while (source.read(sample, milliseconds(100)) == ReadStatus::kSample) samples.push_back(sample);
  return samples;
}

TEST(CsvFileSource, ReadsColumnsWithHeaderCommentsAndBlankLines) {
  // GIVEN a CSV with a header, comments, blank lines, CR LF and spaces
  test::TempDir dir;
  test::write_text(dir / "run.csv",
                   "# recorded on the bench\n"
                   "t_s,gx,gy,gz,ax,ay,az\r\n"
                   "\n"
                   "100.000, 1e-5, -2e-5, 3.5e-5, 0.1, -0.2, 9.8\r\n"
                   "   # indented comment\n"
                   "100.001,4e-5,5e-5,6e-5,0.4,0.5,-9.7\n"
                   "100.0035,0,0,0,0,0,0");  // no final newline
  CsvFileSource source(dir / "run.csv");
  // WHEN read
  const auto samples = read_all(source);
  // THEN the values as written, time relative to the first sample
  ASSERT_EQ(samples.size(), 3u);
  EXPECT_EQ(samples[0].t_ns, 0);
  EXPECT_EQ(samples[1].t_ns, 1'000'000);
  EXPECT_EQ(samples[2].t_ns, 3'500'000);
  EXPECT_EQ(samples[0].gyro_rad_s, (std::array<double, 3>{1e-5, -2e-5, 3.5e-5}));
  EXPECT_EQ(samples[0].accel_m_s2, (std::array<double, 3>{0.1, -0.2, 9.8}));
  EXPECT_EQ(samples[1].accel_m_s2, (std::array<double, 3>{0.4, 0.5, -9.7}));
  EXPECT_TRUE(samples[1].all_valid());
  EXPECT_EQ(samples[1].sequence, 1);
  EXPECT_TRUE(std::isnan(samples[0].temperature_c));
  const auto health = source.health();
  EXPECT_EQ(health.frames_ok, 3u);
  EXPECT_EQ(health.parse_errors, 0u);
  EXPECT_EQ(health.last_error, "");
}

TEST(CsvFileSource, BadLinesAreCountedAndSkipped) {
  test::TempDir dir;
  test::write_text(dir / "bad.csv",
                   "0.0,0,0,0,0,0,0\n"        // line 1
                   "0.001,0,0,0,0,0\n"        // line 2: 6 fields
                   "0.002,0,x,0,0,0,0\n"      // line 3: not a number
                   "0.0,0,0,0,0,0,0\n"        // line 4: time does not advance
                   "t_s,gx,gy,gz,ax,ay,az\n"  // line 5: header only allowed first
                   "0.003,0,0,0,0,0,0,7\n"    // line 6: 8 fields
                   "0.004,1,2,3,4,5,6\n");    // line 7: good
  CsvFileSource source(dir / "bad.csv");
  const auto samples = read_all(source);
  ASSERT_EQ(samples.size(), 2u);
  EXPECT_EQ(samples[1].t_ns, 4'000'000);
  EXPECT_EQ(samples[1].gyro_rad_s[2], 3.0);
  const auto health = source.health();
  EXPECT_EQ(health.parse_errors, 5u);
  EXPECT_EQ(health.last_error,
            "line 6: expected 7 comma-separated numbers (t_s,gx,gy,gz,ax,ay,az), got 8 fields");
}

TEST(CsvFileSource, TimesThatWouldNotGiveIncreasingTNsAreBadLines) {
  // GIVEN times closer than 0.5 ns (the same t_ns) and one too far from the first to fit t_ns
  test::TempDir dir;
  test::write_text(dir / "close.csv",
                   "1,0,0,0,0,0,0\n"
                   "1.0000000000001,0,0,0,0,0,0\n"  // 0.1 ns later: same t_ns
                   "1e12,0,0,0,0,0,0\n"             // 1e21 ns: beyond int64
                   "1.000000001,0,0,0,0,0,0\n");    // 1 ns later: good
  CsvFileSource source(dir / "close.csv");
  const auto samples = read_all(source);
  // THEN those lines are skipped and counted, t_ns stays strictly increasing
  ASSERT_EQ(samples.size(), 2u);
  EXPECT_EQ(samples[0].t_ns, 0);
  EXPECT_EQ(samples[1].t_ns, 1);
  EXPECT_EQ(source.health().parse_errors, 2u);
}

TEST(CsvFileSource, DeltaIncrementOverATinyIntervalThatOverflowsIsABadLine) {
  test::TempDir dir;
  test::write_text(dir / "delta.csv",
                   "0,0,0,0,0,0,0\n"
                   "1e-9,1e300,0,0,0,0,0\n"  // 1e300 rad over 1 ns: not a finite rate
                   "0.001,1e-6,0,0,0,0,0\n");
  CsvSourceOptions options;
  options.rotation = RotationFormat::kDelta;
  CsvFileSource source(dir / "delta.csv", options);
  const auto samples = read_all(source);
  ASSERT_EQ(samples.size(), 2u);
  EXPECT_NEAR(samples[1].gyro_rad_s[0], 1e-3, 1e-12);
  EXPECT_EQ(source.health().parse_errors, 1u);
  EXPECT_NE(source.health().last_error.find("line 2: field 2"), std::string::npos)
      << source.health().last_error;
}

TEST(CsvFileSource, ErrorTextsNameTheLine) {
  test::TempDir dir;
  const auto last_error_for = [&](const std::string& text) {
    test::write_text(dir / "one.csv", text);
    CsvFileSource source(dir / "one.csv");
    (void)read_all(source);
    return source.health().last_error;
  };
  EXPECT_EQ(last_error_for("0,0,0,0,0,0\n"),
            "line 1: expected 7 comma-separated numbers (t_s,gx,gy,gz,ax,ay,az), got 6 fields");
  EXPECT_EQ(last_error_for("# c\n0,0,abc,0,0,0,0\n"),
            "line 2: field 3 'abc' is not a finite number");
  EXPECT_EQ(last_error_for("1,0,0,0,0,0,0\n1,0,0,0,0,0,0\n"),
            "line 2: time 1 s is not after the previous sample's 1 s");
  EXPECT_EQ(last_error_for("0,nan,0,0,0,0,0\n"), "line 1: field 2 'nan' is not a finite number");
}

TEST(CsvFileSource, MissingFileNamesPathAndReason) {
  try {
    CsvFileSource source("/nonexistent/run.csv");
    FAIL() << "opened a missing file";
  } catch (const SourceError& e) {
    EXPECT_STREQ(e.what(),
                 "cannot open IMU recording '/nonexistent/run.csv': No such file or directory");
  }
}

TEST(CsvFileSource, EmptyFileEndsAtOnce) {
  test::TempDir dir;
  test::write_text(dir / "empty.csv", "");
  CsvFileSource source(dir / "empty.csv", {500.0, PlaybackSpeed::max()});
  ImuSample sample;
  EXPECT_EQ(source.read(sample, milliseconds(0)), ReadStatus::kEndOfStream);
  EXPECT_EQ(source.read(sample, milliseconds(0)), ReadStatus::kEndOfStream);
  EXPECT_EQ(source.nominal_rate_hz(), 500.0);
  EXPECT_EQ(source.describe(),
            "csv file '" + (dir / "empty.csv").string() + "' @ 500 Hz, speed max");
}

TEST(CsvFileSource, PacedPlaybackTakesDeviceTime) {
  test::TempDir dir;
  test::write_text(dir / "paced.csv", "0,0,0,0,0,0,0\n0.03,0,0,0,0,0,0\n");
  CsvFileSource source(dir / "paced.csv", {1000.0, PlaybackSpeed::realtime()});
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(read_all(source).size(), 2u);
  EXPECT_GE(std::chrono::steady_clock::now() - start, milliseconds(30));
}

}  // namespace
}  // namespace gyrocompass::hal

namespace gyrocompass::hal {
namespace {

TEST(CsvFileSource, DeltaColumnsAreDividedByTheInterval) {
  test::TempDir dir;
  test::write_text(dir / "inc.csv",
                   "t_s,dthx,dthy,dthz,dvx,dvy,dvz\n"
                   "0.01,1e-5,0,0,0,0,-0.098\n"
                   "0.03,4e-5,0,0,0,0,-0.196\n");
  CsvFileSource source(dir / "inc.csv",
                       CsvSourceOptions{100.0, PlaybackSpeed::max(), RotationFormat::kDelta});
  const auto samples = read_all(source);
  ASSERT_EQ(samples.size(), 2u);
  EXPECT_DOUBLE_EQ(samples[0].gyro_rad_s[0], 1e-3);  // first line: 1 / rate
  EXPECT_DOUBLE_EQ(samples[0].accel_m_s2[2], -9.8);
  EXPECT_NEAR(samples[1].gyro_rad_s[0], 2e-3, 1e-15);  // 20 ms since the previous line
  EXPECT_NEAR(samples[1].accel_m_s2[2], -9.8, 1e-12);
}

}  // namespace
}  // namespace gyrocompass::hal
