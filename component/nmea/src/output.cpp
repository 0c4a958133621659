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

std::vector<std::string> sentences_for(const Fix& fix, const OutputOptions& options) {
  std::vector<std::string> out;
  const bool send_empty = options.when_not_aligned == NotAligned::kInvalid;
  if (fix.aligned) {
    out.push_back(hdt(fix.heading_deg, options.talker));
  } else if (send_empty) {
    out.push_back(hdt(std::nullopt, options.talker));
  }
  if (fix.attitude_valid) {
    out.push_back(phtro(PitchRoll{.pitch_deg = fix.pitch_deg, .roll_deg = fix.roll_deg}));
  } else if (send_empty) {
    out.push_back(phtro(std::nullopt));
  }
  out.push_back(pgyro(Status{.state = fix.state,
                             .heading_valid = fix.aligned,
                             .heading_std_deg = fix.heading_std_deg,
                             .progress = fix.progress,
                             .motion_restarts = fix.motion_restarts}));
  return out;
}

Output::Output(OutputOptions options, std::unique_ptr<Sink> sink)
    : options_(std::move(options)), sink_(std::move(sink)), period_ns_(0) {
  if (!(options_.rate_hz > 0.0 && options_.rate_hz <= 100.0)) {
    throw std::invalid_argument("nmea.rate_hz " + std::to_string(options_.rate_hz) +
                                ": allowed (0, 100] Hz");
  }
  if (options_.talker.size() != 2) {
    throw std::invalid_argument("NMEA talker '" + options_.talker + "': two characters");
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
