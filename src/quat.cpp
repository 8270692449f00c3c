// Transcendental functions of quaternions and the rotation-aware comparisons.
#include <orient/quat.hpp>

#include "numeric.hpp"

#include <cmath>

namespace orient {

template <std::floating_point T>
Quat<T> exp(const Quat<T>& q) noexcept {
    const Vec3<T> v = q.vec();
    T c, sinc;
    detail::cos_sinc_of_length(v.x, v.y, v.z, c, sinc);
    const T e = std::exp(q.w);
    const T k = e * sinc;
    return Quat<T>::from_wxyz(e * c, k * v.x, k * v.y, k * v.z);
}

template <std::floating_point T>
Quat<T> log(const Quat<T>& q) noexcept {
    const Vec3<T> v = q.vec();
    using W = detail::Wider<T>;
    const W s = detail::wide_norm(v.x, v.y, v.z);
    // ln|q| = ½ ln(|q|²) = ½ log1p(|q|² − 1): the subtraction is exact near 1, where unit
    // quaternions live, so the tiny real part is accurate.
    const T lnorm = T(0.5) * std::log1p(squared_norm(q) - T(1));
    if (s == W(0)) {
        if (q.w < T(0)) return Quat<T>::from_wxyz(lnorm, std::numbers::pi_v<T>, T(0), T(0));
        return Quat<T>::from_wxyz(lnorm, T(0), T(0), T(0));
    }
    // atan2(|v|, w)/|v| and its products in the wider type, rounded once.
    const W k = detail::atan2_for<T>(s, W(q.w)) / s;
    return Quat<T>::from_wxyz(lnorm, T(k * v.x), T(k * v.y), T(k * v.z));
}

template <std::floating_point T>
Quat<T> pow(const Quat<T>& q, T t) noexcept {
    ORIENT_ASSERT(detail::unit_or_nan(q), "pow: q must be a unit quaternion");
    const Quat<T> l = log(q);
    return exp(Quat<T>::from_wxyz(t * l.w, t * l.x, t * l.y, t * l.z));
}

template <std::floating_point T>
T angular_distance(const Quat<T>& a, const Quat<T>& b) noexcept {
    ORIENT_ASSERT(detail::unit_or_nan(a) && detail::unit_or_nan(b),
                  "angular_distance: inputs must be unit quaternions");
    // float is computed in double (and rounded once). With b' on a's side, |a − b'| ≤ |a + b'|,
    // so atan2(|a − b'|, |a + b'|) = atan(√(|a − b'|²/|a + b'|²)): one square root, and the
    // argument is in [0, 1] (for a float result, atan_unit_for_float needs no octant).
    using C = detail::Compute<T>;
    const Quat<C> ac = detail::convert<C>(a), bc = detail::convert<C>(b);
    const Quat<C> bb = dot(ac, bc) < C(0) ? -bc : bc;
    const C r = std::sqrt(squared_norm(ac - bb) / squared_norm(ac + bb));
    if constexpr (sizeof(T) <= 4)
        return T(C(4) * detail::atan_unit_for_float(r > C(1) ? C(1) : r));  // NaN stays NaN
    else
        return C(4) * std::atan(r);
}

template <std::floating_point T>
bool approx_equal(const Quat<T>& a, const Quat<T>& b, T tolerance) noexcept {
    return angular_distance(a, b) <= tolerance;
}

#define ORIENT_INST(T)                                                    \
    template Quat<T> exp(const Quat<T>&) noexcept;                        \
    template Quat<T> log(const Quat<T>&) noexcept;                        \
    template Quat<T> pow(const Quat<T>&, T) noexcept;                     \
    template T angular_distance(const Quat<T>&, const Quat<T>&) noexcept; \
    template bool approx_equal(const Quat<T>&, const Quat<T>&, T) noexcept;
ORIENT_INSTANTIATE(ORIENT_INST)
#undef ORIENT_INST

}  // namespace orient
