// Specification of the YAML configuration loader (gyrocompass::config).

#include "gyrocompass/config/config.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "gyrocompass/config/schema.hpp"

namespace gyrocompass::config {
namespace {

namespace fs = std::filesystem;
using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::StartsWith;

// Independent unit conversions (not through NoiseModel::from_datasheet).
double arw_rad_sqrt_s(double deg_sqrt_h) { return deg_sqrt_h * std::numbers::pi / 180.0 / 60.0; }
double accel_si(double mg_sqrt_hz) { return mg_sqrt_hz * 1e-3 * 9.80665; }

void expect_rel_near(double actual, double expected) {
  EXPECT_NEAR(actual, expected, 1e-14 * std::abs(expected)) << "expected " << expected;
}

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// Each test gets its own temporary directory for the YAML files it writes.
class ConfigFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = std::string(info->test_suite_name()) + "_" + info->name();
    for (char& c : name) {
      if (c == '/') c = '_';
    }
    dir_ = fs::temp_directory_path() /
           ("gyrocompass_config_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  /// Writes `text` to <tmp>/<name> and returns the path.
  std::string write(const std::string& text, const std::string& name = "site.yaml") const {
    const fs::path path = dir_ / name;
    std::ofstream(path, std::ios::binary) << text;
    return path.string();
  }
  /// The ConfigError message of loading `text` from a file; fails the test if it loads.
  std::string load_error(const std::string& text) const {
    const std::string path = write(text);
    try {
      (void)load_config(path);
    } catch (const ConfigError& e) {
      std::string what = e.what();
      EXPECT_THAT(what, StartsWith(path + ": ")) << "the message names the file first";
      return what;
    }
    ADD_FAILURE() << "loaded without error:\n" << text;
    return {};
  }

  fs::path dir_;
};

// ---------------------------------------------------------------------------------------------
// Good files

TEST_F(ConfigFileTest, GivenAFullFileWhenLoadedThenEveryKeyIsTaken) {
  const std::string path = write(R"(# every key, none at its default
sensor_id: fog-2.rov_7
source: "file:///data/run1.kvh?rate=1000&speed=max"
position:
  latitude_deg: -33.5
  height_m: -1500
alignment:
  window_s: 120
  block_s: 0.2
  motion_k_sigma: 12
  motion_gyro_floor_rad_s: 3.5e-5
  motion_accel_floor_m_s2: 0.01
  gravity_tolerance: 0.1
noise:
  gyro_arw_deg_sqrt_h: 0.02
  accel_noise_mg_sqrt_hz: 0.3
bias:
  gyro_rad_s: [1.0e-6, -2.0e-6, 3.0e-6]
  accel_m_s2: [0.01, -0.02, 0.03]
publish:
  heading_rate_hz: 50
  health_rate_hz: 0.5
dds:
  domain_id: 42
)");
  const Config c = load_config(path);
  EXPECT_EQ(c.sensor_id, "fog-2.rov_7");
  EXPECT_EQ(c.source, "file:///data/run1.kvh?rate=1000&speed=max");
  EXPECT_EQ(c.latitude_deg, -33.5);
  EXPECT_EQ(c.height_m, -1500.0);
  EXPECT_EQ(c.alignment.window_s, 120.0);
  EXPECT_EQ(c.alignment.block_s, 0.2);
  EXPECT_EQ(c.alignment.motion_k_sigma, 12.0);
  EXPECT_EQ(c.alignment.motion_gyro_floor_rad_s, 3.5e-5);
  EXPECT_EQ(c.alignment.motion_accel_floor_m_s2, 0.01);
  EXPECT_EQ(c.alignment.gravity_tolerance, 0.1);
  expect_rel_near(c.alignment.noise.gyro_arw_rad_sqrt_s, arw_rad_sqrt_s(0.02));
  expect_rel_near(c.alignment.noise.accel_vrw_m_s_sqrt_s, accel_si(0.3));
  EXPECT_EQ(c.alignment.gyro_bias_rad_s, Eigen::Vector3d(1.0e-6, -2.0e-6, 3.0e-6));
  EXPECT_EQ(c.alignment.accel_bias_m_s2, Eigen::Vector3d(0.01, -0.02, 0.03));
  EXPECT_EQ(c.heading_rate_hz, 50.0);
  EXPECT_EQ(c.health_rate_hz, 0.5);
  EXPECT_EQ(c.domain_id, 42U);
  EXPECT_NO_THROW(validate(c));
}

TEST_F(ConfigFileTest, GivenAPartialFileWhenLoadedThenOtherKeysKeepTheirDefaults) {
  const Config c =
      load_config(write("position:\n  latitude_deg: 10\nnoise:\n"
                        "  accel_noise_mg_sqrt_hz: 0.5\n"));
  Config expected;
  expected.latitude_deg = 10.0;
  expected.alignment.noise.accel_vrw_m_s_sqrt_s =
      estimator::NoiseModel::from_datasheet(0.012, 0.5).accel_vrw_m_s_sqrt_s;
  EXPECT_TRUE(c == expected) << to_yaml(c);
  // The untouched half of the noise model is exactly the default.
  EXPECT_EQ(c.alignment.noise.gyro_arw_rad_sqrt_s, Config{}.alignment.noise.gyro_arw_rad_sqrt_s);
}

TEST_F(ConfigFileTest, GivenAnEmptyFileWhenLoadedThenAllDefaults) {
  EXPECT_TRUE(load_config(write("")) == Config{});
  EXPECT_TRUE(load_config(write("# nothing but a comment\n\n")) == Config{});
  EXPECT_TRUE(load_config(write("---\n")) == Config{});
  // A section whose keys are all commented out is empty, not an error.
  EXPECT_TRUE(load_config(write("alignment:\n  # window_s: 60\n")) == Config{});
}

TEST(ConfigDefaults, GivenTheKvh1750DatasheetWhenConvertedThenSiUnits) {
  // 0.012 deg/sqrt(h) = 0.012 * pi/180 / 60 rad/sqrt(s); 0.12 mg/sqrt(Hz) = 0.12e-3 * g0.
  const Config c;
  expect_rel_near(c.alignment.noise.gyro_arw_rad_sqrt_s, 0.012 * std::numbers::pi / 180.0 / 60.0);
  expect_rel_near(c.alignment.noise.accel_vrw_m_s_sqrt_s, 0.12e-3 * 9.80665);
  const Config parsed = parse_config(
      "noise:\n  gyro_arw_deg_sqrt_h: 0.012\n"
      "  accel_noise_mg_sqrt_hz: 0.12\n",
      "kvh.yaml");
  expect_rel_near(parsed.alignment.noise.gyro_arw_rad_sqrt_s, 3.490658503988659e-6);
  expect_rel_near(parsed.alignment.noise.accel_vrw_m_s_sqrt_s, 1.176798e-3);
}

TEST(ConfigDefaults, GivenNumbersInYamlSpellingsWhenParsedThenTheSameValue) {
  const auto lat = [](const std::string& v) {
    return parse_config("position:\n  latitude_deg: " + v + "\n", "t.yaml").latitude_deg;
  };
  EXPECT_EQ(lat("45"), 45.0);
  EXPECT_EQ(lat("+45"), 45.0);
  EXPECT_EQ(lat("4.5e1"), 45.0);
  EXPECT_EQ(lat("-4.5E+1"), -45.0);
  EXPECT_EQ(lat("!!float 45"), 45.0);
  EXPECT_EQ(parse_config("dds:\n  domain_id: +7\n", "t.yaml").domain_id, 7U);
  // Below the smallest double: zero, which is in range here.
  EXPECT_EQ(parse_config("alignment:\n  motion_gyro_floor_rad_s: 1e-400\n", "t.yaml")
                .alignment.motion_gyro_floor_rad_s,
            0.0);
}

// ---------------------------------------------------------------------------------------------
// Errors: every message names the file, the full dotted key, the value and what is allowed.

TEST_F(ConfigFileTest, GivenAnOutOfRangeValueThenTheKeyValueAndRangeAreNamed) {
  EXPECT_THAT(load_error("position:\n  latitude_deg: 95\n"),
              AllOf(HasSubstr("site.yaml: position.latitude_deg = 95: out of range, allowed "
                              "[-89, 89] deg"),
                    HasSubstr("(line 2, column 17)")));
  EXPECT_THAT(load_error("noise:\n  gyro_arw_deg_sqrt_h: 0\n"),
              HasSubstr("noise.gyro_arw_deg_sqrt_h = 0: out of range, allowed (0, 10] "
                        "deg/sqrt(h)"));
  EXPECT_THAT(load_error("alignment:\n  gravity_tolerance: 1.5\n"),
              HasSubstr("alignment.gravity_tolerance = 1.5: out of range, allowed (0, 1]"));
  EXPECT_THAT(load_error("dds:\n  domain_id: 233\n"),
              HasSubstr("dds.domain_id = 233: out of range, allowed [0, 232]"));
  EXPECT_THAT(load_error("dds:\n  domain_id: -1\n"),
              HasSubstr("dds.domain_id = -1: out of range, allowed [0, 232]"));
  EXPECT_THAT(load_error("position:\n  height_m: 1e999\n"),
              HasSubstr("position.height_m = 1e999: out of range, allowed [-12000, 20000] m"));
}

TEST_F(ConfigFileTest, GivenTheFilterKeysThenTheyMapToTheFilterConfigInSiUnits) {
  const Config c = load_config(write(R"(alignment:
  window_s: 60
  method: filter
  gyro_bias_prior_deg_h: 1
  accel_bias_prior_mg: 2
  lever_arm_m: [0.4, 0.3, -0.98]
  lever_arm_sigma_m: 0
noise:
  gyro_arw_deg_sqrt_h: 0.02
bias:
  gyro_rad_s: [1.0e-6, -2.0e-6, 3.0e-6]
)"));
  EXPECT_EQ(c.alignment_method, estimator::AlignmentMethod::kFilter);
  const estimator::FilterConfig f = filter_config(c);
  EXPECT_EQ(f.window_s, 60.0);
  expect_rel_near(f.gyro_bias_prior_rad_s, std::numbers::pi / 180.0 / 3600.0);
  expect_rel_near(f.accel_bias_prior_m_s2, 2e-3 * 9.80665);
  EXPECT_EQ(f.lever_arm_b_m, Eigen::Vector3d(0.4, 0.3, -0.98));
  EXPECT_EQ(f.lever_arm_prior_m, 0.0);
  expect_rel_near(f.noise.gyro_arw_rad_sqrt_s, arw_rad_sqrt_s(0.02));
  EXPECT_EQ(f.gyro_bias_rad_s, Eigen::Vector3d(1.0e-6, -2.0e-6, 3.0e-6));
  EXPECT_EQ(make_aligner(c, estimator::EarthModel(49.0, 0.0)).method(),
            estimator::AlignmentMethod::kFilter);
  // filter is the default; triad is selected by name.
  EXPECT_EQ(make_aligner(Config{}, estimator::EarthModel(49.0, 0.0)).method(),
            estimator::AlignmentMethod::kFilter);
  Config triad;
  triad.alignment_method = estimator::AlignmentMethod::kTriad;
  EXPECT_EQ(make_aligner(triad, estimator::EarthModel(49.0, 0.0)).method(),
            estimator::AlignmentMethod::kTriad);
  EXPECT_EQ(Config{}.filter.lever_arm_sigma_m, 2.0);
  EXPECT_EQ(Config{}.filter.gyro_bias_prior_deg_h, 0.05);
}

TEST_F(ConfigFileTest, GivenABadFilterKeyThenTheKeyValueAndRangeAreNamed) {
  EXPECT_THAT(load_error("alignment:\n  method: kalman\n"),
              AllOf(HasSubstr("alignment.method"), HasSubstr("kalman"), HasSubstr("triad"),
                    HasSubstr("filter")));
  EXPECT_THAT(load_error("alignment:\n  gyro_bias_prior_deg_h: 40000\n"),
              HasSubstr("alignment.gyro_bias_prior_deg_h = 40000: out of range, allowed "
                        "[0, 36000] deg/h"));
  EXPECT_THAT(load_error("alignment:\n  lever_arm_sigma_m: -1\n"),
              HasSubstr("alignment.lever_arm_sigma_m = -1: out of range, allowed [0, 100] m"));
  EXPECT_THAT(load_error("alignment:\n  lever_arm_m: [0, 0, 101]\n"),
              AllOf(HasSubstr("alignment.lever_arm_m"), HasSubstr("101")));
}

TEST_F(ConfigFileTest, GivenTheAidingKeysThenTheyMapToTheFilterAidingConfig) {
  const Config c = load_config(write(R"(aiding:
  max_age_s: 0.25
  still_speed_m_s: 0.05
  dvl:
    mount_rpy_deg: [0, 0, 45]
    lever_arm_m: [0.5, -0.1, 0.8]
    scale_sigma: 0.004
    timeout_s: 12
  depth:
    lever_arm_m: [-0.3, 0, 0.2]
publish:
  navigation_rate_hz: 5
)"));
  EXPECT_EQ(c.navigation_rate_hz, 5.0);
  const estimator::AidingConfig a = filter_config(c).aiding;
  // R_bd = Rz(45 deg): the DVL's x axis lies along body (cos 45, sin 45, 0)
  const Eigen::Vector3d dvl_x_in_body = a.dvl_R_bd * Eigen::Vector3d::UnitX();
  EXPECT_NEAR(dvl_x_in_body.x(), std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(dvl_x_in_body.y(), std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(dvl_x_in_body.z(), 0.0, 1e-15);
  EXPECT_EQ(a.dvl_lever_arm_b_m, Eigen::Vector3d(0.5, -0.1, 0.8));
  EXPECT_EQ(a.dvl_scale_sigma, 0.004);
  EXPECT_EQ(a.dvl_timeout_s, 12.0);
  EXPECT_EQ(a.depth_lever_arm_b_m, Eigen::Vector3d(-0.3, 0.0, 0.2));
  EXPECT_EQ(a.max_age_s, 0.25);
  EXPECT_EQ(a.still_speed_m_s, 0.05);
  // The defaults are the estimator's.
  const estimator::AidingConfig d = filter_config(Config{}).aiding;
  const estimator::AidingConfig e;
  EXPECT_EQ(d.dvl_R_bd, e.dvl_R_bd);
  EXPECT_EQ(d.dvl_scale_sigma, e.dvl_scale_sigma);
  EXPECT_EQ(d.dvl_timeout_s, e.dvl_timeout_s);
  EXPECT_EQ(d.max_age_s, e.max_age_s);
  EXPECT_EQ(d.still_speed_m_s, e.still_speed_m_s);
}

TEST_F(ConfigFileTest, GivenAMountWithRollPitchAndYawThenItIsTheZyxRotation) {
  Config c;
  c.aiding.dvl_mount_rpy_deg = Eigen::Vector3d(10.0, -20.0, 135.0);
  const Eigen::Matrix3d R = filter_config(c).aiding.dvl_R_bd;
  const double r = 10.0 * std::numbers::pi / 180.0;
  const double p = -20.0 * std::numbers::pi / 180.0;
  const double y = 135.0 * std::numbers::pi / 180.0;
  Eigen::Matrix3d Rx;
  Rx << 1, 0, 0, 0, std::cos(r), -std::sin(r), 0, std::sin(r), std::cos(r);
  Eigen::Matrix3d Ry;
  Ry << std::cos(p), 0, std::sin(p), 0, 1, 0, -std::sin(p), 0, std::cos(p);
  Eigen::Matrix3d Rz;
  Rz << std::cos(y), -std::sin(y), 0, std::sin(y), std::cos(y), 0, 0, 0, 1;
  EXPECT_LT((R - Rz * Ry * Rx).cwiseAbs().maxCoeff(), 1e-15);
}

TEST_F(ConfigFileTest, GivenABadAidingKeyThenTheKeyValueAndRangeAreNamed) {
  EXPECT_THAT(load_error("aiding:\n  max_age_s: 0\n"),
              HasSubstr("aiding.max_age_s = 0: out of range, allowed (0, 5] s"));
  EXPECT_THAT(load_error("aiding:\n  dvl:\n    scale_sigma: 0.5\n"),
              HasSubstr("aiding.dvl.scale_sigma = 0.5: out of range, allowed [0, 0.1]"));
  EXPECT_THAT(load_error("aiding:\n  dvl:\n    timeout_s: 601\n"),
              HasSubstr("aiding.dvl.timeout_s = 601: out of range, allowed (0, 600] s"));
  EXPECT_THAT(
      load_error("aiding:\n  dvl:\n    mount_rpy_deg: [0, 0, 200]\n"),
      HasSubstr("aiding.dvl.mount_rpy_deg[2] = 200: out of range, allowed [-180, 180] deg"));
  EXPECT_THAT(load_error("aiding:\n  depth:\n    lever_arm_m: [0, 0]\n"),
              AllOf(HasSubstr("aiding.depth.lever_arm_m"), HasSubstr("got 2 items")));
  EXPECT_THAT(load_error("publish:\n  navigation_rate_hz: 101\n"),
              HasSubstr("publish.navigation_rate_hz = 101: out of range, allowed [0, 100] Hz"));
}

TEST_F(ConfigFileTest, GivenAMisspeltKeyThenTheNearestKeyAndTheSiblingsAreSuggested) {
  EXPECT_THAT(load_error("alignment:\n  windw_s: 30\n"),
              AllOf(HasSubstr("site.yaml: unknown key 'alignment.windw_s' (did you mean "
                              "'alignment.window_s'? known keys in alignment: window_s, block_s, "
                              "motion_k_sigma, motion_gyro_floor_rad_s, motion_accel_floor_m_s2, "
                              "gravity_tolerance, method, gyro_bias_prior_deg_h, "
                              "accel_bias_prior_mg, lever_arm_m, lever_arm_sigma_m)"),
                    HasSubstr("(line 2, column 3)")));
  // Wrong unit suffix.
  EXPECT_THAT(load_error("position:\n  latitude_rad: 0.8\n"),
              HasSubstr("unknown key 'position.latitude_rad' (did you mean "
                        "'position.latitude_deg'?"));
  // Right name, wrong section.
  EXPECT_THAT(load_error("window_s: 30\n"),
              HasSubstr("unknown key 'window_s' (did you mean 'alignment.window_s'? known "
                        "top-level keys: sensor_id, source, position, alignment, aiding, noise, "
                        "bias, publish, dds, nmea, ros2, security)"));
  EXPECT_THAT(load_error("positon:\n  latitude_deg: 3\n"),
              HasSubstr("unknown key 'positon' (did you mean 'position'?"));
  // Nothing close: no guess, but the list.
  EXPECT_THAT(load_error("colour: blue\n"),
              HasSubstr("unknown key 'colour' (known top-level keys: sensor_id,"));
}

TEST_F(ConfigFileTest, GivenTextWhereANumberIsExpectedThenExpectedANumber) {
  EXPECT_THAT(load_error("noise:\n  gyro_arw_deg_sqrt_h: abc\n"),
              HasSubstr("site.yaml: noise.gyro_arw_deg_sqrt_h = \"abc\": expected a number in "
                        "(0, 10] deg/sqrt(h)"));
  EXPECT_THAT(load_error("noise:\n  gyro_arw_deg_sqrt_h: \"abc\"\n"),
              HasSubstr("noise.gyro_arw_deg_sqrt_h = \"abc\": expected a number"));
  // Quoted numbers are strings in YAML: refused, with the reason.
  EXPECT_THAT(load_error("alignment:\n  window_s: \"60\"\n"),
              HasSubstr("alignment.window_s = \"60\": expected a number in [1, 3600] s, got a "
                        "quoted string"));
  EXPECT_THAT(load_error("position:\n  latitude_deg: 12 deg\n"),
              HasSubstr("position.latitude_deg = \"12 deg\": expected a number"));
  EXPECT_THAT(load_error("position:\n  latitude_deg: .nan\n"),
              HasSubstr("position.latitude_deg = .nan: expected a number in [-89, 89] deg, got a "
                        "non-finite number"));
  EXPECT_THAT(load_error("position:\n  latitude_deg: nan\n"),
              HasSubstr("position.latitude_deg = nan: expected a number in [-89, 89] deg, got a "
                        "non-finite number"));
}

TEST_F(ConfigFileTest, GivenTheWrongKindOfNodeThenWhatWasExpectedAndWhatCame) {
  EXPECT_THAT(load_error("position:\n  latitude_deg: {deg: 49}\n"),
              HasSubstr("position.latitude_deg = {deg: 49}: expected a number in [-89, 89] deg, "
                        "got a map"));
  EXPECT_THAT(load_error("position:\n  latitude_deg: [49]\n"),
              HasSubstr("position.latitude_deg = [49]: expected a number in [-89, 89] deg, got a "
                        "list"));
  EXPECT_THAT(load_error("position:\n  latitude_deg:\n"),
              AllOf(HasSubstr("position.latitude_deg: expected a number in [-89, 89] deg, got no "
                              "value"),
                    HasSubstr("(line 2, column 3)")));
  EXPECT_THAT(load_error("position: 49\n"),
              HasSubstr("position = 49: expected a map of keys (known keys in position: "
                        "latitude_deg, height_m), got a single value"));
  EXPECT_THAT(load_error("sensor_id: [a, b]\n"),
              HasSubstr("sensor_id = [a, b]: expected a string of 1..64 chars of "
                        "[A-Za-z0-9_.-], got a list"));
  EXPECT_THAT(load_error("- position\n- alignment\n"),
              HasSubstr("expected a map of keys at the top level, got a list"));
}

TEST_F(ConfigFileTest, GivenAListOfTheWrongLengthOrContentThenTheElementIsNamed) {
  EXPECT_THAT(load_error("bias:\n  gyro_rad_s: [0, 0]\n"),
              HasSubstr("site.yaml: bias.gyro_rad_s = [0, 0]: expected a list of 3 numbers, each "
                        "in [-0.01, 0.01] rad/s, got 2 items"));
  EXPECT_THAT(load_error("bias:\n  accel_m_s2: [0, 0, 0, 0]\n"),
              HasSubstr("bias.accel_m_s2 = [0, 0, 0, 0]: expected a list of 3 numbers, each in "
                        "[-1, 1] m/s^2, got 4 items"));
  EXPECT_THAT(load_error("bias:\n  gyro_rad_s: 0\n"),
              HasSubstr("bias.gyro_rad_s = 0: expected a list of 3 numbers"));
  EXPECT_THAT(load_error("bias:\n  gyro_rad_s: [0, x, 0]\n"),
              AllOf(HasSubstr("bias.gyro_rad_s[1] = \"x\": expected a number in [-0.01, 0.01] "
                              "rad/s"),
                    HasSubstr("(line 2, column 19)")));
  EXPECT_THAT(load_error("bias:\n  gyro_rad_s:\n    - 0\n    - 0\n    - 0.5\n"),
              AllOf(HasSubstr("bias.gyro_rad_s[2] = 0.5: out of range, allowed [-0.01, 0.01] "
                              "rad/s"),
                    HasSubstr("(line 5, column 7)")));
}

TEST_F(ConfigFileTest, GivenAFractionForAnIntegerKeyThenExpectedAnInteger) {
  EXPECT_THAT(load_error("dds:\n  domain_id: 1.5\n"),
              HasSubstr("site.yaml: dds.domain_id = 1.5: expected an integer in [0, 232], got a "
                        "fraction"));
  EXPECT_THAT(load_error("dds:\n  domain_id: 1.0\n"),
              HasSubstr("dds.domain_id = 1.0: expected an integer in [0, 232] (written without a "
                        "decimal point or exponent)"));
  EXPECT_THAT(load_error("dds:\n  domain_id: 1e1\n"),
              HasSubstr("dds.domain_id = 1e1: expected an integer in [0, 232]"));
}

TEST_F(ConfigFileTest, GivenAYamlSyntaxErrorThenItsLineAndColumn) {
  EXPECT_THAT(load_error("position:\n  latitude_deg: 49\n  height_m: [0, 1\n"),
              HasSubstr("site.yaml: YAML syntax error at line 4, column 1: end of sequence flow "
                        "not found"));
  EXPECT_THAT(load_error("position:\n  latitude_deg: 49\n height_m: 0\n"),
              HasSubstr("site.yaml: YAML syntax error at line 3, column"));
}

TEST_F(ConfigFileTest, GivenDuplicateKeysOrSeveralDocumentsThenRefused) {
  EXPECT_THAT(load_error("position:\n  latitude_deg: 1\n  latitude_deg: 2\n"),
              HasSubstr("duplicate key 'position.latitude_deg' (first given at line 2) (line 3, "
                        "column 3)"));
  EXPECT_THAT(load_error("sensor_id: a\n---\nsensor_id: b\n"),
              HasSubstr("2 YAML documents, expected one"));
  EXPECT_THAT(load_error("position.latitude_deg: 3\n"),
              HasSubstr("key 'position.latitude_deg': dotted keys are for the command line"));
}

TEST_F(ConfigFileTest, GivenABadSensorIdThenTheCharacterOrLengthIsNamed) {
  EXPECT_THAT(load_error("sensor_id: \"gyro compass\"\n"),
              HasSubstr("sensor_id = \"gyro compass\": character ' ' not allowed, allowed 1..64 "
                        "chars of [A-Za-z0-9_.-]"));
  EXPECT_THAT(load_error("sensor_id: \"\"\n"), HasSubstr("sensor_id = \"\": empty, allowed 1..64"));
  EXPECT_THAT(load_error("sensor_id: " + std::string(65, 'a') + "\n"),
              HasSubstr("too long (65 chars), allowed 1..64 chars"));
  EXPECT_THAT(load_error("source: \"\"\n"),
              HasSubstr("source = \"\": empty, allowed 1..1024 chars"));
}

TEST_F(ConfigFileTest, GivenAFileThatCannotBeOpenedThenTheSystemErrorText) {
  const std::string missing = (dir_ / "missing.yaml").string();
  try {
    (void)load_config(missing);
    FAIL() << "loaded a missing file";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), missing + ": cannot open: " + std::strerror(ENOENT));
  }
  try {
    (void)load_config(dir_.string());
    FAIL() << "loaded a directory";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), dir_.string() + ": cannot read: " + std::strerror(EISDIR));
  }
}

TEST(ConfigParse, GivenTextWithAnOriginThenMessagesUseTheOrigin) {
  try {
    (void)parse_config("alignment:\n  window_s: 0.5\n", "inline.yaml");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), StartsWith("inline.yaml: alignment.window_s = 0.5: out of range, "
                                     "allowed [1, 3600] s"));
  }
}

