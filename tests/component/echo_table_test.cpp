// echo's field selection and table for people (message_table.hpp), without DDS.

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "gyrocompass/component/message_table.hpp"

namespace gyrocompass::component {
namespace {

TEST(EchoFields, AreTheTopLevelJsonKeys) {
  const std::vector<std::string> heading = topic_fields<gyrocompass_Heading>();
  EXPECT_NE(std::find(heading.begin(), heading.end(), "heading_deg"), heading.end());
  EXPECT_NE(std::find(heading.begin(), heading.end(), "state"), heading.end());
  EXPECT_EQ(unknown_fields({"heading_deg", "bogus", "state"}, heading),
            (std::vector<std::string>{"bogus"}));
  const std::vector<std::string> health = topic_fields<gyrocompass_Health>();
  EXPECT_NE(std::find(health.begin(), health.end(), "heading_readers"), health.end());
}

TEST(EchoFields, SelectionKeepsTheGivenOrder) {
  gyrocompass_Heading h{};
  char id[] = "gc-1";
  h.sensor_id = id;
  h.heading_deg = 123.4;
  h.state = gyrocompass_ALIGNED;
  EXPECT_EQ(select_fields(to_json(h), {"state", "heading_deg"}).dump(),
            R"({"state":"ALIGNED","heading_deg":123.4})");
}

TEST(EchoTable, AlignedColumnsUnderAHeader) {
  const TableFormat table({"sensor_id", "state", "heading_deg"}, 10);
  EXPECT_EQ(table.header(),
            "sensor_id" + std::string(13, ' ') + "state" + std::string(12, ' ') + "heading_deg");
  nlohmann::json row = {{"sensor_id", "gc-1"}, {"state", "ALIGNED"}, {"heading_deg", 123.456789}};
  EXPECT_EQ(table.row(row),
            "gc-1" + std::string(18, ' ') + "ALIGNED" + std::string(10, ' ') + "123.457");
  EXPECT_EQ(cell_text(nlohmann::json{{"sec", 5}, {"nanosec", 7}}), "5.000000007");
  EXPECT_EQ(cell_text(nlohmann::json::array({1.5, 2})), "[1.5, 2]");
  EXPECT_EQ(table.row(nlohmann::json::object()),
            "-" + std::string(21, ' ') + "-" + std::string(16, ' ') + "-");
}

}  // namespace
}  // namespace gyrocompass::component
