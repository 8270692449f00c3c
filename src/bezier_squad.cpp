// Bézier curves on S³ by de Casteljau with slerp, Bézier splines through keys, and squad;
// derivatives by forward-mode jets.
#include <orient/curves.hpp>
#include <orient/interpolate.hpp>

#include "jet.hpp"
#include "keys.hpp"
#include "numeric.hpp"
#include "segments.hpp"

#include <cmath>
#include <optional>
#include <string>

namespace orient {

namespace {

// The parameter u ∈ [0, 1] of time t on [t0, t0 + dt], clamped; NaN stays NaN.
template <class C>
C unit_parameter(C t, C t0, C dt) {
    const C s = (t - t0) / dt;
    return std::isnan(s) ? s : std::fmin(std::fmax(s, C(0)), C(1));
}

// Shoemake's "double" (p reflected through q on the great circle) and "bisect". Antipodal p and
// q have no midpoint (every point of a great sphere is halfway): then `fallback`.
template <std::floating_point T>
Quat<T> reflect_through(const Quat<T>& p, const Quat<T>& q) {
    return normalize(T(2) * dot(p, q) * q - p);
}
template <std::floating_point T>
Quat<T> bisect(const Quat<T>& p, const Quat<T>& q, const Quat<T>& fallback) {
    const Quat<T> s = p + q;
    return s.w == T(0) && s.x == T(0) && s.y == T(0) && s.z == T(0) ? fallback : normalize(s);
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
    const C u = unit_parameter(C(t), C(t0_), C(t1_) - C(t0_));
    return detail::held_outside(
        detail::curve_point<T>(detail::de_casteljau<C, T>(controls_, u), C(1) / (C(t1_) - C(t0_))), t, t0_, t1_);
}

namespace {

// A curve of keys at t0, t0 + dt, …, built by its create(keys, times).
template <class Curve, std::floating_point T>
Result<Curve> create_uniform(std::span<const Quat<T>> keys, T t0, T dt) {
    if (!std::isfinite(t0)) return Error{ErrorCode::invalid_argument, "start time is not finite", 0, 0};
    if (!(dt > T(0)) || !std::isfinite(dt))
        return Error{ErrorCode::invalid_argument, "key spacing must be positive and finite", 0, 0};
    const std::vector<T> times = detail::uniform_times(t0, dt, keys.size());
    return Curve::create(keys, times);
}

}  // namespace

template <std::floating_point T>
Result<BezierSpline<T>> BezierSpline<T>::create(std::span<const Quat<T>> keys, T t0, T dt) {
    return create_uniform<BezierSpline<T>>(keys, t0, dt);
}

template <std::floating_point T>
Result<BezierSpline<T>> BezierSpline<T>::create(std::span<const Quat<T>> keys, std::span<const T> times) {
    std::vector<Quat<T>> q;
    if (auto e = detail::check_keyed("a Bézier spline", keys, times, q)) return *e;
    const std::size_t n = q.size();
    // a[i]: the control leaving key i; b[i]: the control arriving at key i.
    std::vector<Quat<T>> a(n), b(n);
    for (std::size_t i = 0; i < n; ++i) {
        if (i == 0 || i + 1 == n) {  // the end keys: a third of the way towards the neighbour
            (i == 0 ? a[i] : b[i]) = slerp(q[i], q[i == 0 ? 1 : i - 1], T(1) / T(3));
            continue;
        }
        // Where the reflection is q[i + 1]'s antipode, both neighbours lie a quarter turn from
        // q[i] (in one hemisphere, as the keys are), the motion reverses there (X, Z, X), and the
        // tangent is 0: mid = q[i]. (The bisector was 0/0, and the spline NaN from key i on.)
        const Quat<T> mid = bisect(reflect_through(q[i - 1], q[i]), q[i + 1], q[i]);
        a[i] = slerp(q[i], mid, T(1) / T(3));
        b[i] = reflect_through(a[i], q[i]);
        const T h0 = times[i] - times[i - 1], h1 = times[i + 1] - times[i];
        if (h0 != h1) {
            // Shoemake's tangent τ = log(q_i⁻¹ a_i) is per unit key parameter. Taken per unit
            // time over the mean of the two adjacent intervals, with each leg scaled to its own
            // segment's length, the velocity is the same on both sides of the key: C¹ in time.
            using C = detail::Compute<T>;
            const Quat<C> qc = detail::convert<C>(q[i]);
            Quat<C> tau = log(conjugate(qc) * detail::convert<C>(a[i]));
            tau.w = C(0);
            const C mean = (C(h0) + C(h1)) / C(2);
            a[i] = normalize(detail::convert<T>(qc * exp((C(h1) / mean) * tau)));
            b[i] = normalize(detail::convert<T>(qc * exp((-C(h0) / mean) * tau)));
        }
    }
    BezierSpline s;
    s.times_.assign(times.begin(), times.end());
    for (std::size_t i = 0; i + 1 < n; ++i)
        for (const Quat<T>& c : {q[i], a[i], b[i + 1], q[i + 1]}) s.controls_.push_back(c);
    return s;
}

template <std::floating_point T>
CurvePoint<T> BezierSpline<T>::evaluate(T t, std::size_t& cursor) const noexcept {
    using C = detail::Compute<T>;
    const auto [i, u] = detail::locate<C>(times_, t, cursor);
    const std::span<const Quat<T>> seg(controls_.data() + 4 * i, 4);
    return detail::held_outside(
        detail::curve_point<T>(detail::de_casteljau<C, T>(seg, u), C(1) / (C(times_[i + 1]) - C(times_[i]))), t,
        this->start_time(), this->end_time());
}

template <std::floating_point T>
typename BezierSpline<T>::Segment BezierSpline<T>::segment_at(T t) const noexcept {
    using C = detail::Compute<T>;
    std::size_t cursor = 0;
    const auto [i, u] = detail::locate<C>(times_, t, cursor);
    Segment s;
    s.index = i;
    for (std::size_t k = 0; k < 4; ++k) s.controls[k] = controls_[4 * i + k];
    s.u = T(u);
    return s;
}

template <std::floating_point T>
Result<std::vector<std::vector<Quat<T>>>> de_casteljau_levels(std::span<const Quat<T>> controls, T u) {
    if (controls.size() < 2)
        return Error{ErrorCode::invalid_argument,
                     "a Bézier curve needs at least 2 control rotations, got " + std::to_string(controls.size()), 0, 0};
    std::vector<Quat<T>> aligned;
    if (auto e = detail::aligned_keys(controls, aligned, "control rotation")) return *e;
    // The same slerps as detail::de_casteljau, level by level (their values only).
    using C = detail::Compute<T>;
    const auto h = detail::Jet<C>::constant(unit_parameter(C(u), C(0), C(1)));
    std::vector<detail::QuatJet<C>> p;
    for (const Quat<T>& q : aligned) p.push_back(detail::QuatJet<C>::constant(detail::convert<C>(q)));
    std::vector<std::vector<Quat<T>>> levels{aligned};
    while (p.size() > 1) {
        for (std::size_t k = 0; k + 1 < p.size(); ++k) p[k] = detail::slerp(p[k], p[k + 1], h);
        p.pop_back();
        std::vector<Quat<T>>& level = levels.emplace_back();
        for (const auto& j : p) level.push_back(detail::convert<T>(j.v));
    }
    return levels;
}

template <std::floating_point T>
Result<Squad<T>> Squad<T>::create(std::span<const Quat<T>> keys, T t0, T dt) {
    return create_uniform<Squad<T>>(keys, t0, dt);
}

template <std::floating_point T>
Result<Squad<T>> Squad<T>::create(std::span<const Quat<T>> keys, std::span<const T> times) {
    Squad s;
    if (auto e = detail::check_keyed("squad", keys, times, s.keys_)) return *e;
    if (auto e = detail::check_below_half_turns<T>(s.keys_)) return *e;
    s.times_.assign(times.begin(), times.end());
    const std::size_t n = s.keys_.size();
    for (std::size_t i = 0; i < n; ++i) {
        if (i == 0 || i + 1 == n) {
            s.inner_.push_back(s.keys_[i]);
            continue;
        }
        // With L± = log(q_i⁻¹ q_{i±1}), squad leaves key i at q_i (L₊ + 2S) per unit parameter
        // and arrives at q_i (−L₋ − 2S), S = log(q_i⁻¹ s_i). Equal velocities per unit time,
        // (L₊ + 2S)/h₁ = (−L₋ − 2S)/h₀, give S = −(h₀ L₊ + h₁ L₋) / (2 (h₀ + h₁)), which for even
        // spacing is Shoemake's −(L₊ + L₋)/4.
        const T h0 = times[i] - times[i - 1], h1 = times[i + 1] - times[i];
        const Quat<T> inv = conjugate(s.keys_[i]);
        Quat<T> l = h0 * log(inv * s.keys_[i + 1]) + h1 * log(inv * s.keys_[i - 1]);
        l = (T(-1) / (T(2) * (h0 + h1))) * l;
        l.w = T(0);
        s.inner_.push_back(normalize(s.keys_[i] * exp(l)));
    }
    return s;
}

template <std::floating_point T>
CurvePoint<T> Squad<T>::evaluate(T t, std::size_t& cursor) const noexcept {
    using C = detail::Compute<T>;
    using J = detail::Jet<C>;
    using QJ = detail::QuatJet<C>;
    const auto [i, u] = detail::locate<C>(times_, t, cursor);
    const J h = J::variable(u);
    const QJ outer =
        detail::slerp(QJ::constant(detail::convert<C>(keys_[i])), QJ::constant(detail::convert<C>(keys_[i + 1])), h);
    const QJ inner =
        detail::slerp(QJ::constant(detail::convert<C>(inner_[i])), QJ::constant(detail::convert<C>(inner_[i + 1])), h);
    const J g = C(2) * h * (J::constant(C(1)) - h);
    return detail::held_outside(
        detail::curve_point<T>(detail::slerp(outer, inner, g), C(1) / (C(times_[i + 1]) - C(times_[i]))), t,
        this->start_time(), this->end_time());
}

template class BezierCurve<float>;
template class BezierCurve<double>;
template class BezierCurve<long double>;
template class BezierSpline<float>;
template class BezierSpline<double>;
template class BezierSpline<long double>;
template Result<std::vector<std::vector<Quat<float>>>> de_casteljau_levels(std::span<const Quat<float>>, float);
template Result<std::vector<std::vector<Quat<double>>>> de_casteljau_levels(std::span<const Quat<double>>, double);
template Result<std::vector<std::vector<Quat<long double>>>> de_casteljau_levels(std::span<const Quat<long double>>,
                                                                                 long double);
template class Squad<float>;
template class Squad<double>;
template class Squad<long double>;

}  // namespace orient
