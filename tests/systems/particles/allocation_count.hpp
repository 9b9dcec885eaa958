#pragma once
// Every allocation of the test program, counted, for the tests that the hot
// paths allocate nothing once their buffers are sized: calls of malloc,
// calloc and realloc (allocation_count.cpp), which operator new and Eigen's
// matrices both go through.  The count needs glibc (its __libc_malloc
// behind ours); AddressSanitizer brings its own allocator, so under it
// nothing is counted.

#include <cstddef>

namespace stepwise::testing {

#if defined(__GLIBC__) && !defined(__SANITIZE_ADDRESS__)
constexpr bool counting_allocations = true;
#else
constexpr bool counting_allocations = false;
#endif

// Allocations so far (0 where not counting)
std::size_t allocation_count();

}  // namespace stepwise::testing
