#include "gyrocompass/hal/source_uri.hpp"

#include <gtest/gtest.h>

#include <string>

#include "gyrocompass/hal/source_error.hpp"

namespace gyrocompass::hal {
namespace {

std::string error_of(std::string_view uri) {
  try {
    (void)parse_source_uri(uri);
  } catch (const SourceError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(SourceUri, KnownSchemesAreFileSimSerialCan) {
  EXPECT_EQ(SourceUri::known_schemes(), (std::vector<std::string>{"file", "sim", "serial", "can"}));
}

TEST(SourceUri, SerialAndCanUris) {
  const auto serial = parse_source_uri("serial:///dev/ttyUSB0?baud=921600&setup=1");
  EXPECT_EQ(serial.scheme, "serial");
  EXPECT_EQ(serial.path, "/dev/ttyUSB0");
  EXPECT_EQ(serial.options.at("baud"), "921600");
  const auto can = parse_source_uri("can://can0?mapping=seq&id=0x0A8");
  EXPECT_EQ(can.scheme, "can");
  EXPECT_EQ(can.path, "can0");
  EXPECT_EQ(can.options.at("id"), "0x0A8");
}

TEST(SourceUri, AbsoluteFilePathWithOptions) {
  const auto uri = parse_source_uri("file:///data/run1.kvh?rate=1000&speed=max");
  EXPECT_EQ(uri.scheme, "file");
  EXPECT_EQ(uri.path, "/data/run1.kvh");
  EXPECT_EQ(uri.options, (std::map<std::string, std::string>{{"rate", "1000"}, {"speed", "max"}}));
}

TEST(SourceUri, RelativeFilePathIsEverythingAfterTheSeparator) {
  const auto uri = parse_source_uri("file://captures/day1/run.kvh");
  EXPECT_EQ(uri.path, "captures/day1/run.kvh");
  EXPECT_TRUE(uri.options.empty());
}

TEST(SourceUri, SchemeAndKeysAreLowerCasedValuesAreNot) {
  const auto uri = parse_source_uri("SIM://?Heading=45&ROTFMT=Rate");
  EXPECT_EQ(uri.scheme, "sim");
  EXPECT_EQ(uri.options.at("heading"), "45");
  EXPECT_EQ(uri.options.at("rotfmt"), "Rate");
}

TEST(SourceUri, BareSimAndEmptyQuery) {
  const auto bare = parse_source_uri("sim://");
  EXPECT_EQ(bare.scheme, "sim");
  EXPECT_TRUE(bare.path.empty());
  EXPECT_TRUE(bare.options.empty());
  EXPECT_TRUE(parse_source_uri("sim://?").options.empty());
}

TEST(SourceUri, PercentEscapesAreDecodedAfterSplitting) {
  const auto uri = parse_source_uri("file:///tmp/my%20run%2Bx.kvh?note=a%26b%3Dc&k%5F1=%2f");
  EXPECT_EQ(uri.path, "/tmp/my run+x.kvh");
  EXPECT_EQ(uri.options.at("note"), "a&b=c");
  EXPECT_EQ(uri.options.at("k_1"), "/");
}

TEST(SourceUri, EmptyValueIsKeptForTheBackendToJudge) {
  EXPECT_EQ(parse_source_uri("sim://?seed=").options.at("seed"), "");
}

TEST(SourceUri, ValueMayContainEqualsAndCommas) {
  const auto uri = parse_source_uri("sim://?gyro_bias=1,2,3&x=a=b");
  EXPECT_EQ(uri.options.at("gyro_bias"), "1,2,3");
  EXPECT_EQ(uri.options.at("x"), "a=b");
}

TEST(SourceUri, UnknownSchemeListsTheKnownOnes) {
  EXPECT_EQ(error_of("xyz://a"),
            "unknown source scheme 'xyz' in 'xyz://a'; known schemes: file, sim, serial, can");
  EXPECT_EQ(
      error_of("Gps:///dev/ttyUSB0"),
      "unknown source scheme 'gps' in 'Gps:///dev/ttyUSB0'; known schemes: file, sim, serial, "
      "can");
}

TEST(SourceUri, MalformedUrisAreRejectedWithTheReason) {
  struct Case {
    const char* uri;
    const char* reason;
  };
  const Case cases[] = {
      {"", "missing '://'"},
      {"/data/run.kvh", "missing '://'"},
      {"file:/data/run.kvh", "missing '://'"},
      {"://x", "empty scheme"},
      {"1file://x", "malformed"},
      {"fi le://x", "malformed"},
      {"sim://?heading", "has no '='"},
      {"sim://?=45", "empty key"},
      {"sim://?heading=1&heading=2", "duplicate option 'heading'"},
      {"sim://?Heading=1&heading=2", "duplicate option 'heading'"},
      {"sim://?a=1&&b=2", "empty option"},
      {"sim://?a=1&", "empty option"},
      {"sim://?&a=1", "empty option"},
      {"file://", "empty file path"},
      {"file://?rate=5", "empty file path"},
      {"file:///a%zzb", "bad percent-escape '%zz'"},
      {"file:///a%2", "bad percent-escape"},
      {"sim://?seed=%", "bad percent-escape"},
      {"sim://foo", "sim:// takes no path"},
  };
  for (const auto& c : cases) {
    const std::string message = error_of(c.uri);
    EXPECT_NE(message.find(c.reason), std::string::npos) << c.uri << " -> " << message;
    EXPECT_NE(message.find(std::string("'") + c.uri + "'"), std::string::npos)
        << "message should quote the URI: " << message;
  }
}

}  // namespace
}  // namespace gyrocompass::hal
