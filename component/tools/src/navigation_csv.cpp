#include "gyrocompass/tools/navigation_csv.hpp"

#include <spdlog/fmt/fmt.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "gyrocompass/common/atomic_file.hpp"

namespace gyrocompass::tools {

namespace {

double std_of(const Eigen::Matrix3d& cov, int i) { return std::sqrt(std::max(0.0, cov(i, i))); }

}  // namespace

NavigationCsv::NavigationCsv(const std::string& path) : path_(path) {
  try {
    file_ = std::make_unique<common::AtomicFile>(path);
    file_->write(std::string(kNavigationCsvHeader) + "\n");
  } catch (const common::AtomicFileError& e) {
    throw std::runtime_error("navigation CSV '" + path_ + "': " + e.what());
  }
}

NavigationCsv::~NavigationCsv() = default;

void NavigationCsv::add(double t_s, double device_t_s, estimator::AlignmentState state,
                        const estimator::NavigationSolution& n) {
  const Eigen::Vector3d& v = n.velocity_n_m_s;
  const Eigen::Vector3d& p = n.position_n_m;
  const estimator::AidingCounters& vc = n.velocity;
  const estimator::AidingCounters& dc = n.depth;
  std::string line = fmt::format(
      "{:.6f},{:.6f},{},{:d},{:d},{:d},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},", t_s, device_t_s,
      estimator::to_string(state), n.valid ? 1 : 0, n.velocity_aided ? 1 : 0, n.depth_aided ? 1 : 0,
      v.x(), v.y(), v.z(), std_of(n.velocity_cov_m2_s2, 0), std_of(n.velocity_cov_m2_s2, 1),
      std_of(n.velocity_cov_m2_s2, 2));
  line += fmt::format("{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.3f},", p.x(), p.y(), p.z(),
                      std_of(n.position_cov_m2, 0), std_of(n.position_cov_m2, 1),
                      std_of(n.position_cov_m2, 2), n.distance_m);
  line +=
      fmt::format("{},{},{},{},{},{},{},{},{},{}\n", vc.received, vc.used, vc.rejected, vc.invalid,
                  vc.stale, dc.received, dc.used, dc.rejected, dc.invalid, dc.stale);
  try {
    file_->write(line);
  } catch (const common::AtomicFileError& e) {
    throw std::runtime_error("navigation CSV '" + path_ + "': " + e.what());
  }
}

void NavigationCsv::commit() {
  try {
    file_->commit();
  } catch (const common::AtomicFileError& e) {
    throw std::runtime_error("navigation CSV '" + path_ + "': " + e.what());
  }
}

}  // namespace gyrocompass::tools
