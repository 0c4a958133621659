#pragma once

#include <dds/dds.h>

#include <string_view>

namespace gyrocompass::component::dds {

/// Owning handle of one DDS entity (participant, topic, writer, reader, waitset, condition):
/// move-only, dds_delete() in the destructor. Deleting an entity deletes its children, so an
/// Entity whose parent went first is already gone; its dds_delete() then fails harmlessly.
class Entity {
 public:
  Entity() noexcept = default;
  /// Takes ownership of the result of a dds_create_*() call.
  /// @throws Error when `handle` is negative (a dds_return_t), naming `doing`.
  Entity(dds_entity_t handle, std::string_view doing);
  ~Entity();

  Entity(const Entity&) = delete;
  Entity& operator=(const Entity&) = delete;
  Entity(Entity&& other) noexcept;
  Entity& operator=(Entity&& other) noexcept;

  [[nodiscard]] dds_entity_t get() const noexcept { return handle_; }
  [[nodiscard]] explicit operator bool() const noexcept { return handle_ > 0; }
  /// Deletes the entity now (no-op when empty).
  void reset() noexcept;

 private:
  dds_entity_t handle_ = 0;
};

}  // namespace gyrocompass::component::dds
