#include "gyrocompass/hal/sim/write_simulation.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <string>

#include "gyrocompass/hal/csv_file_source.hpp"
#include "gyrocompass/hal/file_channel.hpp"
#include "gyrocompass/hal/kvh_stream_source.hpp"
#include "gyrocompass/hal/sim/sim_source.hpp"
#include "gyrocompass/hal/sim/sim_truth.hpp"
#include "gyrocompass/hal/source_error.hpp"
#include "temp_dir.hpp"

namespace gyrocompass::hal::sim {
namespace {

using std::chrono::milliseconds;

SimConfig scenario() {
  SimConfig config;
  config.heading_deg = 123.4;
  config.duration_s = 1.0;  // speed stays realtime: write_simulation must ignore it
  return config;
}

TEST(WriteSimulation, KvhFileHoldsTheSimulatedFramesAndReplaysIdentically) {
  test::TempDir dir;
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(write_simulation(scenario(), dir / "run.kvh", RecordingFormat::kKvh), 1000u);
  // real time would take 999 ms: the writer runs unpaced
  EXPECT_LT(std::chrono::steady_clock::now() - start, milliseconds(900));
  EXPECT_EQ(std::filesystem::file_size(dir / "run.kvh"), 1000u * kFormatASize);

  SimConfig live = scenario();
  live.speed = PlaybackSpeed::max();
  auto sim = make_sim_source(live);
  KvhStreamSource file(std::make_unique<FileChannel>(dir / "run.kvh"), {});
  ImuSample a;
  ImuSample b;
  int count = 0;
  while (sim->read(a, milliseconds(100)) == ReadStatus::kSample) {
    ASSERT_EQ(file.read(b, milliseconds(100)), ReadStatus::kSample);
    ASSERT_EQ(a.t_ns, b.t_ns);
    ASSERT_EQ(a.gyro_rad_s, b.gyro_rad_s);
    ASSERT_EQ(a.accel_m_s2, b.accel_m_s2);
    ++count;
  }
  EXPECT_EQ(count, 1000);
  EXPECT_EQ(file.read(b, milliseconds(0)), ReadStatus::kEndOfStream);
}

TEST(WriteSimulation, CsvByExtensionReadsBack) {
  test::TempDir dir;
  EXPECT_EQ(write_simulation(scenario(), dir / "run.csv"), 1000u);
  std::ifstream text(dir / "run.csv");
  std::string line;
  std::getline(text, line);
  EXPECT_EQ(line, "t_s,gx,gy,gz,ax,ay,az");
  CsvFileSource csv(dir / "run.csv");
  ImuSample sample;
  int count = 0;
  while (csv.read(sample, milliseconds(100)) == ReadStatus::kSample) ++count;
  EXPECT_EQ(count, 1000);
  EXPECT_EQ(sample.t_ns, 999'000'000);
  EXPECT_EQ(csv.health().parse_errors, 0u);
  // one noisy sample (0.037 m/s^2 per axis): its norm is near the normal gravity
  EXPECT_NEAR(std::hypot(sample.accel_m_s2[0], sample.accel_m_s2[1], sample.accel_m_s2[2]),
              sim_truth(scenario()).gravity_m_s2, 0.2);
}

TEST(WriteSimulation, UnlimitedDurationIsRefused) {
  test::TempDir dir;
  SimConfig config = scenario();
  config.duration_s = 0;
  try {
    (void)write_simulation(config, dir / "x.kvh");
    FAIL();
  } catch (const SourceError& e) {
    EXPECT_NE(std::string(e.what()).find("set a duration > 0"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "x.kvh"));
}

TEST(WriteSimulation, UnwritablePathIsNamed) {
  try {
    (void)write_simulation(scenario(), "/nonexistent/dir/x.csv");
    FAIL();
  } catch (const SourceError& e) {
    EXPECT_STREQ(e.what(),
                 "cannot write IMU recording '/nonexistent/dir/x.csv': No such file or directory");
  }
}

}  // namespace
}  // namespace gyrocompass::hal::sim
