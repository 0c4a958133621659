#pragma once

#include <gyrocompass.h>

#include <cstdint>

namespace gyrocompass::component {

/// Nanoseconds since the POSIX epoch as an IDL Time {sec, nanosec}; nanosec in [0, 1e9).
/// Negative inputs floor (-1 ns -> sec -1, nanosec 999999999).
[[nodiscard]] gyrocompass_Time to_idl_time(std::int64_t ns_since_epoch) noexcept;

/// The inverse of to_idl_time [ns since the POSIX epoch].
[[nodiscard]] std::int64_t from_idl_time(const gyrocompass_Time& time) noexcept;

}  // namespace gyrocompass::component