// ---------------------------------------------------------------------------------------------
// validate(): the same table and YAML names for a Config built in code or after CLI overrides.

std::string validate_error(const Config& c, const std::string& origin = {}) {
  try {
    if (origin.empty()) {
      validate(c);
    } else {
      validate(c, origin);
    }
  } catch (const ConfigError& e) {
    return e.what();
  }
  ADD_FAILURE() << "validated:\n" << to_yaml(c);
  return {};
}

TEST(ConfigValidate, GivenDefaultsThenValid) { EXPECT_NO_THROW(validate(Config{})); }

TEST(ConfigValidate, GivenAnOutOfRangeFieldThenTheYamlKeyIsNamed) {
  Config c;
  c.latitude_deg = 95.0;
  EXPECT_EQ(validate_error(c), "position.latitude_deg = 95: out of range, allowed [-89, 89] deg");
  EXPECT_EQ(validate_error(c, "command line"),
            "command line: position.latitude_deg = 95: out of range, allowed [-89, 89] deg");

  c = Config{};
  c.alignment.window_s = std::nan("");
  EXPECT_EQ(validate_error(c), "alignment.window_s = nan: out of range, allowed [1, 3600] s");

  c = Config{};
  c.domain_id = 300;
  EXPECT_EQ(validate_error(c), "dds.domain_id = 300: out of range, allowed [0, 232]");

  c = Config{};
  c.alignment.accel_bias_m_s2.z() = -2.0;
  EXPECT_EQ(validate_error(c), "bias.accel_m_s2[2] = -2: out of range, allowed [-1, 1] m/s^2");

  c = Config{};
  c.sensor_id = "a/b";
  EXPECT_EQ(validate_error(c),
            "sensor_id = \"a/b\": character '/' not allowed, allowed 1..64 chars of "
            "[A-Za-z0-9_.-]");
}

