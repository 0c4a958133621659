#include "gyrocompass/hal/option_values.hpp"

#include <gtest/gtest.h>

#include <array>
#include <map>
#include <string>

#include "gyrocompass/hal/recording_format.hpp"
#include "gyrocompass/hal/rotation_format.hpp"
#include "gyrocompass/hal/source_error.hpp"
#include "source_error_text.hpp"

namespace gyrocompass::hal {
namespace {

constexpr NumberRange kRate{0.0, 10000.0, true, false, "Hz"};

using test::error_of;  // source_error_text.hpp: the SourceError text f() throws

TEST(OptionValues, RangeText) {
  EXPECT_EQ(to_string(kRate), "(0, 10000] Hz");
  EXPECT_EQ(to_string(NumberRange{-90, 90, false, false, "deg"}), "[-90, 90] deg");
  EXPECT_EQ(to_string(NumberRange{0, 1, false, true, ""}), "[0, 1)");
}

TEST(OptionValues, NumbersInsideTheRange) {
  EXPECT_EQ(parse_number_option("rate", "1000", kRate), 1000.0);
  EXPECT_EQ(parse_number_option("rate", "10000", kRate), 10000.0);
  EXPECT_EQ(parse_number_option("rate", "2.5e2", kRate), 250.0);
  EXPECT_EQ(parse_number_option("rate", "+0.5", kRate), 0.5);
}

TEST(OptionValues, BadNumbersNameKeyValueAndRange) {
  for (const char* bad : {"0", "10000.1", "-5", "abc", "", "1,5", "nan", "inf", "1 ", "0x10"}) {
    const auto message = error_of([&] { (void)parse_number_option("rate", bad, kRate); });
    EXPECT_EQ(message, std::string("invalid value '") + bad +
                           "' for option 'rate': expected a number in (0, 10000] Hz");
  }
}

TEST(OptionValues, VectorOfOneOrThree) {
  constexpr NumberRange kBias{-10, 10, false, false, "deg/h"};
  EXPECT_EQ(parse_vector3_option("b", "2", kBias), (std::array<double, 3>{2, 2, 2}));
  EXPECT_EQ(parse_vector3_option("b", "1,-2,3.5", kBias), (std::array<double, 3>{1, -2, 3.5}));
  for (const char* bad : {"1,2", "1,2,3,4", "1,,3", "a,b,c", "1,2,11", ""}) {
    const auto message = error_of([&] { (void)parse_vector3_option("b", bad, kBias); });
    EXPECT_NE(message.find(std::string("'") + bad + "' for option 'b'"), std::string::npos)
        << message;
    EXPECT_NE(message.find("[-10, 10] deg/h"), std::string::npos) << message;
  }
}

TEST(OptionValues, UnsignedIntegers) {
  EXPECT_EQ(parse_unsigned_option("seed", "0"), 0u);
  EXPECT_EQ(parse_unsigned_option("seed", "18446744073709551615"), 18446744073709551615u);
  for (const char* bad : {"-1", "1.5", "", "18446744073709551616", "x"}) {
    EXPECT_NE(error_of([&] {
                (void)parse_unsigned_option("seed", bad);
              }).find(std::string("'") + bad + "' for option 'seed'"),
              std::string::npos);
  }
}

TEST(OptionValues, UnknownKeysListTheAllowedOnes) {
  constexpr std::array<std::string_view, 2> kAllowed{"rate", "speed"};
  const std::map<std::string, std::string> good{{"rate", "1"}};
  EXPECT_NO_THROW(check_option_keys("file", good, kAllowed));
  const std::map<std::string, std::string> bad{{"rate", "1"}, {"sped", "max"}};
  EXPECT_EQ(error_of([&] { check_option_keys("file", bad, kAllowed); }),
            "unknown option 'sped' for file:// sources; allowed options: rate, speed");
}

TEST(OptionValues, RotationAndRecordingFormats) {
  EXPECT_EQ(parse_rotation_format("delta"), RotationFormat::kDelta);
  EXPECT_EQ(parse_rotation_format("RATE"), RotationFormat::kRate);
  EXPECT_EQ(to_string(RotationFormat::kRate), "rate");
  EXPECT_NE(error_of([] {
              (void)parse_rotation_format("deg");
            }).find("invalid value 'deg' for option 'rotfmt': expected delta"),
            std::string::npos);
  EXPECT_EQ(parse_recording_format("CSV"), RecordingFormat::kCsv);
  EXPECT_EQ(parse_recording_format("kvh"), RecordingFormat::kKvh);
  EXPECT_NE(error_of([] {
              (void)parse_recording_format("bin");
            }).find("invalid value 'bin' for option 'format': expected kvh"),
            std::string::npos);
  EXPECT_EQ(recording_format_for_path("a/b.csv"), RecordingFormat::kCsv);
  EXPECT_EQ(recording_format_for_path("a/b.CSV"), RecordingFormat::kCsv);
  EXPECT_EQ(recording_format_for_path("a/b.kvh"), RecordingFormat::kKvh);
  EXPECT_EQ(recording_format_for_path("a/b.bin"), RecordingFormat::kKvh);
  EXPECT_EQ(recording_format_for_path("a/csv"), RecordingFormat::kKvh);
}

}  // namespace
}  // namespace gyrocompass::hal
