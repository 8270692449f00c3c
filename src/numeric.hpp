#pragma once
// Private numeric helpers shared by the sources: constants split for exact argument
// reduction, sinc with its series, and the explicit-instantiation macro.

#include <orient/detail/charconv.hpp>
#include <orient/quat.hpp>

#include "numeric_tables.hpp"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstring>
#include <cmath>
#include <concepts>
#include <string>
#include <limits>
#include <numbers>
#include <type_traits>

/// For small helpers that return a quaternion or matrix in double: inlined, their result stays
/// in registers; called, it goes through memory, and the caller's wide reloads of the narrow
/// stores stall (store forwarding fails).
#define ORIENT_ALWAYS_INLINE [[gnu::always_inline]] inline

namespace orient::detail {

/// std::bit_cast, or memcpy where the standard library lacks it (the libc++ of Debian's
/// emscripten 3.1.6, docs/web.md).
template <class To, class From>
To bit_cast(const From& from) noexcept {
    static_assert(sizeof(To) == sizeof(From));
#if defined(__cpp_lib_bit_cast)
    return std::bit_cast<To>(from);
#else
    To to;
    std::memcpy(&to, &from, sizeof to);
    return to;
#endif
}

template <std::floating_point T>
inline constexpr T eps = std::numeric_limits<T>::epsilon();

/// 2π split as hi + lo, hi the nearest T to 2π (Cody & Waite's argument reduction): x − hi
/// is exact for x in [π, 4π] (Sterbenz), so x − hi − lo is wrapped with one rounding.
template <std::floating_point T>
struct TwoPi;
template <>
struct TwoPi<float> {
    static constexpr float hi = 6.28318548202514648f;
    static constexpr float lo = -1.7484556000744971e-07f;
};
template <>
struct TwoPi<double> {
    static constexpr double hi = 6.28318530717958623;
    static constexpr double lo = 2.4492935982947064e-16;
};
template <>
struct TwoPi<long double> {
    static constexpr long double hi = 6.283185307179586476925286766559005768L;
    static constexpr long double lo = -1.0033115225336681390734914408223563621755e-19L;
};

/// `x − k·2π` for a whole number `k`, with hi/lo so that for small k the shift adds no
/// rounding of its own.
template <std::floating_point T>
constexpr T shift_by_two_pi(T x, T k) noexcept {
    return (x - k * TwoPi<T>::hi) - k * TwoPi<T>::lo;
}

/// A wider type for the few intermediate results whose rounding would dominate an error
/// bound (a vector's length before a cosine, a cross product of nearly parallel vectors):
/// float → double, double → long double (64-bit mantissa on x86; where long double is
/// double the bound degrades gracefully to the plain computation).
template <std::floating_point T>
struct WiderT {
    using type = long double;
};
template <>
struct WiderT<float> {
    using type = double;
};
template <std::floating_point T>
using Wider = typename WiderT<T>::type;

/// Where widening costs nothing (float computed in double, whose functions are as fast), the
/// type to compute a float result in; double and long double compute in themselves.
template <std::floating_point T>
using Compute = std::conditional_t<sizeof(T) <= 4, double, T>;

/// `q` converted component by component to the type `C`: widened into a compute type, or
/// rounded back to the caller's type.
template <class C, std::floating_point T>
Quat<C> convert(const Quat<T>& q) noexcept {
    return Quat<C>::from_xyzw(C(q.x), C(q.y), C(q.z), C(q.w));
}

/// |v| computed in the wider type, then rounded once: within ½ ulp (plus a hair).
template <std::floating_point T>
Wider<T> wide_norm(T x, T y, T z) noexcept {
    using W = Wider<T>;
    return std::sqrt(W(x) * W(x) + W(y) * W(y) + W(z) * W(z));
}

/// The shortest text that reads back to `v`, for error messages.
inline std::string shortest(double v) {
    char b[32];
    return std::string(b, to_chars_shortest(b, b + sizeof b, v).ptr);
}

/// Below this |x|, `1 − x²/6 + x⁴/120` is sin(x)/x to within the rounding of T
/// (the first omitted term, x⁶/5040, is < ε/1000).
template <std::floating_point T>
inline constexpr T sinc_series_limit = sizeof(T) <= 4 ? T(0.05) : (sizeof(T) <= 8 ? T(1e-3) : T(1e-4));

/// sin(x)/x, 1 at 0, accurate to ~1 ε everywhere.
template <std::floating_point T>
T sinc(T x) noexcept {
    if (std::fabs(x) < sinc_series_limit<T>) {
        const T x2 = x * x;
        return T(1) - x2 * (T(1) / T(6) - x2 / T(120));
    }
    return std::sin(x) / x;
}

// Elementary functions for float results computed in double. The double libm functions are
// accurate to ½ ulp of double, 2²⁹ times more than a float result needs, and cost it. The ones
// below are accurate to ~2⁻³⁰ relative: that
// moves a float result by at most 2⁻⁶ ulp (when the exact value lies that close to a rounding
// boundary), at a fraction of the cost. Double results use atan2_double and sin_cos_double
// below (tables and short series, within 0.75 ulp resp. 0.55·2⁻⁵³), faster than glibc's.

// The polynomials below are evaluated by Estrin's scheme (pairs of terms, then pairs of pairs in
// powers x², x⁴, x⁸): in scalar code without fused multiply–add a Horner step is a multiply then
// an add, 8 cycles of latency each, and a loop over many values is bound by that chain;
// Estrin's depth is logarithmic.

/// sin x / x from its Taylor series to x¹², given x², for |x| ≤ π/2 (truncation below
/// (π/2)¹⁴/15! = 4.3·10⁻¹⁰, relative to sinc(π/2) = 2/π below 7·10⁻¹⁰).
inline double sinc_series(double x2) noexcept {
    const double x4 = x2 * x2, x8 = x4 * x4;
    const double p0 = 1 + x2 * (-1.0 / 6), p1 = 1.0 / 120 + x2 * (-1.0 / 5040),
                 p2 = 1.0 / 362880 + x2 * (-1.0 / 39916800);
    return (p0 + x4 * p1) + x8 * (p2 + x4 * (1.0 / 6227020800));
}

/// sin x from the series above, given x and x² (truncation below (π/2)¹⁵/15! < 7·10⁻¹⁰).
inline double sine_series(double x, double x2) noexcept { return x * sinc_series(x2); }

/// cos x from its Taylor series to x¹⁴, given x², for |x| ≤ π/2 (truncation below
/// (π/2)¹⁶/16! < 7·10⁻¹¹).
inline double cosine_series(double x2) noexcept {
    const double x4 = x2 * x2, x8 = x4 * x4;
    const double p0 = 1 + x2 * (-1.0 / 2), p1 = 1.0 / 24 + x2 * (-1.0 / 720), p2 = 1.0 / 40320 + x2 * (-1.0 / 3628800),
                 p3 = 1.0 / 479001600 + x2 * (-1.0 / 87178291200);
    return (p0 + x4 * p1) + x8 * (p2 + x4 * p3);
}

/// sin x and cos x for |x| ≤ π/2, from the series above.
inline void sin_cos_for_float(double x, double& s, double& c) noexcept {
    const double x2 = x * x;
    s = sine_series(x, x2);
    c = cosine_series(x2);
}

/// sin x for |x| ≤ π/2 (the sine series above), libm beyond.
inline double sin_for_float(double x) noexcept {
    return std::fabs(x) <= std::numbers::pi / 2 ? sine_series(x, x * x) : std::sin(x);
}

/// sin x and cos x of any x: the series above for |x| ≤ π/2, libm beyond.
inline void sin_cos_any_for_float(double x, double& s, double& c) noexcept {
    if (std::fabs(x) <= std::numbers::pi / 2) return sin_cos_for_float(x, s, c);
    s = std::sin(x), c = std::cos(x);
}

/// atan(r)/r for r in [0, 1], given s = r²: P(s), the degree-10 polynomial of scripts/fit_atan.py
/// (Chebyshev interpolant of atan(√s)/√s; relative error below 4.5·10⁻¹⁰).
inline double atan_ratio_for_float(double s) noexcept {
    const double s2 = s * s, s4 = s2 * s2, s8 = s4 * s4;
    const double p0 = 0.9999999995535287 + s * -0.33333322488815376,
                 p1 = 0.19999558098139281 + s * -0.14278576002319812,
                 p2 = 0.11050771151591994 + s * -0.087850428678489259,
                 p3 = 0.066852806456872513 + s * -0.043928399077106987,
                 p4 = 0.021912936269555677 + s * -0.0070306650337773717;
    return ((p0 + s2 * p1) + s4 * (p2 + s2 * p3)) + s8 * (p4 + s2 * 0.0010576065568867225);
}

/// atan r for r in [0, 1]: r·P(r²) with P above.
inline double atan_unit_for_float(double r) noexcept { return r * atan_ratio_for_float(r * r); }

/// atan2(y, x)/y for x, y ≥ 0, not both 0 (1/x at y = 0), for a float result, with one division:
/// with d = max(x, y) and r = min(x, y)/d, it is P(r²)/d when y ≤ x and (π/2 − r P(r²))/d
/// otherwise. (A rotation vector's length over sin(θ/2).)
inline double atan2_over_y_for_float(double y, double x) noexcept {
    const double inv = 1 / std::max(x, y);
    const double r = std::min(x, y) * inv;
    const double p = atan_ratio_for_float(r * r);
    return (y <= x ? p : std::numbers::pi / 2 - r * p) * inv;
}

/// atan2(y, x) for a float result: atan_unit_for_float(min(|x|, |y|) / max(|x|, |y|)) with the
/// octant restored; zeros, infinities and NaN go to std::atan2, so every IEEE special case is
/// its. Branch-free (the octant of random data is unpredictable).
inline double atan2_for_float(double y, double x) noexcept {
    const double ax = std::fabs(x), ay = std::fabs(y);
    if (!(ax < std::numeric_limits<double>::infinity() && ay < std::numeric_limits<double>::infinity()) ||
        (ax == 0 && ay == 0))
        return std::atan2(y, x);
    constexpr double pi = std::numbers::pi;
    static constexpr double offset[4] = {0, pi / 2, pi, pi / 2}, sign[4] = {1, -1, -1, 1};
    const unsigned octant = unsigned(ay > ax) | unsigned(std::signbit(x)) << 1;
    return std::copysign(offset[octant] + sign[octant] * atan_unit_for_float(std::min(ax, ay) / std::max(ax, ay)), y);
}

/// atan2(y, x) for double, within 0.75 ulp (tests/unit/test_numeric.cpp). With the octant folded (0 ≤ r = n/d ≤ 1 for n, d the
/// smaller and larger of |x|, |y|), atan r is a table entry plus a short series, as in fdlibm's
/// atan but with a table fine enough that the series needs five terms: c is r truncated to five
/// significant bits (16 values per binade for r in [2⁻⁸, 1], kAtanTable holds atan c as hi + lo),
/// and atan r = atan c + atan u with u = (r − c)/(1 + r c) = (n − c d)/(d + c n) ∈ [0, 1/17].
/// The numerator is formed exactly (c d split as c d_hi + c d_lo, Dekker's split of d: both
/// products are exact, and n − c d_hi is exact by Sterbenz's lemma), so u's rounding (~2 ε
/// relative) is weighted by |u|/atan r ≤ 1/13 in the result. Below r = 2⁻⁸ the quotient itself
/// is the leading term, and its rounding is taken back exactly (Dekker's product, one division
/// more): atan r = u + (n − u d)/d − u³/3 + …. The octant is restored by a two-sum with
/// π/2 or π as hi + lo, so the last rounding is the only one of the result's size. Zeros,
/// infinities, NaN and magnitudes outside [2⁻⁵⁰⁰, 2⁵⁰⁰] (where the splits could overflow or
/// lose bits) go to std::atan2.
inline double atan2_double(double y, double x) noexcept {
    const double ax = std::fabs(x), ay = std::fabs(y);
    const bool ordinary = ax <= 0x1p500 && ay <= 0x1p500 && (ax == 0 || ax >= 0x1p-500) &&
        (ay == 0 || ay >= 0x1p-500) && (ax != 0 || ay != 0);  // false for NaN
    if (!ordinary) return std::atan2(y, x);
    const bool swap = ay > ax;
    const double n = std::min(ax, ay), d = std::max(ax, ay);
    const double r = n / d;
    constexpr double split = 134217729.0;  // 2²⁷ + 1: Dekker's split into 26 + 27 bits
    const double ds = split * d, d_hi = ds - (ds - d), d_lo = d - d_hi;
    // atan r = t_hi + t_lo + s: t_hi + t_lo known early (a table entry, or the quotient), s the
    // series at the end of the longest chain, so the sums are ordered to leave s for last.
    double t_hi, t_lo, s;
    if (r >= 0x1p-8) {
        const auto bits = bit_cast<std::uint64_t>(r);
        const auto index = ((bits >> 52) - 1015) << 4 | (bits >> 48 & 15);
        const double c = bit_cast<double>(bits & ~((std::uint64_t(1) << 48) - 1));
        const double u = ((n - c * d_hi) - c * d_lo) / (d + c * n), u2 = u * u, u4 = u2 * u2;
        const double q = (-1.0 / 3 + u2 * (1.0 / 5)) + u4 * ((-1.0 / 7 + u2 * (1.0 / 9)) + u4 * (-1.0 / 11));
        t_hi = kAtanTable[index][0], t_lo = kAtanTable[index][1];
        s = u + (u * u2) * q;  // atan u to u¹¹ (the next term is below 2⁻⁶⁰ of the result)
    } else {
        const double u2 = r * r;
        const double q = (-1.0 / 3 + u2 * (1.0 / 5)) + (u2 * u2) * (-1.0 / 7 + u2 * (1.0 / 9));
        t_lo = 0;  // (n − r d)/d, the quotient's rounding; below r = 2⁻²⁷, r³/3 < ulp/4 and it is not needed
        if (r >= 0x1p-27) {
            const double rs = split * r, r_hi = rs - (rs - r), r_lo = r - r_hi;
            const double p = r * d;
            const double perr = ((r_hi * d_hi - p) + r_hi * d_lo + r_lo * d_hi) + r_lo * d_lo;
            t_lo = ((n - p) - perr) / d;
        }
        t_hi = r;
        s = (r * u2) * q;
    }
    // Octant: atan2 = offset + sign·(t_hi + t_lo + s), offset 0, π/2 or π (as hi + lo); offset ≥
    // t_hi, so the fast two-sum of offset and t_hi is exact.
    static constexpr double offset_hi[4] = {0, 0x1.921fb54442d18p0, 0x1.921fb54442d18p1, 0x1.921fb54442d18p0};
    static constexpr double offset_lo[4] = {0, 0x1.1a62633145c07p-54, 0x1.1a62633145c07p-53, 0x1.1a62633145c07p-54};
    static constexpr double sign[4] = {1, -1, -1, 1};
    const unsigned octant = unsigned(swap) | unsigned(std::signbit(x)) << 1;
    const double g = sign[octant], hi = offset_hi[octant] + g * t_hi;
    const double low = ((offset_hi[octant] - hi) + g * t_hi) + (offset_lo[octant] + g * t_lo);
    return std::copysign(hi + (low + g * s), y);
}

/// sin x and cos x for double, each within 0.55·2⁻⁵³ absolute: the last rounding (½·2⁻⁵³ for
/// results in [½, 1)) and a few hundredths from the terms added before it; relative, sine within
/// 1.35 ulp and cosine 0.62 ulp for |x| ≤ 1.5 (near its zero at π/2 only the absolute bound
/// holds); tests/unit/test_numeric.cpp. For |x| ≤ 101.5/64 (past π/2 + 1/128: every half-angle of
/// an angle in [−π, π]) the angle addition formulas from the nearest k/64, whose sine and cosine
/// kSinCosTable holds as hi + lo, and δ = |x| − k/64 (exact by Sterbenz's lemma, |δ| ≤ 1/128),
/// whose sine and cosine − 1 are four and three terms of their series. Beyond, and for NaN, libm.
/// (Shorter in latency than libm's pair, which bounds the loops that use it.)
inline void sin_cos_double(double x, double& s, double& c) noexcept {
    const double ax = std::fabs(x);
    if (!(ax <= 101.5 / 64)) {
        s = std::sin(x), c = std::cos(x);
        return;
    }
    // k = round(64|x|) by adding and subtracting 1.5·2⁵², which leaves k in the low bits (shorter
    // than a conversion to an integer and back).
    constexpr double shifter = 0x1.8p52;
    const double kx = ax * 64 + shifter, k = kx - shifter;
    const double d = ax - k * (1.0 / 64), d2 = d * d, d4 = d2 * d2;
    const double sin_d = d + (d * d2) * ((-1.0 / 6 + d2 * (1.0 / 120)) + d4 * (-1.0 / 5040));
    const double cos_d_minus_1 = d2 * ((-0.5 + d2 * (1.0 / 24)) + d4 * (-1.0 / 720));
    const double* e = kSinCosTable[bit_cast<std::uint64_t>(kx) & 127];  // sin hi, sin lo, cos hi, cos lo of k/64
    s = std::copysign(e[0] + (e[1] + (e[0] * cos_d_minus_1 + e[2] * sin_d)), x);
    c = e[2] + (e[3] + (e[2] * cos_d_minus_1 - e[0] * sin_d));
}

/// sin computed for a result of type R: the series above for float, sin_cos_double's sine for
/// double (the cosine is not computed once inlined), libm for long double.
template <std::floating_point R, std::floating_point C>
C sin_for(C x) noexcept {
    if constexpr (sizeof(R) <= 4) {
        return C(sin_for_float(double(x)));
    } else if constexpr (std::is_same_v<C, double>) {
        double s, c;
        sin_cos_double(x, s, c);
        return s;
    } else {
        return std::sin(x);
    }
}

/// sin x and cos x computed for a result of type R: the series above for float, sin_cos_double
/// for double, libm for long double.
template <std::floating_point R, std::floating_point C>
void sin_cos_for(C x, C& s, C& c) noexcept {
    if constexpr (sizeof(R) <= 4) {
        double sd, cd;
        sin_cos_any_for_float(double(x), sd, cd);
        s = C(sd), c = C(cd);
    } else if constexpr (std::is_same_v<C, double>) {
        sin_cos_double(x, s, c);
    } else {
        s = std::sin(x), c = std::cos(x);
    }
}

/// atan2 computed in C for a result of type R: atan2_for_float for float, atan2_double for
/// double, libm's for long double. (An atan of the rounded ratio, even corrected for the ratio's
/// rounding, makes double rotation vectors and Euler angles measurably less accurate.)
template <std::floating_point R, std::floating_point C>
C atan2_for(C y, C x) noexcept {
    if constexpr (sizeof(R) <= 4)
        return C(atan2_for_float(double(y), double(x)));
    else if constexpr (std::is_same_v<C, double>)
        return atan2_double(y, x);
    else
        return std::atan2(y, x);
}

/// cos θ and sinc θ, rounded to T, of the length θ = |(x, y, z)|, θ computed in the wider type
/// (its rounding, times sin θ, would otherwise dominate cos θ). For float, in double: up to
/// θ = π/2 (every principal rotation vector's half angle) from the series above in θ², with
/// neither the square root nor a division; beyond, from θ. For double, sin and cos of θ rounded
/// to double, corrected to first order by the rounding δ = θ − double(θ) (the second-order term
/// δ²/2 is below ε² while θ < 2²⁰): as accurate as the long double functions, at the cost of the
/// double ones (x87 sine and cosine are ~10× slower). Beyond 2²⁰, where δ grows with θ (it
/// reaches whole radians near 1e16, and the correction then made quaternions of norm 25), the
/// long double functions themselves.
template <std::floating_point T>
void cos_sinc_of_length(T x, T y, T z, T& cos_out, T& sinc_out) noexcept {
    using W = Wider<T>;
    const W theta2 = W(x) * W(x) + W(y) * W(y) + W(z) * W(z);
    if constexpr (sizeof(T) <= 4) {
        if (theta2 <= std::numbers::pi * std::numbers::pi / 4) {
            cos_out = T(cosine_series(theta2)), sinc_out = T(sinc_series(theta2));
            return;
        }
        const double theta = std::sqrt(theta2);
        double s, c;
        sin_cos_any_for_float(theta, s, c);
        cos_out = T(c), sinc_out = T(s / theta);
    } else if constexpr (std::is_same_v<T, W>) {
        const W theta = std::sqrt(theta2);
        cos_out = T(std::cos(theta));
        sinc_out = T(sinc(theta));
    } else {
        const W theta = std::sqrt(theta2);
        if (theta >= W(1 << 20)) {
            cos_out = T(std::cos(theta));
            sinc_out = T(std::sin(theta) / theta);
            return;
        }
        const T t = T(theta);
        const T delta = T(theta - W(t));
        T s, c;
        sin_cos_for<T>(t, s, c);
        cos_out = c - s * delta;
        sinc_out = t < sinc_series_limit<T> ? sinc(t) : (s + delta * (c - s / t)) / t;
    }
}

}  // namespace orient::detail

/// Explicitly instantiates `MACRO(T)` for float, double and long double.
#define ORIENT_INSTANTIATE(MACRO) \
    MACRO(float)                  \
    MACRO(double)                 \
    MACRO(long double)
