#include "allocation_count.hpp"

#include <atomic>
#include <cstdlib>

namespace {
std::atomic<std::size_t> allocations{0};  // the systems' worker threads allocate too
}

namespace stepwise::testing {
std::size_t allocation_count() { return allocations.load(); }
}  // namespace stepwise::testing

#if defined(__GLIBC__) && !defined(STEPWISE_TEST_SANITIZER)
// The program's malloc, calloc and realloc take the place of the C
// library's (glibc allows it: "Replacing malloc" in its manual) and hand
// each request to glibc's own; free stays glibc's
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* malloc(std::size_t size) noexcept {
  allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) noexcept {
  allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_calloc(count, size);
}
void* realloc(void* p, std::size_t size) noexcept {
  allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_realloc(p, size);
}
}
#endif
