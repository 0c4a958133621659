// Validation of the input topics (Command, Position): pure functions, no DDS.

#include "gyrocompass/component/input_validation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

namespace gyrocompass::component {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

gyrocompass_Position position(double lat, double lon, double h) {
  gyrocompass_Position msg{};
  msg.sensor_id = const_cast<char*>("imu");
  msg.latitude_deg = lat;
  msg.longitude_deg = lon;
  msg.height_m = h;
  msg.source = const_cast<char*>("gnss");
  return msg;
}

gyrocompass_Command command(const char* kind) {
  gyrocompass_Command msg{};
  msg.sensor_id = const_cast<char*>("imu");
  msg.kind = const_cast<char*>(kind);
  msg.command_seq = 7;
  msg.issuer = const_cast<char*>("topside");
  return msg;
}

TEST(PositionValidation, GivenAPositionInRangeThenItIsAcceptedAsGiven) {
  const auto v = validate_position(position(-33.5, 151.25, -250.0));
  ASSERT_TRUE(v.ok) << v.reason;
  EXPECT_TRUE(v.reason.empty());
  EXPECT_EQ(v.value.latitude_deg, -33.5);
  EXPECT_EQ(v.value.longitude_deg, 151.25);
  EXPECT_EQ(v.value.height_m, -250.0);
  EXPECT_EQ(v.value.source, "gnss");
}

TEST(PositionValidation, GivenTheRangeLimitsThenTheyAreAccepted) {
  EXPECT_TRUE(validate_position(position(89.0, 180.0, 20000.0)).ok);
  EXPECT_TRUE(validate_position(position(-89.0, -180.0, -12000.0)).ok);
}

struct BadPosition {
  double lat;
  double lon;
  double h;
  const char* expected;  // substring of the reason
};

class PositionRejection : public ::testing::TestWithParam<BadPosition> {};

TEST_P(PositionRejection, GivenABadValueThenTheReasonNamesFieldValueAndRange) {
  const BadPosition& p = GetParam();
  const auto v = validate_position(position(p.lat, p.lon, p.h));
  EXPECT_FALSE(v.ok);
  EXPECT_NE(v.reason.find(p.expected), std::string::npos) << v.reason;
}

INSTANTIATE_TEST_SUITE_P(
    Values, PositionRejection,
    ::testing::Values(
        BadPosition{89.5, 0.0, 0.0, "latitude_deg = 89.5: out of range, allowed [-89, 89] deg"},
        BadPosition{-95.0, 0.0, 0.0, "latitude_deg = -95: out of range"},
        BadPosition{kNaN, 0.0, 0.0, "latitude_deg = nan: not a finite number"},
        BadPosition{49.0, 180.5, 0.0, "longitude_deg = 180.5: out of range, allowed [-180, 180]"},
        BadPosition{49.0, kInf, 0.0, "longitude_deg = inf: not a finite number"},
        BadPosition{49.0, 8.0, -12001.0,
                    "height_m = -12001: out of range, allowed [-12000, "
                    "20000] m"},
        BadPosition{49.0, 8.0, kNaN, "height_m = nan: not a finite number"}));

TEST(PositionValidation, GivenNullStringsThenNothingCrashes) {
  gyrocompass_Position msg = position(49.0, 8.0, 0.0);
  msg.source = nullptr;
  msg.sensor_id = nullptr;
  const auto v = validate_position(msg);
  EXPECT_TRUE(v.ok);
  EXPECT_EQ(v.value.source, "");
  EXPECT_FALSE(addressed_to(nullptr, "imu"));
}

TEST(CommandAddressing, GivenTheOwnIdOrTheWildcardThenItIsForUs) {
  EXPECT_TRUE(addressed_to("imu", "imu"));
  EXPECT_TRUE(addressed_to("*", "imu"));
  EXPECT_FALSE(addressed_to("imu2", "imu"));
  EXPECT_FALSE(addressed_to("", "imu"));
}

TEST(CommandValidation, GivenStartAlignmentThenItIsAccepted) {
  const auto v = validate_command(command("start_alignment"));
  ASSERT_TRUE(v.ok) << v.reason;
  EXPECT_EQ(v.value.kind, CommandKind::kStartAlignment);
  EXPECT_EQ(v.value.sequence, 7U);
  EXPECT_EQ(v.value.issuer, "topside");
}

TEST(CommandValidation, GivenStartCalibrationThenPosesDefaultTo12AndAreRangeChecked) {
  gyrocompass_Command msg = command("start_calibration");
  auto v = validate_command(msg);
  ASSERT_TRUE(v.ok) << v.reason;
  EXPECT_EQ(v.value.kind, CommandKind::kStartCalibration);
  EXPECT_EQ(v.value.poses, 12U);
  msg.poses = 6;
  v = validate_command(msg);
  ASSERT_TRUE(v.ok);
  EXPECT_EQ(v.value.poses, 6U);
  msg.poses = 5;
  v = validate_command(msg);
  EXPECT_FALSE(v.ok);
  EXPECT_EQ(v.reason, "start_calibration: poses = 5: allowed 0 (default 12) or [6, 100]");
  msg.poses = 101;
  EXPECT_FALSE(validate_command(msg).ok);
}

TEST(CommandValidation, GivenSetPositionThenThePositionFieldsAreValidated) {
  gyrocompass_Command msg = command("set_position");
  msg.latitude_deg = 10.5;
  msg.longitude_deg = -20.0;
  msg.height_m = 100.0;
  auto v = validate_command(msg);
  ASSERT_TRUE(v.ok) << v.reason;
  EXPECT_EQ(v.value.kind, CommandKind::kSetPosition);
  EXPECT_EQ(v.value.position.latitude_deg, 10.5);
  EXPECT_EQ(v.value.position.longitude_deg, -20.0);
  EXPECT_EQ(v.value.position.height_m, 100.0);
  EXPECT_EQ(v.value.position.source, "topside");
  msg.latitude_deg = kNaN;
  v = validate_command(msg);
  EXPECT_FALSE(v.ok);
  EXPECT_EQ(v.reason.rfind("set_position: latitude_deg = nan", 0), 0U) << v.reason;
}

TEST(CommandValidation, GivenStartNorthFindingThenProcedureAndHoldAreChecked) {
  gyrocompass_Command msg = command("start_north_finding");
  msg.procedure = const_cast<char*>("four_position");
  auto v = validate_command(msg);
  ASSERT_TRUE(v.ok) << v.reason;
  EXPECT_EQ(v.value.kind, CommandKind::kStartNorthFinding);
  EXPECT_EQ(v.value.procedure, estimator::NorthFindingProcedure::kFourPosition);
  EXPECT_EQ(v.value.hold_s, 150.0);  // 0 = the default
  msg.hold_s = 10.0;
  EXPECT_EQ(validate_command(msg).value.hold_s, 10.0);
  msg.hold_s = 5.0;
  v = validate_command(msg);
  EXPECT_FALSE(v.ok);
  EXPECT_EQ(v.reason,
            "start_north_finding: hold_s = 5: out of range, allowed [10, 3600] s (0 = default "
            "150 s)");
  msg.hold_s = 0.0;
  msg.procedure = const_cast<char*>("spin");
  v = validate_command(msg);
  EXPECT_FALSE(v.ok);
  EXPECT_EQ(v.reason,
            "start_north_finding: procedure = \"spin\": allowed two_position, four_position, "
            "maytag");
  msg.procedure = nullptr;
  EXPECT_FALSE(validate_command(msg).ok);
}

TEST(CommandValidation, GivenPositionFieldsOnOtherKindsThenTheyAreIgnored) {
  gyrocompass_Command msg = command("start_alignment");
  msg.latitude_deg = kNaN;
  EXPECT_TRUE(validate_command(msg).ok);
}

TEST(CommandValidation, GivenAnUnknownKindThenTheReasonListsTheKnownOnes) {
  const auto v = validate_command(command("self_destruct"));
  EXPECT_FALSE(v.ok);
  EXPECT_EQ(v.reason,
            "unknown command kind \"self_destruct\", known: start_alignment, start_calibration, "
            "set_position, start_north_finding");
  gyrocompass_Command msg = command("");
  msg.kind = nullptr;
  EXPECT_FALSE(validate_command(msg).ok);
  EXPECT_FALSE(validate_command(command("START_ALIGNMENT")).ok);  // exact spelling only
}

TEST(CommandValidation, GivenControlCharactersInAnUnknownKindThenTheReasonStaysOneLine) {
  const auto v = validate_command(command("a\nb"));
  EXPECT_FALSE(v.ok);
  EXPECT_EQ(v.reason.find('\n'), std::string::npos);
}

TEST(InputValidation, GivenHugeStringsThenOnlyAShortPartIsKept) {
  // A foreign writer's 1 MB strings cost no more than short ones (issue 15 item 5).
  std::string huge(1 << 20, 'x');
  gyrocompass_Position p = position(10.0, 20.0, 30.0);
  p.source = huge.data();
  const auto vp = validate_position(p);
  ASSERT_TRUE(vp.ok);
  EXPECT_EQ(vp.value.source, std::string(256, 'x'));
  gyrocompass_Command c = command(huge.c_str());
  c.issuer = huge.data();
  const auto vc = validate_command(c);
  EXPECT_FALSE(vc.ok);
  EXPECT_LT(vc.reason.size(), 200u) << vc.reason;
  EXPECT_EQ(vc.value.issuer, std::string(256, 'x'));
}

}  // namespace
}  // namespace gyrocompass::component
