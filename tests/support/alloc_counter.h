#pragma once
// Heap-allocation counter for "no allocation in the step loop" tests (DESIGN §3, Drake's
// malloc guard). The ONE counting allocator of the test binary lives in
// tests/alloc_counter.cpp: it replaces global operator new/delete and interposes glibc's
// malloc family (malloc, calloc, realloc, posix_memalign, aligned_alloc, memalign), which
// the executable exports, so calls from libmujoco.so and libstdc++ are counted as well.
// Only allocations made by the calling thread while a CountAllocations scope is alive are
// counted (thread_local counters); frees are not counted.
#include <cstddef>

namespace hongsim::test {

struct AllocationCounts {
  std::size_t operator_new = 0;  // global operator new / new[] (all overloads)
  std::size_t malloc = 0;        // direct C allocations (malloc, calloc, realloc, memalign...)
  std::size_t total() const { return operator_new + malloc; }
};

// Counts this thread's allocations from construction until stop() / destruction.
class CountAllocations {
 public:
  CountAllocations();
  ~CountAllocations();
  CountAllocations(const CountAllocations&) = delete;
  CountAllocations& operator=(const CountAllocations&) = delete;
  void stop();                           // freezes the counts
  AllocationCounts counts() const;       // so far (or at stop())

 private:
  AllocationCounts start_, frozen_;
  bool running_;
};

// Bytes glibc's allocator currently holds for the program (mallinfo2: arena bytes in use
// plus mmap'ed blocks): a cross-check that does not depend on the interposition.
std::size_t heap_bytes_in_use();

// Self-test: true if an explicit ::operator new and an explicit malloc are both counted
// (guards against a build where the replacement is not linked in).
bool allocation_counter_works();

}  // namespace hongsim::test

// For the no-allocation tests: the counter must work, except in the sanitizers' build, whose
// own allocator replaces the counting one (HONGSIM_NO_ALLOC_COUNTER): there they skip.
#ifdef HONGSIM_NO_ALLOC_COUNTER
#define HONGSIM_REQUIRE_ALLOC_COUNTER() GTEST_SKIP() << "the sanitizers' build has no counting allocator"
#else
#define HONGSIM_REQUIRE_ALLOC_COUNTER() ASSERT_TRUE(::hongsim::test::allocation_counter_works())
#endif
