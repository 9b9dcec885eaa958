#pragma once
// Allocations of the test program, counted, for the tests that the hot
// paths allocate nothing once their buffers are sized: calls of malloc,
// calloc and realloc (allocation_count.cpp), which operator new and Eigen's
// matrices go through (aligned allocations, memalign and operator new with
// an alignment above 16, are not counted).  The count needs glibc (its
// __libc_malloc behind ours); a sanitizer brings its own allocator, whose
// free would refuse glibc's blocks, so under one nothing is counted.

#include <cstddef>

#if defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || \
    __has_feature(memory_sanitizer) || __has_feature(hwaddress_sanitizer)
#define STEPWISE_TEST_SANITIZER 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define STEPWISE_TEST_SANITIZER 1
#endif

namespace stepwise::testing {

#if defined(__GLIBC__) && !defined(STEPWISE_TEST_SANITIZER)
constexpr bool counting_allocations = true;
#else
constexpr bool counting_allocations = false;
#endif

// Allocations so far (0 where not counting)
std::size_t allocation_count();

}  // namespace stepwise::testing