TEST(ConfigValidate, GivenAnSiNoiseModelOutOfRangeThenTheMessageIsInDatasheetUnits) {
  Config c;
  // 20 deg/sqrt(h) in SI: above the 10 deg/sqrt(h) limit.
  c.alignment.noise.gyro_arw_rad_sqrt_s = arw_rad_sqrt_s(20.0);
  EXPECT_EQ(validate_error(c),
            "noise.gyro_arw_deg_sqrt_h = 20: out of range, allowed (0, 10] deg/sqrt(h)");
  c = Config{};
  c.alignment.noise.accel_vrw_m_s_sqrt_s = 0.0;
  EXPECT_EQ(validate_error(c),
            "noise.accel_noise_mg_sqrt_hz = 0: out of range, allowed (0, 100] mg/sqrt(Hz)");
}

// ---------------------------------------------------------------------------------------------
// CLI overrides

TEST(ConfigOverride, GivenKeyValueAssignmentsThenTheKeysAreSet) {
  Config c;
  apply_override(c, "alignment.window_s=60");
  apply_override(c, " position.latitude_deg =-12.5");
  apply_override(c, "bias.gyro_rad_s=[1e-6, 0, -1e-6]");
  apply_override(c, "dds.domain_id=3");
  apply_override(c, "noise.gyro_arw_deg_sqrt_h=0.02");
  // Strings verbatim: a URI with '&' and '?' needs no YAML quoting on a shell.
  apply_override(c, "source=sim://?heading=45&seed=3");
  EXPECT_EQ(c.alignment.window_s, 60.0);
  EXPECT_EQ(c.latitude_deg, -12.5);
  EXPECT_EQ(c.alignment.gyro_bias_rad_s, Eigen::Vector3d(1e-6, 0, -1e-6));
  EXPECT_EQ(c.domain_id, 3U);
  expect_rel_near(c.alignment.noise.gyro_arw_rad_sqrt_s, arw_rad_sqrt_s(0.02));
  EXPECT_EQ(c.source, "sim://?heading=45&seed=3");
  EXPECT_NO_THROW(validate(c, "command line"));
}

