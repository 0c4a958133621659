#pragma once

#include <dds/dds.h>

#include <array>
#include <chrono>
#include <cstddef>
#include <cstdint>

#include "gyrocompass/component/dds/entity.hpp"
#include "gyrocompass/component/dds/error.hpp"
#include "gyrocompass/component/dds/participant.hpp"
#include "gyrocompass/component/dds/qos.hpp"
#include "gyrocompass/component/dds/topic.hpp"

namespace gyrocompass::component::dds {

/// A data reader of T with its own waitset, so that a caller can block with a timeout.
/// Samples are taken on loan and handed to a callback; copy what you keep (strings in T are
/// owned by Cyclone and freed when the loan is returned).
template <typename T>
class Reader {
 public:
  /// Most samples handed over by one take() call.
  static constexpr std::size_t kMaxBatch = 16;

  Reader(const Participant& participant, const Topic<T>& topic, const Qos& qos)
      : reader_(dds_create_reader(participant.handle(), topic.handle(), qos.get(), nullptr),
                "creating reader for topic " + topic.name()),
        condition_(dds_create_readcondition(reader_.get(), DDS_ANY_STATE),
                   "creating read condition for topic " + topic.name()),
        waitset_(dds_create_waitset(participant.handle()),
                 "creating waitset for topic " + topic.name()) {
    check(dds_waitset_attach(waitset_.get(), condition_.get(), 0),
          "attaching read condition for topic " + topic.name());
  }

  /// Blocks until a sample is available or `timeout` passed; true when data is available.
  [[nodiscard]] bool wait(std::chrono::nanoseconds timeout) const {
    const dds_return_t n = dds_waitset_wait(waitset_.get(), nullptr, 0, to_duration(timeout));
    check(n, "waiting for data");
    return n > 0;
  }

  /// Takes up to kMaxBatch samples and calls on_sample(const T&, const dds_sample_info_t&) for
  /// each one carrying data (not for disposal notices). Returns the number handed over.
  /// @throws Error when the take fails.
  template <typename OnSample>
  std::size_t take(OnSample&& on_sample) {
    std::array<void*, kMaxBatch> samples{};
    std::array<dds_sample_info_t, kMaxBatch> infos{};
    const dds_return_t n =
        check(dds_take(reader_.get(), samples.data(), infos.data(), kMaxBatch, kMaxBatch),
              "taking samples");
    std::size_t delivered = 0;
    struct LoanReturn {
      dds_entity_t reader;
      std::array<void*, kMaxBatch>& samples;
      dds_return_t n;
      ~LoanReturn() {
        if (n > 0) dds_return_loan(reader, samples.data(), n);
      }
    } loan{reader_.get(), samples, n};
    for (dds_return_t i = 0; i < n; ++i) {
      const auto index = static_cast<std::size_t>(i);
      if (!infos[index].valid_data) continue;
      on_sample(*static_cast<const T*>(samples[index]), infos[index]);
      ++delivered;
    }
    return delivered;
  }

  /// Writers currently matched (0 on error).
  [[nodiscard]] std::uint32_t matched_writers() const noexcept {
    dds_subscription_matched_status_t status{};
    if (dds_get_subscription_matched_status(reader_.get(), &status) < 0) return 0;
    return status.current_count;
  }

  [[nodiscard]] dds_entity_t handle() const noexcept { return reader_.get(); }

 private:
  Entity reader_;
  Entity condition_;
  Entity waitset_;
};

}  // namespace gyrocompass::component::dds
