#include "gyrocompass/common/uri.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace gyrocompass::common {
namespace {

std::string reason_of(std::string_view uri) {
  try {
    (void)split_uri(uri);
  } catch (const UriError& e) {
    EXPECT_EQ(std::string(e.what()), "URI '" + std::string(uri) + "': " + e.reason());
    return e.reason();
  }
  return "(no error)";
}

TEST(SplitUri, SchemePathAndOptionsInTheOrderWritten) {
  const UriParts parts = split_uri("serial:///dev/ttyUSB0?rate=500&baud=460800");
  EXPECT_EQ(parts.scheme, "serial");
  EXPECT_EQ(parts.path, "/dev/ttyUSB0");
  EXPECT_TRUE(parts.has_query);
  EXPECT_EQ(parts.options, (std::vector<UriOption>{{"rate", "500"}, {"baud", "460800"}}));
}

TEST(SplitUri, TheSchemeIsLowerCasedNothingElseIs) {
  const UriParts parts = split_uri("UDP://Host.Example:10110");
  EXPECT_EQ(parts.scheme, "udp");
  EXPECT_EQ(parts.path, "Host.Example:10110");
  EXPECT_FALSE(parts.has_query);
  EXPECT_TRUE(parts.options.empty());
  EXPECT_EQ(split_uri("sim://?Heading=North").options,
            (std::vector<UriOption>{{"Heading", "North"}}));
}

TEST(SplitUri, ThePathIsEverythingUpToTheFirstQuestionMarkVerbatim) {
  EXPECT_EQ(split_uri("file://captures/day1/run.kvh").path, "captures/day1/run.kvh");
  EXPECT_EQ(split_uri("file:///tmp/my%20run.kvh").path, "/tmp/my%20run.kvh");  // not decoded
  EXPECT_EQ(split_uri("x+y.z-1://a://b").path, "a://b");
  const UriParts parts = split_uri("sim://?a=1?2");
  EXPECT_EQ(parts.path, "");
  EXPECT_EQ(parts.options, (std::vector<UriOption>{{"a", "1?2"}}));
}

TEST(SplitUri, EmptyPathEmptyQueryEmptyValueAndDuplicateKeysAreTheCallersToJudge) {
  const UriParts bare = split_uri("sim://");
  EXPECT_EQ(bare.path, "");
  EXPECT_FALSE(bare.has_query);
  const UriParts empty_query = split_uri("sim://?");
  EXPECT_TRUE(empty_query.has_query);
  EXPECT_TRUE(empty_query.options.empty());
  EXPECT_EQ(split_uri("sim://?seed=").options, (std::vector<UriOption>{{"seed", ""}}));
  EXPECT_EQ(split_uri("sim://?x=a=b&x=c").options,
            (std::vector<UriOption>{{"x", "a=b"}, {"x", "c"}}));
}

TEST(SplitUri, MalformedUrisNameTheUriAndWhatIsWrong) {
  EXPECT_EQ(reason_of(""), "missing '://'");
  EXPECT_EQ(reason_of("udp:127.0.0.1:10110"), "missing '://'");
  EXPECT_EQ(reason_of("serial:/dev/ttyS0"), "missing '://'");
  EXPECT_EQ(reason_of("://h:1"), "empty scheme");
  EXPECT_EQ(reason_of("-udp://h:1"), "scheme '-udp' is malformed");
  EXPECT_EQ(reason_of("se/rial:///dev/tty"), "scheme 'se/rial' is malformed");
  EXPECT_EQ(reason_of("serial:///dev/tty?baud"), "option 'baud' has no '=' (write key=value)");
  EXPECT_EQ(reason_of("serial:///dev/tty?=4800"), "option '=4800' has an empty key");
  EXPECT_EQ(reason_of("can://can0?id=1&&mapping=seq"), "empty option (stray '&')");
  EXPECT_EQ(reason_of("can://can0?id=1&"), "empty option (stray '&')");
  EXPECT_EQ(reason_of("can://can0?&id=1"), "empty option (stray '&')");
}

TEST(SplitUri, UriErrorIsAnInvalidArgument) {
  EXPECT_THROW((void)split_uri("no-separator"), std::invalid_argument);
}

}  // namespace
}  // namespace gyrocompass::common
