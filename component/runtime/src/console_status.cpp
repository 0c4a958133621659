#include "gyrocompass/runtime/console_status.hpp"

#include <spdlog/fmt/fmt.h>
#include <spdlog/spdlog.h>

#include <cmath>
#include <cstdio>

#include "gyrocompass/common/units.hpp"

namespace gyrocompass::runtime {

namespace {

using common::kDegPerRad;
constexpr std::int64_t kStatusPeriodNs = 5'000'000'000;  // device time
constexpr std::chrono::milliseconds kRedrawPeriod{100};  // wall clock

const char* name(estimator::AlignmentState state) noexcept { return estimator::to_string(state); }

}  // namespace

std::string status_text(const estimator::AlignmentSolution& s) {
  const int percent = static_cast<int>(std::floor(s.progress * 100.0 + 1e-9));
  std::string text = fmt::format("{} {:3d}%", name(s.state), percent);
  if (s.attitude_valid) {
    double heading_deg = s.attitude.heading_rad * kDegPerRad;
    if (heading_deg >= 360.0) heading_deg -= 360.0;
    text += fmt::format("  heading {:7.2f} +/- {:.2f} deg  pitch {:6.2f} deg  roll {:7.2f} deg",
                        heading_deg, s.uncertainty.heading_std_rad * kDegPerRad,
                        s.attitude.pitch_rad * kDegPerRad, s.attitude.roll_rad * kDegPerRad);
  } else {
    text += "  heading   ---";
  }
  text += fmt::format("  avg {:.1f} s", s.averaging_s);
  if (!s.fault_reason.empty()) text += "  (" + s.fault_reason + ")";
  return text;
}

ConsoleStatus::ConsoleStatus(bool interactive) : interactive_(interactive) {}

void ConsoleStatus::clear_live_line() {
  if (line_open_) {
    std::fputs("\r\x1b[K", stderr);
    line_open_ = false;
  }
}

void ConsoleStatus::update(const estimator::AlignmentSolution& solution, std::int64_t t_ns) {
  const bool state_changed = !have_state_ || solution.state != last_state_;
  if (state_changed) {
    clear_live_line();
    if (have_state_) {
      spdlog::info("state {} -> {} at t = {:.1f} s{}{}", name(last_state_), name(solution.state),
                   static_cast<double>(t_ns) * 1e-9, solution.fault_reason.empty() ? "" : ": ",
                   solution.fault_reason);
    } else {
      spdlog::info("state {}", name(solution.state));
    }
    have_state_ = true;
    last_state_ = solution.state;
  }
  if (interactive_) {
    const auto now = std::chrono::steady_clock::now();
    if (!state_changed && now - last_draw_ < kRedrawPeriod) return;
    last_draw_ = now;
    std::fprintf(stderr, "\r%s\x1b[K", status_text(solution).c_str());
    std::fflush(stderr);
    line_open_ = true;
  } else if (t_ns - last_status_t_ns_ >= kStatusPeriodNs) {
    last_status_t_ns_ = t_ns;
    spdlog::info("{}", status_text(solution));
  }
}

void ConsoleStatus::finish(const std::string& summary) {
  if (line_open_) {
    std::fputs("\n", stderr);
    line_open_ = false;
  }
  spdlog::info("{}", summary);
}

}  // namespace gyrocompass::runtime
