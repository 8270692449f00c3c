// Counting allocations while a flag is set (anim_support.hpp).
#include <atomic>
#include <cstdlib>
#include <new>

namespace orient::test {
std::atomic<bool> counting{false};
std::atomic<long> allocations{0};
}  // namespace orient::test

// The replacements pair malloc with free, which GCC cannot see through the inlining.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpragmas"
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t n) {
    if (orient::test::counting) ++orient::test::allocations;
    if (void* p = std::malloc(n ? n : 1)) return p;
    throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop
