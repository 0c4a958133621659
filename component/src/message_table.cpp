#include "gyrocompass/component/message_table.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <utility>

#include "gyrocompass/common/text.hpp"

namespace gyrocompass::component {

std::vector<std::string> field_names(const nlohmann::json& object) {
  std::vector<std::string> names;
  for (auto it = object.begin(); it != object.end(); ++it) names.push_back(it.key());
  return names;
}

std::vector<std::string> unknown_fields(const std::vector<std::string>& requested,
                                        const std::vector<std::string>& allowed) {
  std::vector<std::string> unknown;
  for (const std::string& name : requested) {
    if (std::find(allowed.begin(), allowed.end(), name) == allowed.end()) unknown.push_back(name);
  }
  return unknown;
}

nlohmann::ordered_json select_fields(const nlohmann::json& object,
                                     const std::vector<std::string>& fields) {
  nlohmann::ordered_json out = nlohmann::ordered_json::object();
  if (fields.empty()) {
    for (auto it = object.begin(); it != object.end(); ++it) out[it.key()] = *it;
    return out;
  }
  for (const std::string& name : fields) {
    if (const auto it = object.find(name); it != object.end()) out[name] = *it;
  }
  return out;
}

std::string cell_text(const nlohmann::json& value) {
  if (value.is_string()) return value.get<std::string>();
  if (value.is_number_float()) return common::format("%.6g", value.get<double>());
  if (value.is_number_unsigned()) {
    return common::format("%llu", static_cast<unsigned long long>(value.get<std::uint64_t>()));
  }
  if (value.is_number_integer()) {
    return common::format("%lld", static_cast<long long>(value.get<std::int64_t>()));
  }
  if (value.is_boolean()) return value.get<bool>() ? "true" : "false";
  if (value.is_object() && value.contains("sec") && value.contains("nanosec")) {
    return common::format("%lld.%09llu", static_cast<long long>(value["sec"].get<std::int64_t>()),
                          static_cast<unsigned long long>(value["nanosec"].get<std::uint64_t>()));
  }
  if (value.is_array()) {
    std::string out = "[";
    for (const auto& element : value) {
      if (out.size() > 1) out += ", ";
      out += cell_text(element);
    }
    return out + "]";
  }
  return value.dump();
}

namespace {

// Columns whose values are longer than a number: wide enough for the usual values (a sensor_id
// of 20 characters, the longest enumerator names).
std::size_t usual_width(const std::string& column) {
  if (column == "sensor_id") return 20;
  if (column == "state") return 15;           // MOTION_DETECTED
  if (column == "source_state") return 14;    // SOURCE_STALLED
  if (column == "device_state") return 21;    // DEVICE_NOT_APPLICABLE
  if (column == "campaign_state") return 19;  // CAMPAIGN_COLLECTING
  return 0;
}

std::string padded(const std::string& text, std::size_t width, bool last) {
  if (last || text.size() >= width) return text;
  return text + std::string(width - text.size(), ' ');
}
}  // namespace

TableFormat::TableFormat(std::vector<std::string> columns, std::size_t min_width)
    : columns_(std::move(columns)) {
  for (const std::string& c : columns_) {
    widths_.push_back(std::max({c.size(), min_width, usual_width(c)}));
  }
}

std::string TableFormat::header() const {
  std::string line;
  for (std::size_t i = 0; i < columns_.size(); ++i) {
    if (i > 0) line += "  ";
    line += padded(columns_[i], widths_[i], i + 1 == columns_.size());
  }
  return line;
}

std::string TableFormat::row(const nlohmann::json& object) const {
  std::string line;
  for (std::size_t i = 0; i < columns_.size(); ++i) {
    if (i > 0) line += "  ";
    const auto it = object.find(columns_[i]);
    line += padded(it == object.end() ? "-" : cell_text(*it), widths_[i], i + 1 == columns_.size());
  }
  return line;
}

}  // namespace gyrocompass::component
