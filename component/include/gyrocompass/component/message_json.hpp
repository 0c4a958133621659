#pragma once

#include <gyrocompass.h>

#include <nlohmann/json.hpp>

namespace gyrocompass::component {

// One JSON object per topic sample, field names as in the IDL, enums as their enumerator names,
// stamp as {"sec", "nanosec"}. What `gyrocompass echo` prints, one object per line.

[[nodiscard]] nlohmann::json to_json(const gyrocompass_Heading& msg);
[[nodiscard]] nlohmann::json to_json(const gyrocompass_Attitude& msg);
[[nodiscard]] nlohmann::json to_json(const gyrocompass_ImuSample& msg);
[[nodiscard]] nlohmann::json to_json(const gyrocompass_Calibration& msg);
[[nodiscard]] nlohmann::json to_json(const gyrocompass_Health& msg);
[[nodiscard]] nlohmann::json to_json(const gyrocompass_Navigation& msg);
[[nodiscard]] nlohmann::json to_json(const gyrocompass_Velocity& msg);
[[nodiscard]] nlohmann::json to_json(const gyrocompass_Depth& msg);

}  // namespace gyrocompass::component
