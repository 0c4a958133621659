#pragma once

#include <dds/dds.h>

namespace gyrocompass::component::dds {

/// Binds an idlc-generated C type to its topic descriptor. Specialise for every topic type:
///   template <> struct TypeSupport<gyrocompass_Heading> {
///     static const dds_topic_descriptor_t& descriptor() noexcept { return
///     gyrocompass_Heading_desc; }
///   };
/// Topic<T>, Writer<T> and Reader<T> only compile for specialised types.
template <typename T>
struct TypeSupport;

}  // namespace gyrocompass::component::dds
