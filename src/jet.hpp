#pragma once
// Second-order forward-mode differentiation for curve evaluation: a Jet carries a value with
// its first and second derivatives along the curve parameter, and every operation applies the
// chain and product rules. Curves written once in terms of Jets and QuatJets (Bézier by de
// Casteljau, squad) get analytic angular velocity and acceleration without a hand-derived
// formula per curve. Private to the sources.

#include <orient/curves.hpp>
#include <orient/quat.hpp>

#include "numeric.hpp"

#include <cmath>
#include <span>
#include <vector>

namespace orient::detail {

template <class C>
struct Jet {
    C v{}, d{}, dd{};  // f, f', f''

    static Jet constant(C x) { return {x, C(0), C(0)}; }
    static Jet variable(C x) { return {x, C(1), C(0)}; }
};

template <class C>
Jet<C> operator+(const Jet<C>& a, const Jet<C>& b) {
    return {a.v + b.v, a.d + b.d, a.dd + b.dd};
}
template <class C>
Jet<C> operator-(const Jet<C>& a, const Jet<C>& b) {
    return {a.v - b.v, a.d - b.d, a.dd - b.dd};
}
template <class C>
Jet<C> operator-(const Jet<C>& a) {
    return {-a.v, -a.d, -a.dd};
}
template <class C>
Jet<C> operator*(const Jet<C>& a, const Jet<C>& b) {
    return {a.v * b.v, a.d * b.v + a.v * b.d, a.dd * b.v + C(2) * a.d * b.d + a.v * b.dd};
}
template <class C>
Jet<C> operator*(C s, const Jet<C>& a) {
    return {s * a.v, s * a.d, s * a.dd};
}
template <class C>
Jet<C> operator/(const Jet<C>& a, const Jet<C>& b) {
    // q = a/b: q' = (a' − q b')/b, q'' = (a'' − 2 q' b' − q b'')/b.
    const C q = a.v / b.v;
    const C q1 = (a.d - q * b.d) / b.v;
    return {q, q1, (a.dd - C(2) * q1 * b.d - q * b.dd) / b.v};
}

// f(x) with f'(x) = f1 and f''(x) = f2 at x = a.v: (f∘a)' = f1 a', (f∘a)'' = f2 a'² + f1 a''.
template <class C>
Jet<C> chain(const Jet<C>& a, C f, C f1, C f2) {
    return {f, f1 * a.d, f2 * a.d * a.d + f1 * a.dd};
}
template <class C>
Jet<C> sin(const Jet<C>& a) {
    const C s = std::sin(a.v), c = std::cos(a.v);
    return chain(a, s, c, -s);
}
template <class C>
Jet<C> cos(const Jet<C>& a) {
    const C s = std::sin(a.v), c = std::cos(a.v);
    return chain(a, c, -s, -c);
}
template <class C>
Jet<C> sqrt(const Jet<C>& a) {  // requires a.v > 0
    // r' = a'/(2r) and r'' = a''/(2r) − r'²/r: no a^(3/2) is formed, which would underflow to 0
    // for tiny a (keys 1e-114 apart) and turn a constant a (a' = 0) into 0·∞ = NaN.
    const C r = std::sqrt(a.v);
    const C d = a.d / (C(2) * r);
    return {r, d, a.dd / (C(2) * r) - d * d / r};
}
template <class C>
Jet<C> atan2(const Jet<C>& y, const Jet<C>& x) {
    // θ' = (x y' − y x')/r², θ'' = (x y'' − y x'')/r² − 2 θ' (x x' + y y')/r².
    const C r2 = x.v * x.v + y.v * y.v;
    const C t1 = (x.v * y.d - y.v * x.d) / r2;
    const C t2 = (x.v * y.dd - y.v * x.dd) / r2 - C(2) * t1 * (x.v * x.d + y.v * y.d) / r2;
    return {std::atan2(y.v, x.v), t1, t2};
}
// sin(x)/x and its derivatives, by series near 0 (terms to x⁶, exact to rounding for |x| < 0.01).
template <class C>
Jet<C> sinc(const Jet<C>& a) {
    const C x = a.v, x2 = x * x;
    C f, f1, f2;
    if (std::fabs(x) < C(0.01)) {
        f = C(1) - x2 / C(6) + x2 * x2 / C(120) - x2 * x2 * x2 / C(5040);
        f1 = x * (C(-1) / C(3) + x2 / C(30) - x2 * x2 / C(840));
        f2 = C(-1) / C(3) + x2 / C(10) - x2 * x2 / C(168) + x2 * x2 * x2 / C(6480);
    } else {
        const C s = std::sin(x), c = std::cos(x);
        f = s / x;
        f1 = (c - f) / x;
        f2 = -f - C(2) * f1 / x;
    }
    return chain(a, f, f1, f2);
}

// A quaternion-valued function of the parameter, with its first two derivatives.
template <class C>
struct QuatJet {
    Quat<C> v, d, dd;

