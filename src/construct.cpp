// Shortest arc between two vectors; swing–twist decomposition.
#include <orient/construct.hpp>

#include <orient/rotation_matrix.hpp>

#include "numeric.hpp"

#include <cmath>
#include <limits>

namespace orient {

namespace {

// A unit vector perpendicular to unit `u`: u × e, e the coordinate axis least aligned with u.
template <std::floating_point T>
Vec3<T> perpendicular(const Vec3<T>& u) noexcept {
    const T ax = std::fabs(u.x), ay = std::fabs(u.y), az = std::fabs(u.z);
    Vec3<T> e{};
    if (ax <= ay && ax <= az)
        e.x = T(1);
    else if (ay <= az)
        e.y = T(1);
    else
        e.z = T(1);
    const Vec3<T> p = cross(u, e);
    return p / norm(p);
}

}  // namespace

template <std::floating_point T>
Quat<T> from_two_vectors(const Vec3<T>& from, const Vec3<T>& to) noexcept {
    // In the wider type and without normalising first (the angle and axis are scale-free):
    // for nearly (anti)parallel inputs, rounding in a normalisation or in the cross product
    // would be comparable to |a × b| and would tilt the axis.
    using W = detail::Wider<T>;
    const Vec3<W> a{W(from.x), W(from.y), W(from.z)}, b{W(to.x), W(to.y), W(to.z)};
    const W aa = dot(a, a);
    Vec3<W> c = cross(a, b);
    c = c - (dot(c, a) / aa) * a;  // exactly perpendicular to a, to the wider precision
    const W s = norm(c), d = dot(a, b);
    if (s == W(0) && d < W(0)) return Quat<T>::from_scalar_vector(T(0), perpendicular(from / norm(from)));
    if (s == W(0)) return Quat<T>::identity();  // parallel (NaN inputs take the path below)
    // Angle from atan2 of |a × b| and a·b; half-angle sine and cosine directly.
    const W half = std::atan2(s, d) / W(2);
    const W k = std::sin(half) / s;
    return Quat<T>::from_wxyz(T(std::cos(half)), T(k * c.x), T(k * c.y), T(k * c.z));
}

template <std::floating_point T>
SwingTwist<T> swing_twist(const Quat<T>& q, const Vec3<T>& axis) noexcept {
    ORIENT_ASSERT(detail::unit_or_nan(q) && detail::unit_or_nan(axis), "swing_twist: unit q and unit axis required");
    const T p = dot(q.vec(), axis);
    const Quat<T> projected = Quat<T>::from_scalar_vector(q.w, p * axis);
    const T n = norm(projected);
    if (n == T(0)) return {q, Quat<T>::identity()};
    Quat<T> twist = (T(1) / n) * projected;
    if (std::signbit(twist.w)) twist = -twist;
    return {q * conjugate(twist), twist};
}

template <std::floating_point T>
std::optional<Quat<T>> look_rotation(const Vec3<T>& forward, const Vec3<T>& up) noexcept {
    // The frame's columns: z along forward, x = up × z, y = z × x; the matrix [x y z] is the
    // rotation (Shepperd's method in to_quat).
    const T f = norm(forward), u = norm(up);
    if (!(f > T(0)) || !(u > T(0)) || !std::isfinite(f) || !std::isfinite(u)) return std::nullopt;
    const Vec3<T> z = forward / f;
    const Vec3<T> x0 = cross(up / u, z);
    const T s = norm(x0);  // sin of the angle between up and forward
    if (!(s > T(16) * std::numeric_limits<T>::epsilon())) return std::nullopt;
    const Vec3<T> x = x0 / s, y = cross(z, x);
    return to_quat(Mat3<T>::from_rows(x.x, y.x, z.x, x.y, y.y, z.y, x.z, y.z, z.z));
}

#define ORIENT_INST(T)                                                          \
    template Quat<T> from_two_vectors(const Vec3<T>&, const Vec3<T>&) noexcept; \
    template SwingTwist<T> swing_twist(const Quat<T>&, const Vec3<T>&) noexcept; \
    template std::optional<Quat<T>> look_rotation(const Vec3<T>&, const Vec3<T>&) noexcept;
ORIENT_INSTANTIATE(ORIENT_INST)
#undef ORIENT_INST

}  // namespace orient
