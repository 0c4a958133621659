#include "gyrocompass/hal/sim/sim_options.hpp"

#include <gtest/gtest.h>

#include <string>

#include "gyrocompass/hal/source_error.hpp"
#include "source_error_text.hpp"

namespace gyrocompass::hal::sim {
namespace {

/// The SourceError text of sim_config_from_options(options) ("(no error)" when it accepts them).
std::string error_of(const std::map<std::string, std::string>& options) {
  return test::error_of([&] { (void)sim_config_from_options(options); });
}

TEST(SimOptions, EmptyOptionsGiveTheDocumentedDefaults) {
  const SimConfig c = sim_config_from_options({});
  EXPECT_EQ(c.heading_deg, 0.0);
  EXPECT_EQ(c.pitch_deg, 0.0);
  EXPECT_EQ(c.roll_deg, 0.0);
  EXPECT_EQ(c.lat_deg, 49.0);
  EXPECT_EQ(c.height_m, 0.0);
  EXPECT_EQ(c.arw_deg_sqrt_h, 0.012);
  EXPECT_EQ(c.accel_noise_mg_sqrt_hz, 0.12);
  EXPECT_EQ(c.gyro_bias_deg_h, (std::array<double, 3>{0, 0, 0}));
  EXPECT_EQ(c.accel_bias_mg, (std::array<double, 3>{0, 0, 0}));
  EXPECT_EQ(c.seed, 1u);
  EXPECT_EQ(c.duration_s, 60.0);
  EXPECT_EQ(c.rate_hz, 1000.0);
  EXPECT_EQ(c.rotation, RotationFormat::kDelta);
  EXPECT_EQ(c.speed, PlaybackSpeed::realtime());
}

TEST(SimOptions, EveryKeyIsApplied) {
  const SimConfig c = sim_config_from_options({{"heading", "-12.5"},
                                               {"pitch", "3"},
                                               {"roll", "-4"},
                                               {"lat", "-33.9"},
                                               {"height", "120"},
                                               {"arw", "0.02"},
                                               {"accel_noise", "0.3"},
                                               {"gyro_bias", "0.5"},
                                               {"accel_bias", "1,-2,3"},
                                               {"seed", "99"},
                                               {"duration", "0"},
                                               {"rate", "500"},
                                               {"rotfmt", "rate"},
                                               {"speed", "max"}});
  EXPECT_EQ(c.heading_deg, -12.5);
  EXPECT_EQ(c.pitch_deg, 3.0);
  EXPECT_EQ(c.roll_deg, -4.0);
  EXPECT_EQ(c.lat_deg, -33.9);
  EXPECT_EQ(c.height_m, 120.0);
  EXPECT_EQ(c.arw_deg_sqrt_h, 0.02);
  EXPECT_EQ(c.accel_noise_mg_sqrt_hz, 0.3);
  EXPECT_EQ(c.gyro_bias_deg_h, (std::array<double, 3>{0.5, 0.5, 0.5}));
  EXPECT_EQ(c.accel_bias_mg, (std::array<double, 3>{1, -2, 3}));
  EXPECT_EQ(c.seed, 99u);
  EXPECT_EQ(c.duration_s, 0.0);
  EXPECT_EQ(c.rate_hz, 500.0);
  EXPECT_EQ(c.rotation, RotationFormat::kRate);
  EXPECT_EQ(c.speed, PlaybackSpeed::max());
}

TEST(SimOptions, BadValuesNameKeyValueAndRange) {
  struct Case {
    const char* key;
    const char* value;
    const char* expected;
  };
  const Case cases[] = {
      {"heading", "400", "a number in [-360, 360] deg"},
      {"heading", "north", "a number in [-360, 360] deg"},
      {"pitch", "90.5", "a number in [-90, 90] deg"},
      {"roll", "-181", "a number in [-180, 180] deg"},
      {"lat", "91", "a number in [-90, 90] deg"},
      {"lat", "", "a number in [-90, 90] deg"},
      {"height", "1e6", "a number in [-12000, 50000] m"},
      {"arw", "-0.1", "a number in [0, 10] deg/sqrt(h)"},
      {"accel_noise", "200", "a number in [0, 100] mg/sqrt(Hz)"},
      {"gyro_bias", "1,2", "three comma-separated numbers x,y,z, each in [-36000, 36000] deg/h"},
      {"accel_bias", "1,2,3000", "each in [-1000, 1000] mg"},
      {"seed", "-1", "an integer"},
      {"seed", "1.5", "an integer"},
      {"duration", "-1", "a number in [0, 1e+07] s (0 = unlimited)"},
      {"rate", "0", "a number in (0, 10000] Hz"},
      {"rate", "20000", "a number in (0, 10000] Hz"},
      {"rotfmt", "deg", "delta (angle per sample, rad) or rate (rad/s)"},
      {"speed", "0", "max, realtime, or a speed-up factor in (0, 1e6]"},
  };
  for (const auto& c : cases) {
    const std::string message = error_of({{c.key, c.value}});
    const std::string head =
        std::string("invalid value '") + c.value + "' for option '" + c.key + "': expected ";
    EXPECT_EQ(message.rfind(head, 0), 0u) << message;
    EXPECT_NE(message.find(c.expected), std::string::npos) << message;
  }
}

TEST(SimOptions, DurationShorterThanOneFrameIsRejected) {
  EXPECT_EQ(error_of({{"duration", "0.0001"}}),
            "invalid value '0.0001' for option 'duration': shorter than one frame at the data rate "
            "(use 0 for unlimited)");
}

TEST(SimOptions, UnknownKeyListsAllowedKeys) {
  EXPECT_EQ(error_of({{"heading", "1"}, {"latitude", "49"}}),
            "unknown option 'latitude' for sim:// sources; allowed options: heading, pitch, roll, "
            "lat, height, arw, accel_noise, gyro_bias, accel_bias, seed, duration, rate, rotfmt, "
            "speed, gyro_quantum, accel_quantum, gyro_rrw, gyro_bias_instability, "
            "accel_bias_instability, bias_tau, sway_roll, sway_pitch, sway_yaw, heave, surge, "
            "lever_arm, turn, tilt, trajectory, surge_speed, dive, current");
}

TEST(SimOptions, FromUriChecksSchemeAndPath) {
  const auto c = sim_config_from_uri(parse_source_uri("sim://?heading=45&seed=3"));
  EXPECT_EQ(c.heading_deg, 45.0);
  EXPECT_EQ(c.seed, 3u);
  SourceUri wrong{"file", "/x", {}};
  EXPECT_THROW((void)sim_config_from_uri(wrong), SourceError);
  SourceUri with_path{"sim", "x", {}};
  EXPECT_THROW((void)sim_config_from_uri(with_path), SourceError);
}

}  // namespace
}  // namespace gyrocompass::hal::sim
