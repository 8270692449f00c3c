// C² interpolating spline on SO(3) through keys at non-uniform times: cubic polynomials in
// rotation vectors per segment, with key angular velocities solved for continuity of the
// angular acceleration. Evaluation and derivatives through forward-mode jets.
#include <orient/axis_angle.hpp>
#include <orient/curves.hpp>

#include "jet.hpp"
#include "keys.hpp"
#include "numeric.hpp"
#include "segments.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace orient {

namespace {

template <class C>
using V = Vec3<C>;
template <class C>
using M = Mat3<C>;

template <class C>
M<C> skew(const V<C>& p) {
    return M<C>::from_rows(0, -p.z, p.y, p.z, 0, -p.x, -p.y, p.x, 0);
}
template <class C>
M<C> scaled(const M<C>& m, C s) {
    M<C> r;
    for (unsigned i = 0; i < 9; ++i) r.data[i] = s * m.data[i];
    return r;
}
template <class C>
M<C> plus(const M<C>& a, const M<C>& b) {
    M<C> r;
    for (unsigned i = 0; i < 9; ++i) r.data[i] = a.data[i] + b.data[i];
    return r;
}
template <class C>
M<C> inverse3(const M<C>& m) {
    M<C> c;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            const int i1 = (i + 1) % 3, i2 = (i + 2) % 3, j1 = (j + 1) % 3, j2 = (j + 2) % 3;
            c(j, i) = m(i1, j1) * m(i2, j2) - m(i1, j2) * m(i2, j1);  // adjugate (transposed cofactors)
        }
    return scaled(c, C(1) / determinant(m));
}

// Coefficients of the right Jacobian of SO(3), J(p) = I − A [p]× + B [p]×², and the inverse
// J⁻¹ = I + ½ [p]× + D [p]×², with A' and B' (derivatives in θ = |p|); series for small θ.
template <class C>
struct Jacobian {
    C a, b, da, db, d;
};
template <class C>
Jacobian<C> jacobian_coefficients(C th) {
    const C t2 = th * th;
    if (th < C(1e-2))
        return {C(0.5) - t2 / C(24) + t2 * t2 / C(720), C(1) / C(6) - t2 / C(120) + t2 * t2 / C(5040),
                th * (C(-1) / C(12) + t2 / C(180)), th * (C(-1) / C(60) + t2 / C(1260)),
                C(1) / C(12) + t2 / C(720) + t2 * t2 / C(30240)};
    const C s = std::sin(th), c = std::cos(th);
    return {(C(1) - c) / t2, (th - s) / (t2 * th), (th * s - C(2) * (C(1) - c)) / (t2 * th),
            (C(1) - c) / (t2 * th) - C(3) * (th - s) / (t2 * t2), C(1) / t2 - (C(1) + c) / (C(2) * th * s)};
}
template <class C>
M<C> jacobian(const V<C>& p) {
    const Jacobian<C> k = jacobian_coefficients(norm(p));
    const M<C> k1 = skew(p);
    return plus(plus(M<C>::identity(), scaled(k1, -k.a)), scaled(k1 * k1, k.b));
}
template <class C>
M<C> jacobian_inverse(const V<C>& p) {
    const Jacobian<C> k = jacobian_coefficients(norm(p));
    const M<C> k1 = skew(p);
    return plus(plus(M<C>::identity(), scaled(k1, C(0.5))), scaled(k1 * k1, k.d));
}
// (d/dt J(p)) ṗ for p moving at ṗ: −A' θ̇ (p × ṗ) + B' θ̇ p × (p × ṗ) + B ṗ × (p × ṗ).
template <class C>
V<C> jacobian_rate_times(const V<C>& p, const V<C>& pd) {
    const C th = norm(p);
    const Jacobian<C> k = jacobian_coefficients(th);
    const C thd = th > C(0) ? dot(p, pd) / th : C(0);
    const V<C> pxpd = cross(p, pd);
    return (-k.da * thd) * pxpd + (k.db * thd) * cross(p, pxpd) + k.b * cross(pd, pxpd);
}

}  // namespace