TEST(ConfigOverride, GivenBadOverridesThenTheSameMessagesAsAFile) {
  const auto error = [](const std::string& assignment) -> std::string {
    Config c;
    try {
      apply_override(c, assignment);
    } catch (const ConfigError& e) {
      EXPECT_TRUE(c == Config{}) << "a failed override leaves the config as it was";
      return e.what();
    }
    ADD_FAILURE() << assignment << " accepted";
    return {};
  };
  EXPECT_EQ(error("alignment.window_s=0.5"),
            "command line: alignment.window_s = 0.5: out of range, allowed [1, 3600] s");
  EXPECT_EQ(error("dds.domain_id=2.5"),
            "command line: dds.domain_id = 2.5: expected an integer in [0, 232], got a fraction");
  EXPECT_THAT(error("alignment.windw_s=60"),
              HasSubstr("command line: unknown key 'alignment.windw_s' (did you mean "
                        "'alignment.window_s'?"));
  EXPECT_THAT(error("alignmnt.window_s=60"),
              HasSubstr("unknown key 'alignmnt.window_s' (did you mean 'alignment.window_s'?"));
  EXPECT_THAT(error("alignment=60"), HasSubstr("'alignment' is a section, not a key"));
  EXPECT_THAT(error("window_s"), HasSubstr("expected KEY=VALUE"));
  EXPECT_THAT(error("bias.gyro_rad_s=[0, 0"), HasSubstr("bias.gyro_rad_s = \"[0, 0\": not a YAML "
                                                        "value"));
  EXPECT_THAT(error("position.latitude_deg="),
              HasSubstr("position.latitude_deg: expected a number in [-89, 89] deg, got no value"));
}

