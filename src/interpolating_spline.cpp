// C² interpolating spline on SO(3) through keys at non-uniform times: cubic polynomials in
// rotation vectors per segment, centred on the segment's geodesic midpoint, with key angular
// velocities solved for continuity of the angular acceleration. Evaluation and derivatives through forward-mode jets.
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
                                                              const SplineEnds<T>& ends, SplineForm form) {
    using C = detail::Compute<T>;
    const std::size_t n = keys.size();
    InterpolatingSpline s;
    s.outside_ = form.outside;
    if (auto e = detail::check_keyed("a spline", keys, times, s.keys_)) return *e;
    if (form.frame == SegmentFrame::midpoint)
        if (auto e = detail::check_below_half_turns<T>(s.keys_)) return *e;
    for (const auto& w : {ends.start_velocity, ends.end_velocity})
        if (w && !std::isfinite(w->x + w->y + w->z))
            return Error{ErrorCode::invalid_argument, "end angular velocity is not finite", 0, 0};
    s.times_.assign(times.begin(), times.end());

    // Segment i is centred on the geodesic midpoint M_i of its two keys (the normalised sum of
    // the aligned quaternions), in exponential coordinates that run from p0_i = log(M_i⁻¹ R_i)
    // to p1_i = log(M_i⁻¹ R_{i+1}) = −p0_i. Centring on the midpoint rather than on the first key
    // makes the construction the same read forwards or backwards in time (time reversal swaps p0
    // and p1 and negates the velocities; every equation below maps onto itself).
    std::vector<V<C>> p0(n - 1), p1(n - 1);
    std::vector<C> dt(n - 1);
    std::vector<M<C>> J0(n - 1), J1(n - 1), Jinv0(n - 1), Jinv1(n - 1);
    for (std::size_t i = 0; i + 1 < n; ++i) {
        const Quat<C> qa = detail::convert<C>(s.keys_[i]), qb = detail::convert<C>(s.keys_[i + 1]);
        // The midpoint of keys half a turn apart is undefined (refused below, before the loop);
        // anchored at the first key, the segment takes the turn of canonical(R_i⁻¹ R_{i+1}),
        // whichever way a half turn goes.
        // With SegmentFrame::start the "midpoint" is the first key, so p0 = 0 exactly.
        const Quat<T> mid =
            form.frame == SegmentFrame::start ? s.keys_[i] : normalize(detail::convert<T>(normalize(qa + qb)));
        s.mid_.push_back(mid);
        const Quat<C> mc = detail::convert<C>(mid);
        p0[i] = to_rotation_vector(canonical(conjugate(mc) * qa)).vector;
        p1[i] = to_rotation_vector(canonical(conjugate(mc) * qb)).vector;
        dt[i] = C(s.times_[i + 1]) - C(s.times_[i]);
        J0[i] = jacobian(p0[i]), J1[i] = jacobian(p1[i]);
        Jinv0[i] = jacobian_inverse(p0[i]), Jinv1[i] = jacobian_inverse(p1[i]);
    }
    const auto body = [&](std::size_t i, const Vec3<T>& w) {
        return rotate(conjugate(detail::convert<C>(s.keys_[i])), V<C>{C(w.x), C(w.y), C(w.z)});
    };

    // Unknown body velocities ω_i; on segment i the cubic p has end slopes a_i = J(p0_i)⁻¹ ω_i
    // and b_i = J(p1_i)⁻¹ ω_{i+1}, so its body angular accelerations at the two ends are
    //   α_start_i = (6/h²) J(p0) d − (4/h) ω_i − (2/h) J(p0) J(p1)⁻¹ ω_{i+1} + c_start_i,
    //   α_end_i   = −(6/h²) J(p1) d + (2/h) J(p1) J(p0)⁻¹ ω_i + (4/h) ω_{i+1} + c_end_i,
    // with d = p1 − p0 and c = (d/dt J(p)) ṗ at the ends. Row i of the block-tridiagonal system
    // L_i ω_{i−1} + D_i ω_i + U_i ω_{i+1} = rhs_i: α_end_{i−1} = α_start_i at inner keys, the end
    // conditions in the first and last rows. The c terms are quadratic in ω, and row i's depend
    // on ω_i alone (c_end of segment i − 1 and c_start of segment i), so the system is
    //   F_i(ω) = L_i ω_{i−1} + D_i ω_i + U_i ω_{i+1} − r_i + g_i(ω_i) = 0,  g_i = c_end_{i−1} − c_start_i,
    // solved by Newton's method from the linear solution (g = 0): each step solves the
    // block-tridiagonal system with D_i + G_i, G_i = ∂g_i/∂ω_i, which for a quadratic g is exact
    // by polarisation, G δ = g(ω + δ) − g(ω) − g(δ). (A fixed-point iteration on the c terms, as
    // before, diverged where neighbouring segments' rates differ by orders of magnitude: keys
    // 0.5 rad apart at 1 ms next to 0.25 s.)
    const bool fixed0 = ends.start_velocity.has_value(), fixed1 = ends.end_velocity.has_value();
    std::vector<M<C>> L(n), D(n), U(n);
    std::vector<V<C>> r(n);
    const M<C> I = M<C>::identity(), Z{};
    const auto fixed = [&](std::size_t i) { return (i == 0 && fixed0) || (i + 1 == n && fixed1); };
    for (std::size_t i = 0; i < n; ++i) {
        L[i] = Z, U[i] = Z, D[i] = Z, r[i] = V<C>{};
        if (i > 0) {  // the end of segment i − 1
            const std::size_t k = i - 1;
            const C h = dt[k];
            L[i] = scaled(J1[k] * Jinv0[k], C(2) / h);
            D[i] = scaled(I, C(4) / h);
            r[i] = (C(6) / (h * h)) * (J1[k] * (p1[k] - p0[k]));
        }
        if (i + 1 < n) {  // the start of segment i
            const C h = dt[i];
            U[i] = scaled(J0[i] * Jinv1[i], C(2) / h);
            D[i] = plus(D[i], scaled(I, C(4) / h));
            r[i] = r[i] + (C(6) / (h * h)) * (J0[i] * (p1[i] - p0[i]));
        }
        // Natural ends (α = 0 there) are the one-sided rows above; given velocities replace them.
        if (fixed(i)) {
            L[i] = Z, U[i] = Z, D[i] = I;
            r[i] = body(i, i == 0 ? *ends.start_velocity : *ends.end_velocity);
        }
    }
    // g_i(v) for row i at ω_i = v.
    const auto g = [&](std::size_t i, const V<C>& v) {
        V<C> out{};
        if (fixed(i)) return out;
        if (i > 0) out = out + jacobian_rate_times(p1[i - 1], Jinv1[i - 1] * v);
        if (i + 1 < n) out = out - jacobian_rate_times(p0[i], Jinv0[i] * v);
        return out;
    };
    // Block Thomas algorithm: solves L_i x_{i−1} + diag_i x_i + U_i x_{i+1} = b_i.
    const auto solve = [&](const std::vector<M<C>>& diag, const std::vector<V<C>>& b) {
        std::vector<M<C>> Up(n);
        std::vector<V<C>> rp(n), x(n);
        M<C> inv = inverse3(diag[0]);
        Up[0] = inv * U[0], rp[0] = inv * b[0];
        for (std::size_t i = 1; i < n; ++i) {
            inv = inverse3(plus(diag[i], scaled(L[i] * Up[i - 1], C(-1))));
            Up[i] = inv * U[i];
            rp[i] = inv * (b[i] - L[i] * rp[i - 1]);
        }
        x[n - 1] = rp[n - 1];
        for (std::size_t i = n - 1; i-- > 0;) x[i] = rp[i] - Up[i] * x[i + 1];
        return x;
    };
    std::vector<V<C>> w = solve(D, r);
    constexpr int max_iterations = 60;  // quadratic convergence: a handful of steps
    bool converged = false;
    C last_change = std::numeric_limits<C>::infinity();
    std::vector<M<C>> DG(n);
    std::vector<V<C>> minus_f(n);
    for (int iter = 0; iter < max_iterations && !converged; ++iter) {
        for (std::size_t i = 0; i < n; ++i) {
            const V<C> gi = g(i, w[i]);
            M<C> G;
            for (int k = 0; k < 3; ++k) {
                V<C> e{};
                (k == 0 ? e.x : k == 1 ? e.y : e.z) = C(1);
                const V<C> col = g(i, w[i] + e) - gi - g(i, e);
                G(0, k) = col.x, G(1, k) = col.y, G(2, k) = col.z;
            }
            DG[i] = plus(D[i], G);
            V<C> f = D[i] * w[i] + gi - r[i];
            if (i > 0) f = f + L[i] * w[i - 1];
            if (i + 1 < n) f = f + U[i] * w[i + 1];
            minus_f[i] = C(-1) * f;
        }
        const std::vector<V<C>> delta = solve(DG, minus_f);
        C change = 0, scale = 1;
        for (std::size_t i = 0; i < n; ++i) {
            w[i] = w[i] + delta[i];
            change = std::max(change, norm(delta[i])), scale = std::max(scale, norm(w[i]));
        }
        if (!std::isfinite(change))
            return Error{ErrorCode::invalid_argument, "the spline equations have no solution", 0, 0};
        // Converged at 8 ε of the rates, or where the steps stop shrinking at the rounding floor.
        converged = change <= C(8) * std::numeric_limits<C>::epsilon() * scale ||
            (iter > 2 && change >= last_change && change <= C(1e-9) * scale);
        last_change = change;
    }
    if (!converged)
        return Error{ErrorCode::invalid_argument,
                     "the spline equations did not converge: consecutive keys turn too far (near π) for a C² spline", 0,
                     0};
    // Per segment, the cubic in Hermite form over u ∈ [0, 1]: its end values p0, p1 and end
    // slopes in u, h·a and h·b (the basis is exactly 1 and 0 at the ends, so the keys are hit
    // to the rounding of Exp).
    for (std::size_t i = 0; i + 1 < n; ++i) {
        const V<C> ha = dt[i] * (Jinv0[i] * w[i]), hb = dt[i] * (Jinv1[i] * w[i + 1]);
        for (const V<C>& v : {p0[i], p1[i], ha, hb}) s.coef_.push_back(Vec3<T>{T(v.x), T(v.y), T(v.z)});
    }
    return s;
}

