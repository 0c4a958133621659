#include "gyrocompass/estimator/bearing/bearing.hpp"

#include <GeographicLib/Geodesic.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

#include "gyrocompass/common/units.hpp"

namespace gyrocompass::estimator {
namespace {

using common::kRadPerDeg;

using common::wrap_pi;
using common::wrap_two_pi;

void check_point(const char* which, const GeodeticPoint& p) {
  if (!(p.latitude_deg >= -90.0 && p.latitude_deg <= 90.0) ||
      !(p.longitude_deg >= -540.0 && p.longitude_deg <= 540.0)) {
    char text[200];
    std::snprintf(text, sizeof text,
                  "%s (%.10g, %.10g) deg: latitude must be in [-90, 90], longitude in [-540, 540]",
                  which, p.latitude_deg, p.longitude_deg);
    throw std::invalid_argument(text);
  }
}

}  // namespace

LandmarkBearing landmark_bearing(const GeodeticPoint& observer, const GeodeticPoint& landmark) {
  check_point("observer", observer);
  check_point("landmark", landmark);
  double s12_m = 0.0;
  double azi1_deg = 0.0;
  double azi2_deg = 0.0;
  GeographicLib::Geodesic::WGS84().Inverse(observer.latitude_deg, observer.longitude_deg,
                                           landmark.latitude_deg, landmark.longitude_deg, s12_m,
                                           azi1_deg, azi2_deg);
  if (!(s12_m > 0.0)) {
    throw std::invalid_argument("observer and landmark coincide: no bearing between them");
  }
  return {wrap_two_pi(azi1_deg * kRadPerDeg), s12_m};
}

double tube_heading_rad(const Eigen::Matrix3d& R_nb, const Eigen::Matrix3d& R_bt) noexcept {
  const Eigen::Vector3d p_n = R_nb * R_bt * Eigen::Vector3d::UnitX();
  return wrap_two_pi(std::atan2(p_n.y(), p_n.x()));
}

BearingEvaluation evaluate_bearings(std::span<const BearingObservation> observations) {
  BearingEvaluation out;
  const std::size_t n = observations.size();
  double sin_sum = 0.0;
  double cos_sum = 0.0;
  for (const auto& o : observations) {
    const double d = o.measured_rad - o.truth_rad;
    sin_sum += std::sin(d);
    cos_sum += std::cos(d);
  }
  out.offset_rad = n > 0 ? std::atan2(sin_sum, cos_sum) : 0.0;
  double abs_sum = 0.0;
  double sq_sum = 0.0;
  for (const auto& o : observations) {
    const double r = wrap_pi(o.measured_rad - o.truth_rad - out.offset_rad);
    out.residual_rad.push_back(r);
    abs_sum += std::abs(r);
    sq_sum += r * r;
  }
  if (n > 0) {
    out.residual_mean_abs_rad = abs_sum / static_cast<double>(n);
    out.residual_rms_rad = std::sqrt(sq_sum / static_cast<double>(n));
  }

  abs_sum = 0.0;
  sq_sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      if (observations[i].landmark == observations[j].landmark) continue;
      BearingPair p;
      p.first = i;
      p.second = j;
      p.measured_delta_rad = wrap_pi(observations[j].measured_rad - observations[i].measured_rad);
      p.truth_delta_rad = wrap_pi(observations[j].truth_rad - observations[i].truth_rad);
      p.deviation_rad = wrap_pi(p.measured_delta_rad - p.truth_delta_rad);
      abs_sum += std::abs(p.deviation_rad);
      sq_sum += p.deviation_rad * p.deviation_rad;
      out.max_abs_deviation_rad = std::max(out.max_abs_deviation_rad, std::abs(p.deviation_rad));
      out.pairs.push_back(p);
    }
  }
  if (!out.pairs.empty()) {
    const auto m = static_cast<double>(out.pairs.size());
    out.mean_abs_deviation_rad = abs_sum / m;
    out.rms_deviation_rad = std::sqrt(sq_sum / m);
  }
  return out;
}

}  // namespace gyrocompass::estimator
