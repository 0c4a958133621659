#include "gyrocompass/component/dds/entity.hpp"

#include <utility>

#include "gyrocompass/component/dds/error.hpp"

namespace gyrocompass::component::dds {

Entity::Entity(dds_entity_t handle, std::string_view doing) : handle_(check(handle, doing)) {}

Entity::~Entity() { reset(); }

Entity::Entity(Entity&& other) noexcept : handle_(std::exchange(other.handle_, 0)) {}

Entity& Entity::operator=(Entity&& other) noexcept {
  if (this != &other) {
    reset();
    handle_ = std::exchange(other.handle_, 0);
  }
  return *this;
}

void Entity::reset() noexcept {
  if (handle_ > 0) {
    // Fails with DDS_RETCODE_BAD_PARAMETER when a parent already deleted it: nothing to do.
    static_cast<void>(dds_delete(handle_));
  }
  handle_ = 0;
}

}  // namespace gyrocompass::component::dds
