#include "gyrocompass/hal/kvh_bit.hpp"

#include <gtest/gtest.h>

namespace gyrocompass::hal {
namespace {

TEST(KvhBit, AllPassReplyDecodes) {
  // GIVEN the all-pass reply FE 81 00 AA 7F x6 + checksum
  const auto bytes = encode_kvh_bit({0x7F, 0x7F, 0x7F, 0x7F, 0x7F, 0x7F});
  // THEN the checksum is the byte sum mod 256 of bytes 0-9
  unsigned sum = 0;
  for (std::size_t i = 0; i < 10; ++i) sum += bytes[i];
  EXPECT_EQ(bytes[10], sum & 0xFFu);
  EXPECT_EQ(bytes[0], 0xFE);
  EXPECT_EQ(bytes[3], 0xAA);
  // WHEN parsed
  const auto report = parse_kvh_bit(bytes);
  ASSERT_TRUE(report);
  EXPECT_TRUE(report->queried);
  EXPECT_TRUE(report->passed());
  EXPECT_EQ(report->summary(), "pass");
}

TEST(KvhBit, FailedBitsAreNamed) {
  const auto report = parse_kvh_bit(encode_kvh_bit({0x7F, 0x7F, 0x77, 0x7F, 0x7F, 0x7E}));
  ASSERT_TRUE(report);
  EXPECT_FALSE(report->passed());
  EXPECT_EQ(report->status[2], 0x77);
  EXPECT_EQ(report->summary(), "fail: byte 2 bit 3, byte 5 bit 0");
}

TEST(KvhBit, BadChecksumOrHeaderIsRejected) {
  auto bytes = encode_kvh_bit({0x7F, 0x7F, 0x7F, 0x7F, 0x7F, 0x7F});
  bytes[10] ^= 1;
  EXPECT_FALSE(parse_kvh_bit(bytes));
  bytes = encode_kvh_bit({0x7F, 0x7F, 0x7F, 0x7F, 0x7F, 0x7F});
  bytes[3] = 0x55;  // a Format A header, not BIT
  EXPECT_FALSE(parse_kvh_bit(bytes));
}

TEST(KvhBit, NotQueriedIsNeitherPassNorFail) {
  const KvhBitReport report;
  EXPECT_FALSE(report.passed());
  EXPECT_EQ(report.summary(), "not queried");
}

}  // namespace
}  // namespace gyrocompass::hal
