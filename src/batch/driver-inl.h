// Per-target part of the batch kernels: the one loop every operation runs through, and the
// vector functions the operations share (atan2, sinc). Included by kernels.cpp once per SIMD
// target (Highway's foreach_target); the guard below is Highway's per-target toggle.
#if defined(ORIENT_BATCH_DRIVER_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef ORIENT_BATCH_DRIVER_INL_H_
#undef ORIENT_BATCH_DRIVER_INL_H_
#else
#define ORIENT_BATCH_DRIVER_INL_H_
#endif

#include <hwy/contrib/math/math-inl.h>
#include <hwy/highway.h>

#include "batch/call.hpp"

#include <atomic>
#include <cstdint>
#include <numbers>
#include <type_traits>

HWY_BEFORE_NAMESPACE();
namespace orient::batch::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

template <class D>
using V = hn::Vec<D>;

/// atan2(y, x) for y, x ≥ 0, in [0, π/2]: Highway's atan (3 ulp) of the ratio ≤ 1, so that the
/// argument never overflows and the result is well conditioned; atan2(0, 0) = 0.
template <class D>
HWY_INLINE V<D> Atan2Positive(D d, V<D> y, V<D> x) {
    using T = hn::TFromD<D>;
    const auto lo = hn::Min(y, x), hi = hn::Max(y, x);
    const auto zero = hn::Zero(d);
    const auto a = hn::Atan(d, hn::Div(lo, hn::IfThenElse(hn::Eq(hi, zero), hn::Set(d, T(1)), hi)));
    return hn::IfThenElse(hn::Gt(y, x), hn::Sub(hn::Set(d, std::numbers::pi_v<T> / T(2)), a), a);
}

/// atan2(y, x) in (−π, π], as std::atan2 (including the sign of a zero y; x = −0 counts as
/// negative).
template <class D>
HWY_INLINE V<D> Atan2(D d, V<D> y, V<D> x) {
    using T = hn::TFromD<D>;
    const auto one = hn::Set(d, T(1));
    const auto r = Atan2Positive(d, hn::Abs(y), hn::Abs(x));
    const auto x_negative = hn::Lt(hn::CopySign(one, x), hn::Zero(d));
    const auto folded = hn::IfThenElse(x_negative, hn::Sub(hn::Set(d, std::numbers::pi_v<T>), r), r);
    return hn::CopySign(folded, y);
}

/// Below this |x| sinc uses its series (as the scalar detail::sinc).
template <class T>
inline constexpr T kSincSeries = sizeof(T) <= 4 ? T(0.05) : T(1e-3);

/// sin(x)/x by the series 1 − x²/6 + x⁴/120, for |x| < kSincSeries.
template <class D>
HWY_INLINE V<D> SincSeries(D d, V<D> x) {
    using T = hn::TFromD<D>;
    const auto x2 = hn::Mul(x, x);
    return hn::NegMulAdd(x2, hn::NegMulAdd(x2, hn::Set(d, T(1) / T(120)), hn::Set(d, T(1) / T(6))), hn::Set(d, T(1)));
}

/// sin(x)/x, 1 at 0.
template <class D>
HWY_INLINE V<D> Sinc(D d, V<D> x) {
    using T = hn::TFromD<D>;
    const auto small = hn::Lt(hn::Abs(x), hn::Set(d, kSincSeries<T>));
    return hn::IfThenElse(small, SincSeries(d, x), hn::Div(hn::Sin(d, x), x));
}

/// Outputs at least this large (bytes) are written with non-temporal stores: they would not
/// stay in the caches anyway (L2 + L3 here are a few MiB), and skipping the read-for-ownership
/// of every output line is worth up to a third of the memory traffic.
inline constexpr std::size_t kStreamBytes = std::size_t(8) << 20;

template <class Op, class D>
concept HasValid = requires(const Op& op, D d, const V<D>* in) { op.Valid(d, in); };

/// Runs `op` over the call: whole vectors through `op` in the compute type C (T itself, or
/// double for float when the call asks for it), the rest through the scalar reference. Inputs
/// marked `broadcast` are one value for all. An op may say that some lanes of a vector are
/// outside its range (`Valid`): that vector goes through the scalar reference instead.
template <class C, class T, class Op>
void Drive(const Op& op, const detail::Call<T>& c) {
    const hn::ScalableTag<C> dc;
    const hn::Rebind<T, decltype(dc)> dt;  // the same lanes, in the storage type
    const std::size_t N = hn::Lanes(dc);
    constexpr detail::Arity ar = detail::arity(Op::id);
    const std::size_t n = c.n;

    V<decltype(dc)> fixed[ar.in];
    for (unsigned k = 0; k < ar.in; ++k)
        if (c.broadcast >> k & 1u) fixed[k] = hn::Set(dc, C(c.in[k][0]));

    // Non-temporal stores need every output aligned to the vector: possible when all outputs
    // sit at the same offset within a vector (as large allocations do), after a scalar head.
    const std::size_t align = N * sizeof(T);
    bool stream = n * ar.out * sizeof(T) >= kStreamBytes;
    std::size_t i = 0;
    if (stream) {
        const auto offset = [&](unsigned k) { return reinterpret_cast<std::uintptr_t>(c.out[k]) % align; };
        for (unsigned k = 0; k < ar.out; ++k)
            stream = stream && c.out[k] && offset(k) == offset(0) && offset(k) % sizeof(T) == 0;
        if (stream) {
            i = ((align - offset(0)) % align) / sizeof(T);
            detail::run_scalar(Op::id, c, 0, i);
        }
    }
    for (; i + N <= n; i += N) {
        V<decltype(dc)> in[ar.in], out[ar.out];
        for (unsigned k = 0; k < ar.in; ++k) {
            if (c.broadcast >> k & 1u) {
                in[k] = fixed[k];
            } else if constexpr (std::is_same_v<C, T>) {
                in[k] = hn::LoadU(dc, c.in[k] + i);
            } else {
                in[k] = hn::PromoteTo(dc, hn::LoadU(dt, c.in[k] + i));
            }
        }
        if constexpr (HasValid<Op, decltype(dc)>) {
            if (!hn::AllTrue(dc, op.Valid(dc, in))) {
                detail::run_scalar(Op::id, c, i, i + N);
                continue;
            }
        }
        op(dc, in, out);
        for (unsigned k = 0; k < ar.out; ++k) {
            if (!c.out[k]) continue;
            if constexpr (std::is_same_v<C, T>) {
                if (stream)
                    hn::Stream(out[k], dc, c.out[k] + i);
                else
                    hn::StoreU(out[k], dc, c.out[k] + i);
            } else {
                const auto narrow = op.Narrow(dt, hn::DemoteTo(dt, out[k]), k);
                if (stream)
                    hn::Stream(narrow, dt, c.out[k] + i);
                else
                    hn::StoreU(narrow, dt, c.out[k] + i);
            }
        }
    }
    if (stream) std::atomic_thread_fence(std::memory_order_seq_cst);  // orders the streaming stores
    detail::run_scalar(Op::id, c, i, n);
}

/// The default for ops with nothing to fix after rounding a double result to float.
struct OpBase {
    template <class DT, class VT>
    HWY_INLINE VT Narrow(DT, VT v, unsigned) const {
        return v;
    }
};

}  // namespace orient::batch::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif  // ORIENT_BATCH_DRIVER_INL_H_
