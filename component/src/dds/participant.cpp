#include "gyrocompass/component/dds/participant.hpp"

#include <string>

namespace gyrocompass::component::dds {

Participant::Participant(std::uint32_t domain_id)
    : domain_id_(domain_id),
      entity_(dds_create_participant(static_cast<dds_domainid_t>(domain_id), nullptr, nullptr),
              "creating participant on DDS domain " + std::to_string(domain_id)) {}

}  // namespace gyrocompass::component::dds
