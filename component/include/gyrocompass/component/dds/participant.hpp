#pragma once

#include <dds/dds.h>

#include <cstdint>

#include "gyrocompass/component/dds/entity.hpp"

namespace gyrocompass::component::dds {

/// A domain participant. The domain's transport and discovery come from CYCLONEDDS_URI (see
/// docs/topics.md); QoS is set in code. Deleting it deletes every entity created under it.
class Participant {
 public:
  /// @param domain_id DDS domain, [0, 232]
  /// @throws Error naming the domain when Cyclone refuses (bad domain, bad CYCLONEDDS_URI, ...).
  explicit Participant(std::uint32_t domain_id);

  [[nodiscard]] dds_entity_t handle() const noexcept { return entity_.get(); }
  [[nodiscard]] std::uint32_t domain_id() const noexcept { return domain_id_; }

 private:
  std::uint32_t domain_id_;
  Entity entity_;
};

}  // namespace gyrocompass::component::dds