// ---------------------------------------------------------------------------------------------
// Generated text: default_config_yaml(), to_yaml(), the example file and the doc table.

TEST(ConfigYaml, GivenTheDefaultYamlWhenParsedThenTheDefaults) {
  const Config parsed = parse_config(default_config_yaml(), "default");
  EXPECT_TRUE(parsed == Config{}) << to_yaml(parsed);
}

TEST(ConfigYaml, GivenAModifiedConfigWhenWrittenAndParsedThenTheSame) {
  Config c;
  c.sensor_id = "rov-7";
  c.source = "file:///data/run \"1\".kvh";
  c.latitude_deg = 1.0 / 3.0;
  c.height_m = -0.1;
  c.alignment.window_s = 45.0;
  c.alignment.motion_gyro_floor_rad_s = 1.2345678901234567e-5;
  c.alignment.noise = estimator::NoiseModel::from_datasheet(0.0351, 0.07);
  c.alignment.gyro_bias_rad_s = Eigen::Vector3d(1e-7, -3.3e-6, 0.0);
  c.domain_id = 232;
  const std::string yaml = to_yaml(c);
  const Config parsed = parse_config(yaml, "round-trip");
  EXPECT_TRUE(parsed == c) << yaml << "\n---\n" << to_yaml(parsed);
}

