// The YAML calibration file: exact round trip, what align/run take from it, and bad files
// rejected with the key and line.
#include "gyrocompass/tools/calibration_file.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "gyrocompass/config/schema.hpp"
#include "temp_dir.hpp"

namespace gyrocompass::tools {
namespace {

CalibrationFile sample_file() {
  CalibrationFile f;
  f.method = "multi-position joint";
  f.accel_model = "scale_misalignment";
  f.source = "kvh file \"cal\".kvh @ 1000 Hz, delta";
  f.created_utc = "2024-05-01T12:00:00Z";
  f.latitude_deg = 49.0123456789;
  f.height_m = 115.25;
  f.poses = 12;
  f.gyro_bias_rad_s = {4.84813681109536e-06, -3.8785094488762877e-06, 5.8177641733144e-06};
  f.gyro_bias_std_rad_s = {1.8e-7, 1.9e-7, 1.7e-7};
  f.accel_bias_m_s2 = {0.0196133, -0.01470997, 0.024516625};
  f.accel_bias_std_m_s2 = {7.5e-5, 7.9e-5, 8.2e-5};
  f.accel_matrix << 1.0005, 3e-4, -2e-4, 0, 0.9993, 5e-4, 0, 0, 1.0008;
  f.gyro_residual_rms_rad_s = 4.1e-7;
  f.accel_residual_rms_m_s2 = 1.3e-4;
  f.gyro_arw_deg_sqrt_h = 0.01201;
  f.accel_noise_mg_sqrt_hz = 0.1197;
  return f;
}

TEST(CalibrationFile, RoundTripsExactlyThroughYamlAndDisk) {
  // GIVEN a calibration with awkward numbers and a quote in the source text
  const CalibrationFile f = sample_file();
  // WHEN written and read back, as text and as a file
  EXPECT_TRUE(parse_calibration(to_yaml(f), "text") == f) << to_yaml(f);
  accuracy_test::TempDir dir("calfile");
  save_calibration(f, dir.file("cal.yaml"));
  // THEN every field is equal, bit for bit
  EXPECT_TRUE(load_calibration(dir.file("cal.yaml")) == f);
  EXPECT_FALSE(std::filesystem::exists(dir.file("cal.yaml.tmp")));
}

TEST(CalibrationFile, TextWithLineBreaksAndControlCharactersRoundTrips) {
  // GIVEN text fields with a line break, a tab, a carriage return, a bell and a backslash (the
  // fuzzer found a line break inside quotes read back as a space)
  CalibrationFile f = sample_file();
  f.source = "first line\nsecond\tline\r\a end \\ \"q\"";
  f.method = std::string("nul\0inside", 11);
  // WHEN written and read back THEN equal
  const CalibrationFile again = parse_calibration(to_yaml(f), "text");
  EXPECT_EQ(again.source, f.source);
  EXPECT_EQ(again.method, f.method);
  EXPECT_TRUE(again == f) << to_yaml(f);
}

TEST(CalibrationFile, ApplySetsTheAlignerBiases) {
  const CalibrationFile f = sample_file();
  config::Config c;
  apply_calibration(f, c);
  EXPECT_EQ(c.alignment.gyro_bias_rad_s, f.gyro_bias_rad_s);
  EXPECT_EQ(c.alignment.accel_bias_m_s2, f.accel_bias_m_s2);
  // AND the result is a valid configuration
  EXPECT_NO_THROW(config::validate(c));
}

TEST(CalibrationFile, MinimalFileNeedsOnlyTheBiases) {
  const CalibrationFile f = parse_calibration(
      "calibration:\n  gyro_bias_rad_s: [1e-6, 0, 0]\n  accel_bias_m_s2: [0, 0.01, 0]\n", "min");
  EXPECT_EQ(f.gyro_bias_rad_s, Eigen::Vector3d(1e-6, 0, 0));
  EXPECT_EQ(f.accel_matrix, Eigen::Matrix3d::Identity());
}

std::string error_of(const std::string& text) {
  try {
    (void)parse_calibration(text, "cal.yaml");
  } catch (const CalibrationFileError& e) {
    return e.what();
  }
  return "no error";
}

TEST(CalibrationFile, BadFilesNameTheKeyAndLine) {
  EXPECT_NE(error_of("bias:\n  gyro_rad_s: [0,0,0]\n").find("expected a top-level 'calibration:'"),
            std::string::npos);
  EXPECT_NE(error_of("calibration:\n  accel_bias_m_s2: [0, 0, 0]\n")
                .find("missing key 'calibration.gyro_bias_rad_s'"),
            std::string::npos);
  const std::string range =
      error_of("calibration:\n  gyro_bias_rad_s: [0, 0.5, 0]\n  accel_bias_m_s2: [0, 0, 0]\n");
  EXPECT_NE(range.find("cal.yaml: calibration.gyro_bias_rad_s[1] = 0.5: out of range, allowed "
                       "[-0.01, 0.01] (line 2"),
            std::string::npos)
      << range;
  // The biases replace bias.gyro_rad_s and bias.accel_m_s2: the config's bounds, not a copy.
  const std::string accel =
      error_of("calibration:\n  gyro_bias_rad_s: [0, 0, 0]\n  accel_bias_m_s2: [0, 0, -1.5]\n");
  EXPECT_NE(accel.find("calibration.accel_bias_m_s2[2] = -1.5: out of range, allowed " +
                       config::bounds_text(config::key_bounds("bias.accel_m_s2"))),
            std::string::npos)
      << accel;
  EXPECT_NE(error_of("calibration:\n  gyro_bias_rad_s: [0, 0]\n  accel_bias_m_s2: [0, 0, 0]\n")
                .find("expected a list of 3 numbers"),
            std::string::npos);
  EXPECT_NE(error_of("calibration:\n  gyro_bias_rad_s: [0, 0, 0]\n  accel_bias_m_s2: [0, 0, 0]\n"
                     "  gyro_bias_radians: 1\n")
                .find("unknown key 'calibration.gyro_bias_radians'; allowed:"),
            std::string::npos);
  EXPECT_NE(error_of("calibration: [").find("not valid YAML"), std::string::npos);
  EXPECT_THROW((void)load_calibration("/nonexistent/cal.yaml"), CalibrationFileError);
}

}  // namespace
}  // namespace gyrocompass::tools