template <std::floating_point T>
Result<InterpolatingSpline<T>> InterpolatingSpline<T>::create(std::span<const Quat<T>> keys, std::span<const T> times,
                                                              const SplineEnds<T>& ends) {
    using C = detail::Compute<T>;
    const std::size_t n = keys.size();
    if (n < 2)
        return Error{ErrorCode::invalid_argument, "a spline needs at least 2 keys, got " + std::to_string(n), 0, 0};
    if (times.size() != n)
        return Error{ErrorCode::invalid_argument,
                     std::to_string(n) + " keys but " + std::to_string(times.size()) + " times", 0, 0};
    InterpolatingSpline s;
    if (auto e = detail::check_times(times)) return *e;
    if (auto e = detail::aligned_keys(keys, s.keys_)) return *e;
    for (const auto& w : {ends.start_velocity, ends.end_velocity})
        if (w && !std::isfinite(w->x + w->y + w->z))
            return Error{ErrorCode::invalid_argument, "end angular velocity is not finite", 0, 0};
    s.times_.assign(times.begin(), times.end());

    // Relative rotation vectors r_i (|r| < π), segment lengths, Jacobians.
    std::vector<V<C>> r(n - 1);
    std::vector<C> dt(n - 1);
    std::vector<M<C>> J(n - 1), Jinv(n - 1);
    for (std::size_t i = 0; i + 1 < n; ++i) {
        const Quat<C> qa = Quat<C>::from_xyzw(C(s.keys_[i].x), C(s.keys_[i].y), C(s.keys_[i].z), C(s.keys_[i].w));
        const Quat<C> qb =
            Quat<C>::from_xyzw(C(s.keys_[i + 1].x), C(s.keys_[i + 1].y), C(s.keys_[i + 1].z), C(s.keys_[i + 1].w));
        r[i] = to_rotation_vector(canonical(conjugate(qa) * qb)).vector;
        if (!(norm(r[i]) < std::numbers::pi_v<C> * C(0.999)))
            return detail::key_error(i + 1, "turns by π or more from the previous key: the shorter way is undefined");
        dt[i] = C(s.times_[i + 1]) - C(s.times_[i]);
        J[i] = jacobian(r[i]);
        Jinv[i] = jacobian_inverse(r[i]);
    }
    const auto body = [&](std::size_t i, const Vec3<T>& w) {
        const Quat<C> q = Quat<C>::from_xyzw(C(s.keys_[i].x), C(s.keys_[i].y), C(s.keys_[i].z), C(s.keys_[i].w));
        return rotate(conjugate(q), V<C>{C(w.x), C(w.y), C(w.z)});
    };

    // Unknown body velocities ω_i. Row i of the block-tridiagonal system L_i ω_{i−1} + D_i ω_i
    // + U_i ω_{i+1} = rhs_i: continuity of angular acceleration at inner keys, the end
    // conditions in the first and last rows. The term c = (d/dt J) ṗ at segment ends depends
    // on ω and is iterated.
    std::vector<V<C>> w(n, V<C>{}), c(n - 1, V<C>{});
    const bool fixed0 = ends.start_velocity.has_value(), fixed1 = ends.end_velocity.has_value();
    std::vector<M<C>> L(n), D(n), U(n);
    std::vector<V<C>> rhs(n);
    const M<C> I = M<C>::identity(), Z{};
    for (int iter = 0; iter < 100; ++iter) {
        for (std::size_t i = 0; i < n; ++i) {
            L[i] = Z, U[i] = Z;
            if (i == 0) {
                if (fixed0) {
                    D[i] = I, rhs[i] = body(0, *ends.start_velocity);
                } else {  // natural: p̈_0(0) = 0
                    D[i] = scaled(I, C(4) / dt[0]), U[i] = scaled(Jinv[0], C(2) / dt[0]);
                    rhs[i] = (C(6) / (dt[0] * dt[0])) * r[0];
                }
            } else if (i + 1 == n) {
                if (fixed1) {
                    D[i] = I, rhs[i] = body(n - 1, *ends.end_velocity);
                } else {  // natural: J p̈(Δ) + c = 0
                    const C h = dt[i - 1];
                    L[i] = scaled(J[i - 1], C(2) / h), D[i] = scaled(I, C(4) / h);
                    rhs[i] = (C(6) / (h * h)) * r[i - 1] - c[i - 1];
                }
            } else {
                const C h0 = dt[i - 1], h1 = dt[i];
                L[i] = scaled(J[i - 1], C(2) / h0);
                D[i] = scaled(I, C(4) / h0 + C(4) / h1);
                U[i] = scaled(Jinv[i], C(2) / h1);
                rhs[i] = (C(6) / (h0 * h0)) * r[i - 1] + (C(6) / (h1 * h1)) * r[i] - c[i - 1];
            }
        }
        // Block Thomas algorithm.
        std::vector<M<C>> Up(n);
        std::vector<V<C>> rp(n);
        M<C> inv = inverse3(D[0]);
        Up[0] = inv * U[0], rp[0] = inv * rhs[0];
        for (std::size_t i = 1; i < n; ++i) {
            const M<C> denom = plus(D[i], scaled(L[i] * Up[i - 1], C(-1)));
            inv = inverse3(denom);
            Up[i] = inv * U[i];
            rp[i] = inv * (rhs[i] - L[i] * rp[i - 1]);
        }
        std::vector<V<C>> next(n);
        next[n - 1] = rp[n - 1];
        for (std::size_t i = n - 1; i-- > 0;) next[i] = rp[i] - Up[i] * next[i + 1];
        C change = 0, scale = 1;
        for (std::size_t i = 0; i < n; ++i) change = std::max(change, norm(next[i] - w[i])), scale = std::max(scale, norm(next[i]));
        w = next;
        for (std::size_t i = 0; i + 1 < n; ++i) c[i] = jacobian_rate_times(r[i], Jinv[i] * w[i + 1]);
        if (!std::isfinite(change)) return Error{ErrorCode::invalid_argument, "the spline equations have no solution", 0, 0};
        if (change <= C(8) * std::numeric_limits<C>::epsilon() * scale && iter > 0) break;
    }
    // Per segment: p(s) = a s + e s² + f s³ with a = ω_i, b = J⁻¹ ω_{i+1}.
    for (std::size_t i = 0; i + 1 < n; ++i) {
        const C h = dt[i];
        const V<C> a = w[i], b = Jinv[i] * w[i + 1];
        const V<C> e = (C(3) / (h * h)) * r[i] - (C(2) * a + b) / h;
        const V<C> f = (C(-2) / (h * h * h)) * r[i] + (a + b) / (h * h);
        for (const V<C>& v : {a, e, f}) s.coef_.push_back(Vec3<T>{T(v.x), T(v.y), T(v.z)});
    }
    return s;
}

