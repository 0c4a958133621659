#include "gyrocompass/tools/alignment_plot.hpp"

#include <spdlog/fmt/fmt.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "gyrocompass/common/units.hpp"

namespace gyrocompass::tools {

namespace {

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) {
    while (!cell.empty() && (cell.back() == '\r' || cell.back() == ' ')) cell.pop_back();
    cells.push_back(cell);
  }
  return cells;
}

// A gnuplot single-quoted string ('' stands for ').
std::string quoted(const std::string& s) {
  std::string out = "'";
  for (const char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

// The heading shown near `reference` (unwrapped), so that a heading near north stays one line.
double near(double heading_deg, double reference_deg) {
  return reference_deg + std::remainder(heading_deg - reference_deg, 360.0);
}

}  // namespace

std::vector<TruthRow> read_truth_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    throw std::runtime_error(
        fmt::format("--truth {}: cannot open: {}", path, std::strerror(errno)));
  }
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(fmt::format("--truth {}: empty", path));
  const std::vector<std::string> header = split_csv(line);
  std::size_t t_col = header.size();
  std::size_t h_col = header.size();
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (header[i] == "t_s") t_col = i;
    if (header[i] == "heading_deg") h_col = i;
  }
  if (t_col == header.size() || h_col == header.size()) {
    throw std::runtime_error(fmt::format(
        "--truth {}: the first line must name the columns t_s and heading_deg, got '{}'", path,
        line));
  }
  std::vector<TruthRow> rows;
  std::size_t line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line[0] == '#') continue;
    const std::vector<std::string> cells = split_csv(line);
    char* end_t = nullptr;
    char* end_h = nullptr;
    if (cells.size() <= std::max(t_col, h_col)) {
      throw std::runtime_error(fmt::format("--truth {}: line {}: too few columns", path, line_no));
    }
    const double t = std::strtod(cells[t_col].c_str(), &end_t);
    const double h = std::strtod(cells[h_col].c_str(), &end_h);
    if (end_t == cells[t_col].c_str() || end_h == cells[h_col].c_str() || !std::isfinite(t) ||
        !std::isfinite(h)) {
      throw std::runtime_error(fmt::format("--truth {}: line {}: not a number", path, line_no));
    }
    rows.push_back({t, h});
  }
  return rows;
}

void plot_alignment(const std::vector<AlignmentSnapshot>& series,
                    const std::vector<TruthRow>& truth, const std::string& png_path) {
  namespace fs = std::filesystem;
  std::string script = fmt::format(
      "set terminal png size 1000,600\n"
      "set output {}\n"
      "set title 'gyrocompass align: heading +/- 1 sigma'\n"
      "set xlabel 'device time [s]'\n"
      "set ylabel 'heading [deg]'\n"
      "set grid\n"
      "set key top right\n",
      quoted(png_path));
  // Headings unwrapped around the first estimate (or the truth).
  double reference = truth.empty() ? 0.0 : truth.front().heading_deg;
  bool have_reference = !truth.empty();
  std::string estimate = "$estimate << EOD\n";
  for (const AlignmentSnapshot& s : series) {
    if (!s.solution.attitude_valid) continue;
    const double h = common::heading_rad_to_deg(s.solution.attitude.heading_rad);
    if (!have_reference) {
      reference = h;
      have_reference = true;
    }
    estimate += fmt::format("{} {} {}\n", s.t_s, near(h, reference),
                            s.solution.uncertainty.heading_std_rad * common::kDegPerRad);
  }
  estimate += "EOD\n";
  std::string truth_block = "$truth << EOD\n";
  for (const TruthRow& r : truth)
    truth_block += fmt::format("{} {}\n", r.t_s, near(r.heading_deg, reference));
  truth_block += "EOD\n";
  script += estimate + truth_block;
  script +=
      "plot $estimate using 1:($2-$3):($2+$3) with filledcurves fc rgb '#c6dbef' title "
      "'+/- 1 sigma', $estimate using 1:2 with lines lw 2 lc rgb '#08519c' title 'heading'";
  if (!truth.empty()) script += ", $truth using 1:2 with lines lw 2 lc rgb '#d62728' title 'truth'";
  script += "\n";

  std::error_code ec;
  fs::remove(png_path, ec);
  FILE* gnuplot = ::popen("gnuplot", "w");
  if (gnuplot == nullptr) {
    throw std::runtime_error(
        fmt::format("--plot: cannot run gnuplot: {} (install gnuplot-nox)", std::strerror(errno)));
  }
  std::fwrite(script.data(), 1, script.size(), gnuplot);
  const int status = ::pclose(gnuplot);
  if (status != 0 || !fs::exists(png_path, ec) || fs::file_size(png_path, ec) == 0) {
    throw std::runtime_error(fmt::format(
        "--plot {}: gnuplot failed (exit status {}); is gnuplot-nox installed?", png_path, status));
  }
}

}  // namespace gyrocompass::tools
