// Fuzzes the YAML configuration loader (config::parse_config, the text behind load_config):
// any text either gives a Config that validate() accepts and that survives to_yaml() ->
// parse_config() unchanged, or throws ConfigError with a message; no other exception, no
// crash, no out-of-bounds read, no unbounded recursion.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "gyrocompass/config/config.hpp"

namespace config = gyrocompass::config;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  config::Config parsed;
  try {
    parsed = config::parse_config(text, "fuzz.yaml");
  } catch (const config::ConfigError& e) {
    if (std::string(e.what()).empty()) std::abort();
    return 0;
  }
  config::validate(parsed);  // throws (and so fails the run) if the loader let a bad value in
  const config::Config again = config::parse_config(config::to_yaml(parsed), "round trip");
  if (!(again == parsed)) std::abort();
  return 0;
}
