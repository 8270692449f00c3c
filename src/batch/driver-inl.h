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
#include "numeric.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <cstdint>
#include <numbers>
#include <type_traits>

HWY_BEFORE_NAMESPACE();
namespace orient::batch::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

template <class D>
using V = hn::Vec<D>;

/// Quaternions as four vectors (x, y, z, w), and the arithmetic the kernels share.
template <class D>
struct Q {
    V<D> x, y, z, w;
};
template <class D>
HWY_INLINE Q<D> LoadQ(const V<D>* a) {
    return {a[0], a[1], a[2], a[3]};
}
template <class D>
HWY_INLINE void StoreQ(const Q<D>& q, V<D>* r) {
    r[0] = q.x, r[1] = q.y, r[2] = q.z, r[3] = q.w;
}
template <class D>
HWY_INLINE V<D> Dot(const Q<D>& a, const Q<D>& b) {
    return hn::MulAdd(a.w, b.w, hn::MulAdd(a.z, b.z, hn::MulAdd(a.y, b.y, hn::Mul(a.x, b.x))));
}
template <class D>
HWY_INLINE Q<D> Scale(V<D> s, const Q<D>& q) {
    return {hn::Mul(s, q.x), hn::Mul(s, q.y), hn::Mul(s, q.z), hn::Mul(s, q.w)};
}
// The Hamilton product: w = w1w2 − v1·v2, v = w1v2 + w2v1 + v1 × v2.
template <class D>
HWY_INLINE Q<D> Mul(const Q<D>& a, const Q<D>& b) {
    return {hn::NegMulAdd(a.z, b.y, hn::MulAdd(a.y, b.z, hn::MulAdd(a.x, b.w, hn::Mul(a.w, b.x)))),
            hn::MulAdd(a.z, b.x, hn::MulAdd(a.y, b.w, hn::NegMulAdd(a.x, b.z, hn::Mul(a.w, b.y)))),
            hn::MulAdd(a.z, b.w, hn::NegMulAdd(a.y, b.x, hn::MulAdd(a.x, b.y, hn::Mul(a.w, b.z)))),
            hn::NegMulAdd(a.z, b.z, hn::NegMulAdd(a.y, b.y, hn::NegMulAdd(a.x, b.x, hn::Mul(a.w, b.w))))};
}
template <class D>
HWY_INLINE V<D> SquaredNorm4(V<D> x, V<D> y, V<D> z, V<D> w) {
    return hn::MulAdd(w, w, hn::MulAdd(z, z, hn::MulAdd(y, y, hn::Mul(x, x))));
}
template <class D>
HWY_INLINE V<D> Norm4(V<D> x, V<D> y, V<D> z, V<D> w) {
    return hn::Sqrt(SquaredNorm4<D>(x, y, z, w));
}
/// Whether D is double lanes of AVX-512, the one double target with a 1/√x estimate (14 bits;
/// Highway 1.0 offers none for double): vsqrtpd and vdivpd on 512 bits take ~16 cycles each,
/// the estimate and two Newton steps a quarter of that.
template <class D>
constexpr bool kDoubleEstimate =
#if HWY_ARCH_X86 && HWY_TARGET <= HWY_AVX3
    sizeof(hn::TFromD<D>) == 8 && hn::MaxLanes(D()) == 8;
#else
    false;
