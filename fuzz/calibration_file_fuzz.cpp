// Fuzzes the calibration-file loader (tools::parse_calibration, the text behind
// load_calibration and `run --calibration`): any text either gives a CalibrationFile that
// survives to_yaml() -> parse_calibration() bit for bit, or throws CalibrationFileError with a
// message; no other exception, no crash, no out-of-bounds read.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "gyrocompass/tools/calibration_file.hpp"

namespace tools = gyrocompass::tools;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  tools::CalibrationFile parsed;
  try {
    parsed = tools::parse_calibration(text, "fuzz.yaml");
  } catch (const tools::CalibrationFileError& e) {
    if (std::string(e.what()).empty()) std::abort();
    return 0;
  }
  const tools::CalibrationFile again = tools::parse_calibration(tools::to_yaml(parsed), "again");
  if (!(again == parsed)) std::abort();
  return 0;
}
