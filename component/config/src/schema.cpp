// schema(), schema_markdown() and the YAML writer: all generated from the table in
// schema_table.cpp.

#include "gyrocompass/config/schema.hpp"

#include <stdexcept>
#include <string_view>
#include <vector>

#include "gyrocompass/config/config.hpp"
#include "schema_table.hpp"

namespace gyrocompass::config {
namespace {

using detail::Entry;

std::vector<std::string_view> split_key(std::string_view key) {
  std::vector<std::string_view> parts;
  std::size_t start = 0;
  for (;;) {
    const auto dot = key.find('.', start);
    parts.push_back(key.substr(start, dot - start));
    if (dot == std::string_view::npos) return parts;
    start = dot + 1;
  }
}

std::string comment(const Entry& e) {
  return std::string(e.description) + "; " + detail::range_text(e, true);
}

std::string markdown_cell(std::string_view text) {
  std::string out;
  for (const char c : text) {
    if (c == '|') out += '\\';
    out += c;
  }
  return out;
}

std::string write_yaml(const Config& config, std::string_view header) {
  std::string out(header);
  std::vector<std::string_view> open;  // sections currently open, outermost first
  bool first = true;
  for (const Entry& e : detail::entries()) {
    const bool was_nested = !open.empty();
    const std::vector<std::string_view> parts = split_key(e.key);
    const std::vector<std::string_view> sections(parts.begin(), parts.end() - 1);
    std::size_t common = 0;
    while (common < open.size() && common < sections.size() && open[common] == sections[common]) {
      ++common;
    }
    open.resize(common);
    for (std::size_t depth = common; depth < sections.size(); ++depth) {
      const std::string indent(2 * depth, ' ');
      std::string path;
      for (std::size_t i = 0; i <= depth; ++i) path += (i == 0 ? "" : ".") + std::string(parts[i]);
      if (depth == 0) out += "\n";
      if (const auto* s = detail::find_section(path)) {
        out += indent + "# " + std::string(s->description) + "\n";
      }
      out += indent + std::string(parts[depth]) + ":\n";
      open.push_back(parts[depth]);
    }
    if (sections.empty() && (first || was_nested)) out += "\n";
    first = false;
    const std::string indent(2 * sections.size(), ' ');
    out += indent + "# " + comment(e) + "\n";
    out += indent + std::string(parts.back()) + ": " + detail::value_yaml(e, config) + "\n";
  }
  return out;
}

}  // namespace

std::vector<KeyInfo> schema() {
  std::vector<KeyInfo> keys;
  const Config defaults;
  for (const Entry& e : detail::entries()) {
    keys.push_back(KeyInfo{.key = std::string(e.key),
                           .type = detail::type_name(e),
                           .default_value = detail::value_yaml(e, defaults),
                           .range = detail::range_text(e, false),
                           .unit = std::string(e.unit),
                           .description = std::string(e.description)});
  }
  return keys;
}

Bounds key_bounds(std::string_view key) {
  const Entry* e = detail::find_entry(key);
  if (e == nullptr || (e->kind != detail::Kind::kNumber && e->kind != detail::Kind::kInteger &&
                       e->kind != detail::Kind::kVector3)) {
    throw std::invalid_argument("config::key_bounds: '" + std::string(key) +
                                "' is not a number or vector key of the schema");
  }
  return e->bounds;
}

std::string schema_markdown() {
  std::string out =
      "| key | type | default | range | unit | meaning |\n"
      "|---|---|---|---|---|---|\n";
  for (const KeyInfo& k : schema()) {
    out += "| `" + k.key + "` | " + k.type + " | `" + markdown_cell(k.default_value) + "` | `" +
           markdown_cell(k.range) + "` | " + markdown_cell(k.unit) + " | " +
           markdown_cell(k.description) + " |\n";
  }
  return out;
}

std::string to_yaml(const Config& config) {
  return write_yaml(config,
                    "# gyrocompass configuration. Every key is optional: a key left out keeps its\n"
                    "# default. Units are part of the key names; each value is checked at load\n"
                    "# against the range given (docs/configuration.md).\n");
}

std::string default_config_yaml() {
  return write_yaml(
      Config{},
      "# gyrocompass configuration: the defaults (config::default_config_yaml()).\n"
      "# Every key is optional: a key left out keeps the default shown here. Units are\n"
      "# part of the key names; each value is checked at load against the range given\n"
      "# (docs/configuration.md).\n");
}

}  // namespace gyrocompass::config
