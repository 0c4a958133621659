#include "alloc_counter.hpp"

#include <atomic>
#include <cstdlib>
#include <new>

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};

void* counted_malloc(std::size_t size) {
  if (g_counting.load(std::memory_order_relaxed)) {
    g_allocations.fetch_add(1, std::memory_order_relaxed);
  }
  if (void* p = std::malloc(size == 0 ? 1 : size)) {
    return p;
  }
  throw std::bad_alloc();
}
}  // namespace

namespace gyrocompass::estimator::testing {
void start_counting_allocations() noexcept {
  g_allocations.store(0);
  g_counting.store(true);
}
long stop_counting_allocations() noexcept {
  g_counting.store(false);
  return g_allocations.load();
}
}  // namespace gyrocompass::estimator::testing

// Replacements for the whole test binary (aligned and nothrow forms keep their defaults, which
// forward to these or to aligned_alloc/free).
void* operator new(std::size_t size) { return counted_malloc(size); }
void* operator new[](std::size_t size) { return counted_malloc(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
