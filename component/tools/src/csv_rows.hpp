#pragma once
// A CSV file read line by line with its columns found by header name (private to the aiding
// readers): fields by column, numbers parsed with errors that name the file, line, column and
// value.

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace gyrocompass::tools::detail {

class CsvRows {
 public:
  /// Opens `path` and reads its header; `kind` names the file in messages ("DVL file").
  /// @throws AidingCsvError when the file cannot be opened or has no header line.
  CsvRows(std::string kind, const std::string& path);

  /// The index of a column, nullopt when the header does not have it.
  [[nodiscard]] std::optional<std::size_t> find(std::string_view name) const;
  /// The index of a column that must be there; throws naming the columns the header has.
  [[nodiscard]] std::size_t require(std::string_view name) const;

  /// Reads the next non-blank line into fields; false at the end of the file.
  /// @throws AidingCsvError when its field count differs from the header's.
  bool next();
  [[nodiscard]] std::uint64_t line() const noexcept { return line_; }

  /// The field of column `index` as a number ("nan" and "inf" are numbers).
  [[nodiscard]] double number(std::size_t index) const;
  /// The field as a flag: "1" or "0".
  [[nodiscard]] bool flag(std::size_t index) const;
  /// Throws AidingCsvError "<file>:<line>: column <name> = '<value>': <allowed>".
  [[noreturn]] void fail(std::size_t index, const std::string& allowed) const;
  /// Throws AidingCsvError "<file>:<line>: <what>".
  [[noreturn]] void fail_line(const std::string& what) const;

 private:
  std::string kind_;
  std::string path_;
  std::ifstream in_;
  std::vector<std::string> header_;
  std::vector<std::string_view> fields_;
  std::string text_;
  std::uint64_t line_ = 0;
};

}  // namespace gyrocompass::tools::detail
