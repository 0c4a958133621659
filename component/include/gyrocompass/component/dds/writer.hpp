#pragma once

#include <dds/dds.h>

#include <chrono>
#include <cstdint>

#include "gyrocompass/component/dds/entity.hpp"
#include "gyrocompass/component/dds/participant.hpp"
#include "gyrocompass/component/dds/qos.hpp"
#include "gyrocompass/component/dds/topic.hpp"

namespace gyrocompass::component::dds {

/// A data writer of T. Construction throws Error; writing never throws: it returns the
/// dds_return_t so that the caller can count failures (the sample loop must not throw).
template <typename T>
class Writer {
 public:
  /// @param listener status callbacks (copied by Cyclone; their argument must outlive the
  ///                 writer), nullptr for none
  Writer(const Participant& participant, const Topic<T>& topic, const Qos& qos,
         const dds_listener_t* listener = nullptr)
      : entity_(dds_create_writer(participant.handle(), topic.handle(), qos.get(), listener),
                "creating writer for topic " + topic.name()) {}

  /// Writes with the current host time as source timestamp. Returns DDS_RETCODE_OK or an error.
  [[nodiscard]] dds_return_t write(const T& sample) noexcept {
    return dds_write(entity_.get(), &sample);
  }
  /// Writes with an explicit source timestamp [ns since the POSIX epoch].
  [[nodiscard]] dds_return_t write(const T& sample, dds_time_t source_timestamp_ns) noexcept {
    return dds_write_ts(entity_.get(), &sample, source_timestamp_ns);
  }
  /// Blocks until every matched reliable reader acknowledged everything written, at most
  /// `timeout`. DDS_RETCODE_OK (also with no reader), DDS_RETCODE_TIMEOUT, or an error.
  [[nodiscard]] dds_return_t wait_for_acks(std::chrono::nanoseconds timeout) noexcept {
    return dds_wait_for_acks(entity_.get(), to_duration(timeout));
  }
  /// Readers currently matched (0 on error).
  [[nodiscard]] std::uint32_t matched_readers() const noexcept {
    dds_publication_matched_status_t status{};
    if (dds_get_publication_matched_status(entity_.get(), &status) < 0) return 0;
    return status.current_count;
  }

  [[nodiscard]] dds_entity_t handle() const noexcept { return entity_.get(); }

 private:
  Entity entity_;
};

}  // namespace gyrocompass::component::dds
