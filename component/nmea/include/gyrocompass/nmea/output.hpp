#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gyrocompass/nmea/sentences.hpp"
#include "gyrocompass/nmea/sinks.hpp"

namespace gyrocompass::nmea {

/// What to do with heading (and pitch/roll while they are not valid) before ALIGNED.
enum class NotAligned : std::uint8_t {
  kInvalid,  ///< send the sentence with empty fields ("$HEHDT,,T*hh")
  kSilent,   ///< do not send it
};
/// "invalid" | "silent". @throws std::invalid_argument otherwise.
[[nodiscard]] NotAligned parse_not_aligned(std::string_view text);
[[nodiscard]] const char* to_string(NotAligned policy) noexcept;

/// One sentence of a group (config nmea.sentences).
enum class SentenceKind : std::uint8_t { kHdt, kThs, kPhtro, kPgyro, kRot };
/// "hdt" | "ths" | "phtro" | "pgyro" | "rot". @throws std::invalid_argument otherwise.
[[nodiscard]] SentenceKind parse_sentence_kind(std::string_view text);
[[nodiscard]] const char* to_string(SentenceKind kind) noexcept;
/// What is sent today and by default: HDT, PHTRO, PGYRO.
[[nodiscard]] std::vector<SentenceKind> default_sentences();

struct OutputOptions {
  double rate_hz = 1.0;  ///< sentence groups per second of device time
  NotAligned when_not_aligned = NotAligned::kInvalid;
  std::string talker = "HE";  ///< HDT and THS talker id, two upper-case letters
  std::vector<SentenceKind> sentences = default_sentences();  ///< the group, in order
  bool simulator = false;  ///< the source is the simulator: THS mode S instead of A
};

/// THS mode of a fix: A (S from the simulator) when ALIGNED, E (estimated: dead reckoning by
/// the gyros) when NAVIGATING, V otherwise. M (manual) is never sent: there is no manual
/// heading input.
[[nodiscard]] ThsMode ths_mode(bool aligned, bool simulator, bool navigating = false) noexcept;

/// One snapshot of the solution, in degrees.
struct Fix {
  bool aligned = false;         ///< heading valid (state ALIGNED)
  bool attitude_valid = false;  ///< pitch and roll meaningful (levelled)
  double heading_deg = 0.0;
  double pitch_deg = 0.0;
  double roll_deg = 0.0;
  std::string_view state = "WAITING";  ///< estimator::to_string(state): WAITING, ..., FAULT
  std::optional<double> heading_std_deg;
  double progress = 0.0;
  std::uint32_t motion_restarts = 0;
  bool navigating = false;  ///< state NAVIGATING: the heading is carried by the gyros
  /// Rate of turn of the heading [deg/min], positive clockwise seen from above; nullopt when
  /// the attitude is not valid.
  std::optional<double> rate_of_turn_deg_min;
};

/// The sentences of one group, in the order of options.sentences, after the not-aligned policy:
/// HDT and THS carry the heading only when aligned (THS mode A or S, else V); PHTRO carries
/// pitch/roll when attitude_valid; a sentence without its value is sent with empty fields
/// (kInvalid) or left out (kSilent); PGYRO (status), when configured, is always sent.
[[nodiscard]] std::vector<std::string> sentences_for(const Fix& fix, const OutputOptions& options);

/// Paces sentence groups by device time and writes them to a sink. Never blocks, never throws
/// from update()/emit() (a sink that cannot take a sentence drops and counts it).
class Output {
 public:
  /// @throws std::invalid_argument for rate_hz outside (0, 100], a talker not of 2 upper-case
  ///         letters or an empty sentence list.
  Output(OutputOptions options, std::unique_ptr<Sink> sink);

  /// Call on every sample: emits a group when the device time reaches the next slot.
  void update(std::int64_t t_ns, const Fix& fix) noexcept;
  /// Emits one group now.
  void emit(const Fix& fix) noexcept;

  [[nodiscard]] const OutputOptions& options() const noexcept { return options_; }
  [[nodiscard]] const Sink& sink() const noexcept { return *sink_; }

 private:
  OutputOptions options_;
  std::unique_ptr<Sink> sink_;
  std::int64_t period_ns_;
  std::int64_t next_ns_ = 0;
  bool started_ = false;
};

}  // namespace gyrocompass::nmea
