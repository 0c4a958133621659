// The config keys of the tether profile, ownership and the raw stream (docs/configuration.md).

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "gyrocompass/config/config.hpp"

namespace gyrocompass {
namespace {

using config::Config;
using config::ConfigError;
using ::testing::HasSubstr;

std::string error_of(const std::string& yaml) {
  try {
    (void)config::parse_config(yaml, "site.yaml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

TEST(DdsConfigKeys, DefaultsAreTheInteroperableOnes) {
  const Config c;
  EXPECT_EQ(c.dds_profile, config::DdsProfile::kDefault);
  EXPECT_EQ(c.ownership, config::Ownership::kShared);
  EXPECT_EQ(c.ownership_strength, 0);
  EXPECT_EQ(c.imu_rate_hz, 0.0);
}

TEST(DdsConfigKeys, GivenAFileWithTheKeysThenTheyAreSet) {
  const Config c = config::parse_config(
      "dds:\n  profile: tether\n  ownership: exclusive\n  ownership_strength: 20\n"
      "publish:\n  imu_rate_hz: 100\n",
      "site.yaml");
  EXPECT_EQ(c.dds_profile, config::DdsProfile::kTether);
  EXPECT_EQ(c.ownership, config::Ownership::kExclusive);
  EXPECT_EQ(c.ownership_strength, 20);
  EXPECT_EQ(c.imu_rate_hz, 100.0);
  // AND they survive the YAML writer
  EXPECT_TRUE(config::parse_config(config::to_yaml(c), "round trip") == c);
}

TEST(DdsConfigKeys, GivenAnUnknownChoiceThenTheErrorListsTheAllowedOnes) {
  EXPECT_THAT(error_of("dds:\n  profile: satellite\n"),
              HasSubstr("site.yaml: dds.profile = \"satellite\": not allowed, allowed one of "
                        "default, tether (line 2, column 12)"));
  EXPECT_THAT(error_of("dds:\n  ownership: EXCLUSIVE\n"),
              HasSubstr("dds.ownership = \"EXCLUSIVE\": not allowed, allowed one of shared, "
                        "exclusive"));
  EXPECT_THAT(error_of("dds:\n  ownership_strength: -1\n"),
              HasSubstr("dds.ownership_strength = -1: out of range, allowed [0, 2147483647]"));
  EXPECT_THAT(error_of("publish:\n  imu_rate_hz: 2000\n"),
              HasSubstr("publish.imu_rate_hz = 2000: out of range, allowed [0, 1000] Hz"));
}

TEST(DdsConfigKeys, CommandLineOverridesUseTheSameChecks) {
  Config c;
  config::apply_override(c, "dds.ownership=exclusive");
  EXPECT_EQ(c.ownership, config::Ownership::kExclusive);
  try {
    config::apply_override(c, "dds.profile=fast");
    FAIL() << "no exception";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("command line: dds.profile = \"fast\": not allowed"));
  }
}

}  // namespace
}  // namespace gyrocompass
