#pragma once

#include "gyrocompass/common/units.hpp"

namespace gyrocompass::hal {

/// Standard gravity g0 [m/s^2], the unit "g" of the KVH 1750 (common/units.hpp has the
/// definition and what it is not).
using common::kStandardGravity_m_s2;

}  // namespace gyrocompass::hal
