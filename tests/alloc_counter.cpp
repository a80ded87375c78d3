// Not a test: the test binary's single counting allocator (see tests/support/alloc_counter.h).
// Globbed into hongsim_tests with the tests. Every replacement forwards to glibc's own
// allocator (__libc_malloc & co.), so all blocks remain ordinary glibc blocks: free(),
// realloc() and malloc_usable_size() work on them whichever path allocated them.
#include "support/alloc_counter.h"

#include <malloc.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <new>

extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
void __libc_free(void*);
}

namespace {
// Constant-initialised thread_locals of the executable: plain %fs-relative accesses that
// never allocate, so they are safe inside malloc itself.
thread_local int t_active = 0;
thread_local std::size_t t_new = 0;
thread_local std::size_t t_malloc = 0;

void* counted_new(std::size_t size) {
  if (t_active) ++t_new;
  if (void* p = __libc_malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* counted_new_aligned(std::size_t size, std::align_val_t align) {
  if (t_active) ++t_new;
  const std::size_t a = std::max(static_cast<std::size_t>(align), sizeof(void*));
  if (void* p = __libc_memalign(a, size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
}  // namespace

// Under the sanitizers (HONGSIM_SANITIZE) AddressSanitizer owns the allocator: no replacement,
// the counts stay 0 (the no-allocation tests prove nothing there) and allocation_counter_works()
// says so (its self-test skips).
#ifndef HONGSIM_NO_ALLOC_COUNTER
// ---- global operator new / delete ---------------------------------------------------------
void* operator new(std::size_t size) { return counted_new(size); }
void* operator new[](std::size_t size) { return counted_new(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  try { return counted_new(size); } catch (...) { return nullptr; }
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  try { return counted_new(size); } catch (...) { return nullptr; }
}
void* operator new(std::size_t size, std::align_val_t a) { return counted_new_aligned(size, a); }
void* operator new[](std::size_t size, std::align_val_t a) { return counted_new_aligned(size, a); }
void operator delete(void* p) noexcept { __libc_free(p); }
void operator delete[](void* p) noexcept { __libc_free(p); }
void operator delete(void* p, std::size_t) noexcept { __libc_free(p); }
void operator delete[](void* p, std::size_t) noexcept { __libc_free(p); }
void operator delete(void* p, std::align_val_t) noexcept { __libc_free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { __libc_free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { __libc_free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { __libc_free(p); }

// ---- glibc malloc family (interposed for the whole process) -------------------------------
extern "C" {
void* malloc(std::size_t size) {
  if (t_active) ++t_malloc;
  return __libc_malloc(size);
}
void* calloc(std::size_t n, std::size_t size) {
  if (t_active) ++t_malloc;
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t size) {
  if (t_active) ++t_malloc;
  return __libc_realloc(p, size);
}
void free(void* p) { __libc_free(p); }
void* memalign(std::size_t align, std::size_t size) {
  if (t_active) ++t_malloc;
  return __libc_memalign(align, size);
}
void* aligned_alloc(std::size_t align, std::size_t size) {
  if (t_active) ++t_malloc;
  return __libc_memalign(align, size);
}
int posix_memalign(void** out, std::size_t align, std::size_t size) {
  if (t_active) ++t_malloc;
  if (align < sizeof(void*) || (align & (align - 1)) != 0) return EINVAL;
  void* p = __libc_memalign(align, size);
  if (!p) return ENOMEM;
  *out = p;
  return 0;
}
}  // extern "C"
#endif  // HONGSIM_NO_ALLOC_COUNTER

namespace hongsim::test {

CountAllocations::CountAllocations() : start_{t_new, t_malloc}, running_(true) { ++t_active; }

CountAllocations::~CountAllocations() { stop(); }

void CountAllocations::stop() {
  if (!running_) return;
  frozen_ = counts();
  running_ = false;
  --t_active;
}

AllocationCounts CountAllocations::counts() const {
  if (!running_) return frozen_;
  return {t_new - start_.operator_new, t_malloc - start_.malloc};
}

std::size_t heap_bytes_in_use() {
  const struct mallinfo2 info = mallinfo2();
  return info.uordblks + info.hblkhd;
}

bool allocation_counter_works() {
  CountAllocations count;
  // Through volatile function pointers: the compiler may not elide or merge these.
  void* (*volatile new_fn)(std::size_t) = &::operator new;
  void* (*volatile malloc_fn)(std::size_t) = &std::malloc;
  ::operator delete(new_fn(16));
  std::free(malloc_fn(16));
  count.stop();
  return count.counts().operator_new == 1 && count.counts().malloc == 1;
}

}  // namespace hongsim::test
