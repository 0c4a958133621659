#include "gyrocompass/hal/live_source_options.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "gyrocompass/hal/option_values.hpp"
#include "gyrocompass/hal/source_error.hpp"
#include "text_util.hpp"

namespace gyrocompass::hal {
namespace {

constexpr NumberRange kOverTemperatureRange{-40.0, 150.0, false, false, "degC"};
constexpr NumberRange kStallRange{0.0, 600000.0, false, false, "ms"};
constexpr NumberRange kBackoffMinRange{1.0, 60000.0, false, false, "ms"};
constexpr std::chrono::milliseconds kMinStall{200};
constexpr std::chrono::milliseconds kMinReopen{2000};
constexpr double kStallPeriods = 10.0;
constexpr int kReopenStalls = 10;

const std::string* find(const SourceUri& uri, const char* key) {
  const auto it = uri.options.find(key);
  return it == uri.options.end() ? nullptr : &it->second;
}

std::chrono::milliseconds parse_ms(std::string_view key, std::string_view value,
                                   const NumberRange& range) {
  const double ms = parse_number_option(key, value, range);
  if (ms != std::floor(ms)) {
    throw SourceError("invalid value '" + std::string(value) + "' for option '" + std::string(key) +
                      "': expected a whole number of milliseconds in " + to_string(range));
  }
  return std::chrono::milliseconds(static_cast<std::int64_t>(ms));
}

}  // namespace

LiveSourceOptions parse_live_source_options(const SourceUri& uri, double rate_hz) {
  LiveSourceOptions out;
  if (const auto* clock = find(uri, "clock")) {
    if (detail::iequals(*clock, "measured")) {
      out.stream.measure_rate = true;
    } else if (detail::iequals(*clock, "nominal")) {
      out.stream.measure_rate = false;
    } else {
      throw SourceError("invalid value '" + *clock +
                        "' for option 'clock': expected measured (rate from arrival times) or "
                        "nominal (the declared rate)");
    }
  }
  if (const auto* limit = find(uri, "overtemp")) {
    out.stream.over_temperature_limit_c =
        parse_number_option("overtemp", *limit, kOverTemperatureRange);
  }

  const auto periods = std::chrono::milliseconds(
      static_cast<std::int64_t>(std::ceil(kStallPeriods * 1000.0 / rate_hz)));
  out.reconnect.stall = std::max(kMinStall, periods);
  if (const auto* stall = find(uri, "stall_ms"))
    out.reconnect.stall = parse_ms("stall_ms", *stall, kStallRange);
  out.reconnect.stall_reopen = std::max(kMinReopen, out.reconnect.stall * kReopenStalls);
  if (const auto* reopen = find(uri, "reopen_ms")) {
    out.reconnect.stall_reopen = parse_ms("reopen_ms", *reopen, kStallRange);
  }
  if (const auto* low = find(uri, "backoff_min_ms")) {
    out.reconnect.backoff_min = parse_ms("backoff_min_ms", *low, kBackoffMinRange);
  }
  if (const auto* high = find(uri, "backoff_max_ms")) {
    const NumberRange range{static_cast<double>(out.reconnect.backoff_min.count()), 600000.0, false,
                            false, "ms (>= backoff_min_ms)"};
    out.reconnect.backoff_max = parse_ms("backoff_max_ms", *high, range);
  } else {
    out.reconnect.backoff_max = std::max(out.reconnect.backoff_max, out.reconnect.backoff_min);
  }
  return out;
}

}  // namespace gyrocompass::hal
