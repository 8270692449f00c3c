// Cumulative cubic B-spline on the unit quaternions (Kim, Kim & Shin 1995), with angular
// velocity and acceleration by the product rule.
#include <orient/curves.hpp>

#include "jet.hpp"
#include "keys.hpp"
#include "numeric.hpp"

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
CurvePoint<T> CumulativeBSpline<T>::evaluate(T t) const noexcept {
    using C = detail::Compute<T>;
    using Q = Quat<C>;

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
    return detail::curve_point<T>(q, C(1) / C(dt_));
}

template class CumulativeBSpline<float>;
template class CumulativeBSpline<double>;
template class CumulativeBSpline<long double>;

}  // namespace orient
