// Hermite interpolation on S³ with given angular velocities (each segment a cubic Bézier curve
// by de Casteljau with slerp, Shoemake 1985, its inner controls a third of the way along the
// key tangents), and the glTF 2.0 CUBICSPLINE rotation track; derivatives by forward-mode jets.
#include <orient/curves.hpp>

#include "jet.hpp"
#include "keys.hpp"
#include "numeric.hpp"
#include "segments.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <string>

namespace orient {

template <std::floating_point T>
Result<HermiteSpline<T>> HermiteSpline<T>::create(std::span<const Quat<T>> keys, std::span<const T> times,
                                                  std::span<const Vec3<T>> velocities) {
    HermiteSpline s;
    std::vector<Quat<T>> aligned;
    if (auto e = detail::check_keyed("Hermite interpolation", keys, times, aligned)) return *e;
    if (velocities.size() != keys.size())
        return Error{
            ErrorCode::invalid_argument,
            std::to_string(keys.size()) + " keys but " + std::to_string(velocities.size()) + " angular velocities", 0,
            0};
    for (std::size_t i = 0; i < keys.size(); ++i) {
        const Vec3<T>& w = velocities[i];
        if (!std::isfinite(w.x + w.y + w.z)) return detail::key_error(i, "angular velocity is not finite");
    }
    s.times_.assign(times.begin(), times.end());
    using C = detail::Compute<T>;
    for (std::size_t i = 0; i + 1 < keys.size(); ++i) {
        const C dt = C(s.times_[i + 1]) - C(s.times_[i]);
        // A cubic Bézier curve leaves its first control with derivative 3 log(c0⁻¹ c1) c0 in its
        // parameter, and q̇ = ½ q ω_body; so c1 = q_i exp(ω_body,i dt/6), and symmetrically
        // c2 = q_{i+1} exp(−ω_body,i+1 dt/6). Read backwards in time (velocities negated) the
        // controls come in reverse order, and de Casteljau gives the same curve backwards.
        const auto control = [&](std::size_t k, C sign) -> std::optional<Quat<T>> {
            const Quat<C> q = detail::convert<C>(aligned[k]);
            const Vec3<T>& w = velocities[k];
            const Vec3<C> b = (sign * dt / C(6)) * rotate(conjugate(q), Vec3<C>{C(w.x), C(w.y), C(w.z)});
            // The leg from the key to its control is the arc of angle |b| on S³, which slerp
            // can follow only while it is less than π (a turn of 2π in a third of the segment).
            if (!(norm(b) < std::numbers::pi_v<C> * C(0.999))) return std::nullopt;
            const Quat<C> c = q * exp(Quat<C>::from_scalar_vector(C(0), b));
            return normalize(detail::convert<T>(c));
        };
        const auto c1 = control(i, C(1)), c2 = control(i + 1, C(-1));
        if (!c1 || !c2)
            return detail::key_error(c1 ? i + 1 : i,
                                     "angular velocity too fast for the segment (it turns by 2π or "
                                     "more in a third of the segment's time)");
        for (const Quat<T>& c : {aligned[i], *c1, *c2, aligned[i + 1]}) s.controls_.push_back(c);
    }
    return s;
}

template <std::floating_point T>
CurvePoint<T> HermiteSpline<T>::evaluate(T t, std::size_t& cursor) const noexcept {
    using C = detail::Compute<T>;
    const auto [i, u] = detail::locate<C>(times_, t, cursor);
    const std::span<const Quat<T>> seg(controls_.data() + 4 * i, 4);
    return detail::held_outside(
        detail::curve_point<T>(detail::de_casteljau<C, T>(seg, u), C(1) / (C(times_[i + 1]) - C(times_[i]))), t,
        this->start_time(), this->end_time());
}

template <std::floating_point T>
Result<GltfCubicSpline<T>> GltfCubicSpline<T>::create(std::span<const T> times, std::span<const Quat<T>> in,
                                                      std::span<const Quat<T>> values, std::span<const Quat<T>> out) {
    if (values.size() < 2)
        return Error{ErrorCode::invalid_argument,
                     "a CUBICSPLINE track needs at least 2 keyframes, got " + std::to_string(values.size()), 0, 0};
    if (times.size() != values.size() || in.size() != values.size() || out.size() != values.size())
        return Error{ErrorCode::invalid_argument,
                     "CUBICSPLINE needs an in-tangent, a value and an out-tangent per keyframe time", 0, 0};
    if (auto e = detail::check_times(times)) return *e;
    for (std::size_t i = 0; i < values.size(); ++i) {
        const auto finite = [](const Quat<T>& q) { return std::isfinite(q.x + q.y + q.z + q.w); };
        if (!finite(values[i]) || squared_norm(values[i]) == T(0))
            return detail::key_error(i, "value is zero or not finite");
        if (!finite(in[i]) || !finite(out[i])) return detail::key_error(i, "tangent is not finite");
    }
    GltfCubicSpline s;
    s.times_.assign(times.begin(), times.end());
    s.in_.assign(in.begin(), in.end());
    s.values_.assign(values.begin(), values.end());
    s.out_.assign(out.begin(), out.end());
    return s;
}

template <std::floating_point T>
CurvePoint<T> GltfCubicSpline<T>::evaluate(T t, std::size_t& cursor) const noexcept {
    using C = detail::Compute<T>;
    using J = detail::Jet<C>;
    using QJ = detail::QuatJet<C>;
    const auto [k, s] = detail::locate<C>(times_, t, cursor);
    const C td = C(times_[k + 1]) - C(times_[k]);
    const J x = J::variable(s), one = J::constant(C(1));
    const J x2 = x * x, x3 = x2 * x;
    const J h00 = C(2) * x3 - C(3) * x2 + one, h10 = x3 - C(2) * x2 + x;
    const J h01 = C(3) * x2 - C(2) * x3, h11 = x3 - x2;
    const QJ p = h00 * QJ::constant(detail::convert<C>(values_[k])) +
        (td * h10) * QJ::constant(detail::convert<C>(out_[k])) +
        h01 * QJ::constant(detail::convert<C>(values_[k + 1])) +
        (td * h11) * QJ::constant(detail::convert<C>(in_[k + 1]));
    const J inv = one / sqrt(dot(p, p));
    return detail::held_outside(detail::curve_point<T>(inv * p, C(1) / td), t, this->start_time(), this->end_time());
}

template class HermiteSpline<float>;
template class HermiteSpline<double>;
template class HermiteSpline<long double>;
template class GltfCubicSpline<float>;
template class GltfCubicSpline<double>;
template class GltfCubicSpline<long double>;

}  // namespace orient
