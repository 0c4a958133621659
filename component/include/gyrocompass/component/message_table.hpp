#pragma once

// Field selection and the human-readable table of `gyrocompass echo` (--fields, --format
// table), on top of the JSON objects of message_json.hpp: the field names are the top-level keys
// of to_json(), so the two outputs cannot drift apart.

#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "gyrocompass/component/message_json.hpp"

namespace gyrocompass::component {

/// The top-level keys of `object`, in its (alphabetical) order.
[[nodiscard]] std::vector<std::string> field_names(const nlohmann::json& object);

/// The top-level field names of to_json(T{}), in the JSON object's (alphabetical) order.
template <typename T>
[[nodiscard]] std::vector<std::string> topic_fields() {
  const nlohmann::json object = to_json(T{});
  return field_names(object);
}

/// The names of `requested` that are not in `allowed` (empty: all known).
[[nodiscard]] std::vector<std::string> unknown_fields(const std::vector<std::string>& requested,
                                                      const std::vector<std::string>& allowed);

/// `object` reduced to `fields`, in that order (an ordered JSON object; empty fields: all).
[[nodiscard]] nlohmann::ordered_json select_fields(const nlohmann::json& object,
                                                   const std::vector<std::string>& fields);

/// One cell of the table: numbers with 6 significant digits, stamps as sec.nanosec, arrays as
/// "[a, b, c]", strings verbatim.
[[nodiscard]] std::string cell_text(const nlohmann::json& value);

/// Aligned columns for people: each column as wide as its header, at least `min_width`, and
/// for text columns as their usual values (sensor_id 20, state 15, ...); a longer value widens
/// only its own line.
class TableFormat {
 public:
  explicit TableFormat(std::vector<std::string> columns, std::size_t min_width = 10);
  [[nodiscard]] std::string header() const;
  /// One line of the cells of `object` in the column order (a missing field is "-").
  [[nodiscard]] std::string row(const nlohmann::json& object) const;

 private:
  std::vector<std::string> columns_;
  std::vector<std::size_t> widths_;
};

}  // namespace gyrocompass::component