template <std::floating_point T>
CurvePoint<T> InterpolatingSpline<T>::evaluate(T t, std::size_t& cursor) const noexcept {
    using C = detail::Compute<T>;
    using J = detail::Jet<C>;
    const std::size_t i = detail::find_segment(times_, t, cursor);
    const C sloc = std::isnan(t) ? C(t) : C(std::clamp(t, times_.front(), times_.back())) - C(times_[i]);
    const J s = J::variable(sloc);
    const J s2 = s * s, s3 = s2 * s;
    const Vec3<T>& a = coef_[3 * i];
    const Vec3<T>& e = coef_[3 * i + 1];
    const Vec3<T>& f = coef_[3 * i + 2];
    const J p[3] = {C(a.x) * s + C(e.x) * s2 + C(f.x) * s3, C(a.y) * s + C(e.y) * s2 + C(f.y) * s3,
                    C(a.z) * s + C(e.z) * s2 + C(f.z) * s3};
    const Quat<T>& k = keys_[i];
    const auto q = detail::QuatJet<C>::constant(Quat<C>::from_xyzw(C(k.x), C(k.y), C(k.z), C(k.w))) *
                   detail::exp_rotation_vector(p);
    return detail::curve_point<T>(q, C(1));
}

template class InterpolatingSpline<float>;
template class InterpolatingSpline<double>;
template class InterpolatingSpline<long double>;

}  // namespace orient
