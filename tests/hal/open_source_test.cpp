// open_source(): the URI picks the backend; every bad URI fails at construction with a message.
#include "gyrocompass/hal/open_source.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <string>

#include "frame_builder.hpp"
#include "gyrocompass/hal/sim/sim_truth.hpp"
#include "gyrocompass/hal/source_error.hpp"
#include "temp_dir.hpp"

namespace gyrocompass::hal {
namespace {

using std::chrono::milliseconds;

std::string error_of(std::string_view uri) {
  try {
    (void)open_source(uri);
  } catch (const SourceError& e) {
    return e.what();
  }
  return "(no error)";
}

std::vector<ImuSample> read_all(ImuSource& source) {
  std::vector<ImuSample> samples;
  ImuSample sample;
  while (source.read(sample, milliseconds(1000)) == ReadStatus::kSample) samples.push_back(sample);
  return samples;
}

constexpr const char* kCsv =
    "t_s,gx,gy,gz,ax,ay,az\n"
    "10.0,0.001,0.002,0.003,0.1,0.2,-9.8\n"
    "10.002,0.004,0.005,0.006,0.4,0.5,-9.7\n";

class OpenSourceFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    test::write_file(dir_ / "run.kvh", test::make_stream(5));
    test::write_file(dir_ / "run.bin", test::make_stream(5));
    test::write_file(dir_ / "noext", test::make_stream(5));
    test::write_file(dir_ / "kvh_named.csv", test::make_stream(5));
    test::write_text(dir_ / "run.csv", kCsv);
    test::write_text(dir_ / "RUN.CSV", kCsv);
    test::write_text(dir_ / "run.txt", kCsv);
  }
  std::string uri(std::string_view name, std::string_view query = "") const {
    return "file://" + (dir_ / name).string() + std::string(query);
  }
  test::TempDir dir_;
};

TEST_F(OpenSourceFiles, KvhByExtensionOrDefault) {
  for (const char* name : {"run.kvh", "run.bin", "noext"}) {
    auto source = open_source(uri(name));
    const auto samples = read_all(*source);
    ASSERT_EQ(samples.size(), 5u) << name;
    EXPECT_NEAR(samples[4].gyro_rad_s[0], 5e-5 * 1000.0, 1e-8);  // float32 delta at 1000 Hz
    EXPECT_EQ(samples[4].t_ns, 4'000'000);
    EXPECT_NE(source->describe().find("@ 1000 Hz, delta, speed max"), std::string::npos);
  }
}

TEST_F(OpenSourceFiles, CsvByExtensionAnyCase) {
  for (const char* name : {"run.csv", "RUN.CSV"}) {
    auto source = open_source(uri(name));
    const auto samples = read_all(*source);
    ASSERT_EQ(samples.size(), 2u) << name;
    EXPECT_EQ(samples[1].t_ns, 2'000'000);
    EXPECT_EQ(samples[1].gyro_rad_s[2], 0.006);
    EXPECT_EQ(samples[1].accel_m_s2[2], -9.7);
    EXPECT_NE(source->describe().find("csv file"), std::string::npos);
  }
}

TEST_F(OpenSourceFiles, FormatOptionOverridesTheExtension) {
  EXPECT_EQ(read_all(*open_source(uri("run.txt", "?format=csv"))).size(), 2u);
  EXPECT_EQ(read_all(*open_source(uri("kvh_named.csv", "?format=kvh"))).size(), 5u);
  // a CSV read as kvh yields nothing but discarded bytes
  auto wrong = open_source(uri("run.txt"));
  EXPECT_TRUE(read_all(*wrong).empty());
  EXPECT_EQ(wrong->health().bytes_discarded, std::string_view(kCsv).size());
}

TEST_F(OpenSourceFiles, RateRotfmtAndSpeedOptions) {
  auto source = open_source(uri("run.kvh", "?rate=500&rotfmt=rate&speed=10"));
  EXPECT_EQ(source->nominal_rate_hz(), 500.0);
  const auto samples = read_all(*source);
  ASSERT_EQ(samples.size(), 5u);
  EXPECT_EQ(samples[1].t_ns, 2'000'000);
  EXPECT_NEAR(samples[1].gyro_rad_s[0], 2e-5, 1e-12);  // rate format: as sent
  EXPECT_NE(source->describe().find("@ 500 Hz, rate, speed 10"), std::string::npos)
      << source->describe();
  EXPECT_EQ(open_source(uri("run.csv", "?rate=250&speed=realtime"))->nominal_rate_hz(), 250.0);
}

TEST_F(OpenSourceFiles, RelativePathIsRelativeToTheWorkingDirectory) {
  const auto previous = std::filesystem::current_path();
  std::filesystem::current_path(dir_.path());
  auto source = open_source("file://run.kvh");
  std::filesystem::current_path(previous);
  EXPECT_EQ(read_all(*source).size(), 5u);
}

