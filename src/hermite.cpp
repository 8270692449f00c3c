// Hermite interpolation on S³ with given angular velocities (cumulative form of Kim, Kim &
// Shin 1995), and the glTF 2.0 CUBICSPLINE rotation track; derivatives by forward-mode jets.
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

// Segment of t (clamped) and u ∈ [0, 1] within it, through the cursor.
template <std::floating_point T, class C>
std::pair<std::size_t, C> locate(const std::vector<T>& times, T t, std::size_t& cursor) {
    const std::size_t i = detail::find_segment(times, t, cursor);
    if (std::isnan(t)) return {0, C(t)};
    const C tc = std::clamp(C(t), C(times.front()), C(times.back()));
    return {i, (tc - C(times[i])) / (C(times[i + 1]) - C(times[i]))};
}

}  // namespace

template <std::floating_point T>
Result<HermiteSpline<T>> HermiteSpline<T>::create(std::span<const Quat<T>> keys, std::span<const T> times,
                                                  std::span<const Vec3<T>> velocities) {
    if (keys.size() < 2)
        return Error{ErrorCode::invalid_argument, "Hermite interpolation needs at least 2 keys, got " +
                                                      std::to_string(keys.size()), 0, 0};
    if (times.size() != keys.size() || velocities.size() != keys.size())
        return Error{ErrorCode::invalid_argument,
                     "need one time and one angular velocity per key: " + std::to_string(keys.size()) + " keys, " +
                         std::to_string(times.size()) + " times, " + std::to_string(velocities.size()) +
                         " velocities",
                     0, 0};
    if (auto e = detail::check_times(times)) return *e;
    HermiteSpline s;
    if (auto e = detail::aligned_keys(keys, s.keys_)) return *e;
    for (std::size_t i = 0; i < keys.size(); ++i) {
        const Vec3<T>& w = velocities[i];
        if (!std::isfinite(w.x + w.y + w.z)) return detail::key_error(i, "angular velocity is not finite");
    }
    s.times_.assign(times.begin(), times.end());
    using C = detail::Compute<T>;
    for (std::size_t i = 0; i + 1 < keys.size(); ++i) {
        const C dt = C(s.times_[i + 1]) - C(s.times_[i]);
        const Quat<C> qa = detail::widen<C>(s.keys_[i]), qb = detail::widen<C>(s.keys_[i + 1]);
        // Body-frame velocities at the two ends, as pure quaternions Ω = (dt/6) ω_body.
        const auto body = [&](const Quat<C>& q, const Vec3<T>& w) {
            const Vec3<C> b = rotate(conjugate(q), Vec3<C>{C(w.x), C(w.y), C(w.z)});
            return Quat<C>::from_scalar_vector(C(0), (dt / C(6)) * b);
        };
        const Quat<C> o1 = body(qa, velocities[i]), o3 = body(qb, velocities[i + 1]);
        Quat<C> o2 = log(exp(-o1) * canonical(conjugate(qa) * qb) * exp(-o3));
        o2.w = C(0);
        for (const Quat<C>& o : {o1, o2, o3}) s.omega_.push_back(Quat<T>::from_xyzw(T(o.x), T(o.y), T(o.z), T(0)));
    }
    return s;
}

template <std::floating_point T>
CurvePoint<T> HermiteSpline<T>::evaluate(T t, std::size_t& cursor) const noexcept {
    using C = detail::Compute<T>;
    using Q = Quat<C>;
    const auto [i, u] = locate<T, C>(times_, t, cursor);
    const C v = C(1) - u;
    // Cumulative Hermite basis and derivatives in u.
    const C b[3] = {C(1) - v * v * v, u * u * (C(3) - C(2) * u), u * u * u};
    const C d1[3] = {C(3) * v * v, C(6) * u * v, C(3) * u * u};
    const C d2[3] = {C(-6) * v, C(6) - C(12) * u, C(6) * u};
    auto q = detail::QuatJet<C>::constant(detail::widen<C>(keys_[i]));
    for (std::size_t j = 0; j < 3; ++j) {
        const Q om = detail::widen<C>(omega_[3 * i + j]);
        const Q a = exp(b[j] * om);
        q = q * detail::QuatJet<C>{a, (d1[j] * om) * a, (d2[j] * om + (d1[j] * d1[j]) * (om * om)) * a};
    }
    return detail::curve_point<T>(q, C(1) / (C(times_[i + 1]) - C(times_[i])));
}

template <std::floating_point T>
Result<GltfCubicSpline<T>> GltfCubicSpline<T>::create(std::span<const T> times, std::span<const Quat<T>> in,
                                                      std::span<const Quat<T>> values,
                                                      std::span<const Quat<T>> out) {
    if (values.size() < 2)
        return Error{ErrorCode::invalid_argument,
                     "a CUBICSPLINE track needs at least 2 keyframes, got " + std::to_string(values.size()), 0, 0};
    if (times.size() != values.size() || in.size() != values.size() || out.size() != values.size())
        return Error{ErrorCode::invalid_argument,
                     "CUBICSPLINE needs an in-tangent, a value and an out-tangent per keyframe time", 0, 0};
    if (auto e = detail::check_times(times)) return *e;
    for (std::size_t i = 0; i < values.size(); ++i) {
        const auto finite = [](const Quat<T>& q) { return std::isfinite(q.x + q.y + q.z + q.w); };
        if (!finite(values[i]) || squared_norm(values[i]) == T(0)) return detail::key_error(i, "value is zero or not finite");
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
    const auto [k, s] = locate<T, C>(times_, t, cursor);
    const C td = C(times_[k + 1]) - C(times_[k]);
    const J x = J::variable(s), one = J::constant(C(1));
    const J x2 = x * x, x3 = x2 * x;
    const J h00 = C(2) * x3 - C(3) * x2 + one, h10 = x3 - C(2) * x2 + x;
    const J h01 = C(3) * x2 - C(2) * x3, h11 = x3 - x2;
    const QJ p = h00 * QJ::constant(detail::widen<C>(values_[k])) + (td * h10) * QJ::constant(detail::widen<C>(out_[k])) +
                 h01 * QJ::constant(detail::widen<C>(values_[k + 1])) + (td * h11) * QJ::constant(detail::widen<C>(in_[k + 1]));
    const J inv = one / sqrt(dot(p, p));
    return detail::curve_point<T>(inv * p, C(1) / td);
}

template class HermiteSpline<float>;
template class HermiteSpline<double>;
template class HermiteSpline<long double>;
template class GltfCubicSpline<float>;
template class GltfCubicSpline<double>;
template class GltfCubicSpline<long double>;

}  // namespace orient
