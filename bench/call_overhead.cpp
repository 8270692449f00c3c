// The Hamilton product out of line, to measure what a call costs against the inline fast tier
// (issue: keep the inline/out-of-line choice honest). Two bodies behind the same plain
// signature: the plain product, and one with SSE2 intrinsics (the product Eigen computes in
// its header, one quaternion per register: broadcasts of a, permutations of b, sign masks).
// noinline, so that link-time optimisation cannot undo the call being measured.
#include "call_overhead.hpp"

#include <orient/quat.hpp>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace orient::bench {

template <class T>
[[gnu::noinline]] Quat<T> multiply_call_plain(const Quat<T>& a, const Quat<T>& b) noexcept {
    return a * b;
}
template Quat<float> multiply_call_plain(const Quat<float>&, const Quat<float>&) noexcept;
template Quat<double> multiply_call_plain(const Quat<double>&, const Quat<double>&) noexcept;

#if defined(__SSE2__)
// r = a.w b + a.x (b.w, −b.z, b.y, −b.x) + a.y (b.z, b.w, −b.x, −b.y) + a.z (−b.y, b.x, b.w, −b.z),
// components in memory order (x, y, z, w).
[[gnu::noinline]] Quat<float> multiply_call_sse(const Quat<float>& a, const Quat<float>& b) noexcept {
    const __m128 va = _mm_loadu_ps(&a.x), vb = _mm_loadu_ps(&b.x);
    const auto sign = [](bool x, bool y, bool z, bool w) {
        return _mm_castsi128_ps(_mm_set_epi32(w ? int(0x80000000u) : 0, z ? int(0x80000000u) : 0,
                                              y ? int(0x80000000u) : 0, x ? int(0x80000000u) : 0));
    };
    __m128 r = _mm_mul_ps(_mm_shuffle_ps(va, va, _MM_SHUFFLE(3, 3, 3, 3)), vb);
    r = _mm_add_ps(r,
                   _mm_xor_ps(_mm_mul_ps(_mm_shuffle_ps(va, va, _MM_SHUFFLE(0, 0, 0, 0)),
                                         _mm_shuffle_ps(vb, vb, _MM_SHUFFLE(0, 1, 2, 3))),
                              sign(false, true, false, true)));
    r = _mm_add_ps(r,
                   _mm_xor_ps(_mm_mul_ps(_mm_shuffle_ps(va, va, _MM_SHUFFLE(1, 1, 1, 1)),
                                         _mm_shuffle_ps(vb, vb, _MM_SHUFFLE(1, 0, 3, 2))),
                              sign(false, false, true, true)));
    r = _mm_add_ps(r,
                   _mm_xor_ps(_mm_mul_ps(_mm_shuffle_ps(va, va, _MM_SHUFFLE(2, 2, 2, 2)),
                                         _mm_shuffle_ps(vb, vb, _MM_SHUFFLE(2, 3, 0, 1))),
                              sign(true, false, false, true)));
    Quat<float> out;
    _mm_storeu_ps(&out.x, r);
    return out;
}
#else
[[gnu::noinline]] Quat<float> multiply_call_sse(const Quat<float>& a, const Quat<float>& b) noexcept { return a * b; }
#endif

}  // namespace orient::bench
