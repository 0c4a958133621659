// Fuzzes the CSV recording source (CsvFileSource): the input's first byte picks the options
// (rate or delta columns, nominal rate), the rest is the file. Invariants: no crash and no
// sanitizer report; every returned sample is finite with t_ns strictly increasing (the first one
// 0); every content line is either a sample or a parse error (samples + parse_errors equals the
// number of content lines, header excepted), and the read ends with kEndOfStream.
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "gyrocompass/hal/csv_file_source.hpp"

namespace hal = gyrocompass::hal;

namespace {

// One scratch file per fuzzing process, rewritten for every input.
const std::string& scratch_path() {
  static const std::string path = [] {
    std::string p = "/tmp/gyrocompass_csv_fuzz_" + std::to_string(::getpid()) + ".csv";
    std::atexit([] { std::remove(scratch_path().c_str()); });
    return p;
  }();
  return path;
}

bool is_letter(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }
bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

/// Content lines as the source defines them (non-blank after trimming, not a '#' comment), with
/// a leading header line (the first content line starting with a letter) not counted.
std::uint64_t content_lines(std::string_view text) {
  std::uint64_t count = 0;
  bool first = true;
  while (!text.empty()) {
    const auto newline = text.find('\n');
    std::string_view line = text.substr(0, newline);
    text.remove_prefix(newline == std::string_view::npos ? text.size() : newline + 1);
    while (!line.empty() && is_blank(line.front())) line.remove_prefix(1);
    while (!line.empty() && is_blank(line.back())) line.remove_suffix(1);
    if (line.empty() || line.front() == '#') continue;
    const bool header = first && is_letter(line.front());
    first = false;
    if (!header) ++count;
  }
  return count;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const std::string_view text(reinterpret_cast<const char*>(data + 1), size - 1);
  // getline() counts NUL bytes as line content while a string_view line split agrees; keep the
  // line count simple by leaving NULs to the decoder tests.
  if (text.find('\0') != std::string_view::npos) return 0;
  {
    std::FILE* file = std::fopen(scratch_path().c_str(), "wb");
    if (file == nullptr) std::abort();
    if (!text.empty() && std::fwrite(text.data(), 1, text.size(), file) != text.size())
      std::abort();
    std::fclose(file);
  }
  hal::CsvSourceOptions options;
  options.rotation = (data[0] & 1) != 0 ? hal::RotationFormat::kDelta : hal::RotationFormat::kRate;
  options.nominal_rate_hz = 1.0 + static_cast<double>(data[0] >> 1) * 78.0;  // 1 .. 9907 Hz
  hal::CsvFileSource source(scratch_path(), options);

  hal::ImuSample sample;
  std::uint64_t samples = 0;
  std::int64_t last_t_ns = 0;
  hal::ReadStatus status = hal::ReadStatus::kSample;
  for (;;) {
    status = source.read(sample, std::chrono::milliseconds(0));
    if (status != hal::ReadStatus::kSample) break;
    if (samples == 0 ? sample.t_ns != 0 : sample.t_ns <= last_t_ns) std::abort();
    last_t_ns = sample.t_ns;
    for (std::size_t axis = 0; axis < 3; ++axis) {
      if (!std::isfinite(sample.gyro_rad_s[axis]) || !std::isfinite(sample.accel_m_s2[axis])) {
        std::abort();
      }
    }
    ++samples;
  }
  if (status != hal::ReadStatus::kEndOfStream) std::abort();
  const hal::SourceHealth health = source.health();
  if (health.frames_ok != samples) std::abort();
  if (samples + health.parse_errors != content_lines(text)) std::abort();
  if ((health.parse_errors > 0) != !health.last_error.empty()) std::abort();
  return 0;
}