#endif
/// 1/√n: for float lanes the hardware estimate (14 bits on AVX-512, 12 on SSE/AVX2) and one
/// Newton step, y(3 − n y²)/2, within 2 ulp; for double lanes with kDoubleEstimate the estimate
/// and two steps (14 → 28 → 56 bits), within 2 ulp; otherwise, and on the emulated targets
/// (HWY_SCALAR, HWY_EMU128: their estimate is a coarse bit trick), division and square root.
template <class D>
HWY_INLINE V<D> InvSqrt(D d, V<D> n) {
    using T = hn::TFromD<D>;
    const auto newton = [&](V<D> y) {
        return hn::Mul(hn::Mul(hn::Set(d, T(0.5)), y), hn::NegMulAdd(hn::Mul(n, y), y, hn::Set(d, T(3))));
    };
    if constexpr (sizeof(T) == 4 && HWY_TARGET != HWY_SCALAR && HWY_TARGET != HWY_EMU128) {
        return newton(hn::ApproximateReciprocalSqrt(n));
    }
#if HWY_ARCH_X86 && HWY_TARGET <= HWY_AVX3
    if constexpr (kDoubleEstimate<D>) return newton(newton(V<D>{_mm512_rsqrt14_pd(n.raw)}));
#endif
    return hn::Div(hn::Set(d, T(1)), hn::Sqrt(n));
}
/// 1/|q| for normalising: division by the square root (float lanes keep it: their one-step
/// estimate would not stay within normalize's 2 ε), except with kDoubleEstimate, where vsqrtpd
/// and vdivpd were the kernel's whole cost and InvSqrt is as accurate.
template <class D>
HWY_INLINE V<D> InvNorm4(D d, V<D> x, V<D> y, V<D> z, V<D> w) {
    using T = hn::TFromD<D>;
    if constexpr (kDoubleEstimate<D>) return InvSqrt(d, SquaredNorm4<D>(x, y, z, w));
    return hn::Div(hn::Set(d, T(1)), Norm4<D>(x, y, z, w));
}
template <class D>
HWY_INLINE V<D> Norm3(V<D> x, V<D> y, V<D> z) {
    return hn::Sqrt(hn::MulAdd(z, z, hn::MulAdd(y, y, hn::Mul(x, x))));
}

// q v q* for unit q = (u, w): t = 2 u × v, v' = v + w t + u × t (as the scalar rotate).
template <class D>
HWY_INLINE void RotateVector(D d, V<D> ux, V<D> uy, V<D> uz, V<D> w, V<D> x, V<D> y, V<D> z, V<D>* r) {
    using T = hn::TFromD<D>;
    const auto two = hn::Set(d, T(2));
    const auto tx = hn::Mul(two, hn::MulSub(uy, z, hn::Mul(uz, y)));
    const auto ty = hn::Mul(two, hn::MulSub(uz, x, hn::Mul(ux, z)));
    const auto tz = hn::Mul(two, hn::MulSub(ux, y, hn::Mul(uy, x)));
    r[0] = hn::Add(hn::MulAdd(w, tx, x), hn::MulSub(uy, tz, hn::Mul(uz, ty)));
    r[1] = hn::Add(hn::MulAdd(w, ty, y), hn::MulSub(uz, tx, hn::Mul(ux, tz)));
    r[2] = hn::Add(hn::MulAdd(w, tz, z), hn::MulSub(ux, ty, hn::Mul(uy, tx)));
}

