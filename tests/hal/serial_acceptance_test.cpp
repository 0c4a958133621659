// Acceptance of the device I/O issue: a pty-fed 1 kHz KVH 1750 stream of 60 s with a corrupted
// frame every 500 frames and one disconnect + reconnect. Every good frame sent before and after
// the disconnect is decoded (counted against what the fake device sent), every error is counted
// in health, and the decoded samples align to within 3 sigma of the true heading.
//
// Two runs of it:
// - RealTime: the fake device sends on its own 1 kHz clock for 60 s of wall time, and the source
//   times samples from the sequence counter and the measured rate (clock=measured, the default);
//   the clock runs on while the line is dead, so the frames lost over the disconnect are
//   recovered from arrival times across several sequence-counter wraps.
// - Replay: the same 60 s of device time sent as fast as the pty takes it (a few seconds), with
//   clock=nominal (arrival times of a replay say nothing about the device clock).

#include <gtest/gtest.h>

#include <GeographicLib/Constants.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "fake_kvh_device.hpp"
#include "gyrocompass/estimator/alignment/static_aligner.hpp"
#include "gyrocompass/hal/serial_source.hpp"
#include "gyrocompass/hal/sim/sim_frame_generator.hpp"
#include "temp_dir.hpp"

namespace gyrocompass::hal {
namespace {

using std::chrono::milliseconds;
using Clock = std::chrono::steady_clock;

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kHeadingDeg = 123.4;
constexpr double kLatitudeDeg = 49.0;
// 60 s at 1 kHz, plus 10 frames so that the last corrupted frame (59999) is followed by a good
// one and its gap shows
constexpr std::uint64_t kTotalFrames = 60010;
constexpr std::uint64_t kFramesBefore = 30100;  // then the disconnect
constexpr std::uint64_t kCorruptEvery = 500;
constexpr std::uint64_t kLostWhileUnplugged = 100;
constexpr double kPeriodNs = 1e6;  // 1 kHz

/// Frames n < count that the fake device corrupts (every kCorruptEvery-th: 499, 999, ...).
constexpr std::uint64_t corrupt_below(std::uint64_t count) { return count / kCorruptEvery; }
bool corrupted(std::uint64_t n) { return (n + 1) % kCorruptEvery == 0; }

sim::SimConfig static_truth() {
  sim::SimConfig truth;
  truth.heading_deg = kHeadingDeg;
  truth.pitch_deg = 2.0;
  truth.roll_deg = -1.5;
  truth.lat_deg = kLatitudeDeg;
  truth.duration_s = 0.0;
  truth.seed = 17;
  return truth;
}

/// The fake KVH's options of both runs: frames from `generator` at `rate_hz` (0: as fast as the
/// pty takes them), every kCorruptEvery-th corrupted, held until the port is open (opening it
/// flushes its input).
test::FakeKvhDevice::Options device_options(sim::SimFrameGenerator& generator, double rate_hz) {
  test::FakeKvhDevice::Options options;
  options.rate_hz = rate_hz;
  options.hold = true;
  options.corrupt_every = kCorruptEvery;
  options.frame_source = [&generator](std::uint64_t) { return generator.next(); };
  return options;
}

class Reader {
 public:
  explicit Reader(ImuSource& source)
      : source_(source), aligner_(config(), estimator::EarthModel(kLatitudeDeg, 0.0)) {}

  static estimator::AlignerConfig config() {
    estimator::AlignerConfig c;
    c.window_s = 30.0;
    return c;
  }

  /// Reads until `done()` or `limit`; returns the samples read.
  template <typename Done>
  std::uint64_t read(Done done, milliseconds limit) {
    const auto start = Clock::now();
    std::uint64_t count = 0;
    ImuSample sample;
    while (!done() && Clock::now() - start < limit) {
      const ReadStatus status = source_.read(sample, milliseconds(100));
      if (status == ReadStatus::kError) ++errors_;
      if (status != ReadStatus::kSample) continue;
      if (have_last_) {
        const std::int64_t step_ns = sample.t_ns - last_t_ns_;
        const std::int64_t periods = std::llround(static_cast<double>(step_ns) / kPeriodNs);
        span_periods_ += periods;
        if (periods != 1) {
          jumps_.push_back(step_ns);
        } else {
          max_period_error_ns_ = std::max(max_period_error_ns_, std::abs(step_ns - 1'000'000));
        }
      } else {
        first_t_ns_ = sample.t_ns;
      }
      have_last_ = true;
      last_t_ns_ = sample.t_ns;
      estimator::ImuMeasurement m;
      m.t_ns = sample.t_ns;
      m.gyro_rad_s = Eigen::Vector3d(sample.gyro_rad_s.data());
      m.accel_m_s2 = Eigen::Vector3d(sample.accel_m_s2.data());
      m.valid = sample.all_valid();
      aligner_.add(m);
      ++count;
      ++samples_;
    }
    return count;
  }

