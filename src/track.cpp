// Keyframe rotation tracks: validation, extrapolation, segment lookup with a cursor, and the
// interpolation modes (the smooth ones delegate to the curves).
#include <orient/interpolate.hpp>
#include <orient/track.hpp>

#include "jet.hpp"
#include "keys.hpp"
#include "numeric.hpp"
#include "segments.hpp"
#include "track_sample.hpp"

#include <cmath>
#include <string>

namespace orient {

template <std::floating_point T>
Result<RotationTrack<T>> RotationTrack<T>::create(std::span<const T> times, std::span<const Quat<T>> keys,
                                                  Interpolation mode, Extrapolation extrapolation,
                                                  std::span<const Vec3<T>> velocities, const SplineEnds<T>& ends) {
    if (keys.empty()) return Error{ErrorCode::invalid_argument, "a track needs at least 1 key", 0, 0};
    if (mode == Interpolation::cubic_spline)
        return Error{ErrorCode::invalid_argument, "a cubic_spline track takes tangents: use create_cubic_spline", 0, 0};
    if (times.size() != keys.size())
        return Error{ErrorCode::invalid_argument,
                     std::to_string(keys.size()) + " keys but " + std::to_string(times.size()) + " times", 0, 0};
    const bool smooth = mode != Interpolation::step && mode != Interpolation::slerp && mode != Interpolation::nlerp;
    if (smooth && keys.size() < 2)
        return Error{ErrorCode::invalid_argument, "this interpolation mode needs at least 2 keys", 0, 0};
    if (mode == Interpolation::hermite && velocities.size() != keys.size())
        return Error{ErrorCode::invalid_argument,
                     "hermite needs one angular velocity per key: " + std::to_string(keys.size()) + " keys, " +
                         std::to_string(velocities.size()) + " velocities",
                     0, 0};
    RotationTrack r;
    r.mode_ = mode;
    r.extrapolation_ = extrapolation;
    if (auto e = detail::check_times(times)) return *e;
    if (auto e = detail::aligned_keys(keys, r.keys_)) return *e;
    r.times_.assign(times.begin(), times.end());
    const auto pass = [](auto result) -> std::optional<Error> {
        return result.ok() ? std::nullopt : std::optional<Error>(result.error());
    };
    std::optional<Error> e;
    if (mode == Interpolation::squad) {
        auto c = Squad<T>::create(r.keys_, r.times_);
        if (!(e = pass(c))) r.squad_ = std::move(c).value();
    } else if (mode == Interpolation::bezier) {
        auto c = BezierSpline<T>::create(r.keys_, r.times_);
        if (!(e = pass(c))) r.bezier_ = std::move(c).value();
    } else if (mode == Interpolation::spline) {
        auto c = InterpolatingSpline<T>::create(r.keys_, r.times_, ends);
        if (!(e = pass(c))) r.spline_ = std::move(c).value();
    } else if (mode == Interpolation::hermite) {
        auto c = HermiteSpline<T>::create(r.keys_, r.times_, velocities);
        if (!(e = pass(c))) r.hermite_ = std::move(c).value();
    }
    if (e) return *e;
    if (mode == Interpolation::slerp || mode == Interpolation::nlerp) {
        // ω from the half chords h = |b − a|/2 = sin(ω/2) and g = |b + a|/2 = cos(ω/2) (never acos of
        // a dot product), and p = (b − a cos ω)/sin ω written as ((b − a) + 2h² a)/(2hg), which
        // keeps its digits as ω → 0. Sampling then matches slerp (interpolate.cpp) to rounding.
        using W = Wide;
        for (std::size_t i = 0; i + 1 < r.keys_.size(); ++i) {
            Arc arc{W(0), W(1) / (W(r.times_[i + 1]) - W(r.times_[i])), Quat<W>::from_xyzw(0, 0, 0, 0)};
            if (mode == Interpolation::slerp) {  // nlerp needs the rate alone
                const Quat<W> a = detail::convert<W>(r.keys_[i]);
                Quat<W> b = detail::convert<W>(r.keys_[i + 1]);
                if (dot(a, b) < W(0)) b = -b;
                const Quat<W> d = b - a;
                const W h = std::sqrt(squared_norm(d)) / W(2), g = std::sqrt(squared_norm(b + a)) / W(2);
                const W sin_omega = W(2) * h * g;
                arc.omega = W(2) * std::atan2(h, g);
                if (sin_omega > W(0)) arc.p = (W(1) / sin_omega) * (d + (W(2) * h * h) * a);
            }
            r.arcs_.push_back(arc);
        }
    }
    return r;
}

template <std::floating_point T>
Result<RotationTrack<T>> RotationTrack<T>::create_cubic_spline(std::span<const T> times,
                                                               std::span<const Quat<T>> in_tangents,
                                                               std::span<const Quat<T>> values,
                                                               std::span<const Quat<T>> out_tangents,
                                                               Extrapolation extrapolation) {
    auto c = GltfCubicSpline<T>::create(times, in_tangents, values, out_tangents);
    if (!c) return c.error();
    RotationTrack r;
    r.mode_ = Interpolation::cubic_spline;
    r.extrapolation_ = extrapolation;
    r.times_.assign(times.begin(), times.end());
    for (const Quat<T>& v : values) r.keys_.push_back(normalize(v));
    r.gltf_ = std::move(c).value();
    return r;
}

template <std::floating_point T>
typename RotationTrack<T>::Mapped RotationTrack<T>::map_time(T t) const noexcept {
    const T t0 = times_.front(), t1 = times_.back(), len = t1 - t0;
    Mapped m{t, T(1), false};
    if (keys_.size() == 1 || len == T(0)) {
        m.held = true;
    } else if (t < t0 || t > t1) {
        if (extrapolation_ == Extrapolation::clamp) {
            m.t = t < t0 ? t0 : t1;
            m.held = true;
        } else if (extrapolation_ == Extrapolation::loop) {
            T u = std::fmod(t - t0, len);
            if (u < T(0)) u += len;
            m.t = t0 + u;
        } else {
            T u = std::fmod(t - t0, T(2) * len);
            if (u < T(0)) u += T(2) * len;
            if (u > len) u = T(2) * len - u, m.sign = T(-1);
            m.t = t0 + u;
        }
    }
    return m;
}

template <std::floating_point T>
CurvePoint<T> RotationTrack<T>::evaluate(T time, std::size_t& cursor) const noexcept {
    using C = detail::Compute<T>;
    CurvePoint<T> p;
    if (std::isnan(time)) {
        const T nan = std::numeric_limits<T>::quiet_NaN();
        p.rotation = Quat<T>::from_wxyz(nan, nan, nan, nan);
        p.angular_velocity = p.angular_acceleration = {nan, nan, nan};
        return p;
    }
    const Mapped m = map_time(time);
    const T t = m.t, sign = m.sign;
    const bool held = m.held;
    switch (held ? Interpolation::step : mode_) {
        // The smooth modes find their segment themselves, through the same cursor.
        case Interpolation::squad: p = squad_->evaluate(t, cursor); break;
        case Interpolation::bezier: p = bezier_->evaluate(t, cursor); break;
        case Interpolation::spline: p = spline_->evaluate(t, cursor); break;
        case Interpolation::hermite: p = hermite_->evaluate(t, cursor); break;
        case Interpolation::cubic_spline: p = gltf_->evaluate(t, cursor); break;
        case Interpolation::step:
        case Interpolation::slerp:
        case Interpolation::nlerp: {
            if (keys_.size() == 1) {
                p.rotation = keys_[0];
                break;
            }
            const auto [i, u] = detail::locate<C>(times_, t, cursor);
            const C rate = C(1) / (C(times_[i + 1]) - C(times_[i]));
            using QJ = detail::QuatJet<C>;
            using J = detail::Jet<C>;
            const QJ a = QJ::constant(detail::convert<C>(keys_[i])), b = QJ::constant(detail::convert<C>(keys_[i + 1]));
            if (held || mode_ == Interpolation::step) {  // the later key from its own time on
                p.rotation = t >= times_[i + 1] ? keys_[i + 1] : keys_[i];
            } else if (mode_ == Interpolation::slerp) {
                p = detail::curve_point<T>(detail::slerp(a, b, J::variable(u)), rate);
            } else {
                const J h = J::variable(u);
                const QJ l = (J::constant(C(1)) - h) * a + h * b;
                p = detail::curve_point<T>(J::constant(C(1)) / detail::sqrt(dot(l, l)) * l, rate);
            }
            // At a key's own time, the key itself, as `sample` gives it.
            if (!held && mode_ != Interpolation::step && (u == C(0) || t >= times_[i + 1]))
                p.rotation = t >= times_[i + 1] ? keys_[i + 1] : keys_[i];
            break;
        }
    }
    p.angular_velocity = sign * p.angular_velocity;
    return p;
}

template <std::floating_point T>
void RotationTrack<T>::sample(std::span<const T> times, std::span<Quat<T>> out) const noexcept {
    ORIENT_ASSERT(times.size() == out.size(), "RotationTrack::sample: one output per time");
    std::size_t cursor = 0;
    for (std::size_t k = 0; k < times.size() && k < out.size(); ++k) out[k] = sample(times[k], cursor);
}

template class RotationTrack<float>;
template class RotationTrack<double>;
template class RotationTrack<long double>;

}  // namespace orient