/// atan2(y, x) for y, x ≥ 0, in [0, π/2]: Highway's atan polynomial for [0, 1] (the core of its
/// 3-ulp Atan) on the ratio min/max, so that the argument never exceeds 1 and one division
/// serves; atan2(0, 0) = 0.
template <class D>
HWY_INLINE V<D> Atan2Positive(D d, V<D> y, V<D> x) {
    using T = hn::TFromD<D>;
    const auto lo = hn::Min(y, x), hi = hn::Max(y, x);
    const auto ratio = hn::Div(lo, hn::IfThenElse(hn::Eq(hi, hn::Zero(d)), hn::Set(d, T(1)), hi));
    const auto a = hn::impl::AtanImpl<T>().AtanPoly(d, ratio);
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

/// The Taylor coefficients ±1/n! of sin (odd powers: c[i][0] for x^(2i+1)) and cos (even
/// powers: c[i][1] for x^(2i)), built at compile time; both sine/cosine kernels below use them.
template <class T>
struct TaylorSinCos {
    static constexpr std::size_t kTerms = 12;
    static constexpr std::array<std::array<T, 2>, kTerms> c = [] {
        std::array<std::array<T, 2>, kTerms> r{};
        double factorial = 1;  // (2i)!
        for (std::size_t i = 0; i < kTerms; ++i) {
            if (i > 0) factorial *= double(2 * i - 1) * double(2 * i);
            const double sign = i % 2 == 0 ? 1.0 : -1.0;
            r[i] = {T(sign / (factorial * double(2 * i + 1))), T(sign / factorial)};
        }
        return r;
    }();
};

/// π/2 in three parts for Cody & Waite's reduction: hi and mid have 12 (float) or 26 (double)
/// significant bits, so k·hi and k·mid are exact for |k| < 2¹² or 2²⁶ (no fused multiply-add
/// needed), and x − k·hi is exact near k·π/2 (Sterbenz); the sum leaves π/2 off by < 10⁻¹⁷.
template <class T>
struct HalfPi;
template <>
struct HalfPi<float> {
    static constexpr float hi = 1.57080078125f, mid = -4.453584551811218e-06f, lo = -8.705515752716053e-10f;
    static constexpr float range = 6000.0f;  // |x| below which |k| < 2¹²
};
template <>
struct HalfPi<double> {
    static constexpr double hi = 1.5707963407039642, mid = -1.3909067675399456e-08, lo = 6.123233995736766e-17;
    static constexpr double range = 1e8;  // |k| < 2²⁶
};

/// |x| ≤ HalfPi<T>::range, where SinCos keeps its accuracy.
template <class D>
HWY_INLINE auto InTrigRange(D d, V<D> x) {
    using T = hn::TFromD<D>;
    return hn::Le(hn::Abs(x), hn::Set(d, HalfPi<T>::range));
}

/// sin x and cos x with one argument reduction: x = k·π/2 + r, |r| ≤ π/4, then the Taylor
/// series of sin r and cos r (to r¹¹ and r¹² in float, r¹⁹ and r¹⁸ in double: the first
/// omitted term is below ½ ulp on |r| ≤ π/4), and the quadrant k mod 4 swaps and negates them.
/// Within about 1 ulp for |x| ≤ HalfPi<T>::range.
template <class D>
HWY_INLINE void SinCos(D d, V<D> x, V<D>& sin_out, V<D>& cos_out) {
    using T = hn::TFromD<D>;
    const auto k = hn::Round(hn::Mul(x, hn::Set(d, T(2) / std::numbers::pi_v<T>)));
    auto r = hn::NegMulAdd(k, hn::Set(d, HalfPi<T>::hi), x);
    r = hn::NegMulAdd(k, hn::Set(d, HalfPi<T>::mid), r);
    r = hn::NegMulAdd(k, hn::Set(d, HalfPi<T>::lo), r);
    const auto r2 = hn::Mul(r, r);
    // Horner from the highest term, with the Taylor coefficients of TaylorSinCos.
    constexpr std::size_t kTerms = sizeof(T) == 4 ? 6 : 10;  // sin: r, r³, …; cos: 1, r², …
    const auto& kCoefficients = TaylorSinCos<T>::c;
    auto ps = hn::Zero(d), pc = hn::Zero(d);
    for (std::size_t i = kTerms; i-- > 0;) {
        ps = hn::MulAdd(ps, r2, hn::Set(d, kCoefficients[i][0]));
        pc = hn::MulAdd(pc, r2, hn::Set(d, kCoefficients[i][1]));
    }
    const auto sr = hn::Mul(ps, r), cr = pc;
    // k mod 4 in floating point (k is a whole number well inside the exact range).
    const auto q = hn::NegMulAdd(hn::Set(d, T(4)), hn::Floor(hn::Mul(k, hn::Set(d, T(0.25)))), k);
    const auto one = hn::Set(d, T(1)), two = hn::Set(d, T(2)), three = hn::Set(d, T(3));
    const auto odd = hn::Or(hn::Eq(q, one), hn::Eq(q, three));
    const auto s = hn::IfThenElse(odd, cr, sr), c = hn::IfThenElse(odd, sr, cr);
    sin_out = hn::IfThenElse(hn::Ge(q, two), hn::Neg(s), s);
    cos_out = hn::IfThenElse(hn::Or(hn::Eq(q, one), hn::Eq(q, two)), hn::Neg(c), c);
}

/// sin x and cos x for |x| ≤ π/2 (half of an angle in [−π, π]) without argument reduction: the
/// Taylor series to x¹³ and x¹² (float) or x²¹ and x²² (double), whose first omitted terms at
/// π/2 are 7·10⁻¹⁰ and 6·10⁻⁹, or 3·10⁻¹⁸ and 4·10⁻¹⁹ — below ½ ulp. About 40 % fewer
/// operations than SinCos.
template <class D>
HWY_INLINE void SinCosHalfTurn(D d, V<D> x, V<D>& sin_out, V<D>& cos_out) {
    using T = hn::TFromD<D>;
    constexpr std::size_t kSin = sizeof(T) == 4 ? 7 : 11, kCos = sizeof(T) == 4 ? 7 : 12;
    const auto& kCoefficients = TaylorSinCos<T>::c;
    const auto x2 = hn::Mul(x, x);
    auto ps = hn::Set(d, kCoefficients[kSin - 1][0]), pc = hn::Set(d, kCoefficients[kCos - 1][1]);
    for (std::size_t i = kSin - 1; i-- > 0;) ps = hn::MulAdd(ps, x2, hn::Set(d, kCoefficients[i][0]));
    for (std::size_t i = kCos - 1; i-- > 0;) pc = hn::MulAdd(pc, x2, hn::Set(d, kCoefficients[i][1]));
    sin_out = hn::Mul(ps, x), cos_out = pc;
}

/// sin x and cos x: without reduction when every lane is within ±π/2 (the common case for
/// half-angles and slerp weights), else through the reduction.
template <class D>
HWY_INLINE void SinCosAny(D d, V<D> x, V<D>& sin_out, V<D>& cos_out) {
    using T = hn::TFromD<D>;
    if (hn::AllTrue(d, hn::Le(hn::Abs(x), hn::Set(d, std::numbers::pi_v<T> / T(2)))))
        SinCosHalfTurn(d, x, sin_out, cos_out);
    else
        SinCos(d, x, sin_out, cos_out);
}

/// sin(x)/x by the series 1 − x²/6 + x⁴/120, for |x| < orient::detail::sinc_series_limit.
template <class D>
HWY_INLINE V<D> SincSeries(D d, V<D> x) {
    using T = hn::TFromD<D>;
    const auto x2 = hn::Mul(x, x);
    return hn::NegMulAdd(x2, hn::NegMulAdd(x2, hn::Set(d, T(1) / T(120)), hn::Set(d, T(1) / T(6))), hn::Set(d, T(1)));
}

/// Outputs at least this large (bytes) are written with non-temporal stores: they would not
/// stay in the caches anyway (L2 + L3 here are a few MiB), and skipping the read-for-ownership
/// of every output line is worth up to a third of the memory traffic.
inline constexpr std::size_t kStreamBytes = std::size_t(8) << 20;

template <class Op, class D>
concept HasValid = requires(const Op& op, D d, const V<D>* in) {
    op.Valid(d, in);
};

/// Drive's loop over whole passes of kUnroll vectors from element i; returns where it stopped.
/// Compile-time choices, so that the loop has no per-component branch and its vectors stay in
/// registers: kShared, the last input is one value for every element (the t of nlerp/slerp);
/// kStores, how many outputs are written (the last of to_euler is optional); kStream,
/// non-temporal stores.
template <class C, unsigned kUnroll, bool kStream, bool kShared, unsigned kStores, class T, class Op>
HWY_INLINE std::size_t Pass(const Op& shared_op, const detail::Call<T>& c, std::size_t i) {
    // A local copy: the compiler then knows that the output stores cannot change the op's
    // parameters (polynomial coefficients, say), and keeps them out of the loop.
    const Op op = shared_op;
    const hn::ScalableTag<C> dc;
    const hn::Rebind<T, decltype(dc)> dt;  // the same lanes, in the storage type
    const std::size_t N = hn::Lanes(dc), n = c.n;
    constexpr detail::Arity ar = detail::arity(Op::id);
    const auto load = [&](unsigned k, std::size_t at) {
        if constexpr (std::is_same_v<C, T>)
            return hn::LoadU(dc, c.in[k] + at);
        else
            return hn::PromoteTo(dc, hn::LoadU(dt, c.in[k] + at));
    };
    V<decltype(dc)> shared = hn::Zero(dc);
    if constexpr (kShared) shared = hn::Set(dc, C(c.in[ar.in - 1][0]));
    for (; i + kUnroll * N <= n; i += kUnroll * N) {
        V<decltype(dc)> out[kUnroll][ar.out];
        bool done[kUnroll] = {};  // computed by the scalar reference instead
        for (unsigned u = 0; u < kUnroll; ++u) {
            const std::size_t at = i + u * N;
            V<decltype(dc)> in[ar.in];
            for (unsigned k = 0; k < ar.in; ++k) in[k] = kShared && k == ar.in - 1 ? shared : load(k, at);
            if constexpr (HasValid<Op, decltype(dc)>) {
                if (!hn::AllTrue(dc, op.Valid(dc, in))) {
                    detail::run_scalar(Op::id, c, at, at + N);
                    detail::fallback_elements += N;
                    done[u] = true;
                    continue;
                }
            }
            op(dc, in, out[u]);
        }
        for (unsigned k = 0; k < kStores; ++k) {
            for (unsigned u = 0; u < kUnroll; ++u) {
                if (done[u]) continue;
                T* p = c.out[k] + i + u * N;
                if constexpr (std::is_same_v<C, T>) {
                    if constexpr (kStream)
                        hn::Stream(out[u][k], dc, p);
                    else
                        hn::StoreU(out[u][k], dc, p);
                } else {
                    const auto narrow = op.Narrow(dt, hn::DemoteTo(dt, out[u][k]), k);
                    if constexpr (kStream)
                        hn::Stream(narrow, dt, p);
                    else
                        hn::StoreU(narrow, dt, p);
                }
            }
        }
    }
    return i;
}

/// Runs `op` over the call: whole vectors through `op` in the compute type C (T itself, or
/// double for float when the call asks for it), the rest through the scalar reference. Inputs
/// marked `broadcast` are one value for all (only the last input, the t of nlerp and slerp,
/// can be: src/batch/api.cpp). An op may say that some lanes of a vector are outside its range
/// (`Valid`): that vector goes through the scalar reference instead.
template <class C, class T, class Op>
void Drive(const Op& op, const detail::Call<T>& c) {
    constexpr std::size_t kMaxLanes = hn::MaxLanes(hn::ScalableTag<C>());
    const std::size_t N = hn::Lanes(hn::ScalableTag<C>());
    constexpr detail::Arity ar = detail::arity(Op::id);
    const std::size_t n = c.n;

    // Non-temporal stores need every output aligned to the vector, and go fast only when each
    // fills whole 64-byte lines: a write-combining buffer left part-filled when the next output
    // array's store arrives is flushed as a slow partial write (several times slower for
    // nine arrays of 32-byte stores). So when streaming, every output starts a line after a
    // scalar head (possible when all sit at the same offset within a line, as large allocations
    // do), and each pass writes kUnroll consecutive vectors, one whole line, per array.
    constexpr std::size_t kLine = 64, kVectorBytes = kMaxLanes * sizeof(T);
    constexpr unsigned kUnroll = kVectorBytes <= kLine && kLine % kVectorBytes == 0 ? kLine / kVectorBytes : 0;
    bool stream = kUnroll >= 1 && kUnroll <= 4 && N == kMaxLanes && n * ar.out * sizeof(T) >= kStreamBytes;
    std::size_t i = 0;
    if (stream) {
        const auto offset = [&](unsigned k) { return reinterpret_cast<std::uintptr_t>(c.out[k]) % kLine; };
        for (unsigned k = 0; k < ar.out; ++k)
            stream = stream && c.out[k] && offset(k) == offset(0) && offset(k) % sizeof(T) == 0;
        if (stream) {
            i = std::min(n, ((kLine - offset(0)) % kLine) / sizeof(T));
            detail::run_scalar(Op::id, c, 0, i);
        }
    }
    const bool shared = c.broadcast != 0;
    const bool all_outputs = c.out[ar.out - 1] != nullptr;
    const auto run = [&]<bool kShared, unsigned kStores>() {
        if constexpr (kUnroll >= 1 && kUnroll <= 4) {
            if (stream) return Pass<C, kUnroll, true, kShared, kStores>(op, c, i);
        }
        return Pass<C, 1, false, kShared, kStores>(op, c, i);
    };
    if constexpr (Op::id == detail::Op::nlerp || Op::id == detail::Op::slerp) {
        i = shared ? run.template operator()<true, ar.out>() : run.template operator()<false, ar.out>();
    } else if constexpr (Op::id == detail::Op::to_euler) {
        i = all_outputs ? run.template operator()<false, ar.out>() : run.template operator()<false, ar.out - 1>();
    } else {
        i = run.template operator()<false, ar.out>();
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