template <std::floating_point T>
CurvePoint<T> InterpolatingSpline<T>::evaluate(T t, std::size_t& cursor) const noexcept {
    using C = detail::Compute<T>;
    using J = detail::Jet<C>;
    const auto [i, uloc] = detail::locate<C>(times_, t, cursor, outside_ == Outside::extend);
    const C h = C(times_[i + 1]) - C(times_[i]);
    const J u = J::variable(uloc), one = J::constant(C(1));
    const J u2 = u * u, u3 = u2 * u;
    const J basis[4] = {C(2) * u3 - C(3) * u2 + one, C(3) * u2 - C(2) * u3, u3 - C(2) * u2 + u, u3 - u2};
    const Vec3<T>* k = &coef_[4 * i];  // p0, p1, h·a, h·b
    const auto poly = [&](T Vec3<T>::*c) {
        return C(k[0].*c) * basis[0] + C(k[1].*c) * basis[1] + C(k[2].*c) * basis[2] + C(k[3].*c) * basis[3];
    };
    const J p[3] = {poly(&Vec3<T>::x), poly(&Vec3<T>::y), poly(&Vec3<T>::z)};
    const auto q = detail::QuatJet<C>::constant(detail::convert<C>(mid_[i])) * detail::exp_rotation_vector(p);
    const CurvePoint<T> point = detail::curve_point<T>(q, C(1) / h);
    return outside_ == Outside::extend ? point : detail::held_outside(point, t, this->start_time(), this->end_time());
}

template class InterpolatingSpline<float>;
template class InterpolatingSpline<double>;
template class InterpolatingSpline<long double>;

}  // namespace orient