TEST_F(OpenSourceFiles, PercentEscapedPath) {
  test::write_file(dir_ / "my run.kvh", test::make_stream(2));
  EXPECT_EQ(read_all(*open_source("file://" + dir_.path().string() + "/my%20run.kvh")).size(), 2u);
}

TEST_F(OpenSourceFiles, BadFileOptionsAreRejected) {
  EXPECT_EQ(error_of(uri("run.kvh", "?speeed=max")),
            "unknown option 'speeed' for file:// sources; allowed options: format, rate, rotfmt, "
            "speed");
  EXPECT_EQ(error_of(uri("run.kvh", "?rate=0")),
            "invalid value '0' for option 'rate': expected a number in (0, 10000] Hz");
  EXPECT_EQ(error_of(uri("run.kvh", "?rate=10001")),
            "invalid value '10001' for option 'rate': expected a number in (0, 10000] Hz");
  EXPECT_EQ(error_of(uri("run.kvh", "?rate=fast")),
            "invalid value 'fast' for option 'rate': expected a number in (0, 10000] Hz");
  EXPECT_EQ(error_of(uri("run.kvh", "?format=bin")),
            "invalid value 'bin' for option 'format': expected kvh (raw Format A bytes) or csv "
            "(t_s,gx,gy,gz,ax,ay,az)");
  EXPECT_EQ(error_of(uri("run.kvh", "?rotfmt=deg")),
            "invalid value 'deg' for option 'rotfmt': expected delta (angle per sample, rad) or "
            "rate (rad/s)");
  EXPECT_EQ(error_of(uri("run.kvh", "?speed=-2")),
            "invalid value '-2' for option 'speed': expected max, realtime, or a speed-up factor "
            "in (0, 1e6] (e.g. 0.5, 10)");
  EXPECT_NE(error_of(uri("run.csv", "?rotfmt=deg")).find("invalid value 'deg' for option 'rotfmt'"),
            std::string::npos);
}

TEST(OpenSource, MissingFileNamesPathAndReason) {
  EXPECT_EQ(error_of("file:///nonexistent/dir/run.kvh"),
            "cannot open IMU recording '/nonexistent/dir/run.kvh': No such file or directory");
  EXPECT_EQ(error_of("file:///nonexistent/dir/run.csv"),
            "cannot open IMU recording '/nonexistent/dir/run.csv': No such file or directory");
  EXPECT_EQ(error_of("file://no/such/relative.kvh"),
            "cannot open IMU recording 'no/such/relative.kvh': No such file or directory");
}

TEST(OpenSource, UnknownSchemeListsTheKnownOnes) {
  EXPECT_EQ(error_of("xyz://a"),
            "unknown source scheme 'xyz' in 'xyz://a'; known schemes: file, sim, serial, can");
  SourceUri hand_built{"gps", "/dev/ttyUSB0", {}};
  try {
    (void)open_source(hand_built);
    FAIL();
  } catch (const SourceError& e) {
    EXPECT_STREQ(e.what(), "unknown source scheme 'gps'; known schemes: file, sim, serial, can");
  }
}

TEST(OpenSource, SimulatorThroughTheUri) {
  // GIVEN a noise-free simulation at heading 45, lat 30 WHEN opened by URI
  auto source = open_source(
      "sim://?heading=45&pitch=2&roll=-3&lat=30&arw=0&accel_noise=0&duration=0.05&speed=max");
  sim::SimConfig config;
  config.heading_deg = 45;
  config.pitch_deg = 2;
  config.roll_deg = -3;
  config.lat_deg = 30;
  const auto truth = sim::sim_truth(config);
  // THEN 50 samples equal to the truth (float32)
  const auto samples = read_all(*source);
  ASSERT_EQ(samples.size(), 50u);
  for (const auto& s : samples) {
    for (std::size_t a = 0; a < 3; ++a) {
      const int i = static_cast<int>(a);
      ASSERT_NEAR(s.gyro_rad_s[a], truth.gyro_rad_s[i], 1.2e-7 * std::abs(truth.gyro_rad_s[i]));
      ASSERT_NEAR(s.accel_m_s2[a], truth.accel_m_s2[i], 1.2e-7 * std::abs(truth.accel_m_s2[i]));
    }
  }
  EXPECT_EQ(source->nominal_rate_hz(), 1000.0);
}

TEST(OpenSource, BadSimOptionsAreRejected) {
  EXPECT_EQ(error_of("sim://?heading=400"),
            "invalid value '400' for option 'heading': expected a number in [-360, 360] deg");
  EXPECT_EQ(error_of("sim://?rate=0&speed=max"),
            "invalid value '0' for option 'rate': expected a number in (0, 10000] Hz");
  EXPECT_NE(error_of("sim://?colour=red")
                .find("unknown option 'colour' for sim:// sources; "
                      "allowed options: heading, pitch"),
            std::string::npos);
  EXPECT_NE(error_of("sim://here").find("sim:// takes no path"), std::string::npos);
}

}  // namespace
}  // namespace gyrocompass::hal
