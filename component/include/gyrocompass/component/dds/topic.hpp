#pragma once

#include <dds/dds.h>

#include <string>

#include "gyrocompass/component/dds/entity.hpp"
#include "gyrocompass/component/dds/participant.hpp"
#include "gyrocompass/component/dds/type_support.hpp"

namespace gyrocompass::component::dds {

/// A topic of the generated type T (descriptor from TypeSupport<T>).
template <typename T>
class Topic {
 public:
  /// @throws Error naming the topic (invalid name, a same-named topic of another type, ...).
  Topic(const Participant& participant, std::string name)
      : name_(std::move(name)),
        entity_(dds_create_topic(participant.handle(), &TypeSupport<T>::descriptor(), name_.c_str(),
                                 nullptr, nullptr),
                "creating topic " + name_) {}

  [[nodiscard]] dds_entity_t handle() const noexcept { return entity_.get(); }
  [[nodiscard]] const std::string& name() const noexcept { return name_; }

 private:
  std::string name_;
  Entity entity_;
};

}  // namespace gyrocompass::component::dds
