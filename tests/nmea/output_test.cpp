#include "gyrocompass/nmea/output.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "nmea_parser.hpp"

namespace gyrocompass::nmea {
namespace {

class MemorySink final : public Sink {
 public:
  explicit MemorySink(std::vector<std::string>* lines) : lines_(lines) {}
  bool write(std::string_view sentence) noexcept override {
    lines_->emplace_back(sentence);
    count(true);
    return true;
  }

 private:
  std::vector<std::string>* lines_;
};

std::vector<std::string> addresses(const std::vector<std::string>& lines) {
  std::vector<std::string> out;
  for (const std::string& l : lines) {
    const auto p = test::parse(l);
    out.push_back(p ? p->address : "BAD:" + l);
  }
  return out;
}

Fix collecting() {
  return Fix{.aligned = false,
             .attitude_valid = true,
             .heading_deg = 10.0,
             .pitch_deg = 1.0,
             .roll_deg = 2.0,
             .state = "COLLECTING",
             .heading_std_deg = std::nullopt,
             .progress = 0.5,
             .motion_restarts = 0,
             .navigating = false,
             .rate_of_turn_deg_min = std::nullopt};
}

TEST(NmeaPolicy, InvalidSendsEmptyHeadingBeforeAlignment) {
  const auto lines = sentences_for(collecting(), OutputOptions{});
  ASSERT_EQ(addresses(lines), (std::vector<std::string>{"HEHDT", "PHTRO", "PGYRO"}));
  EXPECT_EQ(test::parse(lines[0])->fields[0], "");
  EXPECT_EQ(test::parse(lines[1])->fields[0], "1.00");
  EXPECT_EQ(test::parse(lines[2])->fields[1], "V");
  Fix waiting;
  const auto w = sentences_for(waiting, OutputOptions{});
  EXPECT_EQ(test::parse(w[1])->fields[0], "");  // no attitude yet
}

TEST(NmeaPolicy, SilentLeavesHeadingOutBeforeAlignment) {
  const OutputOptions silent{.when_not_aligned = NotAligned::kSilent};
  EXPECT_EQ(addresses(sentences_for(collecting(), silent)),
            (std::vector<std::string>{"PHTRO", "PGYRO"}));
  EXPECT_EQ(addresses(sentences_for(Fix{}, silent)), (std::vector<std::string>{"PGYRO"}));
  Fix aligned = collecting();
  aligned.aligned = true;
  aligned.state = "ALIGNED";
  const auto lines = sentences_for(aligned, silent);
  ASSERT_EQ(addresses(lines), (std::vector<std::string>{"HEHDT", "PHTRO", "PGYRO"}));
  EXPECT_EQ(test::parse(lines[0])->fields[0], "10.00");
  EXPECT_EQ(test::parse(lines[2])->fields[1], "A");
}

TEST(NmeaSentenceSet, OrderTalkerAndThsMode) {
  Fix aligned = collecting();
  aligned.aligned = true;
  aligned.state = "ALIGNED";
  const OutputOptions options{.talker = "IN",
                              .sentences = {SentenceKind::kThs, SentenceKind::kHdt}};
  const auto lines = sentences_for(aligned, options);
  ASSERT_EQ(addresses(lines), (std::vector<std::string>{"INTHS", "INHDT"}));
  EXPECT_EQ(test::parse(lines[0])->fields, (std::vector<std::string>{"10.00", "A"}));
  OutputOptions sim = options;
  sim.simulator = true;
  EXPECT_EQ(test::parse(sentences_for(aligned, sim)[0])->fields,
            (std::vector<std::string>{"10.00", "S"}));
  // Before ALIGNED: V with an empty heading (invalid), or nothing (silent).
  EXPECT_EQ(test::parse(sentences_for(collecting(), sim)[0])->fields,
            (std::vector<std::string>{"", "V"}));
  sim.when_not_aligned = NotAligned::kSilent;
  EXPECT_TRUE(sentences_for(collecting(), sim).empty());
}

TEST(NmeaSentenceSet, ParsesNames) {
  EXPECT_EQ(parse_sentence_kind("ths"), SentenceKind::kThs);
  EXPECT_STREQ(to_string(SentenceKind::kPgyro), "pgyro");
  EXPECT_THROW((void)parse_sentence_kind("vtg"), std::invalid_argument);
  EXPECT_EQ(
      default_sentences(),
      (std::vector<SentenceKind>{SentenceKind::kHdt, SentenceKind::kPhtro, SentenceKind::kPgyro}));
}

TEST(NmeaPolicy, ParsesItsName) {
  EXPECT_EQ(parse_not_aligned("invalid"), NotAligned::kInvalid);
  EXPECT_EQ(parse_not_aligned("silent"), NotAligned::kSilent);
  EXPECT_THROW((void)parse_not_aligned("quiet"), std::invalid_argument);
}

TEST(NmeaOutput, PacesGroupsByDeviceTime) {
  std::vector<std::string> lines;
  Output out(OutputOptions{.rate_hz = 2.0}, std::make_unique<MemorySink>(&lines));
  // 10 s of samples at 100 Hz -> groups at 0, 0.5, ..., 9.5 s: 20 groups of 3 sentences.
  for (std::int64_t i = 0; i < 1000; ++i) out.update(i * 10'000'000, collecting());
  EXPECT_EQ(lines.size(), 60U);
  EXPECT_EQ(out.sink().written(), 60U);
}

TEST(NmeaOutput, RejectsBadOptions) {
  std::vector<std::string> lines;
  EXPECT_THROW(Output(OutputOptions{.rate_hz = 0.0}, std::make_unique<MemorySink>(&lines)),
               std::invalid_argument);
  EXPECT_THROW(
      Output(OutputOptions{.rate_hz = 1.0, .talker = "HEX"}, std::make_unique<MemorySink>(&lines)),
      std::invalid_argument);
  EXPECT_THROW(
      Output(OutputOptions{.rate_hz = 1.0, .talker = "in"}, std::make_unique<MemorySink>(&lines)),
      std::invalid_argument);
  EXPECT_THROW(Output(OutputOptions{.sentences = {}}, std::make_unique<MemorySink>(&lines)),
               std::invalid_argument);
  EXPECT_THROW(Output(OutputOptions{}, nullptr), std::invalid_argument);
}

}  // namespace
}  // namespace gyrocompass::nmea
