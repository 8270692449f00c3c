// Slerp and Euler-angle interpolation.
#include <orient/interpolate.hpp>

#include "numeric.hpp"

#include <cmath>

namespace orient {

namespace {

// In the compute type T of a result of type R (sines by sin_for<R>).
template <std::floating_point R, std::floating_point T>
Quat<T> slerp_in(const Quat<T>& a, const Quat<T>& b, T t, Path path) noexcept {
    // b or −b, by a multiplication rather than a branch (the hemisphere of random pairs is
    // unpredictable); d + 0 makes −0 count as +0.
    const T d = dot(a, b) + T(0);
    const T side = std::copysign(T(1), d);
    const Quat<T> bb = (path == Path::shortest ? side : -side) * b;
    const T plus2 = squared_norm(bb + a);
    if (path == Path::longest && plus2 == T(0)) {
        // bb = −a: every great circle through a and −a is a longest path. Turn about the
        // axis of a's vector part: p = a·(0, u) is a unit quaternion orthogonal to a.
        const T s = norm(a.vec());
        const Vec3<T> u = s > T(0) ? a.vec() / s : Vec3<T>{T(1), T(0), T(0)};
        const Quat<T> p = a * Quat<T>::from_scalar_vector(T(0), u);
        const T angle = std::numbers::pi_v<T> * t;
        return std::cos(angle) * a + std::sin(angle) * p;
    }
    // ω, the angle between the 4-vectors, from the half chords h = |b − a|/2 = sin(ω/2) and
    // g = |b + a|/2 = cos(ω/2), and sin ω = 2 h g (no sine call). Never acos of a dot product.
    const T minus2 = squared_norm(bb - a);
    T omega, inv;  // ω and 1/sin ω
    if constexpr (sizeof(R) <= 4) {
        // For a float result: ω/2 = atan(h/g) (or π/2 − atan(g/h)), with h/g = 4h²/√(4h²·4g²)
        // and 1/sin ω = 2/√(4h²·4g²): one square root and one division.
        const T q = std::sqrt(minus2 * plus2), qinv = T(1) / q;
        const T z = q > T(0) ? (minus2 <= plus2 ? minus2 : plus2) * qinv : T(0);
        const T half = T(detail::atan_unit_for_float(z));  // ω/2, or π/2 − ω/2
        omega = minus2 <= plus2 ? T(2) * half : std::numbers::pi_v<T> - T(2) * half;
        inv = T(2) * qinv;
    } else {
        // asin of the smaller half chord is well conditioned (argument ≤ 0.71).
        const T h = std::sqrt(minus2) / T(2), g = std::sqrt(plus2) / T(2);
        omega = h <= g ? T(2) * std::asin(h) : std::numbers::pi_v<T> - T(2) * std::asin(g > T(1) ? T(1) : g);
        inv = T(1) / (T(2) * h * g);
    }
    const T u = T(1) - t;
    T wa, wb;
    if (omega < detail::sinc_series_limit<T>) {
        // Weights u·sinc(uω)/sinc(ω) and t·sinc(tω)/sinc(ω): exact, no 0/0, as ω → 0.
        const T s = detail::sinc(omega);
        wa = u * detail::sinc(u * omega) / s;
        wb = t * detail::sinc(t * omega) / s;
    } else {
        wa = detail::sin_for<R>(u * omega) * inv;
        wb = detail::sin_for<R>(t * omega) * inv;
    }
    // One Newton step towards unit length, k = (3 − |r|²)/2: removes the rounding of the
    // weights from the norm (|r| − 1 ≤ ~1 ε after it) at the cost of five multiplications.
    const Quat<T> r = wa * a + wb * bb;
    return ((T(3) - squared_norm(r)) / T(2)) * r;
}

}  // namespace

template <std::floating_point T>
Quat<T> slerp(const Quat<T>& a, const Quat<T>& b, T t, Path path) noexcept {
    ORIENT_ASSERT(detail::unit_or_nan(a) && detail::unit_or_nan(b), "slerp: inputs must be unit quaternions");
    // float is computed in double (sines sized for a float result, numeric.hpp): the error drops
    // from ~2 ε to ~½ ε.
    using C = detail::Compute<T>;
    const Quat<C> r = slerp_in<T>(detail::convert<C>(a), detail::convert<C>(b), C(t), path);
    return detail::convert<T>(r);
}

template <std::floating_point T>
EulerAngles<T> lerp_euler(const EulerAngles<T>& a, const EulerAngles<T>& b, T t) noexcept {
    ORIENT_ASSERT(a.order == b.order, "lerp_euler: both triples must use the same convention");
    EulerAngles<T> r;
    r.order = a.order;
    for (std::size_t i = 0; i < 3; ++i) {
        const T delta = wrap_angle(b.angles[i] - a.angles[i]);
        r.angles[i] = wrap_angle(a.angles[i] + t * delta);
    }
    return r;
}

#define ORIENT_INST(T)                                                        \
    template Quat<T> slerp(const Quat<T>&, const Quat<T>&, T, Path) noexcept; \
    template EulerAngles<T> lerp_euler(const EulerAngles<T>&, const EulerAngles<T>&, T) noexcept;
ORIENT_INSTANTIATE(ORIENT_INST)
#undef ORIENT_INST

}  // namespace orient
