#pragma once

#include <cstddef>
#include <span>

#include "gyrocompass/estimator/allan/allan_accumulator.hpp"

namespace gyrocompass::estimator {

/// Noise terms of one channel read off its Allan deviation curve (IEEE Std 952 slopes), in the
/// channel's units u (rad/s for a gyro, m/s^2 for an accelerometer).
struct ChannelNoise {
  /// White-noise density N [u sqrt(s)] = ARW [rad/sqrt(s)] or VRW [m/s/sqrt(s)]: the -1/2 line
  /// ADEV = N / sqrt(tau), read at tau = 1 s; from the points whose local slope is within
  /// 0.1 of -1/2 (median of ADEV sqrt(tau)); 0 when the curve has no such stretch.
  double white_density = 0.0;
  std::size_t white_points = 0;  ///< points used for white_density
  /// Bias instability B [u] = min ADEV / 0.664 (the flicker floor), at bias_instability_tau_s.
  /// When the curve is still falling at its last reliable point (bias_instability_found false)
  /// the minimum is where the data ends: B is then an upper bound, and the record is too short
  /// to see the floor.
  double bias_instability = 0.0;
  double bias_instability_tau_s = 0.0;
  bool bias_instability_found = false;
  /// Rate random walk K [u / sqrt(s)]: the +1/2 line ADEV = K sqrt(tau / 3) after the minimum,
  /// read at tau = 3 s; 0 when the curve does not rise at +1/2.
  double random_walk = 0.0;
};

/// Reads the noise terms of `channel` from `curve` (AllanAccumulator::curve()). Points with
/// fewer than `min_clusters` clusters are too uncertain for the slope and minimum search
/// (relative error 1 / sqrt(2 (clusters - 1))) and are ignored. [2, 1e6]
[[nodiscard]] ChannelNoise read_channel_noise(std::span<const AllanPoint> curve,
                                              std::size_t channel, double min_clusters = 9.0);

}  // namespace gyrocompass::estimator
