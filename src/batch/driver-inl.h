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
#include <utility>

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

/// sin x and cos x: lanes within ±π/2 (the common case for half-angles and slerp weights)
/// without reduction, the others through it. Chosen per lane, so that a lane's result depends
/// on its own value only, never on its neighbours'; the vector computes both only when it
/// holds both kinds.
template <class D>
HWY_INLINE void SinCosAny(D d, V<D> x, V<D>& sin_out, V<D>& cos_out) {
    using T = hn::TFromD<D>;
    const auto direct = hn::Le(hn::Abs(x), hn::Set(d, std::numbers::pi_v<T> / T(2)));
    if (hn::AllTrue(d, direct)) return SinCosHalfTurn(d, x, sin_out, cos_out);
    SinCos(d, x, sin_out, cos_out);
    if (hn::AllFalse(d, direct)) return;
    V<D> s, c;
    SinCosHalfTurn(d, x, s, c);
    sin_out = hn::IfThenElse(direct, s, sin_out), cos_out = hn::IfThenElse(direct, c, cos_out);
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

/// f(integral_constant<0>), …, f(integral_constant<kCount − 1>): a loop whose index is a
/// compile-time constant in the body.
template <std::size_t kCount, class F>
HWY_INLINE void Unroll(F&& f) {
    [&]<std::size_t... I>(std::index_sequence<I...>) { (f(std::integral_constant<std::size_t, I>{}), ...); }
    (std::make_index_sequence<kCount>{});
}

/// N rows of nine (3×3 matrices, row-major) into nine vectors of one entry each, and back, by
/// two rounds of three-way de-interleaving: the rows of the N matrices are 3N triples, whose
/// first members, in order, interleave entries 0, 3 and 6 of the matrices (second members: 1, 4,
/// 7; third: 2, 5, 8). Highway's interleaved loads and stores use shuffles within the
/// registers; gathers and scatters, their alternative, took 2.6 times as long here
/// (docs/performance.md, "Structure of arrays, and rows").
template <class D>
HWY_INLINE void LoadRows9(D d, const hn::TFromD<D>* HWY_RESTRICT p, V<D>* m) {
    using T = hn::TFromD<D>;
    const std::size_t N = hn::Lanes(d);
    T first[3 * hn::MaxLanes(d)], second[3 * hn::MaxLanes(d)], third[3 * hn::MaxLanes(d)];
    for (std::size_t c = 0; c < 3; ++c) {
        V<D> a, b, e;
        hn::LoadInterleaved3(d, p + 3 * N * c, a, b, e);
        hn::StoreU(a, d, first + N * c), hn::StoreU(b, d, second + N * c), hn::StoreU(e, d, third + N * c);
    }
    hn::LoadInterleaved3(d, first, m[0], m[3], m[6]);
    hn::LoadInterleaved3(d, second, m[1], m[4], m[7]);
    hn::LoadInterleaved3(d, third, m[2], m[5], m[8]);
}
template <class D>
HWY_INLINE void StoreRows9(D d, const V<D>* m, hn::TFromD<D>* HWY_RESTRICT p) {
    using T = hn::TFromD<D>;
    const std::size_t N = hn::Lanes(d);
    T first[3 * hn::MaxLanes(d)], second[3 * hn::MaxLanes(d)], third[3 * hn::MaxLanes(d)];
    hn::StoreInterleaved3(m[0], m[3], m[6], d, first);
    hn::StoreInterleaved3(m[1], m[4], m[7], d, second);
    hn::StoreInterleaved3(m[2], m[5], m[8], d, third);
    for (std::size_t c = 0; c < 3; ++c)
        hn::StoreInterleaved3(hn::LoadU(d, first + N * c), hn::LoadU(d, second + N * c), hn::LoadU(d, third + N * c), d,
                              p + 3 * N * c);
}

/// Drive's loop over whole passes of kUnroll vectors from element i; returns where it stopped.
/// Compile-time choices, so that the loop has no per-component branch and its vectors stay in
/// registers: kShared, the last input is one value for every element (the t of nlerp/slerp);
/// kStores, how many outputs are written (an optional last output may be absent); kStream,
/// non-temporal stores; kInterleaved, the groups wider than one component are rows in memory
/// (Quat, Vec3, Mat3 arrays), read and written with Highway's interleaved loads and stores.
template <class C, unsigned kUnroll, bool kStream, bool kShared, unsigned kStores, bool kInterleaved, class T, class Op>
HWY_INLINE std::size_t Pass(const Op& shared_op, const detail::Call<T>& c, std::size_t i) {
    // A local copy: the compiler then knows that the output stores cannot change the op's
    // parameters (polynomial coefficients, say), and keeps them out of the loop.
    const Op op = shared_op;
    const hn::ScalableTag<C> dc;
    const hn::Rebind<T, decltype(dc)> dt;  // the same lanes, in the storage type
    using VC = V<decltype(dc)>;
    using VT = V<decltype(dt)>;
    const std::size_t N = hn::Lanes(dc), n = c.n;
    constexpr detail::Arity ar = detail::arity(Op::id);
    constexpr detail::Groups gr = detail::groups(Op::id);
    const auto widen = [&](VT v) {
        if constexpr (std::is_same_v<C, T>)
            return v;
        else
            return hn::PromoteTo(dc, v);
    };
    const auto narrow = [&](VC v, unsigned k) {
        if constexpr (std::is_same_v<C, T>)
            return v;
        else
            return op.Narrow(dt, hn::DemoteTo(dt, v), k);
    };
    VC shared = hn::Zero(dc);
    if constexpr (kShared) shared = hn::Set(dc, C(c.in[ar.in - 1][0]));
    // Lanes outside the op's range (Valid), and only those, are replaced by the scalar
    // reference's results before the stores (which may overwrite the inputs, in place).
    const auto patch = [&](VC* r, std::size_t at, VC valid) {
        C lanes[ar.out][hn::MaxLanes(dc)], flags[hn::MaxLanes(dc)];
        hn::StoreU(valid, dc, flags);
        for (unsigned k = 0; k < ar.out; ++k) hn::StoreU(r[k], dc, lanes[k]);
        for (std::size_t lane = 0; lane < N; ++lane) {
            if (flags[lane] != C(0)) continue;
            detail::Call<T> one = c;
            one.n = 1;
            for (unsigned k = 0; k < ar.in; ++k) one.in[k] = c.in[k] + (at + lane) * c.in_step[k];
            T result[ar.out];
            for (unsigned k = 0; k < ar.out; ++k) one.out[k] = &result[k], one.out_step[k] = 1;
            detail::run_scalar(Op::id, one, 0, 1);
            for (unsigned k = 0; k < ar.out; ++k) lanes[k][lane] = C(result[k]);
            ++detail::fallback_elements;
        }
        for (unsigned k = 0; k < ar.out; ++k) r[k] = hn::LoadU(dc, lanes[k]);
    };
    for (; i + kUnroll * N <= n; i += kUnroll * N) {
        VC out[kUnroll][ar.out];
        for (unsigned u = 0; u < kUnroll; ++u) {
            const std::size_t at = i + u * N;
            VC in[ar.in];
            Unroll<std::size(gr.in)>([&](auto g) {
                constexpr std::size_t G = decltype(g)::value;
                constexpr unsigned W = detail::groups(Op::id).in[G];
                constexpr unsigned K = detail::first_component(detail::groups(Op::id).in, G);
                if constexpr (W == 0) {
                    return;
                } else if constexpr (kShared && K == ar.in - 1) {
                    in[K] = shared;
                } else if constexpr (!kInterleaved || W == 1) {
                    for (unsigned j = 0; j < W; ++j) in[K + j] = widen(hn::LoadU(dt, c.in[K + j] + at));
                } else if constexpr (W == 3) {
                    VT a, b, e;
                    hn::LoadInterleaved3(dt, c.in[K] + 3 * at, a, b, e);
                    in[K] = widen(a), in[K + 1] = widen(b), in[K + 2] = widen(e);
                } else if constexpr (W == 4) {
                    VT a, b, e, f;
                    hn::LoadInterleaved4(dt, c.in[K] + 4 * at, a, b, e, f);
                    in[K] = widen(a), in[K + 1] = widen(b), in[K + 2] = widen(e), in[K + 3] = widen(f);
                } else {
                    static_assert(W == 9);
                    VT m[9];
                    LoadRows9(dt, c.in[K] + 9 * at, m);
                    for (unsigned j = 0; j < W; ++j) in[K + j] = widen(m[j]);
                }
            });
            op(dc, in, out[u]);
            if constexpr (HasValid<Op, decltype(dc)>) {
                const auto ok = op.Valid(dc, in);
                if (!hn::AllTrue(dc, ok)) patch(out[u], at, hn::VecFromMask(dc, ok));
            }
        }
        if constexpr (!kInterleaved) {
            for (unsigned k = 0; k < kStores; ++k) {
                for (unsigned u = 0; u < kUnroll; ++u) {
                    T* p = c.out[k] + i + u * N;
                    if constexpr (kStream)
                        hn::Stream(narrow(out[u][k], k), dt, p);
                    else
                        hn::StoreU(narrow(out[u][k], k), dt, p);
                }
            }
        } else {
            static_assert(!kStream, "interleaved rows are written with ordinary stores");
            for (unsigned u = 0; u < kUnroll; ++u) {
                const std::size_t at = i + u * N;
                Unroll<std::size(gr.out)>([&](auto g) {
                    constexpr std::size_t G = decltype(g)::value;
                    constexpr unsigned W = detail::groups(Op::id).out[G];
                    constexpr unsigned K = detail::first_component(detail::groups(Op::id).out, G);
                    if constexpr (W != 0 && K < kStores) {  // the empty groups' K is past the last component
                        const VC* r = out[u] + K;
                        T* p = c.out[K];
                        if constexpr (W == 1) {
                            hn::StoreU(narrow(r[0], K), dt, p + at);
                        } else if constexpr (W == 3) {
                            hn::StoreInterleaved3(narrow(r[0], K), narrow(r[1], K + 1), narrow(r[2], K + 2), dt,
                                                  p + 3 * at);
                        } else if constexpr (W == 4) {
                            hn::StoreInterleaved4(narrow(r[0], K), narrow(r[1], K + 1), narrow(r[2], K + 2),
                                                  narrow(r[3], K + 3), dt, p + 4 * at);
                        } else {
                            static_assert(W == 9);
                            VT m[9];
                            for (unsigned j = 0; j < W; ++j) m[j] = narrow(r[j], K + j);
                            StoreRows9(dt, m, p + 9 * at);
                        }
                    }
                });
            }
        }
    }
    return i;
}

/// Elements [i, end), fewer than one vector (the tail of a call, or the head before aligned
/// streaming stores), through the same vector code as the rest, so that no result depends on
/// where its element sits in the array: the elements are copied into component arrays of one
/// vector, zeros in the unused lanes (inside every op's range), and the results copied back.
template <class C, bool kShared, unsigned kStores, class T, class Op>
HWY_INLINE void Padded(const Op& op, const detail::Call<T>& c, std::size_t i, std::size_t end) {
    constexpr std::size_t kMaxLanes = hn::MaxLanes(hn::ScalableTag<C>());
    constexpr detail::Arity ar = detail::arity(Op::id);
    if constexpr (kMaxLanes > 64) {  // scalable vectors too long for the stack: the scalar reference
        detail::run_scalar(Op::id, c, i, end);
    } else {
        const std::size_t N = hn::Lanes(hn::ScalableTag<C>()), r = end - i;
        T in[ar.in][kMaxLanes], out[ar.out][kMaxLanes];
        detail::Call<T> t = c;  // the order, the accuracy, the shared inputs
        t.n = N;
        for (unsigned k = 0; k < ar.in; ++k) {
            if (c.shared(k)) continue;  // one value for all: as it is
            for (std::size_t lane = 0; lane < N; ++lane) in[k][lane] = lane < r ? c.input(k, i + lane) : T(0);
            t.in[k] = in[k], t.in_step[k] = 1;
        }
        for (unsigned k = 0; k < ar.out; ++k)
            t.out[k] = out[k], t.out_step[k] = 1;  // an absent output: not copied back
        Pass<C, 1, false, kShared, kStores, false>(op, t, 0);
        for (unsigned k = 0; k < kStores; ++k)
            for (std::size_t lane = 0; lane < r; ++lane) c.output(k, i + lane) = out[k][lane];
    }
}

/// Runs `op` over the call: whole vectors through `op` in the compute type C (T itself, or
/// double for float when the call asks for it), a last partial vector likewise (Padded). Inputs
/// with step 0 are one value for all (only the last input, the t of nlerp and slerp,
/// can be: src/batch/api.cpp). An op may say that some lanes of a vector are outside its range
/// (`Valid`): those lanes, and only those, take the scalar reference's results.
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
    // head of fewer than one vector (possible when all sit at the same offset within a line, as
    // large allocations do), and each pass writes kUnroll consecutive vectors, one whole line,
    // per array.
    // Interleaved rows are written with ordinary stores.
    constexpr std::size_t kLine = 64, kVectorBytes = kMaxLanes * sizeof(T);
    constexpr unsigned kUnroll = kVectorBytes <= kLine && kLine % kVectorBytes == 0 ? kLine / kVectorBytes : 0;
    const bool interleaved = c.interleaved();
    bool stream =
        kUnroll >= 1 && kUnroll <= 4 && N == kMaxLanes && !interleaved && n * ar.out * sizeof(T) >= kStreamBytes;
    std::size_t head = 0;
    if (stream) {
        const auto offset = [&](unsigned k) { return reinterpret_cast<std::uintptr_t>(c.out[k]) % kLine; };
        for (unsigned k = 0; k < ar.out; ++k)
            stream = stream && c.out[k] && offset(k) == offset(0) && offset(k) % sizeof(T) == 0;
        if (stream) head = std::min(n, ((kLine - offset(0)) % kLine) / sizeof(T));
    }
    const bool shared = c.shared(ar.in - 1);
    const bool all_outputs = c.out[ar.out - 1] != nullptr;
    const auto run = [&]<bool kShared, unsigned kStores>() {
        std::size_t i = 0;
        if (interleaved) {
            i = Pass<C, 1, false, kShared, kStores, true>(op, c, 0);
        } else {
            if constexpr (kUnroll >= 1 && kUnroll <= 4) {
                if (stream) {
                    if (head > 0) Padded<C, kShared, kStores>(op, c, 0, head);
                    i = Pass<C, kUnroll, true, kShared, kStores, false>(op, c, head);
                    std::atomic_thread_fence(std::memory_order_seq_cst);  // orders the streaming stores
                }
            }
            i = Pass<C, 1, false, kShared, kStores, false>(op, c, i);  // after streaming: the rest of a line
        }
        if (i < n) Padded<C, kShared, kStores>(op, c, i, n);
    };
    if constexpr (Op::id == detail::Op::nlerp || Op::id == detail::Op::slerp) {
        shared ? run.template operator()<true, ar.out>() : run.template operator()<false, ar.out>();
    } else if constexpr (detail::optional_last_output(Op::id)) {
        all_outputs ? run.template operator()<false, ar.out>() : run.template operator()<false, ar.out - 1>();
    } else {
        run.template operator()<false, ar.out>();
    }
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
