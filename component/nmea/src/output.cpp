#include "gyrocompass/nmea/output.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

namespace gyrocompass::nmea {

NotAligned parse_not_aligned(std::string_view text) {
  if (text == "invalid") return NotAligned::kInvalid;
  if (text == "silent") return NotAligned::kSilent;
  throw std::invalid_argument("nmea.when_not_aligned '" + std::string(text) +
                              "': allowed invalid | silent");
}

const char* to_string(NotAligned policy) noexcept {
  return policy == NotAligned::kSilent ? "silent" : "invalid";
}

SentenceKind parse_sentence_kind(std::string_view text) {
  if (text == "hdt") return SentenceKind::kHdt;
  if (text == "ths") return SentenceKind::kThs;
  if (text == "phtro") return SentenceKind::kPhtro;
  if (text == "pgyro") return SentenceKind::kPgyro;
  if (text == "rot") return SentenceKind::kRot;
  throw std::invalid_argument("nmea.sentences item '" + std::string(text) +
                              "': allowed hdt | ths | phtro | pgyro | rot");
}

const char* to_string(SentenceKind kind) noexcept {
  switch (kind) {
    case SentenceKind::kHdt:
      return "hdt";
    case SentenceKind::kThs:
      return "ths";
    case SentenceKind::kPhtro:
      return "phtro";
    case SentenceKind::kPgyro:
      return "pgyro";
    case SentenceKind::kRot:
      return "rot";
  }
  return "?";
}

std::vector<SentenceKind> default_sentences() {
  return {SentenceKind::kHdt, SentenceKind::kPhtro, SentenceKind::kPgyro};
}

ThsMode ths_mode(bool aligned, bool simulator, bool navigating) noexcept {
  if (!aligned) return ThsMode::kNotValid;
  if (navigating) return ThsMode::kEstimated;
  return simulator ? ThsMode::kSimulator : ThsMode::kAutonomous;
}

std::vector<std::string> sentences_for(const Fix& fix, const OutputOptions& options) {
  std::vector<std::string> out;
  const bool send_empty = options.when_not_aligned == NotAligned::kInvalid;
  const std::optional<double> heading =
      fix.aligned ? std::optional<double>(fix.heading_deg) : std::nullopt;
  for (const SentenceKind kind : options.sentences) {
    switch (kind) {
      case SentenceKind::kHdt:
        if (heading || send_empty) out.push_back(hdt(heading, options.talker));
        break;
      case SentenceKind::kThs:
        if (heading || send_empty) {
          out.push_back(ths(heading, ths_mode(fix.aligned, options.simulator, fix.navigating),
                            options.talker));
        }
        break;
      case SentenceKind::kPhtro:
        if (fix.attitude_valid) {
          out.push_back(phtro(PitchRoll{.pitch_deg = fix.pitch_deg, .roll_deg = fix.roll_deg}));
        } else if (send_empty) {
          out.push_back(phtro(std::nullopt));
        }
        break;
      case SentenceKind::kRot:
        if (fix.rate_of_turn_deg_min || send_empty) {
          out.push_back(rot(fix.rate_of_turn_deg_min, options.talker));
        }
        break;
      case SentenceKind::kPgyro:
        out.push_back(pgyro(Status{.state = fix.state,
                                   .heading_valid = fix.aligned,
                                   .heading_std_deg = fix.heading_std_deg,
                                   .progress = fix.progress,
                                   .motion_restarts = fix.motion_restarts}));
        break;
    }
  }
  return out;
}

Output::Output(OutputOptions options, std::unique_ptr<Sink> sink)
    : options_(std::move(options)), sink_(std::move(sink)), period_ns_(0) {
  if (!(options_.rate_hz > 0.0 && options_.rate_hz <= 100.0)) {
    throw std::invalid_argument("nmea.rate_hz " + std::to_string(options_.rate_hz) +
                                ": allowed (0, 100] Hz");
  }
  if (!valid_talker(options_.talker)) {
    throw std::invalid_argument("nmea.talker '" + options_.talker +
                                "': allowed two upper-case letters A-Z (HE, IN, HC, GP, ...)");
  }
  if (options_.sentences.empty()) {
    throw std::invalid_argument(
        "nmea.sentences: empty, allowed 1..5 of hdt, ths, phtro, pgyro, rot");
  }
  if (!sink_) throw std::invalid_argument("NMEA output without a sink");
  period_ns_ = static_cast<std::int64_t>(std::llround(1e9 / options_.rate_hz));
}

void Output::update(std::int64_t t_ns, const Fix& fix) noexcept {
  if (!started_ || t_ns < next_ns_ - period_ns_) {
    // First sample, or time ran backwards (a new stream): start the grid here.
    started_ = true;
    next_ns_ = t_ns;
  }
  if (t_ns < next_ns_) return;
  emit(fix);
  next_ns_ += period_ns_;
  if (next_ns_ <= t_ns) next_ns_ = t_ns + period_ns_;  // after a gap: no burst of old slots
}

void Output::emit(const Fix& fix) noexcept {
  try {
    for (const std::string& s : sentences_for(fix, options_)) sink_->write(s);
  } catch (...) {  // NOLINT(bugprone-empty-catch): out of memory; this group is lost
  }
}

}  // namespace gyrocompass::nmea
