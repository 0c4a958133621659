// Measuring a device's real output rate from jittery, bursty host arrival times.
#include "gyrocompass/hal/frame_rate_estimator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>

namespace gyrocompass::hal {
namespace {

constexpr double kTrueRateHz = 962.4;  // a real 1750 on its internal clock
constexpr double kDeclaredRateHz = 1000.0;

FrameRateEstimatorConfig declared_1000() {
  FrameRateEstimatorConfig config;
  config.nominal_rate_hz = kDeclaredRateHz;
  return config;
}

/// Arrival [ns] of frame k sent at k / rate from t0, through a USB adapter that delivers in
/// latency-timer bursts (every burst_ms all frames sent so far arrive at once) plus host jitter.
std::int64_t usb_arrival_ns(std::int64_t k, double rate_hz, double burst_ms, double jitter_ms,
                            std::mt19937_64& rng) {
  const double sent_ms = 1000.0 * static_cast<double>(k) / rate_hz;
  const double burst_end_ms = (std::floor(sent_ms / burst_ms) + 1.0) * burst_ms;
  std::uniform_real_distribution<double> jitter(0.0, jitter_ms);
  return 5'000'000'000 + std::llround((burst_end_ms + jitter(rng)) * 1e6);
}

TEST(FrameRateEstimator, NotValidBeforeTheMinimumSpan) {
  FrameRateEstimator estimator(declared_1000());
  for (std::int64_t k = 0; k < 1500; ++k) {
    estimator.add(k, std::llround(1e9 * static_cast<double>(k) / kTrueRateHz));
  }
  // 1.56 s of data < 2 s: the declared period is used
  EXPECT_FALSE(estimator.valid());
  EXPECT_EQ(estimator.measured_rate_hz(), 0.0);
  EXPECT_DOUBLE_EQ(estimator.period_s(), 1.0 / kDeclaredRateHz);
}

TEST(FrameRateEstimator, A962HzDeviceDeclared1000IsMeasuredWithin0p1Percent) {
  // GIVEN a 962.4 Hz device declared as 1000 Hz behind a 16 ms USB latency timer and 2 ms of
  // host jitter, for 10 s
  FrameRateEstimator estimator(declared_1000());
  std::mt19937_64 rng(7);
  for (std::int64_t k = 0; k < 9624; ++k) {
    estimator.add(k, usb_arrival_ns(k, kTrueRateHz, 16.0, 2.0, rng));
  }
  // THEN the measured rate is within 0.1 % (in fact far better) of the truth
  ASSERT_TRUE(estimator.valid());
  EXPECT_NEAR(estimator.measured_rate_hz(), kTrueRateHz, kTrueRateHz * 1e-3);
  EXPECT_NEAR(estimator.measured_rate_hz(), kTrueRateHz, kTrueRateHz * 1e-5);
  EXPECT_NEAR(estimator.period_s(), 1.0 / kTrueRateHz, 1e-8);
  // AND the residual shows the burst sawtooth (16 ms uniform ~ 4.6 ms RMS)
  EXPECT_GT(estimator.residual_rms_s(), 3e-3);
  EXPECT_LT(estimator.residual_rms_s(), 7e-3);
  EXPECT_EQ(estimator.outliers(), 0u);
}

TEST(FrameRateEstimator, ReconnectSegmentsKeepTheRate) {
  // GIVEN 3 s of data, a reconnect with an unknown frame offset and 1 s arrival shift, 3 s more
  FrameRateEstimator estimator(declared_1000());
  std::mt19937_64 rng(3);
  std::normal_distribution<double> jitter_ns(0.0, 2e5);
  std::int64_t k = 0;
  for (; k < 2887; ++k) {
    estimator.add(k, std::llround(1e9 * static_cast<double>(k) / kTrueRateHz + jitter_ns(rng)));
  }
  const double before = estimator.measured_rate_hz();
  estimator.new_segment();
  // the frame index after the reconnect is off by 5000 frames: only the slope is shared
  for (std::int64_t j = 0; j < 2887; ++j) {
    const std::int64_t index = k + 5000 + j;
    const double t_s = 1.0 + static_cast<double>(k + j) / kTrueRateHz + 3.0;
    estimator.add(index, std::llround(t_s * 1e9 + jitter_ns(rng)));
  }
  EXPECT_NEAR(before, kTrueRateHz, kTrueRateHz * 1e-4);
  EXPECT_NEAR(estimator.measured_rate_hz(), kTrueRateHz, kTrueRateHz * 1e-5);
}

TEST(FrameRateEstimator, HostStallsAreOutliersNotRateChanges) {
  FrameRateEstimator estimator(declared_1000());
  std::int64_t k = 0;
  for (; k < 3000; ++k) estimator.add(k, std::llround(1e9 * static_cast<double>(k) / kTrueRateHz));
  // GIVEN a host stall: 50 frames arrive 200 ms late
  for (int i = 0; i < 50; ++i, ++k) {
    estimator.add(k, std::llround(1e9 * static_cast<double>(k) / kTrueRateHz + 2e8));
  }
  for (int i = 0; i < 1000; ++i, ++k) {
    estimator.add(k, std::llround(1e9 * static_cast<double>(k) / kTrueRateHz));
  }
  EXPECT_EQ(estimator.outliers(), 50u);
  EXPECT_NEAR(estimator.measured_rate_hz(), kTrueRateHz, kTrueRateHz * 1e-9);
}

TEST(FrameRateEstimator, ALastingShiftStartsANewSegment) {
  FrameRateEstimator estimator(declared_1000());
  std::int64_t k = 0;
  for (; k < 3000; ++k) estimator.add(k, std::llround(1e9 * static_cast<double>(k) / kTrueRateHz));
  // the arrivals move by 1 s for good (e.g. a reconnect the source did not signal)
  for (int i = 0; i < 3000; ++i, ++k) {
    estimator.add(k, std::llround(1e9 * static_cast<double>(k) / kTrueRateHz + 1e9));
  }
  // about 0.5 s of them are rejected, then the line follows
  EXPECT_GT(estimator.outliers(), 400u);
  EXPECT_LT(estimator.outliers(), 600u);
  EXPECT_NEAR(estimator.measured_rate_hz(), kTrueRateHz, kTrueRateHz * 1e-6);
}

TEST(FrameRateEstimator, ImplausibleRatesAreNotUsed) {
  // GIVEN arrivals 100x faster than declared (a recording replayed over a pty at full speed)
  FrameRateEstimator estimator(declared_1000());
  for (std::int64_t k = 0; k < 200000; ++k) estimator.add(k, k * 10'000);
  EXPECT_TRUE(estimator.implausible());
  EXPECT_FALSE(estimator.valid());
  EXPECT_EQ(estimator.measured_rate_hz(), 0.0);
  EXPECT_DOUBLE_EQ(estimator.period_s(), 1e-3);
}

TEST(FrameRateEstimator, ConfigIsClamped) {
  FrameRateEstimatorConfig config;
  config.nominal_rate_hz = -1.0;
  config.window_s = 0.0;
  config.max_deviation = 5.0;
  const FrameRateEstimator estimator(config);
  EXPECT_GT(estimator.config().nominal_rate_hz, 0.0);
  EXPECT_EQ(estimator.config().window_s, 1.0);
  EXPECT_LT(estimator.config().max_deviation, 1.0);
}

}  // namespace
}  // namespace gyrocompass::hal
