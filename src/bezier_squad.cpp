// Bézier curves on S³ by de Casteljau with slerp, Bézier splines through keys, and squad;
// derivatives by forward-mode jets.
#include <orient/curves.hpp>
#include <orient/interpolate.hpp>

#include "jet.hpp"
#include "keys.hpp"
#include "numeric.hpp"

#include <cmath>
#include <string>

namespace orient {

namespace {

// Parameter and segment for time t on n uniform segments from t0, clamped; NaN stays NaN.
template <class C>
std::pair<std::size_t, C> locate(C t, C t0, C dt, std::size_t n) {
    const C s = (t - t0) / dt;
    if (std::isnan(s)) return {0, s};
    const C sc = std::fmin(std::fmax(s, C(0)), C(n));
    const std::size_t i = sc >= C(n) ? n - 1 : static_cast<std::size_t>(sc);
    return {i, sc - C(i)};
}

// de Casteljau with slerp on `controls` at parameter u, as a jet in u.
template <class C, std::floating_point T>
detail::QuatJet<C> de_casteljau(std::span<const Quat<T>> controls, C u) {
    std::vector<detail::QuatJet<C>> p;
    p.reserve(controls.size());
    for (const auto& q : controls) p.push_back(detail::QuatJet<C>::constant(detail::widen<C>(q)));
    const auto h = detail::Jet<C>::variable(u);
    for (std::size_t level = p.size() - 1; level > 0; --level)
        for (std::size_t k = 0; k < level; ++k) p[k] = detail::slerp(p[k], p[k + 1], h);
    return p[0];
}

// Shoemake's "double" (p reflected through q on the great circle) and "bisect".
template <std::floating_point T>
Quat<T> reflect_through(const Quat<T>& p, const Quat<T>& q) {
    return normalize(T(2) * dot(p, q) * q - p);
}
template <std::floating_point T>
Quat<T> bisect(const Quat<T>& p, const Quat<T>& q) {
    return normalize(p + q);
}

}  // namespace

template <std::floating_point T>
Result<BezierCurve<T>> BezierCurve<T>::create(std::span<const Quat<T>> controls, T t0, T t1) {
    if (controls.size() < 2)
        return Error{ErrorCode::invalid_argument,
                     "a Bézier curve needs at least 2 control rotations, got " + std::to_string(controls.size()), 0, 0};
    if (!std::isfinite(t0) || !std::isfinite(t1) || !(t0 < t1))
        return Error{ErrorCode::invalid_argument, "the time range must be finite with start < end", 0, 0};
    BezierCurve c;
    if (auto e = detail::aligned_keys(controls, c.controls_, "control rotation")) return *e;
    c.t0_ = t0;
    c.t1_ = t1;
    return c;
}

template <std::floating_point T>
CurvePoint<T> BezierCurve<T>::evaluate(T t) const noexcept {
    using C = detail::Compute<T>;
    const auto [seg, u] = locate(C(t), C(t0_), C(t1_) - C(t0_), 1);
    (void)seg;
    return detail::curve_point<T>(de_casteljau<C, T>(controls_, u), C(1) / (C(t1_) - C(t0_)));
}

template <std::floating_point T>
Result<BezierSpline<T>> BezierSpline<T>::create(std::span<const Quat<T>> keys, T t0, T dt) {
    if (keys.size() < 2)
        return Error{ErrorCode::invalid_argument,
                     "a Bézier spline needs at least 2 keys, got " + std::to_string(keys.size()), 0, 0};
    if (!std::isfinite(t0)) return Error{ErrorCode::invalid_argument, "start time is not finite", 0, 0};
    if (!(dt > T(0)) || !std::isfinite(dt))
        return Error{ErrorCode::invalid_argument, "key spacing must be positive and finite", 0, 0};
    std::vector<Quat<T>> q;
    if (auto e = detail::aligned_keys(keys, q)) return *e;
    const std::size_t n = q.size();
    // a[i]: the control leaving key i; b[i]: the control arriving at key i.
    std::vector<Quat<T>> a(n), b(n);
    for (std::size_t i = 0; i < n; ++i) {
        if (i == 0) {
            a[i] = slerp(q[0], q[1], T(1) / T(3));
        } else if (i + 1 == n) {
            b[i] = slerp(q[i], q[i - 1], T(1) / T(3));
        } else {
            const Quat<T> mid = bisect(reflect_through(q[i - 1], q[i]), q[i + 1]);
            a[i] = slerp(q[i], mid, T(1) / T(3));
            b[i] = reflect_through(a[i], q[i]);
        }
    }
    BezierSpline s;
    s.t0_ = t0;
    s.dt_ = dt;
    for (std::size_t i = 0; i + 1 < n; ++i) {
        s.controls_.push_back(q[i]);
        s.controls_.push_back(a[i]);
        s.controls_.push_back(b[i + 1]);
        s.controls_.push_back(q[i + 1]);
    }
    return s;
}

template <std::floating_point T>
CurvePoint<T> BezierSpline<T>::evaluate(T t) const noexcept {
    using C = detail::Compute<T>;
    const auto [i, u] = locate(C(t), C(t0_), C(dt_), segments());
    const std::span<const Quat<T>> seg(controls_.data() + 4 * i, 4);
    return detail::curve_point<T>(de_casteljau<C, T>(seg, u), C(1) / C(dt_));
}

template <std::floating_point T>
Result<Squad<T>> Squad<T>::create(std::span<const Quat<T>> keys, T t0, T dt) {
    if (keys.size() < 2)
        return Error{ErrorCode::invalid_argument, "squad needs at least 2 keys, got " + std::to_string(keys.size()), 0,
                     0};
    if (!std::isfinite(t0)) return Error{ErrorCode::invalid_argument, "start time is not finite", 0, 0};
    if (!(dt > T(0)) || !std::isfinite(dt))
        return Error{ErrorCode::invalid_argument, "key spacing must be positive and finite", 0, 0};
    Squad s;
    if (auto e = detail::aligned_keys(keys, s.keys_)) return *e;
    s.t0_ = t0;
    s.dt_ = dt;
    const std::size_t n = s.keys_.size();
    for (std::size_t i = 0; i < n; ++i) {
        if (i == 0 || i + 1 == n) {
            s.inner_.push_back(s.keys_[i]);
            continue;
        }
        const Quat<T> inv = conjugate(s.keys_[i]);
        Quat<T> l = log(inv * s.keys_[i + 1]) + log(inv * s.keys_[i - 1]);
        l = T(-0.25) * l;
        l.w = T(0);
        s.inner_.push_back(normalize(s.keys_[i] * exp(l)));
    }
    return s;
}

template <std::floating_point T>
CurvePoint<T> Squad<T>::evaluate(T t) const noexcept {
    using C = detail::Compute<T>;
    using J = detail::Jet<C>;
    using QJ = detail::QuatJet<C>;
    const auto [i, u] = locate(C(t), C(t0_), C(dt_), segments());
    const J h = J::variable(u);
    const QJ outer = detail::slerp(QJ::constant(detail::widen<C>(keys_[i])), QJ::constant(detail::widen<C>(keys_[i + 1])), h);
    const QJ inner = detail::slerp(QJ::constant(detail::widen<C>(inner_[i])), QJ::constant(detail::widen<C>(inner_[i + 1])), h);
    const J g = C(2) * h * (J::constant(C(1)) - h);
    return detail::curve_point<T>(detail::slerp(outer, inner, g), C(1) / C(dt_));
}

template class BezierCurve<float>;
template class BezierCurve<double>;
template class BezierCurve<long double>;
template class BezierSpline<float>;
template class BezierSpline<double>;
template class BezierSpline<long double>;
template class Squad<float>;
template class Squad<double>;
template class Squad<long double>;

}  // namespace orient
