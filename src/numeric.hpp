#pragma once
// Private numeric helpers shared by the sources: constants split for exact argument
// reduction, sinc with its series, and the explicit-instantiation macro.

#include <orient/quat.hpp>

#include <charconv>
#include <cmath>
#include <concepts>
#include <string>
#include <limits>
#include <numbers>
#include <type_traits>

namespace orient::detail {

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
    return std::string(b, std::to_chars(b, b + sizeof b, v).ptr);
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

/// cos θ and sinc θ, rounded to T, of an angle θ known in the wider type. For float, computed
/// in double. For double, sin and cos of θ rounded to double, corrected to first order by the
/// rounding δ = θ − double(θ) (the second-order term δ²/2 is below ε²): as accurate as the
/// long double functions, at the cost of the double ones (x87 sine and cosine are ~10× slower).
template <std::floating_point T>
void cos_sinc(Wider<T> theta, T& cos_out, T& sinc_out) noexcept {
    if constexpr (sizeof(T) <= 4 || std::is_same_v<T, Wider<T>>) {
        cos_out = T(std::cos(theta));
        sinc_out = T(sinc(theta));
    } else {
        const T t = T(theta);
        const T delta = T(theta - Wider<T>(t));
        const T s = std::sin(t), c = std::cos(t);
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
