#include "gyrocompass/estimator/allan/noise_readout.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace gyrocompass::estimator {
namespace {

constexpr double kWhiteSlope = -0.5;
constexpr double kWalkSlope = 0.5;
constexpr double kSlopeTolerance = 0.1;
constexpr double kFlickerFactor = 0.664;  // ADEV floor of flicker noise = 0.664 B (IEEE 952)
// A minimum is a floor when the curve rises by this fraction after it (beyond the scatter).
constexpr double kRiseForFloor = 1.05;

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

ChannelNoise read_channel_noise(std::span<const AllanPoint> curve, std::size_t channel,
                                double min_clusters) {
  ChannelNoise out;
  std::vector<double> tau;
  std::vector<double> adev;
  for (const AllanPoint& p : curve) {
    if (p.clusters < min_clusters || channel >= p.adev.size() || !(p.adev[channel] > 0.0)) {
      continue;
    }
    tau.push_back(p.tau_s);
    adev.push_back(p.adev[channel]);
  }
  const std::size_t n = tau.size();
  if (n == 0) return out;

  // Local log-log slope at each point (central differences, one-sided at the ends).
  std::vector<double> slope(n, 0.0);
  for (std::size_t i = 0; i < n && n > 1; ++i) {
    const std::size_t a = i == 0 ? 0 : i - 1;
    const std::size_t b = i + 1 == n ? n - 1 : i + 1;
    slope[i] = std::log(adev[b] / adev[a]) / std::log(tau[b] / tau[a]);
  }

  // Minimum: the bias-instability floor, if the curve turns up after it.
  const auto min_it = std::min_element(adev.begin(), adev.end());
  const std::size_t imin = static_cast<std::size_t>(min_it - adev.begin());
  out.bias_instability = *min_it / kFlickerFactor;
  out.bias_instability_tau_s = tau[imin];
  out.bias_instability_found =
      imin + 1 < n && *std::max_element(adev.begin() + static_cast<std::ptrdiff_t>(imin),
                                        adev.end()) > kRiseForFloor * *min_it;

  std::vector<double> white;
  std::vector<double> walk;
  for (std::size_t i = 0; i < n; ++i) {
    if (i <= imin && std::abs(slope[i] - kWhiteSlope) <= kSlopeTolerance) {
      white.push_back(adev[i] * std::sqrt(tau[i]));
    }
    if (i > imin && std::abs(slope[i] - kWalkSlope) <= kSlopeTolerance) {
      walk.push_back(adev[i] * std::sqrt(3.0 / tau[i]));
    }
  }
  out.white_points = white.size();
  out.white_density = median(white);
  out.random_walk = median(walk);
  return out;
}

}  // namespace gyrocompass::estimator
