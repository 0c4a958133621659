#include "gyrocompass/tools/aiding_replay.hpp"

#include <cmath>

#include "gyrocompass/common/units.hpp"

namespace gyrocompass::tools {

AidingReplay::AidingReplay(const std::string& velocity_path, const std::string& depth_path,
                           double device_offset_s)
    : device_offset_s_(device_offset_s),
      has_velocity_(!velocity_path.empty()),
      has_depth_(!depth_path.empty()) {
  if (!velocity_path.empty()) velocity_ = std::make_unique<DvlCsvReader>(velocity_path);
  if (!depth_path.empty()) depth_ = std::make_unique<DepthCsvReader>(depth_path);
}

std::int64_t AidingReplay::device_t_ns(double t_s) const noexcept {
  return std::llround((t_s - device_offset_s_) * common::kNsPerS);
}

double AidingReplay::aiding_time_s(std::int64_t t_ns) const noexcept {
  return static_cast<double>(t_ns) / common::kNsPerS + device_offset_s_;
}

void AidingReplay::feed_until(std::int64_t t_ns, estimator::Aligner& aligner) {
  for (;;) {
    if (velocity_ && !next_velocity_) {
      next_velocity_ = velocity_->next();
      if (next_velocity_) {
        ++velocity_n_.rows;
      } else {
        velocity_.reset();
      }
    }
    if (!next_velocity_) break;
    const std::int64_t row_t_ns = device_t_ns(next_velocity_->t_s);
    if (row_t_ns > t_ns) break;
    estimator::VelocityMeasurement v;
    v.t_ns = row_t_ns;
    v.velocity_d_m_s = next_velocity_->velocity_d_m_s;
    v.sigma_m_s = next_velocity_->sigma_m_s;
    v.valid = next_velocity_->valid;
    (void)aligner.add_velocity(v);
    ++velocity_n_.handed;
    next_velocity_.reset();
  }
  for (;;) {
    if (depth_ && !next_depth_) {
      next_depth_ = depth_->next();
      if (next_depth_) {
        ++depth_n_.rows;
      } else {
        depth_.reset();
      }
    }
    if (!next_depth_) break;
    const std::int64_t row_t_ns = device_t_ns(next_depth_->t_s);
    if (row_t_ns > t_ns) break;
    estimator::DepthMeasurement d;
    d.t_ns = row_t_ns;
    d.depth_m = next_depth_->depth_m;
    d.sigma_m = next_depth_->sigma_m;
    d.valid = next_depth_->valid;
    (void)aligner.add_depth(d);
    ++depth_n_.handed;
    next_depth_.reset();
  }
}

void AidingReplay::finish() {
  if (next_velocity_) ++velocity_n_.after_end;
  next_velocity_.reset();
  while (velocity_ && velocity_->next()) {
    ++velocity_n_.rows;
    ++velocity_n_.after_end;
  }
  velocity_.reset();
  if (next_depth_) ++depth_n_.after_end;
  next_depth_.reset();
  while (depth_ && depth_->next()) {
    ++depth_n_.rows;
    ++depth_n_.after_end;
  }
  depth_.reset();
}

}  // namespace gyrocompass::tools
