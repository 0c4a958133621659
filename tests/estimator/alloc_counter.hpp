#pragma once
// Counts global operator new calls while an AllocationCounter is alive (the replacement
// operators live in alloc_counter.cpp, a TU of their own so that the compiler does not pair
// them with inlined new-expressions).

namespace gyrocompass::estimator::testing {

void start_counting_allocations() noexcept;
long stop_counting_allocations() noexcept;

class AllocationCounter {
 public:
  AllocationCounter() noexcept { start_counting_allocations(); }
  ~AllocationCounter() { stop(); }
  AllocationCounter(const AllocationCounter&) = delete;
  AllocationCounter& operator=(const AllocationCounter&) = delete;
  /// Stops counting (idempotent) and returns the allocations seen.
  long count() noexcept { return stop(); }

 private:
  long stop() noexcept {
    if (running_) {
      count_ = stop_counting_allocations();
      running_ = false;
    }
    return count_;
  }
  bool running_ = true;
  long count_ = 0;
};

}  // namespace gyrocompass::estimator::testing