TEST(ConfigYaml, GivenTheDefaultYamlThenEveryKeyWithItsRangeAndUnit) {
  const std::string yaml = default_config_yaml();
  EXPECT_THAT(yaml, HasSubstr("  latitude_deg: 49.0\n"));
  EXPECT_THAT(yaml, HasSubstr("  motion_gyro_floor_rad_s: 2.0e-5\n"));
  EXPECT_THAT(yaml, HasSubstr("  gyro_arw_deg_sqrt_h: 0.012\n"));
  EXPECT_THAT(yaml, HasSubstr("  accel_noise_mg_sqrt_hz: 0.12\n"));
  EXPECT_THAT(yaml, HasSubstr("[-89, 89] deg\n"));
  for (const KeyInfo& k : schema()) {
    const std::string leaf = k.key.substr(k.key.rfind('.') + 1);
    EXPECT_THAT(yaml, HasSubstr(leaf + ": " + k.default_value + "\n")) << k.key;
  }
}

// The committed copies must be what the library generates; GYROCOMPASS_UPDATE_GENERATED=1
// rewrites them.
bool update_generated() {
  const char* v = std::getenv("GYROCOMPASS_UPDATE_GENERATED");
  return v != nullptr && std::string(v) == "1";
}

TEST(ConfigGenerated, GivenTheExampleFileThenItIsTheDefaultYaml) {
  const fs::path path = GYROCOMPASS_EXAMPLE_CONFIG;
  if (update_generated()) std::ofstream(path, std::ios::binary) << default_config_yaml();
  EXPECT_EQ(read_file(path), default_config_yaml())
      << path << " is stale: rerun this test with GYROCOMPASS_UPDATE_GENERATED=1";
  EXPECT_TRUE(load_config(path.string()) == Config{});
}

