#include "gyrocompass/nmea/sentences.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "nmea_parser.hpp"

namespace gyrocompass::nmea {
namespace {

TEST(NmeaChecksum, XorOfTheBodyBytes) {
  EXPECT_EQ(checksum(""), 0);
  EXPECT_EQ(checksum("A"), 0x41);
  EXPECT_EQ(checksum("AB"), 0x41 ^ 0x42);
  // A published example sentence (NMEA 0183 GGA, widely quoted with checksum 47).
  EXPECT_EQ(checksum("GPGGA,123519,4807.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,"), 0x47);
}

TEST(NmeaSentence, FramesBodyWithUpperCaseChecksumAndCrLf) {
  EXPECT_EQ(sentence("GPGGA,123519,4807.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,"),
            "$GPGGA,123519,4807.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,*47\r\n");
  const std::string s = sentence("PXYZ,j");  // 'j' makes a checksum with hex letters
  ASSERT_TRUE(test::parse(s)) << s;
}

TEST(NmeaHdt, KnownValues) {
  // Expected checksums computed outside this code (Python reduce-XOR of the body).
  EXPECT_EQ(hdt(123.4), sentence("HEHDT,123.40,T"));
  const auto p = test::parse(hdt(123.4));
  ASSERT_TRUE(p);
  EXPECT_EQ(p->address, "HEHDT");
  ASSERT_EQ(p->fields.size(), 2U);
  EXPECT_EQ(p->fields[0], "123.40");
  EXPECT_EQ(p->fields[1], "T");
  EXPECT_EQ(hdt(0.0), "$HEHDT,0.00,T*1F\r\n");
}

TEST(NmeaHdt, WrapsAndRoundsIntoZeroTo360) {
  EXPECT_EQ(test::parse(hdt(359.996))->fields[0], "0.00");
  EXPECT_EQ(test::parse(hdt(360.0))->fields[0], "0.00");
  EXPECT_EQ(test::parse(hdt(-0.001))->fields[0], "0.00");
  EXPECT_EQ(test::parse(hdt(-90.0))->fields[0], "270.00");
  EXPECT_EQ(test::parse(hdt(721.25))->fields[0], "1.25");
  EXPECT_EQ(test::parse(hdt(359.994))->fields[0], "359.99");
}

TEST(NmeaHdt, InvalidHeadingIsAnEmptyField) {
  EXPECT_EQ(hdt(std::nullopt), "$HEHDT,,T*01\r\n");
  EXPECT_EQ(hdt(std::numeric_limits<double>::quiet_NaN()), hdt(std::nullopt));
  const auto p = test::parse(hdt(std::nullopt));
  ASSERT_TRUE(p);
  EXPECT_EQ(p->fields[0], "");
  EXPECT_EQ(test::parse(hdt(10.0, "GP"))->address, "GPHDT");
}

TEST(NmeaThs, HeadingAndModeIndicator) {
  const auto a = test::parse(ths(123.4, ThsMode::kAutonomous, "IN"));
  ASSERT_TRUE(a);
  EXPECT_EQ(a->address, "INTHS");
  EXPECT_EQ(a->fields, (std::vector<std::string>{"123.40", "A"}));
  EXPECT_EQ(test::parse(ths(359.996, ThsMode::kSimulator))->fields,
            (std::vector<std::string>{"0.00", "S"}));
  // No heading is never valid, whatever the caller's mode says.
  EXPECT_EQ(test::parse(ths(std::nullopt, ThsMode::kAutonomous))->fields,
            (std::vector<std::string>{"", "V"}));
  EXPECT_EQ(ths(std::nullopt, ThsMode::kNotValid), "$HETHS,,V*14\r\n");
}

TEST(NmeaRot, RateOfTurnInDegreesPerMinuteWithStatus) {
  const auto a = test::parse(rot(-12.34, "IN"));
  ASSERT_TRUE(a);
  EXPECT_EQ(a->address, "INROT");
  EXPECT_EQ(a->fields, (std::vector<std::string>{"-12.3", "A"}));
  EXPECT_EQ(test::parse(rot(68.75))->fields, (std::vector<std::string>{"68.8", "A"}));
  // A rate that rounds to zero is "0.0", never "-0.0".
  EXPECT_EQ(test::parse(rot(-0.04))->fields, (std::vector<std::string>{"0.0", "A"}));
  EXPECT_EQ(test::parse(rot(std::nullopt))->fields, (std::vector<std::string>{"", "V"}));
  EXPECT_EQ(test::parse(rot(std::nan("")))->fields, (std::vector<std::string>{"", "V"}));
}

TEST(NmeaTalker, TwoUpperCaseLetters) {
  EXPECT_TRUE(valid_talker("HE"));
  EXPECT_TRUE(valid_talker("IN"));
  EXPECT_FALSE(valid_talker("he"));
  EXPECT_FALSE(valid_talker("H"));
  EXPECT_FALSE(valid_talker("HEX"));
  EXPECT_FALSE(valid_talker("H1"));
}

TEST(NmeaPhtro, OctansSignLetters) {
  // pitch + = bow up (M), roll + = starboard down = port up (T)
  const auto up_stbd_down = test::parse(phtro(PitchRoll{.pitch_deg = 5.0, .roll_deg = 3.25}));
  ASSERT_TRUE(up_stbd_down);
  EXPECT_EQ(up_stbd_down->address, "PHTRO");
  EXPECT_EQ(up_stbd_down->fields, (std::vector<std::string>{"5.00", "M", "3.25", "T"}));
  const auto down_port_down = test::parse(phtro(PitchRoll{.pitch_deg = -1.5, .roll_deg = -0.004}));
  ASSERT_TRUE(down_port_down);
  EXPECT_EQ(down_port_down->fields, (std::vector<std::string>{"1.50", "P", "0.00", "B"}));
  EXPECT_EQ(phtro(PitchRoll{.pitch_deg = 5.0, .roll_deg = 3.25}), sentence("PHTRO,5.00,M,3.25,T"));
  EXPECT_EQ(test::parse(phtro(std::nullopt))->fields, (std::vector<std::string>{"", "", "", ""}));
}

TEST(NmeaPgyro, StatusFields) {
  const auto p = test::parse(pgyro(Status{.state = "ALIGNED",
                                          .heading_valid = true,
                                          .heading_std_deg = 0.7612,
                                          .progress = 1.0,
                                          .motion_restarts = 2}));
  ASSERT_TRUE(p);
  EXPECT_EQ(p->address, "PGYRO");
  EXPECT_EQ(p->fields, (std::vector<std::string>{"ALIGNED", "A", "0.76", "100", "2"}));
  const auto c = test::parse(pgyro(Status{.state = "COLLECTING",
                                          .heading_valid = false,
                                          .heading_std_deg = std::nullopt,
                                          .progress = 0.426}));
  ASSERT_TRUE(c);
  EXPECT_EQ(c->fields, (std::vector<std::string>{"COLLECTING", "V", "", "43", "0"}));
}

TEST(NmeaSentences, FitTheMaximumLength) {
  for (const std::string& s :
       {hdt(359.99), phtro(PitchRoll{.pitch_deg = -89.99, .roll_deg = -179.99}),
        pgyro(Status{
            .state = "COLLECTING", .heading_std_deg = 180.0, .motion_restarts = 4000000000U})}) {
    EXPECT_LE(s.size(), kMaxSentenceLength) << s;
    EXPECT_TRUE(test::parse(s)) << s;
  }
}

TEST(NmeaParser, RejectsABadChecksum) {
  std::string s = hdt(12.0);
  s[s.size() - 3] = s[s.size() - 3] == '0' ? '1' : '0';
  EXPECT_FALSE(test::parse(s));
  EXPECT_FALSE(test::parse("HEHDT,1.00,T*00"));
}

}  // namespace
}  // namespace gyrocompass::nmea
