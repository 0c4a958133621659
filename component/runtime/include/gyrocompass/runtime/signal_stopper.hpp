#pragma once

#include <csignal>

namespace gyrocompass::runtime {

/// While alive, SIGINT and SIGTERM call `target.stop()`, which must be async-signal-safe (an
/// atomic store, as Component::stop() is). The first signal also restores the default action,
/// so a second Ctrl-C terminates a process that does not stop. One instance at a time; the
/// previous handlers are restored on destruction.
class SignalStopper {
 public:
  using StopFunction = void (*)(void* target) noexcept;

  template <typename T>
  explicit SignalStopper(T& target)
      : SignalStopper(static_cast<void*>(&target),
                      [](void* t) noexcept { static_cast<T*>(t)->stop(); }) {}
  SignalStopper(void* target, StopFunction stop);
  ~SignalStopper();

  SignalStopper(const SignalStopper&) = delete;
  SignalStopper& operator=(const SignalStopper&) = delete;

  /// The last signal received (SIGINT, SIGTERM), 0 if none.
  [[nodiscard]] static int last_signal() noexcept;

 private:
  struct sigaction previous_int_ {};
  struct sigaction previous_term_ {};
};

}  // namespace gyrocompass::runtime