TEST(ConfigGenerated, GivenTheConfigurationDocThenItHoldsTheSchemaTable) {
  const fs::path path = GYROCOMPASS_CONFIGURATION_DOC;
  const std::string begin =
      "<!-- schema table: generated by gyrocompass::config::schema_markdown() -->\n";
  const std::string end = "<!-- end of schema table -->\n";
  std::string doc = read_file(path);
  const auto b = doc.find(begin);
  const auto e = doc.find(end);
  ASSERT_NE(b, std::string::npos) << path << " lacks the line " << begin;
  ASSERT_NE(e, std::string::npos) << path << " lacks the line " << end;
  ASSERT_LT(b, e);
  const std::string table = doc.substr(b + begin.size(), e - b - begin.size());
  if (update_generated() && table != schema_markdown()) {
    doc.replace(b + begin.size(), e - b - begin.size(), schema_markdown());
    std::ofstream(path, std::ios::binary) << doc;
    return;
  }
  EXPECT_EQ(table, schema_markdown())
      << path << " is stale: rerun this test with GYROCOMPASS_UPDATE_GENERATED=1";
}

// ---------------------------------------------------------------------------------------------
// The schema table itself: every key is parsed, range-checked and settable.

TEST(ConfigSchema, GivenTheSchemaThenKeysAreUniqueAndComplete) {
  const std::vector<KeyInfo> keys = schema();
  ASSERT_EQ(keys.size(), 51U);
  std::set<std::string> seen;
  for (const KeyInfo& k : keys) {
    EXPECT_TRUE(seen.insert(k.key).second) << "duplicate " << k.key;
    EXPECT_FALSE(k.type.empty()) << k.key;
    EXPECT_FALSE(k.default_value.empty()) << k.key;
    EXPECT_FALSE(k.range.empty()) << k.key;
    EXPECT_FALSE(k.description.empty()) << k.key;
    // Setting each key to its documented default keeps the defaults.
    Config c;
    set_key(c, k.key,
            k.type == "string" ? k.default_value.substr(1, k.default_value.size() - 2)
                               : k.default_value);
    EXPECT_TRUE(c == Config{}) << k.key;
  }
  EXPECT_EQ(keys[5].key, "alignment.block_s");
  EXPECT_EQ(keys[5].range, "[0.01, 1], <= alignment.window_s");
}

