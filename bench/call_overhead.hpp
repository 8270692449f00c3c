#pragma once
// Out-of-line Hamilton products (bench/call_overhead.cpp): the cost of a call.
#include <orient/quat.hpp>

namespace orient::bench {
template <class T>
Quat<T> multiply_call_plain(const Quat<T>& a, const Quat<T>& b) noexcept;
/// float only: SSE2 intrinsics (the plain product where SSE2 is missing).
Quat<float> multiply_call_sse(const Quat<float>& a, const Quat<float>& b) noexcept;
}  // namespace orient::bench
