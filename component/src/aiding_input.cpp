// The aiding inputs of the InputController (Velocity, Depth): a validated sample's wall-clock
// stamp is mapped to IMU device time (the inverse of the Heading stamp mapping) and the sample
// is handed to the aligner, on the sample loop's thread (InputController::poll).

#include "gyrocompass/component/aiding_input.hpp"

#include <spdlog/spdlog.h>

#include "gyrocompass/component/input_controller.hpp"

namespace gyrocompass::component {

estimator::VelocityMeasurement to_velocity_measurement(const VelocityPing& ping,
                                                       const runtime::StampClock& clock) noexcept {
  estimator::VelocityMeasurement m;
  m.t_ns = clock.device_ns(ping.stamp_ns);
  m.velocity_d_m_s = ping.velocity_dvl_m_s;
  m.sigma_m_s = ping.sigma_m_s;
  m.valid = ping.valid;
  return m;
}

estimator::DepthMeasurement to_depth_measurement(const DepthReading& reading,
                                                 const runtime::StampClock& clock) noexcept {
  estimator::DepthMeasurement m;
  m.t_ns = clock.device_ns(reading.stamp_ns);
  m.depth_m = reading.depth_m;
  m.sigma_m = reading.sigma_m;
  m.valid = reading.valid;
  return m;
}

const char* InputController::aiding_refusal() const noexcept {
  if (control_.aligner().method() != estimator::AlignmentMethod::kFilter) {
    return "needs alignment.method filter (the method in use is triad)";
  }
  if (!stamp_clock_.anchored()) {
    return "no IMU sample yet: the stamp cannot be mapped to device time";
  }
  return "";
}

void InputController::handle_velocity(const InputEvent& event) noexcept {
  if (const char* why = aiding_refusal(); *why != '\0') {
    try {
      reject(InputEvent::refused(InputEvent::Topic::kVelocity, why));
    } catch (...) {
      ++velocities_rejected_;
    }
    return;
  }
  if (velocities_accepted_ == 0) {
    spdlog::info("first Velocity (from {}): the filter is DVL-aided",
                 event.velocity.source.empty() ? "?" : event.velocity.source);
  }
  ++velocities_accepted_;
  // The filter counts a ping flagged invalid (no bottom lock) and does not use it.
  (void)control_.add_velocity(to_velocity_measurement(event.velocity, stamp_clock_));
}

void InputController::handle_depth(const InputEvent& event) noexcept {
  if (const char* why = aiding_refusal(); *why != '\0') {
    try {
      reject(InputEvent::refused(InputEvent::Topic::kDepth, why));
    } catch (...) {
      ++depths_rejected_;
    }
    return;
  }
  if (depths_accepted_ == 0) {
    spdlog::info("first Depth (from {}): the filter is depth-aided",
                 event.depth.source.empty() ? "?" : event.depth.source);
  }
  ++depths_accepted_;
  (void)control_.add_depth(to_depth_measurement(event.depth, stamp_clock_));
}

}  // namespace gyrocompass::component
