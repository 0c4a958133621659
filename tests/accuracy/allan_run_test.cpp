// `gyrocompass allan` behind the CLI: the simulated KVH 1750's white noise read back as the
// configured ARW and accelerometer noise, the config keys, and the plot (or its absence).
#include "gyrocompass/tools/allan_run.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <string>

#include "calibration_support.hpp"
#include "temp_dir.hpp"

namespace gyrocompass::tools {
namespace {

AllanRun simulated(double arw, double accel_noise, double duration_s) {
  hal::sim::SimConfig config;
  config.duration_s = duration_s;
  config.arw_deg_sqrt_h = arw;
  config.accel_noise_mg_sqrt_hz = accel_noise;
  config.heading_deg = 30.0;
  config.pitch_deg = 4.0;
  hal::sim::SimSampleSource source(config);
  return run_allan(source);
}

TEST(AllanRun, SimulatedWhiteNoiseReadsBackAsTheConfiguredDensities) {
  // GIVEN 20 min of a KVH 1750-class IMU at 1 kHz, with a noisier gyro than the datasheet
  const AllanRun run = simulated(0.016, 0.12, 1200.0);
  // THEN ARW and accelerometer noise are the simulated ones within 3 % on every axis
  for (std::size_t i = 0; i < 3; ++i) {
    const double arw_deg_sqrt_h = run.noise[i].white_density /
                                  estimator::NoiseModel::from_datasheet(1, 1).gyro_arw_rad_sqrt_s;
    EXPECT_NEAR(arw_deg_sqrt_h / 0.016, 1.0, 0.03) << i;
    const double mg = run.noise[3 + i].white_density /
                      estimator::NoiseModel::from_datasheet(1, 1).accel_vrw_m_s_sqrt_s;
    EXPECT_NEAR(mg / 0.12, 1.0, 0.03) << i;
    EXPECT_FALSE(run.noise[i].bias_instability_found);
  }
  EXPECT_NEAR(run.gyro_arw_deg_sqrt_h / 0.016, 1.0, 0.03);
  EXPECT_NEAR(run.accel_noise_mg_sqrt_hz / 0.12, 1.0, 0.03);
  EXPECT_EQ(run.samples, 1200000u);
  EXPECT_LT(run.memory_bytes, 2u * 1024u * 1024u);
  // AND the JSON and the text carry the config's noise keys
  const nlohmann::json j = allan_json(run);
  EXPECT_NEAR(j["config"]["noise.gyro_arw_deg_sqrt_h"].get<double>(), run.gyro_arw_deg_sqrt_h,
              1e-12);
  EXPECT_TRUE(j["config"].contains("noise.accel_noise_mg_sqrt_hz"));
  EXPECT_EQ(j["gyro"].size(), 3u);
  const std::string text = allan_text(run);
  EXPECT_NE(text.find("noise:\n  gyro_arw_deg_sqrt_h: 0.01"), std::string::npos) << text;
  EXPECT_NE(text.find("accel_noise_mg_sqrt_hz: 0.1"), std::string::npos) << text;
}

bool is_png(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char magic[8] = {};
  in.read(magic, 8);
  return in && std::string(magic + 1, 3) == "PNG";
}

TEST(AllanRun, PlotIsWrittenWithGnuplotAndSkippedWithAMessageWithout) {
  const AllanRun run = simulated(0.012, 0.12, 60.0);
  accuracy_test::TempDir dir("allanplot");
  // WITHOUT gnuplot on PATH: no PNG, a message, the data and the script to plot later
  const char* path_env = std::getenv("PATH");
  const std::string saved = path_env ? path_env : "";
  ::setenv("PATH", dir.path().c_str(), 1);
  const PlotOutcome without = plot_allan(run, dir.file("none.png"));
  ::setenv("PATH", saved.c_str(), 1);
  EXPECT_FALSE(without.plotted);
  EXPECT_NE(without.message.find("gnuplot not found"), std::string::npos) << without.message;
  EXPECT_TRUE(std::filesystem::exists(without.data_path));
  EXPECT_TRUE(std::filesystem::exists(without.script_path));
  EXPECT_FALSE(std::filesystem::exists(dir.file("none.png")));
  // WITH gnuplot (when installed: scripts/setup.sh installs gnuplot-nox): a PNG
  const PlotOutcome with = plot_allan(run, dir.file("adev.png"));
  if (with.message.find("gnuplot not found") != std::string::npos) {
    GTEST_SKIP() << "gnuplot is not installed: " << with.message;
  }
  EXPECT_TRUE(with.plotted) << with.message;
  EXPECT_TRUE(is_png(dir.file("adev.png")));
}

TEST(AllanRun, TooShortARecordIsRefused) {
  hal::sim::SimConfig config;
  config.duration_s = 0.05;
  hal::sim::SimSampleSource source(config);
  EXPECT_THROW((void)run_allan(source), std::runtime_error);
}

}  // namespace
}  // namespace gyrocompass::tools
