// The tether profile (packaging/cyclonedds-tether.xml) as `run --tether` hands it to Cyclone.

#include "gyrocompass/component/dds_profile.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace gyrocompass {
namespace {

using component::apply_tether_rates;
using component::cyclonedds_uri_for;
using component::kTetherAttitudeRateHz;
using component::kTetherHealthRateHz;
using component::kTetherNavigationRateHz;
using component::tether_profile_fragment;

TEST(TetherProfile, FragmentIsOneUriElementWithTheTetherSettings) {
  const std::string xml = tether_profile_fragment();
  // One element of the comma-separated CYCLONEDDS_URI: no comma, no comment, no prolog.
  EXPECT_EQ(xml.find(','), std::string::npos);
  EXPECT_EQ(xml.find("<!--"), std::string::npos);
  EXPECT_EQ(xml.find("<?xml"), std::string::npos);
  EXPECT_EQ(xml.rfind("<CycloneDDS", 0), 0U) << xml.substr(0, 80);
  EXPECT_NE(xml.find("<AllowMulticast>false</AllowMulticast>"), std::string::npos);
  EXPECT_NE(xml.find("<ParticipantIndex>auto</ParticipantIndex>"), std::string::npos);
  EXPECT_NE(xml.find("<Peer Address=\"${GYROCOMPASS_PEERS:-localhost}\"/>"), std::string::npos);
  EXPECT_NE(xml.find("<MaxMessageSize>1400B</MaxMessageSize>"), std::string::npos);
  EXPECT_NE(xml.find("<LeaseDuration>30s</LeaseDuration>"), std::string::npos);
  EXPECT_NE(xml.find("<WhcHigh>16kB</WhcHigh>"), std::string::npos);
}

TEST(TetherProfile, CallerSettingsComeAfterTheProfileSoThatTheyWin) {
  const std::string mine = "file:///etc/site-dds.xml";
  EXPECT_EQ(cyclonedds_uri_for("tether", mine), tether_profile_fragment() + "," + mine);
  EXPECT_EQ(cyclonedds_uri_for("tether", ""), tether_profile_fragment());
  EXPECT_EQ(cyclonedds_uri_for("default", mine), mine);
  EXPECT_EQ(cyclonedds_uri_for("default", ""), "");
  // The sizing of `run` goes in front: the user's and the profile's settings win.
  EXPECT_EQ(component::with_run_sizing(mine), component::run_sizing_fragment() + "," + mine);
  EXPECT_EQ(component::with_run_sizing(""), component::run_sizing_fragment());
  EXPECT_NE(component::run_sizing_fragment().find("<ReceiveBufferSize>160KiB<"), std::string::npos);
  EXPECT_NE(component::run_sizing_fragment().find("<MaxSampleSize>64KiB<"), std::string::npos);
}

TEST(TetherProfile, UnknownProfileIsRefusedByName) {
  try {
    (void)cyclonedds_uri_for("satellite", "");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "DDS profile \"satellite\" unknown, allowed: default, tether");
  }
}

TEST(TetherRates, TheTetherSetSlowsAttitudeHealthAndNavigationLeftAtTheirDefaults) {
  config::Config config;
  config.dds_profile = config::DdsProfile::kTether;
  EXPECT_TRUE(apply_tether_rates(config));
  EXPECT_DOUBLE_EQ(config.attitude_rate_hz, kTetherAttitudeRateHz);
  EXPECT_DOUBLE_EQ(config.health_rate_hz, kTetherHealthRateHz);
  EXPECT_DOUBLE_EQ(config.navigation_rate_hz, kTetherNavigationRateHz);
  EXPECT_LT(config.navigation_rate_hz, config::Config{}.navigation_rate_hz);
  EXPECT_DOUBLE_EQ(config.heading_rate_hz, config::Config{}.heading_rate_hz);
}

TEST(TetherRates, RatesSetByTheUserAndOtherProfilesAreKept) {
  config::Config config;
  config.dds_profile = config::DdsProfile::kTether;
  config.attitude_rate_hz = 5.0;
  config.health_rate_hz = 0.5;
  config.navigation_rate_hz = 2.0;
  EXPECT_FALSE(apply_tether_rates(config));
  EXPECT_DOUBLE_EQ(config.attitude_rate_hz, 5.0);
  EXPECT_DOUBLE_EQ(config.health_rate_hz, 0.5);
  EXPECT_DOUBLE_EQ(config.navigation_rate_hz, 2.0);
  config::Config plain;
  EXPECT_FALSE(apply_tether_rates(plain));
  EXPECT_DOUBLE_EQ(plain.health_rate_hz, config::Config{}.health_rate_hz);
}

}  // namespace
}  // namespace gyrocompass
