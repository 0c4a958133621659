#include "gyrocompass/runtime/signal_stopper.hpp"

#include <atomic>
#include <cassert>

namespace gyrocompass::runtime {

namespace {

std::atomic<void*> g_target{nullptr};
std::atomic<SignalStopper::StopFunction> g_stop{nullptr};
std::atomic<int> g_last_signal{0};
static_assert(std::atomic<void*>::is_always_lock_free);
static_assert(std::atomic<int>::is_always_lock_free);

extern "C" void on_stop_signal(int signal_number) {
  g_last_signal.store(signal_number);
  std::signal(signal_number, SIG_DFL);  // a second signal terminates
  const SignalStopper::StopFunction stop = g_stop.load();
  void* target = g_target.load();
  if (stop != nullptr && target != nullptr) stop(target);
}

}  // namespace

SignalStopper::SignalStopper(void* target, StopFunction stop) {
  assert(g_target.load() == nullptr && "one SignalStopper at a time");
  g_last_signal.store(0);
  g_target.store(target);
  g_stop.store(stop);
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = 0;  // no SA_RESTART: a blocking read returns EINTR and the loop sees stop
  sigaction(SIGINT, &action, &previous_int_);
  sigaction(SIGTERM, &action, &previous_term_);
}

SignalStopper::~SignalStopper() {
  sigaction(SIGINT, &previous_int_, nullptr);
  sigaction(SIGTERM, &previous_term_, nullptr);
  g_stop.store(nullptr);
  g_target.store(nullptr);
}

int SignalStopper::last_signal() noexcept { return g_last_signal.load(); }

}  // namespace gyrocompass::runtime