TEST(ConfigSchema, GivenNmeaTalkerAndSentencesThenCheckedAtLoad) {
  const Config c = parse_config("nmea:\n  talker: IN\n  sentences: [ths, hdt]\n", "t.yaml");
  EXPECT_EQ(c.nmea.talker, "IN");
  EXPECT_EQ(c.nmea.sentences, (std::vector<std::string>{"ths", "hdt"}));
  EXPECT_EQ(Config{}.nmea.sentences, (std::vector<std::string>{"hdt", "phtro", "pgyro"}));
  Config o;
  apply_override(o, "nmea.sentences=hdt,ths");
  EXPECT_EQ(o.nmea.sentences, (std::vector<std::string>{"hdt", "ths"}));
  apply_override(o, "nmea.sentences=[pgyro]");
  EXPECT_EQ(o.nmea.sentences, (std::vector<std::string>{"pgyro"}));
  const auto error = [](const std::string& text) -> std::string {
    try {
      (void)parse_config(text, "t.yaml");
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "no error";
  };
  EXPECT_THAT(error("nmea:\n  talker: in\n"),
              HasSubstr("nmea.talker = \"in\": character 'i' not allowed, allowed 2..2 chars "
                        "of [A-Z]"));
  EXPECT_THAT(error("nmea:\n  talker: HEX\n"), HasSubstr("nmea.talker = \"HEX\": too long"));
  EXPECT_THAT(error("nmea:\n  sentences: [hdt, vtg]\n"),
              HasSubstr("nmea.sentences = [hdt, vtg]: \"vtg\" not allowed, allowed 1..5 of hdt, "
                        "ths, phtro, pgyro, rot, no repeats"));
  EXPECT_THAT(error("nmea:\n  sentences: [hdt, hdt]\n"), HasSubstr("\"hdt\" given twice"));
  EXPECT_THAT(error("nmea:\n  sentences: []\n"), HasSubstr("0 items"));
  Config bad;
  bad.nmea.talker = "H";
  EXPECT_THROW(validate(bad), ConfigError);
}

TEST(ConfigSchema, GivenTheCalibrationFileKeyThenEmptyMeansNoneAndAPathIsKept) {
  Config c = parse_config("bias:\n  calibration_file: \"\"\n", "site.yaml");
  EXPECT_EQ(c.calibration_file, "");
  c = parse_config("bias:\n  calibration_file: cal/imu7.yaml\n", "site.yaml");
  EXPECT_EQ(c.calibration_file, "cal/imu7.yaml");
  EXPECT_FALSE(c == Config{});
  set_key(c, "bias.calibration_file", "");
  EXPECT_TRUE(c == Config{});
  // still a string key: a map is refused with the key named
  EXPECT_THROW((void)parse_config("bias:\n  calibration_file: {a: 1}\n", "site.yaml"), ConfigError);
  // other string keys still refuse the empty string
  EXPECT_THROW(set_key(c, "sensor_id", ""), ConfigError);
}

TEST(ConfigSchema, GivenAValueJustOutsideEachNumericRangeThenRefusedNamingTheKey) {
  for (const KeyInfo& k : schema()) {
    if (k.type == "string" || k.type == "list of strings") continue;  // not numbers
    // The range text is "[lo, hi]" or "(lo, hi]", or "each in ..." for lists.
    const std::string range = k.range.substr(k.range.find_first_of("[("));
    const double hi = std::stod(range.substr(range.find(',') + 1));
    const std::string too_big = std::to_string(hi + 1.0);
    const std::string value = k.type == "list of 3 numbers" ? "[0, 0, " + too_big + "]"
                              : k.type == "integer" ? std::to_string(static_cast<long>(hi) + 1)
                                                    : too_big;
    Config c;
    try {
      set_key(c, k.key, value, "test");
      ADD_FAILURE() << k.key << " = " << value << " accepted";
    } catch (const ConfigError& e) {
      EXPECT_THAT(e.what(), AllOf(StartsWith("test: " + k.key), HasSubstr("out of range")))
          << k.key;
    }
  }
}

TEST(ConfigChoices, GivenEachEnumeratedValueThenItsWordIsTheSchemasAndReadsBack) {
  // GIVEN every value of the enumerated keys WHEN set from its word and written again THEN the
  // word is parsed back to the value and to_yaml writes the same word
  const auto written = [](const std::string& key, std::string_view word) {
    Config c;
    set_key(c, key, std::string(word), "test");
    return to_yaml(c);
  };
  const auto line = [](const std::string& leaf, std::string_view word) {
    return "  " + leaf + ": \"" + std::string(word) + "\"\n";
  };
  for (const DdsProfile p : {DdsProfile::kDefault, DdsProfile::kTether}) {
    EXPECT_EQ(parse_dds_profile(to_string(p)), p);
    EXPECT_THAT(written("dds.profile", to_string(p)), HasSubstr(line("profile", to_string(p))));
  }
  for (const Ownership o : {Ownership::kShared, Ownership::kExclusive}) {
    EXPECT_EQ(parse_ownership(to_string(o)), o);
    EXPECT_THAT(written("dds.ownership", to_string(o)), HasSubstr(line("ownership", to_string(o))));
  }
  for (const NmeaNotAligned n : {NmeaNotAligned::kInvalid, NmeaNotAligned::kSilent}) {
    EXPECT_EQ(parse_nmea_not_aligned(to_string(n)), n);
    EXPECT_THAT(written("nmea.when_not_aligned", to_string(n)),
                HasSubstr(line("when_not_aligned", to_string(n))));
  }
  // AND the words are the YAML ones; nothing else parses
  EXPECT_EQ(to_string(DdsProfile::kTether), "tether");
  EXPECT_EQ(to_string(Ownership::kExclusive), "exclusive");
  EXPECT_EQ(to_string(NmeaNotAligned::kSilent), "silent");
  EXPECT_FALSE(parse_dds_profile("Tether").has_value());
  EXPECT_FALSE(parse_ownership("").has_value());
  EXPECT_FALSE(parse_nmea_not_aligned("quiet").has_value());
}

TEST(ConfigSchema, GivenAKeyThenItsBoundsCheckOtherFilesAsTheConfigDoes) {
  // GIVEN the bounds of the bias keys (what the calibration file checks its biases against)
  const Bounds gyro = key_bounds("bias.gyro_rad_s");
  EXPECT_EQ(bounds_text(gyro), "[-0.01, 0.01]");
  EXPECT_EQ(bounds_text(key_bounds("alignment.gravity_tolerance")), "(0, 1]");
  // THEN a value is judged and explained as a configuration value is, with or without the unit
  EXPECT_FALSE(check_bounds(gyro, 0.01).has_value());
  EXPECT_EQ(check_bounds(gyro, 0.5).value_or(""), "out of range, allowed [-0.01, 0.01]");
  EXPECT_EQ(check_bounds(gyro, std::nan(""), "rad/s").value_or(""),
            "out of range, allowed [-0.01, 0.01] rad/s");
  // AND a key that is not a number or a vector has no bounds to give
  EXPECT_THROW((void)key_bounds("bias.calibration_file"), std::invalid_argument);
  EXPECT_THROW((void)key_bounds("bias.gyro"), std::invalid_argument);
}

}  // namespace
}  // namespace gyrocompass::config
