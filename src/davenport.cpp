// Davenport angles about arbitrary axes (davenport.hpp), reduced to proper Euler angles.
#include <orient/axis_angle.hpp>
#include <orient/davenport.hpp>
#include <orient/rotation_matrix.hpp>

#include "numeric.hpp"

#include <cmath>
#include <numbers>
#include <string>

namespace orient {

template <std::floating_point T>
Result<DavenportAxes<T>> DavenportAxes<T>::create(const std::array<Vec3<T>, 3>& axes, Frame frame) {
    DavenportAxes out;
    out.frame = frame;
    for (std::size_t i = 0; i < 3; ++i) {
        const T n = norm(axes[i]);
        if (!(n > 0) || !std::isfinite(n))
            return Error{ErrorCode::invalid_argument,
                         "Davenport axis " + std::to_string(i + 1) + " is zero or not finite", 0, 0};
        out.axes[i] = axes[i] / n;
    }
    const T tol = sizeof(T) <= 4 ? T(1e-4) : T(1e-7);
    for (std::size_t i = 0; i < 2; ++i)
        if (std::abs(dot(out.axes[i], out.axes[i + 1])) > tol)
            return Error{ErrorCode::invalid_argument,
                         "Davenport axes " + std::to_string(i + 1) + " and " + std::to_string(i + 2) +
                             " are not perpendicular (consecutive axes must be orthogonal)",
                         0, 0};
    return out;
}

template <std::floating_point T>
Quat<T> to_quat(const DavenportAxes<T>& d, const std::array<T, 3>& angles) noexcept {
    using C = detail::Compute<T>;
    Quat<C> q[3];
    for (std::size_t i = 0; i < 3; ++i) {
        const Vec3<C> a{C(d.axes[i].x), C(d.axes[i].y), C(d.axes[i].z)};
        q[i] = to_quat(AxisAngle<C>{a, C(angles[i])});
    }
    const Quat<C> r = d.frame == Frame::intrinsic ? q[0] * q[1] * q[2] : q[2] * q[1] * q[0];
    return Quat<T>::from_xyzw(T(r.x), T(r.y), T(r.z), T(r.w));
}

template <std::floating_point T>
DavenportResult<T> to_davenport(const Quat<T>& q, const DavenportAxes<T>& d) noexcept {
    using C = detail::Compute<T>;
    using V = Vec3<C>;
    // Extrinsic about (e₁, e₂, e₃) is intrinsic about (e₃, e₂, e₁) with the angles reversed.
    const bool ext = d.frame == Frame::extrinsic;
    const auto conv = [](const Vec3<T>& v) { return V{C(v.x), C(v.y), C(v.z)}; };
    const V e1 = conv(d.axes[ext ? 2 : 0]), e2 = conv(d.axes[1]), e3 = conv(d.axes[ext ? 0 : 2]);
    const V n = cross(e1, e2);
    // e₃ = R(e₂, −λ) e₁.
    const C lambda = std::atan2(dot(n, e3), dot(e1, e3));
    const Quat<C> qc = Quat<C>::from_xyzw(C(q.x), C(q.y), C(q.z), C(q.w));
    const Quat<C> proper = qc * to_quat(AxisAngle<C>{e2, -lambda});
    // Into the frame with x = e₁, y = e₂, z = e₁ × e₂ (rows of the change of basis).
    const Quat<C> m = to_quat(Mat3<C>::from_rows(e1.x, e1.y, e1.z, e2.x, e2.y, e2.z, n.x, n.y, n.z));
    const Quat<C> local = m * proper * conjugate(m);
    const auto e = to_euler(local, EulerOrder{Axis::x, Axis::y, Axis::x, Frame::intrinsic},
                            ext ? GimbalZero::first : GimbalZero::third);
    C a = e.euler.angles[0], b = e.euler.angles[1], c = e.euler.angles[2];  // b in [0, π]
    if (lambda > 0) {
        // The middle angle in [−π, 0] instead: (a + π, −b, c + π) is the same rotation about
        // (x, y, x). At gimbal lock (b = 0 or π) only b changes: R(y, −π) = R(y, π) as rotations.
        const C pi = std::numbers::pi_v<C>;
        if (!e.gimbal_lock) a = a > 0 ? a - pi : a + pi, c = c > 0 ? c - pi : c + pi;
        b = -b;
    }
    b += lambda;
    DavenportResult<T> out;
    out.gimbal_lock = e.gimbal_lock;
    out.angles = ext ? std::array<T, 3>{T(c), T(b), T(a)} : std::array<T, 3>{T(a), T(b), T(c)};
    return out;
}

#define ORIENT_INST(T)                                                                   \
    template struct DavenportAxes<T>;                                                    \
    template Quat<T> to_quat(const DavenportAxes<T>&, const std::array<T, 3>&) noexcept; \
    template DavenportResult<T> to_davenport(const Quat<T>&, const DavenportAxes<T>&) noexcept;
ORIENT_INSTANTIATE(ORIENT_INST)
#undef ORIENT_INST

}  // namespace orient
