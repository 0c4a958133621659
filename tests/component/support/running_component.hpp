#pragma once

// What the in-process DDS tests of the running component share (aiding_dds_test.cpp,
// inputs_dds_test.cpp): the component on a thread of its own, the static simulated IMU it runs
// on, and a test peer's writer QoS and waits (on matched readers, on a sample that satisfies a
// condition). Header-only: the tests that include it link gyrocompass::component and hal_sim.

#include <dds/dds.h>

#include <atomic>
#include <chrono>
#include <functional>
#include <initializer_list>
#include <memory>
#include <thread>

#include "gyrocompass/component/component.hpp"
#include "gyrocompass/component/dds/qos.hpp"
#include "gyrocompass/component/dds/reader.hpp"
#include "gyrocompass/config/config.hpp"
#include "gyrocompass/hal/sim/sim_config.hpp"
#include "gyrocompass/hal/sim/sim_source.hpp"
#include "gyrocompass/runtime/console_status.hpp"

namespace gyrocompass::test {

/// The component on its own thread, stopped and joined at the end of the scope.
class RunningComponent {
 public:
  /// `before_run` (if set) is called on the component before its thread starts.
  RunningComponent(const config::Config& config, const hal::sim::SimConfig& sim,
                   const std::function<void(component::Component&)>& before_run = {})
      : component_(config, hal::sim::make_sim_source(sim),
                   std::make_unique<runtime::ConsoleStatus>(false)) {
    if (before_run) before_run(component_);
    thread_ = std::thread([this] {
      summary_ = component_.run();
      done_ = true;
    });
  }
  ~RunningComponent() { join(); }
  RunningComponent(const RunningComponent&) = delete;
  RunningComponent& operator=(const RunningComponent&) = delete;
  void join() {
    component_.stop();
    if (thread_.joinable()) thread_.join();
  }
  /// Waits for the end of the source (at most `timeout`), then joins.
  bool wait_end(std::chrono::seconds timeout) {
    const auto until = std::chrono::steady_clock::now() + timeout;
    while (!done_ && std::chrono::steady_clock::now() < until) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    const bool ended = done_;
    join();
    return ended;
  }
  [[nodiscard]] const component::RunSummary& summary() const { return summary_; }

 private:
  component::Component component_;
  std::thread thread_;
  std::atomic<bool> done_{false};
  component::RunSummary summary_;
};

/// A static IMU at heading 30 deg, 49 deg N, played at `speed` x real time (at 1, the stamps of
/// a sender on the wall clock land on its device time line).
inline hal::sim::SimConfig static_sim(double duration_s, double speed = 1.0) {
  hal::sim::SimConfig sim;
  sim.heading_deg = 30.0;
  sim.lat_deg = 49.0;
  sim.duration_s = duration_s;
  sim.speed = hal::PlaybackSpeed{true, speed};
  return sim;
}

/// A test peer's input writer QoS: RELIABLE (100 ms blocking), KEEP_LAST `depth`, VOLATILE.
inline component::dds::Qos peer_writer_qos(int depth) {
  component::dds::Qos qos;
  qos.reliable(std::chrono::milliseconds(100)).keep_last(depth).volatile_durability();
  return qos;
}

/// Polls (every 10 ms, up to `timeout`) until every one of `writers` matched a reader.
inline bool publications_matched(std::initializer_list<dds_entity_t> writers,
                                 std::chrono::milliseconds timeout) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < until) {
    bool all = true;
    for (const dds_entity_t writer : writers) {
      dds_publication_matched_status_t status{};
      dds_get_publication_matched_status(writer, &status);
      all = all && status.current_count > 0;
    }
    if (all) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

/// Takes samples of `reader` (waiting up to 100 ms at a time, up to `timeout`) until `done`
/// returns true for one; the samples after it in the same take are passed over.
template <typename T, typename Done>
bool take_until(component::dds::Reader<T>& reader, std::chrono::milliseconds timeout, Done&& done) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  bool ok = false;
  while (!ok && std::chrono::steady_clock::now() < until) {
    if (!reader.wait(std::chrono::milliseconds(100))) continue;
    reader.take([&](const T& sample, const dds_sample_info_t& info) {
      if (!ok) ok = done(sample, info);
    });
  }
  return ok;
}

}  // namespace gyrocompass::test
