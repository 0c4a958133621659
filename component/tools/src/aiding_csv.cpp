#include "gyrocompass/tools/aiding_csv.hpp"

#include <spdlog/fmt/fmt.h>

#include <cmath>

#include "csv_rows.hpp"

namespace gyrocompass::tools {

namespace {

// t_s of the current row: finite and after the previous row's.
double read_time(const detail::CsvRows& rows, std::size_t column, std::optional<double>& last_t_s) {
  const double t_s = rows.number(column);
  if (!std::isfinite(t_s)) rows.fail(column, "expected a finite time [s]");
  if (last_t_s && !(t_s > *last_t_s)) {
    rows.fail(column, fmt::format("expected a time after the previous row's {} s (strictly "
                                  "increasing)",
                                  *last_t_s));
  }
  last_t_s = t_s;
  return t_s;
}

double read_finite(const detail::CsvRows& rows, std::size_t column, const char* unit) {
  const double value = rows.number(column);
  if (!std::isfinite(value)) {
    rows.fail(column, fmt::format("expected a finite number [{}] on a valid row", unit));
  }
  return value;
}

double read_sigma(const detail::CsvRows& rows, std::size_t column, const char* unit) {
  const double sigma = rows.number(column);
  if (!(std::isfinite(sigma) && sigma > 0.0)) {
    rows.fail(column, fmt::format("expected a finite sigma > 0 [{}] on a valid row", unit));
  }
  return sigma;
}

}  // namespace

DvlCsvReader::DvlCsvReader(const std::string& path)
    : rows_(std::make_unique<detail::CsvRows>("DVL file", path)) {
  t_ = rows_->require("t_s");
  v_[0] = rows_->require("vx_m_s");
  v_[1] = rows_->require("vy_m_s");
  v_[2] = rows_->require("vz_m_s");
  const auto sx = rows_->find("sigma_x_m_s");
  const auto sy = rows_->find("sigma_y_m_s");
  const auto sz = rows_->find("sigma_z_m_s");
  if (sx || sy || sz) {
    sigma_[0] = rows_->require("sigma_x_m_s");
    sigma_[1] = rows_->require("sigma_y_m_s");
    sigma_[2] = rows_->require("sigma_z_m_s");
  } else {
    sigma_[0] = sigma_[1] = sigma_[2] = rows_->require("sigma_m_s");
  }
  valid_ = rows_->find("valid");
}

DvlCsvReader::~DvlCsvReader() = default;

std::optional<DvlRow> DvlCsvReader::next() {
  if (!rows_->next()) return std::nullopt;
  DvlRow row;
  row.line = rows_->line();
  row.t_s = read_time(*rows_, t_, last_t_s_);
  row.valid = valid_ ? rows_->flag(*valid_) : true;
  for (int i = 0; i < 3; ++i) {
    if (row.valid) {
      row.velocity_d_m_s[i] = read_finite(*rows_, v_[i], "m/s");
      row.sigma_m_s[i] = read_sigma(*rows_, sigma_[i], "m/s");
    } else {
      row.velocity_d_m_s[i] = rows_->number(v_[i]);
      row.sigma_m_s[i] = rows_->number(sigma_[i]);
    }
  }
  return row;
}

DepthCsvReader::DepthCsvReader(const std::string& path)
    : rows_(std::make_unique<detail::CsvRows>("depth file", path)) {
  t_ = rows_->require("t_s");
  depth_ = rows_->require("depth_m");
  sigma_ = rows_->require("sigma_m");
  valid_ = rows_->find("valid");
}

DepthCsvReader::~DepthCsvReader() = default;

std::optional<DepthRow> DepthCsvReader::next() {
  if (!rows_->next()) return std::nullopt;
  DepthRow row;
  row.line = rows_->line();
  row.t_s = read_time(*rows_, t_, last_t_s_);
  row.valid = valid_ ? rows_->flag(*valid_) : true;
  if (row.valid) {
    row.depth_m = read_finite(*rows_, depth_, "m");
    row.sigma_m = read_sigma(*rows_, sigma_, "m");
  } else {
    row.depth_m = rows_->number(depth_);
    row.sigma_m = rows_->number(sigma_);
  }
  return row;
}

}  // namespace gyrocompass::tools
