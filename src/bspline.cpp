// Cumulative cubic B-spline on the unit quaternions (Kim, Kim & Shin 1995), with angular
// velocity and acceleration by the product rule: uniform knots in closed form, non-uniform ones
// by the Cox–de Boor recursion (de Boor, "A Practical Guide to Splines", 1978) and its
// derivative formula.
#include <orient/curves.hpp>

#include "jet.hpp"
#include "keys.hpp"
#include "numeric.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace orient {

template <std::floating_point T>
Result<CumulativeBSpline<T>> CumulativeBSpline<T>::create(std::span<const Quat<T>> controls, T t0, T dt) {
    if (controls.size() < 4)
        return Error{ErrorCode::invalid_argument,
                     "a cubic B-spline needs at least 4 control rotations, got " + std::to_string(controls.size()), 0,
                     0};
    if (!std::isfinite(t0)) return Error{ErrorCode::invalid_argument, "start time is not finite", 0, 0};
    if (!(dt > T(0)) || !std::isfinite(dt))
        return Error{ErrorCode::invalid_argument, "knot spacing must be positive and finite", 0, 0};
    CumulativeBSpline s;
    s.t0_ = t0;
    s.dt_ = dt;
    if (auto e = detail::aligned_keys(controls, s.controls_, "control rotation")) return *e;
    for (std::size_t i = 0; i + 1 < s.controls_.size(); ++i) {
        // The short way: canonical relative rotation (w ≥ 0), so control signs do not matter.
        Quat<T> l = log(canonical(conjugate(s.controls_[i]) * s.controls_[i + 1]));
        l.w = T(0);  // unit inputs: the real part is rounding
        s.logs_.push_back(l);
    }
    return s;
}

template <std::floating_point T>
Result<CumulativeBSpline<T>> CumulativeBSpline<T>::create(std::span<const Quat<T>> controls, std::span<const T> times) {
    if (times.size() != controls.size())
        return Error{
            ErrorCode::invalid_argument,
            std::to_string(controls.size()) + " control rotations but " + std::to_string(times.size()) + " times", 0,
            0};
    if (auto e = detail::check_times(times)) return *e;
    auto s = create(controls, T(0), T(1));
    if (!s) return s;
    // u_{i+2} = t_i; the two knots beyond each end reflected (the first and last are not used
    // by any segment of the curve's range, but keep the vector whole).
    const std::size_t n = times.size();
    std::vector<T>& u = s.value().knots_;
    u.resize(n + 4);
    for (std::size_t i = 0; i < n; ++i) u[i + 2] = times[i];
    u[1] = T(2) * u[2] - u[3], u[0] = T(2) * u[1] - u[2];
    u[n + 2] = T(2) * u[n + 1] - u[n], u[n + 3] = T(2) * u[n + 2] - u[n + 1];
    for (T k : u)
        if (!std::isfinite(k)) return Error{ErrorCode::invalid_argument, "the times are too far apart", 0, 0};
    return s;
}

namespace {

// The cumulative basis of the cubic B-spline on knots `u` for span [u_k, u_{k+1}] at t, with
// its first and second derivatives in t: b[j] = Σ_{l ≥ k−2+j} N_{l,3}(t) for j = 0, 1, 2
// (the sum over all four is 1). N_{i,d} by the Cox–de Boor recursion; the derivatives by
// N'_{i,d} = d (N_{i,d−1} / (u_{i+d} − u_i) − N_{i+1,d−1} / (u_{i+d+1} − u_{i+1})).
template <class C, class T>
void cumulative_basis(const std::vector<T>& knots, std::size_t k, C t, C (&b)[3], C (&d1)[3], C (&d2)[3]) {
    const auto u = [&](std::size_t i) { return C(knots[i]); };
    // n[d][i − (k − 3)]: N_{i,d}(t) for i = k − 3 … k (zero where i < k − d).
    C n[4][5] = {};
    n[0][3] = 1;
    for (std::size_t d = 1; d <= 3; ++d)
        for (std::size_t i = k - d; i <= k; ++i) {
            const std::size_t a = i - (k - 3);
            const C left = n[d - 1][a] == C(0) ? C(0) : (t - u(i)) / (u(i + d) - u(i)) * n[d - 1][a];
            const C right =
                n[d - 1][a + 1] == C(0) ? C(0) : (u(i + d + 1) - t) / (u(i + d + 1) - u(i + 1)) * n[d - 1][a + 1];
            n[d][a] = left + right;
        }
    // First derivatives of the degree-2 and degree-3 functions, then the second of degree 3.
    const auto slope = [&](const C* lower, std::size_t d, std::size_t i) {
        const std::size_t a = i - (k - 3);
        return C(d) * (lower[a] / (u(i + d) - u(i)) - lower[a + 1] / (u(i + d + 1) - u(i + 1)));
    };
    C n2d[5] = {}, n3d[4], n3dd[4];
    for (std::size_t i = k - 3; i <= k; ++i) n2d[i - (k - 3)] = slope(n[1], 2, i);
    for (std::size_t i = k - 3; i <= k; ++i) {
        n3d[i - (k - 3)] = slope(n[2], 3, i);
        n3dd[i - (k - 3)] = slope(n2d, 3, i);
    }
    C v = 0, dv = 0, ddv = 0;
    for (int j = 2; j >= 0; --j) {  // sums from the last function down
        v += n[3][j + 1], dv += n3d[j + 1], ddv += n3dd[j + 1];
        b[j] = v, d1[j] = dv, d2[j] = ddv;
    }
}

}  // namespace

