#pragma once

#include <atomic>
#include <chrono>
#include <functional>
#include <thread>
#include <utility>

namespace gyrocompass::test {

/// Calls `step` on a thread of its own, then sleeps `period`, over and over until stop() or the
/// end of the scope (also on a failed ASSERT's early return): a test's pinger of inputs.
class RepeatingThread {
 public:
  RepeatingThread(std::chrono::milliseconds period, std::function<void()> step)
      : thread_([this, period, step = std::move(step)] {
          while (!stop_.load()) {
            step();
            std::this_thread::sleep_for(period);
          }
        }) {}
  ~RepeatingThread() { stop(); }
  RepeatingThread(const RepeatingThread&) = delete;
  RepeatingThread& operator=(const RepeatingThread&) = delete;

  /// Ends the loop (after the step and sleep under way) and joins the thread.
  void stop() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
  }

 private:
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace gyrocompass::test