  std::uint64_t samples_ = 0;
  int errors_ = 0;
  std::vector<std::int64_t> jumps_;       // t_ns steps of more than one 1 ms period
  std::int64_t span_periods_ = 0;         // sum of all steps, in whole periods
  std::int64_t max_period_error_ns_ = 0;  // largest deviation of a one-period step from 1 ms
  std::int64_t first_t_ns_ = 0;
  std::int64_t last_t_ns() const { return last_t_ns_; }
  const estimator::StaticAligner& aligner() const { return aligner_; }

 private:
  ImuSource& source_;
  estimator::StaticAligner aligner_;
  bool have_last_ = false;
  std::int64_t last_t_ns_ = 0;
};

/// Reads until `good` samples were decoded in all (at most `limit`); then true when the device
/// has sent `sent` frames (waiting up to 1 s for them).
bool read_until_decoded(Reader& reader, const test::FakeKvhDevice& device, std::uint64_t good,
                        std::uint64_t sent, milliseconds limit) {
  reader.read([&] { return reader.samples_ >= good; }, limit);
  return device.wait_for_frames(sent, milliseconds(1000));
}

void expect_heading_within_3_sigma(const Reader& reader) {
  const auto& solution = reader.aligner().solution();
  EXPECT_EQ(solution.state, estimator::AlignmentState::kAligned) << solution.fault_reason;
  const double error_rad =
      std::remainder(solution.attitude.heading_rad - kHeadingDeg * kDeg, 2.0 * std::numbers::pi);
  const double sigma_rad = solution.uncertainty.heading_std_rad;
  EXPECT_GT(sigma_rad, 0.0);
  EXPECT_LT(std::abs(error_rad), 3.0 * sigma_rad)
      << "heading error " << error_rad / kDeg << " deg, sigma " << sigma_rad / kDeg << " deg";
  std::printf("heading error %.3f deg, sigma %.3f deg\n", error_rad / kDeg, sigma_rad / kDeg);
}

TEST(SerialAcceptance, RealTimeSixtySecondsAt1kHzWithCorruptionAndADisconnect) {
  const auto wall_start = Clock::now();
  // GIVEN a simulated static KVH 1750 at 49 N, heading 123.4 deg, behind a pty, sending on its
  // own 1 kHz clock; the line goes dead after frame 30010 (30 s), until it is unplugged
  constexpr std::uint64_t kTotal = 60010;  // frames produced in all, 60.01 s
  constexpr std::uint64_t kCut = 30010;
  sim::SimFrameGenerator generator(static_truth());
  test::TempDir dir;
  test::FakeKvhDevice::Options options = device_options(generator, 1000.0);
  options.frame_limit = kTotal;
  test::FakeKvhDevice device(dir / "ttyUSB0", options);
  auto source = open_serial_source(serial_options_from_uri(parse_source_uri(
      "serial://" + (dir / "ttyUSB0").string() + "?backoff_min_ms=20&backoff_max_ms=100")));
  Reader reader(*source);

  // WHEN the first 30 s are sent and read
  device.go_silent_after(kCut);
  device.allow_frames(kTotal);
  const std::uint64_t good_before = kCut - corrupt_below(kCut);
  ASSERT_TRUE(read_until_decoded(reader, device, good_before, kCut, milliseconds(45000)));
  // THEN every good frame sent so far was decoded
  EXPECT_EQ(device.frames_sent(), kCut);
  EXPECT_EQ(device.corrupted_sent(), corrupt_below(kCut));
  EXPECT_EQ(reader.samples_, good_before);

  // WHEN the silent line is unplugged for 300 ms, then plugged in again, and the stream resumes
  // once the port is open again; the device clock runs on throughout
  reader.read([] { return false; }, milliseconds(200));
  device.unplug();
  reader.read([] { return false; }, milliseconds(300));
  EXPECT_EQ(source->health().device_state, DeviceState::kReconnecting);
  device.replug();
  reader.read([&] { return source->health().reconnects >= 1; }, milliseconds(5000));
  ASSERT_EQ(source->health().device_state, DeviceState::kConnected);
  device.resume();
  reader.read(
      [&] {
        return device.frames_sent() + device.frames_lost() >= kTotal &&
               reader.samples_ >= device.frames_sent() - device.corrupted_sent();
      },
      milliseconds(45000));

  // THEN every good frame after the reconnect was decoded too
  const std::uint64_t lost = device.frames_lost();
  const std::uint64_t sent = device.frames_sent();
  const std::uint64_t corrupt_sent = device.corrupted_sent();
  ASSERT_EQ(sent + lost, kTotal);
  EXPECT_GT(lost, 500u);  // 200 + 300 ms dead, plus the reconnect: several counter wraps (128)
  const std::uint64_t first_after = kCut + lost;
  std::uint64_t corrupt_lost = 0;
  for (std::uint64_t n = kCut; n < first_after; ++n) corrupt_lost += corrupted(n) ? 1 : 0;
  EXPECT_EQ(corrupt_sent, corrupt_below(kTotal) - corrupt_lost);
  EXPECT_EQ(reader.samples_, sent - corrupt_sent);
  // AND every error is counted in health
  const SourceHealth h = source->health();
  EXPECT_EQ(h.frames_ok, sent - corrupt_sent);
  EXPECT_EQ(h.crc_errors, corrupt_sent);
  EXPECT_EQ(h.resyncs, corrupt_sent);
  EXPECT_EQ(h.bytes_discarded, corrupt_sent * kFormatASize);
  EXPECT_EQ(h.sequence_gaps, corrupt_sent + lost);
  // a corrupted frame right after the dead span merges with it into one gap
  const std::uint64_t merged = corrupted(first_after) ? 1 : 0;
  EXPECT_EQ(h.sequence_gap_events, corrupt_sent + 1 - merged);
  EXPECT_EQ(h.truncated_bytes, 0u);
  EXPECT_EQ(h.disconnects, 1u);
  EXPECT_EQ(h.reconnects, 1u);
  EXPECT_EQ(h.io_errors, h.disconnects + h.reconnect_failures);
  EXPECT_EQ(static_cast<std::uint64_t>(reader.errors_), h.io_errors);
  EXPECT_EQ(h.device_state, DeviceState::kConnected) << h.last_error;
  EXPECT_EQ(h.axis_invalid, (std::array<std::uint64_t, 6>{}));
  // AND the rate measured from arrival times is the device's 1000 Hz
  EXPECT_NEAR(h.measured_rate_hz, 1000.0, 1.0);
  // AND device time comes from the sequence counter, not host arrival: every step is a whole
  // number of periods without host jitter, the dead span is recovered to the frame, and the
  // whole recording spans frame 0 to frame 60009
  EXPECT_LT(reader.max_period_error_ns_, 1000);
  EXPECT_EQ(reader.jumps_.size(), h.sequence_gap_events);
  EXPECT_EQ(reader.span_periods_, static_cast<std::int64_t>(kTotal - 1));
  const std::int64_t longest = *std::max_element(reader.jumps_.begin(), reader.jumps_.end());
  EXPECT_EQ(std::llround(static_cast<double>(longest) / kPeriodNs),
            static_cast<std::int64_t>(lost + 1 + merged));
  EXPECT_NEAR(static_cast<double>(reader.last_t_ns() - reader.first_t_ns_),
              static_cast<double>(kTotal - 1) * kPeriodNs, 0.001 * 60e9);

  // AND the heading converges to within 3 sigma of the truth
  expect_heading_within_3_sigma(reader);
  std::printf(
      "60 s at 1 kHz in real time: %.2f s wall, measured %.4f Hz, %llu frames lost on the "
      "dead line, %llu reconnect failures\n",
      std::chrono::duration<double>(Clock::now() - wall_start).count(), h.measured_rate_hz,
      static_cast<unsigned long long>(lost), static_cast<unsigned long long>(h.reconnect_failures));
}

TEST(SerialAcceptance, ReplayOfSixtySecondsWithCorruptionAndADisconnectIsAllAccountedFor) {
  const auto wall_start = Clock::now();
  // GIVEN a simulated static KVH 1750 at 49 N, heading 123.4 deg, behind a pty
  sim::SimFrameGenerator generator(static_truth());
  test::TempDir dir;
  test::FakeKvhDevice device(dir / "ttyUSB0", device_options(generator, 0.0));
  auto source = open_serial_source(serial_options_from_uri(
      parse_source_uri("serial://" + (dir / "ttyUSB0").string() +
                       "?clock=nominal&backoff_min_ms=20&backoff_max_ms=100")));
  Reader reader(*source);

  // WHEN the first 30.1 s are sent and read
  device.allow_frames(kFramesBefore);
  const std::uint64_t corrupt_before = kFramesBefore / kCorruptEvery;
  const std::uint64_t good_before = kFramesBefore - corrupt_before;
  ASSERT_TRUE(read_until_decoded(reader, device, good_before, kFramesBefore, milliseconds(30000)));
  // THEN every good frame sent so far was decoded
  EXPECT_EQ(device.frames_sent(), kFramesBefore);
  EXPECT_EQ(device.corrupted_sent(), corrupt_before);
  EXPECT_EQ(reader.samples_, good_before);

  // WHEN the device is unplugged for 300 ms (100 frames are lost meanwhile), then plugged in
  device.unplug();
  reader.read([] { return false; }, milliseconds(300));
  EXPECT_EQ(source->health().device_state, DeviceState::kReconnecting);
  device.replug();
  reader.read([&] { return source->health().reconnects >= 1; }, milliseconds(5000));
  ASSERT_EQ(source->health().device_state, DeviceState::kConnected);
  device.skip_frames(kLostWhileUnplugged);
  device.allow_frames(kTotalFrames);
  const std::uint64_t corrupt_total = kTotalFrames / kCorruptEvery;
  const std::uint64_t good_total = kTotalFrames - corrupt_total;
  ASSERT_TRUE(read_until_decoded(reader, device, good_total, kTotalFrames, milliseconds(30000)));

  // THEN every good frame after the reconnect was decoded too
  EXPECT_EQ(device.frames_sent(), kTotalFrames);
  EXPECT_EQ(device.corrupted_sent(), corrupt_total);
  EXPECT_EQ(reader.samples_, good_total);
  // AND every error is counted in health
  const SourceHealth h = source->health();
  EXPECT_EQ(h.frames_ok, good_total);
  EXPECT_EQ(h.crc_errors, corrupt_total);
  EXPECT_EQ(h.resyncs, corrupt_total);
  EXPECT_EQ(h.bytes_discarded, corrupt_total * kFormatASize);
  EXPECT_EQ(h.sequence_gaps, corrupt_total + kLostWhileUnplugged);
  EXPECT_EQ(h.sequence_gap_events, corrupt_total + 1);
  EXPECT_EQ(h.truncated_bytes, 0u);
  EXPECT_EQ(h.disconnects, 1u);
  EXPECT_EQ(h.reconnects, 1u);
  EXPECT_GE(h.reconnect_failures, 1u);
  EXPECT_EQ(h.io_errors, h.disconnects + h.reconnect_failures);
  EXPECT_EQ(static_cast<std::uint64_t>(reader.errors_), h.io_errors);
  EXPECT_EQ(h.device_state, DeviceState::kConnected);
  EXPECT_EQ(h.axis_invalid, (std::array<std::uint64_t, 6>{}));
  // AND device time skips exactly the missing frames: 2 ms over each corrupted frame, 101 ms
  // over the disconnect
  std::uint64_t two_ms = 0;
  std::uint64_t disconnect = 0;
  for (const auto jump : reader.jumps_) {
    if (jump == 2'000'000) ++two_ms;
    if (jump == static_cast<std::int64_t>(kLostWhileUnplugged + 1) * 1'000'000) ++disconnect;
  }
  EXPECT_EQ(two_ms, corrupt_total);
  EXPECT_EQ(disconnect, 1u);
  EXPECT_EQ(reader.jumps_.size(), corrupt_total + 1);

  // AND the heading converges to within 3 sigma of the truth
  expect_heading_within_3_sigma(reader);
  std::printf("60 s of device time in %.2f s wall; %llu reconnect failures\n",
              std::chrono::duration<double>(Clock::now() - wall_start).count(),
              static_cast<unsigned long long>(h.reconnect_failures));
}

}  // namespace
}  // namespace gyrocompass::hal
