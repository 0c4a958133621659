// The decoder must not allocate in the sample loop: global operator new is counted here.
#include <gtest/gtest.h>

#include <cstdlib>
#include <new>
#include <vector>

#include "frame_builder.hpp"
#include "gyrocompass/hal/kvh_decoder.hpp"

namespace {
thread_local std::size_t g_allocations = 0;
}  // namespace

void* operator new(std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace gyrocompass::hal {
namespace {

TEST(KvhDecoderAllocation, FeedNextAndFinishNeverAllocate) {
  // GIVEN a stream with garbage, a bad CRC, gaps and invalid status bits
  std::vector<std::uint8_t> stream{0x00, 0xFE, 0x81, 0xFF, 0x55, 0x01};
  test::append(stream, test::make_stream(200));
  auto broken = test::make_stream(1, 77);
  broken[9] ^= 1;
  test::append(stream, broken);
  test::append(stream, test::make_frame(90, 0x00));
  auto decoder = std::make_unique<KvhDecoder>();
  ImuSample sample;
  std::size_t decoded = 0;

  // AND the counter works: a call of the replaced global operator new (not elidable) counts
  const std::size_t probe_before = g_allocations;
  ::operator delete(::operator new(64));
  ASSERT_EQ(g_allocations - probe_before, 1u) << "operator new is not counted; the check is void";

  // WHEN decoded in small chunks
  const std::size_t before = g_allocations;
  for (std::size_t offset = 0; offset < stream.size(); offset += 7) {
    decoder->feed(
        std::span(stream).subspan(offset, std::min<std::size_t>(7, stream.size() - offset)));
    while (decoder->next(sample)) ++decoded;
  }
  decoder->finish();
  const std::size_t after = g_allocations;

  // THEN no allocation happened
  EXPECT_EQ(after - before, 0u);
  EXPECT_EQ(decoded, 201u);
  EXPECT_EQ(decoder->counters().crc_errors, 2u);
}

}  // namespace
}  // namespace gyrocompass::hal
