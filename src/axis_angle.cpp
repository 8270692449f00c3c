// Axis–angle and rotation-vector conversions.
#include <orient/axis_angle.hpp>
#include <orient/rotation_matrix.hpp>

#include "numeric.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace orient {

template <std::floating_point T>
Quat<T> to_quat(const AxisAngle<T>& aa) noexcept {
    ORIENT_ASSERT(detail::unit_or_nan(aa.axis), "to_quat: the axis must be a unit vector");
    const T h = aa.angle / T(2);
    const T s = std::sin(h);
    return Quat<T>::from_wxyz(std::cos(h), s * aa.axis.x, s * aa.axis.y, s * aa.axis.z);
}

template <std::floating_point T>
AxisAngle<T> to_axis_angle(const Quat<T>& q) noexcept {
    ORIENT_ASSERT(detail::unit_or_nan(q), "to_axis_angle: q must be a unit quaternion");
    using C = detail::Compute<T>;
    const C s = std::sqrt(C(q.x) * C(q.x) + C(q.y) * C(q.y) + C(q.z) * C(q.z));
    if (s == C(0)) return {{T(1), T(0), T(0)}, T(0)};
    const C sg = q.w < T(0) ? C(-s) : s;  // fold the sign of w into the axis
    // Divide (one rounding), rather than multiply by a rounded 1/s.
    return {{T(C(q.x) / sg), T(C(q.y) / sg), T(C(q.z) / sg)}, T(C(2) * detail::atan2_for<T>(s, C(std::fabs(q.w))))};
}

template <std::floating_point T>
Mat3<T> to_matrix(const AxisAngle<T>& aa) noexcept {
    ORIENT_ASSERT(detail::unit_or_nan(aa.axis), "to_matrix: the axis must be a unit vector");
    // Rodrigues: R = I + sin θ [a]× + (1 − cos θ) [a]×², with 1 − cos θ = 2 sin²(θ/2) to
    // avoid cancellation at small angles.
    // Evaluated in the wider type and rounded once per entry (about ½ ε instead of ~3 ε).
    using W = detail::Wider<T>;
    const Vec3<W> a{W(aa.axis.x), W(aa.axis.y), W(aa.axis.z)};
    const W s = std::sin(W(aa.angle));
    const W sh = std::sin(W(aa.angle) / W(2));
    const W c1 = W(2) * sh * sh;
    const W xx = c1 * a.x * a.x, yy = c1 * a.y * a.y, zz = c1 * a.z * a.z;
    const W xy = c1 * a.x * a.y, xz = c1 * a.x * a.z, yz = c1 * a.y * a.z;
    return Mat3<T>::from_rows(T(W(1) - (yy + zz)), T(xy - s * a.z), T(xz + s * a.y),  //
                              T(xy + s * a.z), T(W(1) - (xx + zz)), T(yz - s * a.x),  //
                              T(xz - s * a.y), T(yz + s * a.x), T(W(1) - (xx + yy)));
}

template <std::floating_point T>
AxisAngle<T> to_axis_angle(const Mat3<T>& m) noexcept {
    return to_axis_angle(to_quat(m));
}

template <std::floating_point T>
Quat<T> to_quat(const RotationVector<T>& r) noexcept {
    Vec3<T> h = r.vector / T(2);
    // A vector too long to square (a double component beyond about 1e154): the same quaternion
    // with |h| reduced modulo 2π, its period, computed after scaling. Its angle has lost its
    // digits (consecutive doubles there are far more than 2π apart), but it is a rotation, never
    // NaN. NaN and infinity stay as they are.
    // (4m² overflows exactly where m > √max / 2: a multiply on the common path, no static.)
    const T m = std::max({std::fabs(h.x), std::fabs(h.y), std::fabs(h.z)});
    if (!(T(4) * m * m <= std::numeric_limits<T>::max()) && m <= std::numeric_limits<T>::max()) {
        const Vec3<T> u = h / m;
        const T length = norm(u);  // in [1, √3]
        const T angle = std::fmod(m, T(2) * std::numbers::pi_v<T> / length) * length;
        h = (angle / length) * u;
    }
    T c, k;
    detail::cos_sinc_of_length(h.x, h.y, h.z, c, k);
    return Quat<T>::from_wxyz(c, k * h.x, k * h.y, k * h.z);
}

template <std::floating_point T>
RotationVector<T> to_rotation_vector(const Quat<T>& q) noexcept {
    ORIENT_ASSERT(detail::unit_or_nan(q), "to_rotation_vector: q must be a unit quaternion");
    using C = detail::Compute<T>;
    const C s = std::sqrt(C(q.x) * C(q.x) + C(q.y) * C(q.y) + C(q.z) * C(q.z));
    const C aw = std::fabs(C(q.w));
    // 2 atan2(s, |w|)/s → 2/|w| as s → 0 (and the vector part is then 0 anyway).
    C k0;
    if constexpr (sizeof(T) <= 4)
        k0 = 2 * detail::atan2_over_y_for_float(s, aw);
    else
        k0 = s == C(0) ? C(2) / aw : C(2) * detail::atan2_for<T>(s, aw) / s;
    // The sign of w, without a branch (+0 for −0, which the addition gives).
    const C k = std::copysign(k0, C(q.w) + C(0));
    return {{T(k * C(q.x)), T(k * C(q.y)), T(k * C(q.z))}};
}

#define ORIENT_INST(T)                                            \
    template Quat<T> to_quat(const AxisAngle<T>&) noexcept;       \
    template AxisAngle<T> to_axis_angle(const Quat<T>&) noexcept; \
    template Mat3<T> to_matrix(const AxisAngle<T>&) noexcept;     \
    template AxisAngle<T> to_axis_angle(const Mat3<T>&) noexcept; \
    template Quat<T> to_quat(const RotationVector<T>&) noexcept;  \
    template RotationVector<T> to_rotation_vector(const Quat<T>&) noexcept;
ORIENT_INSTANTIATE(ORIENT_INST)
#undef ORIENT_INST

}  // namespace orient
