// ImuSource::read_batch: the same samples, in the same order, with the same counters as the
// equivalent read() calls, for the KVH stream source (its own batch path) and the CSV source
// (the default built on read()).
#include <gtest/gtest.h>

#include <chrono>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "frame_builder.hpp"
#include "gyrocompass/hal/csv_file_source.hpp"
#include "gyrocompass/hal/file_channel.hpp"
#include "gyrocompass/hal/kvh_stream_source.hpp"
#include "scripted_channel.hpp"
#include "temp_dir.hpp"

namespace gyrocompass::hal {
namespace {

using std::chrono::milliseconds;

using test::ScriptedChannel;  // scripted_channel.hpp: plays a fixed list of reads

/// A corrupted stream: frames with gaps, garbage, flipped bits and a cut end.
std::vector<std::uint8_t> corrupted_stream(int frames, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::vector<std::uint8_t> stream;
  for (int i = 0; i < frames; ++i) {
    auto frame = test::make_frame(static_cast<std::uint8_t>((i + i / 50) % 128));
    auto bytes = encode_format_a(frame);
    if (rng() % 17 == 0) bytes[rng() % kFormatASize] ^= 0x10;
    stream.insert(stream.end(), bytes.begin(), bytes.end());
    if (rng() % 13 == 0) stream.insert(stream.end(), rng() % 9, 0xFE);
  }
  stream.insert(stream.end(), {0xFE, 0x81, 0xFF});
  return stream;
}

struct Played {
  std::vector<ImuSample> samples;
  std::vector<ReadStatus> stops;  // non-sample statuses, in order
  SourceHealth health;
};

Played play_by_read(ImuSource& source) {
  Played out;
  ImuSample sample;
  for (int calls = 0; calls < 100000; ++calls) {
    const ReadStatus status = source.read(sample, milliseconds(0));
    if (status == ReadStatus::kSample) {
      out.samples.push_back(sample);
      continue;
    }
    out.stops.push_back(status);
    if (status == ReadStatus::kEndOfStream) break;
  }
  out.health = source.health();
  return out;
}

Played play_by_batch(ImuSource& source, std::size_t batch_size) {
  Played out;
  std::vector<ImuSample> batch(batch_size);
  for (int calls = 0; calls < 100000; ++calls) {
    const BatchRead got = source.read_batch(batch, milliseconds(0));
    EXPECT_TRUE(got.status != ReadStatus::kSample || got.count == batch.size());
    out.samples.insert(out.samples.end(), batch.begin(),
                       batch.begin() + static_cast<std::ptrdiff_t>(got.count));
    if (got.status != ReadStatus::kSample) {
      out.stops.push_back(got.status);
      if (got.status == ReadStatus::kEndOfStream) break;
    }
  }
  out.health = source.health();
  return out;
}

void expect_same(const Played& batch, const Played& single, const std::string& what) {
  ASSERT_EQ(batch.samples.size(), single.samples.size()) << what;
  for (std::size_t k = 0; k < batch.samples.size(); ++k) {
    ASSERT_EQ(batch.samples[k].t_ns, single.samples[k].t_ns) << what << " sample " << k;
    ASSERT_EQ(batch.samples[k].sequence, single.samples[k].sequence) << what << " sample " << k;
    ASSERT_EQ(batch.samples[k].gyro_rad_s, single.samples[k].gyro_rad_s) << what;
    ASSERT_EQ(batch.samples[k].accel_m_s2, single.samples[k].accel_m_s2) << what;
    ASSERT_EQ(batch.samples[k].status, single.samples[k].status) << what;
  }
  EXPECT_EQ(batch.health.frames_ok, single.health.frames_ok) << what;
  EXPECT_EQ(batch.health.crc_errors, single.health.crc_errors) << what;
  EXPECT_EQ(batch.health.resyncs, single.health.resyncs) << what;
  EXPECT_EQ(batch.health.bytes_discarded, single.health.bytes_discarded) << what;
  EXPECT_EQ(batch.health.truncated_bytes, single.health.truncated_bytes) << what;
  EXPECT_EQ(batch.health.sequence_gaps, single.health.sequence_gaps) << what;
  EXPECT_EQ(batch.health.io_errors, single.health.io_errors) << what;
  EXPECT_EQ(batch.health.parse_errors, single.health.parse_errors) << what;
  EXPECT_EQ(batch.health.last_error, single.health.last_error) << what;
}

TEST(ReadBatch, KvhFileGivesTheSameSamplesAndCountersAsRead) {
  // GIVEN a corrupted capture larger than the decoder's 64 KiB buffer
  test::TempDir dir;
  test::write_file(dir / "run.kvh", corrupted_stream(5000, 7));
  const auto open = [&] {
    return std::make_unique<KvhStreamSource>(std::make_unique<FileChannel>(dir / "run.kvh"),
                                             KvhDecoderConfig{});
  };
  auto reference_source = open();
  const Played reference = play_by_read(*reference_source);
  ASSERT_GT(reference.samples.size(), 4000u);
  ASSERT_GT(reference.health.crc_errors, 100u);
  // WHEN read in batches of 1, 7, 256 and 4096 THEN the same samples and counters
  for (const std::size_t size : {1u, 7u, 256u, 4096u}) {
    auto source = open();
    const Played batch = play_by_batch(*source, size);
    expect_same(batch, reference, "batch " + std::to_string(size));
    EXPECT_EQ(batch.stops, std::vector<ReadStatus>{ReadStatus::kEndOfStream});
  }
}

TEST(ReadBatch, KvhChannelTimeoutsAndErrorsAreReportedInOrder) {
  // GIVEN a channel delivering odd chunks with a timeout and an error in between
  const auto stream = corrupted_stream(300, 11);
  const auto script = [&] {
    std::vector<ScriptedChannel::Step> steps;
    std::size_t offset = 0;
    int n = 0;
    while (offset < stream.size()) {
      const std::size_t size = std::min<std::size_t>(100 + 37 * (n % 7), stream.size() - offset);
      steps.push_back(
          {ChannelStatus::kData,
           std::vector<std::uint8_t>(stream.begin() + static_cast<std::ptrdiff_t>(offset),
                                     stream.begin() + static_cast<std::ptrdiff_t>(offset + size))});
      offset += size;
      if (n == 20) steps.push_back({ChannelStatus::kTimeout, {}});
      if (n == 40) steps.push_back({ChannelStatus::kError, {}});
      ++n;
    }
    return steps;
  };
  KvhStreamSource by_read(std::make_unique<ScriptedChannel>(script()), KvhDecoderConfig{});
  const Played reference = play_by_read(by_read);
  ASSERT_EQ(reference.health.io_errors, 1u);
  for (const std::size_t size : {1u, 5u, 1000u}) {
    KvhStreamSource by_batch(std::make_unique<ScriptedChannel>(script()), KvhDecoderConfig{});
    const Played batch = play_by_batch(by_batch, size);
    // THEN the same samples and counters; the timeout and the error are not lost
    expect_same(batch, reference, "batch " + std::to_string(size));
    EXPECT_EQ(batch.stops, reference.stops) << "batch " << size;
  }
}

TEST(ReadBatch, EmptySpanReturnsNothing) {
  test::TempDir dir;
  test::write_file(dir / "run.kvh", test::make_stream(3));
  KvhStreamSource source(std::make_unique<FileChannel>(dir / "run.kvh"), KvhDecoderConfig{});
  const BatchRead got = source.read_batch({}, milliseconds(0));
  EXPECT_EQ(got.count, 0u);
  EXPECT_EQ(got.status, ReadStatus::kTimeout);
  ImuSample sample;
  EXPECT_EQ(source.read(sample, milliseconds(0)), ReadStatus::kSample);
  EXPECT_EQ(sample.sequence, 0);
}

TEST(ReadBatch, CsvSourceDefaultGivesTheSameSamplesAsRead) {
  // GIVEN a CSV recording with a header, a bad line and a time going backwards
  test::TempDir dir;
  std::string text = "t_s,gx,gy,gz,ax,ay,az\n";
  for (int i = 0; i < 500; ++i) {
    text += std::to_string(i * 0.001) + ",1e-5,2e-5,3e-5,0,0,9.8\n";
    if (i == 100) text += "oops\n";
    if (i == 200) text += "0.1,0,0,0,0,0,0\n";
  }
  test::write_text(dir / "run.csv", text);
  CsvFileSource by_read(dir / "run.csv");
  const Played reference = play_by_read(by_read);
  ASSERT_EQ(reference.samples.size(), 500u);
  ASSERT_EQ(reference.health.parse_errors, 2u);
  for (const std::size_t size : {1u, 64u}) {
    CsvFileSource by_batch(dir / "run.csv");
    expect_same(play_by_batch(by_batch, size), reference, "csv batch " + std::to_string(size));
  }
}

}  // namespace
}  // namespace gyrocompass::hal