    static QuatJet constant(const Quat<C>& q) {
        const Quat<C> z = Quat<C>::from_xyzw(C(0), C(0), C(0), C(0));
        return {q, z, z};
    }
};

template <class C>
QuatJet<C> operator+(const QuatJet<C>& a, const QuatJet<C>& b) {
    return {a.v + b.v, a.d + b.d, a.dd + b.dd};
}
template <class C>
QuatJet<C> operator-(const QuatJet<C>& a, const QuatJet<C>& b) {
    return {a.v - b.v, a.d - b.d, a.dd - b.dd};
}
template <class C>
QuatJet<C> operator-(const QuatJet<C>& a) {
    return {-a.v, -a.d, -a.dd};
}
template <class C>
QuatJet<C> operator*(const QuatJet<C>& a, const QuatJet<C>& b) {
    return {a.v * b.v, a.d * b.v + a.v * b.d, a.dd * b.v + C(2) * (a.d * b.d) + a.v * b.dd};
}
template <class C>
QuatJet<C> operator*(const Jet<C>& s, const QuatJet<C>& a) {
    return {s.v * a.v, s.d * a.v + s.v * a.d, s.dd * a.v + C(2) * s.d * a.d + s.v * a.dd};
}
template <class C>
Jet<C> dot(const QuatJet<C>& a, const QuatJet<C>& b) {
    return {dot(a.v, b.v), dot(a.d, b.v) + dot(a.v, b.d), dot(a.dd, b.v) + C(2) * dot(a.d, b.d) + dot(a.v, b.dd)};
}

// Slerp between moving unit quaternions at a moving parameter, along the great circle from a
// to b as given — no hemisphere flip, which would make a curve jump where the moving endpoints'
// dot product changes sign (callers align their fixed points once, at build time). The sine
// formula with ω = 2 atan2(|b − a|, |b + a|), written as h·sinc(hω)/sinc(ω) so that coinciding
// endpoints stay smooth.
template <class C>
QuatJet<C> slerp(const QuatJet<C>& a, const QuatJet<C>& b, const Jet<C>& h) {
    const QuatJet<C> dm = b - a, dp = b + a;
    const Jet<C> nm2 = dot(dm, dm), np2 = dot(dp, dp);
    // |b − a| is not differentiable where it vanishes; there ω is 0 to first order and the
    // weights are 1 − h and h, whose derivatives then follow from h alone.
    const Jet<C> omega = nm2.v > C(0) ? C(2) * atan2(sqrt(nm2), sqrt(np2)) : Jet<C>::constant(C(0));
    const Jet<C> u = Jet<C>::constant(C(1)) - h;
    const Jet<C> s = sinc(omega);
    const Jet<C> wa = u * sinc(u * omega) / s, wb = h * sinc(h * omega) / s;
    return wa * a + wb * b;
}

// de Casteljau's algorithm with slerp in place of lerp (Shoemake 1985) on `controls` at
// parameter u, as a jet in u. No allocation up to degree 7.
template <class C, std::floating_point T>
QuatJet<C> de_casteljau(std::span<const Quat<T>> controls, C u) {
    constexpr std::size_t inline_size = 8;
    QuatJet<C> buffer[inline_size];
    std::vector<QuatJet<C>> heap;
    QuatJet<C>* p = buffer;
    if (controls.size() > inline_size) {
        heap.resize(controls.size());
        p = heap.data();
    }
    for (std::size_t k = 0; k < controls.size(); ++k) p[k] = QuatJet<C>::constant(convert<C>(controls[k]));
    const auto h = Jet<C>::variable(u);
    for (std::size_t level = controls.size() - 1; level > 0; --level)
        for (std::size_t k = 0; k < level; ++k) p[k] = slerp(p[k], p[k + 1], h);
    return p[0];
}

}  // namespace orient::detail