template <std::floating_point T>
CurvePoint<T> CumulativeBSpline<T>::evaluate(T t) const noexcept {
    using C = detail::Compute<T>;
    using Q = Quat<C>;
    if (!knots_.empty()) {
        // Span k with u_k ≤ t < u_{k+1}, k in [3, n − 1]; segment i = k − 3.
        const std::size_t n = controls_.size();
        const C tc = std::isnan(t) ? C(t) : std::fmin(std::fmax(C(t), C(knots_[3])), C(knots_[n]));
        std::size_t k = 3;
        if (!std::isnan(tc))
            k = std::clamp<std::size_t>(
                std::size_t(std::upper_bound(knots_.begin() + 3, knots_.begin() + std::ptrdiff_t(n), T(tc)) -
                            knots_.begin()) -
                    1,
                3, n - 1);
        C b[3], d1[3], d2[3];
        cumulative_basis<C>(knots_, k, tc, b, d1, d2);
        auto q = detail::QuatJet<C>::constant(detail::convert<C>(controls_[k - 3]));
        for (std::size_t j = 0; j < 3; ++j) {
            const Q om = detail::convert<C>(logs_[k - 3 + j]);
            const Q a = exp(b[j] * om);
            q = q * detail::QuatJet<C>{a, (d1[j] * om) * a, (d2[j] * om + (d1[j] * d1[j]) * (om * om)) * a};
        }
        return detail::held_outside(detail::curve_point<T>(q, C(1)), t, start_time(), end_time());
    }

    // Segment and local parameter u ∈ [0, 1].
    const C s = (C(t) - C(t0_)) / C(dt_);
    const C last = C(segments());
    const C sc = std::isnan(s) ? s : std::fmin(std::fmax(s, C(0)), last);
    std::size_t i = sc >= last ? segments() - 1 : static_cast<std::size_t>(sc);
    if (std::isnan(sc)) i = 0;
    const C u = sc - C(i);

    // Cumulative basis B̃_j(u) and its first two derivatives in u.
    const C u2 = u * u, u3 = u2 * u;
    const C b[3] = {(C(5) + C(3) * u - C(3) * u2 + u3) / C(6), (C(1) + C(3) * u + C(3) * u2 - C(2) * u3) / C(6),
                    u3 / C(6)};
    const C d1[3] = {(C(1) - u) * (C(1) - u) / C(2), (C(1) + C(2) * u - C(2) * u2) / C(2), u2 / C(2)};
    const C d2[3] = {u - C(1), C(1) - C(2) * u, u};

    // A_j = exp(B̃_j Ω_j) with A_j' = B̃_j' Ω_j A_j and A_j'' = (B̃_j'' Ω_j + B̃_j'² Ω_j²) A_j
    // (Ω_j commutes with its own exponential); the product rule does the rest.
    auto q = detail::QuatJet<C>::constant(detail::convert<C>(controls_[i]));
    for (std::size_t j = 0; j < 3; ++j) {
        const Q om = detail::convert<C>(logs_[i + j]);
        const Q a = exp(b[j] * om);
        q = q * detail::QuatJet<C>{a, (d1[j] * om) * a, (d2[j] * om + (d1[j] * d1[j]) * (om * om)) * a};
    }
    return detail::held_outside(detail::curve_point<T>(q, C(1) / C(dt_)), t, start_time(), end_time());
}

template class CumulativeBSpline<float>;
template class CumulativeBSpline<double>;
template class CumulativeBSpline<long double>;

}  // namespace orient
