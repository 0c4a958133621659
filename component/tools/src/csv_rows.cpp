#include "csv_rows.hpp"

#include <charconv>
#include <system_error>
#include <utility>

#include "gyrocompass/tools/aiding_csv.hpp"

namespace gyrocompass::tools::detail {

namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) {
    s.remove_suffix(1);
  }
  return s;
}

void split(std::string_view text, std::vector<std::string_view>& out) {
  out.clear();
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = text.find(',', start);
    out.push_back(
        trim(text.substr(start, comma == std::string_view::npos ? text.npos : comma - start)));
    if (comma == std::string_view::npos) return;
    start = comma + 1;
  }
}

}  // namespace

CsvRows::CsvRows(std::string kind, const std::string& path)
    : kind_(std::move(kind)), path_(path), in_(path) {
  if (!in_) throw AidingCsvError(kind_ + " '" + path_ + "': cannot open it");
  if (!next()) throw AidingCsvError(kind_ + " '" + path_ + "': empty, expected a header line");
  header_.assign(fields_.begin(), fields_.end());
}

std::optional<std::size_t> CsvRows::find(std::string_view name) const {
  for (std::size_t i = 0; i < header_.size(); ++i) {
    if (header_[i] == name) return i;
  }
  return std::nullopt;
}

std::size_t CsvRows::require(std::string_view name) const {
  if (const auto index = find(name)) return *index;
  std::string have;
  for (const std::string& h : header_) have += (have.empty() ? "" : ",") + h;
  throw AidingCsvError(kind_ + " '" + path_ + "' line 1: no column " + std::string(name) +
                       " in the header '" + have + "'");
}

bool CsvRows::next() {
  while (std::getline(in_, text_)) {
    ++line_;
    if (trim(text_).empty()) continue;
    split(text_, fields_);
    if (!header_.empty() && fields_.size() != header_.size()) {
      fail_line(std::to_string(fields_.size()) + " fields, the header has " +
                std::to_string(header_.size()));
    }
    return true;
  }
  if (in_.bad()) throw AidingCsvError(kind_ + " '" + path_ + "': read error");
  return false;
}

double CsvRows::number(std::size_t index) const {
  const std::string_view field = fields_[index];
  if (field.empty()) fail(index, "expected a number");
  double value = 0.0;
  const char* end = field.data() + field.size();
  const auto [ptr, ec] = std::from_chars(field.data(), end, value);
  if (ec != std::errc() || ptr != end) fail(index, "expected a number");
  return value;
}

bool CsvRows::flag(std::size_t index) const {
  if (fields_[index] == "1") return true;
  if (fields_[index] == "0") return false;
  fail(index, "expected 1 (valid) or 0 (not valid)");
}

void CsvRows::fail(std::size_t index, const std::string& allowed) const {
  fail_line("column " + header_[index] + " = '" + std::string(fields_[index]) + "': " + allowed);
}

void CsvRows::fail_line(const std::string& what) const {
  throw AidingCsvError(kind_ + " '" + path_ + "' line " + std::to_string(line_) + ": " + what);
}

}  // namespace gyrocompass::tools::detail
