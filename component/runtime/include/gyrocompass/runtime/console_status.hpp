#pragma once

#include <chrono>
#include <cstdint>
#include <string>

#include "gyrocompass/estimator/alignment/static_aligner.hpp"

namespace gyrocompass::runtime {

/// One line of alignment status: state, progress %, heading +/- sigma, pitch, roll, averaging
/// time, e.g. "ALIGNED 100% heading 123.41 +/- 0.76 deg  pitch 5.00 deg  roll -3.00 deg  avg 30.0
/// s".
[[nodiscard]] std::string status_text(const estimator::AlignmentSolution& solution);

/// What the operator sees on stderr while `gyrocompass run` works.
/// - interactive (stderr is a terminal): a live line redrawn in place with '\r' (at most
///   10 times per wall-clock second);
/// - otherwise (a log file, systemd): state changes, and a status line every 5 s of device
///   time, through spdlog.
/// Either way finish() writes one final summary line.
class ConsoleStatus {
 public:
  explicit ConsoleStatus(bool interactive);
  ConsoleStatus(const ConsoleStatus&) = delete;
  ConsoleStatus& operator=(const ConsoleStatus&) = delete;

  /// Called whenever a new solution was published; `t_ns` is the device time.
  void update(const estimator::AlignmentSolution& solution, std::int64_t t_ns);
  /// Ends the live line and logs `summary`.
  void finish(const std::string& summary);

  [[nodiscard]] bool interactive() const noexcept { return interactive_; }

 private:
  void clear_live_line();

  bool interactive_;
  bool line_open_ = false;
  bool have_state_ = false;
  estimator::AlignmentState last_state_ = estimator::AlignmentState::kWaiting;
  std::int64_t last_status_t_ns_ = 0;
  std::chrono::steady_clock::time_point last_draw_{};
};

}  // namespace gyrocompass::runtime
