#pragma once

#include <cctype>
#include <cstdarg>
#include <cstdio>
#include <string>
#include <string_view>

namespace gyrocompass::common {

/// printf into a std::string of the length the text needs (no truncation). Allocates: not for
/// the sample loop (see StaticAligner's fixed-capacity fault reason for that).
__attribute__((format(printf, 1, 2))) inline std::string format(const char* fmt, ...) {
  va_list args;
  va_start(args, fmt);
  va_list copy;
  va_copy(copy, args);
  const int n = std::vsnprintf(nullptr, 0, fmt, copy);
  va_end(copy);
  std::string text;
  if (n > 0) {
    text.resize(static_cast<std::size_t>(n));
    std::vsnprintf(text.data(), text.size() + 1, fmt, args);
  }
  va_end(args);
  return text;
}

/// ASCII lower case of `text` (for case-insensitive names on the command line and in files).
inline std::string lower_case(std::string_view text) {
  std::string lower(text);
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return lower;
}

}  // namespace gyrocompass::common