namespace orient::detail {

/// The curve point of a unit-quaternion jet whose derivatives are per unit of a parameter
/// that advances `rate` per unit time: q̇ = rate q', q̈ = rate² q''; world frame
/// ω = 2 q̇ q̄ and α = 2 (q̈ q̄ + q̇ q̄̇) (vector parts; the real parts vanish for unit q).
template <std::floating_point T, class C>
CurvePoint<T> curve_point(const QuatJet<C>& j, C rate) {
    const Quat<C> qd = rate * j.d, qdd = (rate * rate) * j.dd;
    const Quat<C> w = C(2) * (qd * conjugate(j.v));
    const Quat<C> a = C(2) * (qdd * conjugate(j.v) + qd * conjugate(qd));
    CurvePoint<T> p;
    p.rotation = convert<T>(j.v);
    p.angular_velocity = {T(w.x), T(w.y), T(w.z)};
    p.angular_acceleration = {T(a.x), T(a.y), T(a.z)};
    return p;
}

/// A curve held at its end outside its time range [t0, t1]: the rotation evaluated at the
/// clamped time, with angular velocity and acceleration 0, since a held rotation does not turn
/// (docs/design.md: a curve's rotation and its derivatives agree everywhere). NaN stays NaN.
template <std::floating_point T>
CurvePoint<T> held_outside(CurvePoint<T> p, T t, T t0, T t1) {
    if (t < t0 || t > t1) p.angular_velocity = p.angular_acceleration = Vec3<T>{T(0), T(0), T(0)};
    return p;
}

}  // namespace orient::detail

namespace orient::detail {

/// exp of the pure quaternion (0, p/2) for a vector of jets p: the unit quaternion of the
/// rotation vector p, with cos and sinc taken as analytic functions of x = |p/2|² (so that
/// p passing through 0 is smooth), by series for small x.
template <class C>
QuatJet<C> exp_rotation_vector(const Jet<C> (&p)[3]) {
    const Jet<C> h[3] = {C(0.5) * p[0], C(0.5) * p[1], C(0.5) * p[2]};
    const Jet<C> x = h[0] * h[0] + h[1] * h[1] + h[2] * h[2];
    C f, f1, f2, g, g1, g2;  // f(x) = cos √x, g(x) = sin √x / √x, and derivatives in x
    if (x.v < C(1e-3)) {
        const C y = x.v;
        f = C(1) - y / C(2) + y * y / C(24) - y * y * y / C(720);
        f1 = C(-1) / C(2) + y / C(12) - y * y / C(240);
        f2 = C(1) / C(12) - y / C(120);
        g = C(1) - y / C(6) + y * y / C(120) - y * y * y / C(5040);
        g1 = C(-1) / C(6) + y / C(60) - y * y / C(1680);
        g2 = C(1) / C(60) - y / C(840) + y * y / C(30240);
    } else {
        const C r = std::sqrt(x.v);
        f = std::cos(r);
        g = std::sin(r) / r;
        f1 = -g / C(2);
        g1 = (f - g) / (C(2) * x.v);
        f2 = -g1 / C(2);
        g2 = (f1 - g1) / (C(2) * x.v) - g1 / x.v;
    }
    const Jet<C> fw = chain(x, f, f1, f2), gs = chain(x, g, g1, g2);
    const Jet<C> vx = gs * h[0], vy = gs * h[1], vz = gs * h[2];
    return {Quat<C>::from_xyzw(vx.v, vy.v, vz.v, fw.v), Quat<C>::from_xyzw(vx.d, vy.d, vz.d, fw.d),
            Quat<C>::from_xyzw(vx.dd, vy.dd, vz.dd, fw.dd)};
}

}  // namespace orient::detail
