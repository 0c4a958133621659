#pragma once

#include <gyrocompass.h>

#include <cstdint>
#include <string>

#include "gyrocompass/component/input_health.hpp"
#include "gyrocompass/component/writer_status.hpp"
#include "gyrocompass/estimator/alignment/static_aligner.hpp"
#include "gyrocompass/hal/source_health.hpp"

namespace gyrocompass::component {

/// What a Health report is made of. The strings are referenced, not copied, by make_health().
struct HealthInputs {
  const std::string& sensor_id;
  gyrocompass_Time stamp{};               ///< host wall clock of the report
  const std::string& source_description;  ///< ImuSource::describe()
  const hal::SourceHealth& source;        ///< decoder counters
  const estimator::AlignmentSolution& solution;
  gyrocompass_SourceState source_state = gyrocompass_SOURCE_OK;
  std::uint64_t samples_total = 0;    ///< samples read from the source since start
  double measured_rate_hz = 0.0;      ///< samples per host second over the last period [Hz]
  double nominal_rate_hz = 0.0;       ///< [Hz]
  double temperature_c = 0.0;         ///< latest sample [degC]
  std::uint64_t published_count = 0;  ///< DDS writes that succeeded, all topics
  std::uint64_t publish_errors = 0;   ///< DDS writes that failed, all topics
  const std::string& last_error;      ///< most recent source or publish error
  const std::string& bit_summary;     ///< source.bit.summary() (made by the caller: it allocates)
  PublisherStatus dds_status{};       ///< writer listener counts (Publisher::status())
  InputHealth inputs{};  ///< Command/Position counters, the campaign (input_health.hpp)
};

/// The IDL value of a HAL device link state.
[[nodiscard]] gyrocompass_DeviceState to_idl_device_state(hal::DeviceState state) noexcept;

/// Builds a Health sample; it points into the strings of `inputs` (keep them alive).
[[nodiscard]] gyrocompass_Health make_health(const HealthInputs& inputs) noexcept;

}  // namespace gyrocompass::component
