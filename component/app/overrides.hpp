#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>
#include <vector>

#include "gyrocompass/config/config.hpp"

namespace gyrocompass::app {

/// The configuration flags shared by `run` and `align`: a config file, then flags on top.
/// Precedence: embedded defaults < --config FILE < --set KEY=VALUE < flags; validate() runs once
/// after all overrides, so an error names the key as spelled in YAML.
class ConfigOverrides {
 public:
  /// Which flags a subcommand offers.
  struct Flags {
    bool source_required = false;
    bool domain = false;     ///< --domain
    bool sensor_id = false;  ///< --sensor-id
  };

  void add_to(CLI::App& command, Flags flags);

  /// Loads --config (if given), applies the flags given, validates.
  /// @throws config::ConfigError for a bad file, key or value.
  [[nodiscard]] config::Config build() const;

 private:
  CLI::Option* config_file_opt_ = nullptr;
  CLI::Option* source_opt_ = nullptr;
  CLI::Option* latitude_opt_ = nullptr;
  CLI::Option* height_opt_ = nullptr;
  CLI::Option* window_opt_ = nullptr;
  CLI::Option* domain_opt_ = nullptr;
  CLI::Option* sensor_id_opt_ = nullptr;
  CLI::Option* calibration_opt_ = nullptr;
  CLI::Option* method_opt_ = nullptr;
  std::vector<std::string> assignments_;  // --set KEY=VALUE
  std::string config_file_;
  std::string source_;
  double latitude_deg_ = 0.0;
  double height_m_ = 0.0;
  double window_s_ = 0.0;
  std::uint32_t domain_id_ = 0;
  std::string sensor_id_;
  std::string calibration_file_;
  std::string method_;  // --method, lower-case after the check
};

}  // namespace gyrocompass::app
