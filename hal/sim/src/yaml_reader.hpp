#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <algorithm>
#include <initializer_list>
#include <string>
#include <utility>

#include "gyrocompass/hal/source_error.hpp"

namespace gyrocompass::hal::sim {

/// Reads one trajectory YAML file, every error naming the file and the key path.
class YamlReader {
 public:
  explicit YamlReader(std::string path) : path_(std::move(path)) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw SourceError("trajectory file '" + path_ + "': " + what);
  }

  /// The document; a null node for an empty file.
  [[nodiscard]] YAML::Node load() const {
    try {
      return YAML::LoadFile(path_);
    } catch (const YAML::BadFile&) {
      fail("cannot be read");
    } catch (const YAML::Exception& e) {
      fail(std::string("not valid YAML: ") + e.what());
    }
  }

  void check_keys(const YAML::Node& node, const std::string& at,
                  std::initializer_list<const char*> allowed) const {
    if (!node.IsMap())
      fail((at.empty() ? std::string("the document") : "'" + at + "'") + " must be a mapping");
    for (const auto& entry : node) {
      const std::string key = entry.first.as<std::string>();
      if (std::none_of(allowed.begin(), allowed.end(), [&](const char* a) { return key == a; })) {
        std::string list;
        for (const char* a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
        fail("unknown key '" + (at.empty() ? key : at + "." + key) + "' (allowed: " + list + ")");
      }
    }
  }

  /// node[key] into out if present; `at` is the key path prefix ("sway.roll." or "").
  void number(const YAML::Node& node, const char* key, const std::string& at, double& out) const {
    const YAML::Node value = node[key];
    if (!value) return;
    try {
      out = value.as<double>();
    } catch (const YAML::Exception&) {
      fail("'" + at + key + "' must be a number");
    }
  }

  /// node[key] = [x, y, z] into out if present.
  void vector3(const YAML::Node& node, const char* key, const std::string& at,
               Eigen::Vector3d& out) const {
    const YAML::Node value = node[key];
    if (!value) return;
    const std::string name = at + key;
    if (!value.IsSequence() || value.size() != 3) fail("'" + name + "' must be [x, y, z]");
    for (std::size_t i = 0; i < 3; ++i) {
      try {
        out[static_cast<int>(i)] = value[i].as<double>();
      } catch (const YAML::Exception&) {
        fail("'" + name + "[" + std::to_string(i) + "]' must be a number");
      }
    }
  }

  /// node[key] as a list (or nothing when absent).
  [[nodiscard]] YAML::Node list(const YAML::Node& node, const char* key,
                                const std::string& at) const {
    const YAML::Node value = node[key];
    if (value && !value.IsSequence()) fail("'" + at + key + "' must be a list");
    return value;
  }

 private:
  std::string path_;
};

}  // namespace gyrocompass::hal::sim
