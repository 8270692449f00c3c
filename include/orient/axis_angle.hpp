#pragma once
/// \file axis_angle.hpp
/// Axis–angle pairs and rotation vectors (axis × angle), and their conversions to and from
/// quaternions and matrices. (convert.hpp has the remaining pairs.)

#include <orient/mat3.hpp>
#include <orient/quat.hpp>
#include <orient/vec3.hpp>

#include <concepts>

namespace orient {

/// A rotation by `angle` radians about the unit vector `axis` (right-hand rule).
template <std::floating_point T>
struct AxisAngle {
    /// Unit axis.
    Vec3<T> axis{T(1), T(0), T(0)};
    /// Radians, right-handed about the axis.
    T angle{};

    /// Component-wise equality.
    friend constexpr bool operator==(const AxisAngle&, const AxisAngle&) = default;
};

/// A rotation vector: the unit axis scaled by the angle in radians (the exponential
/// coordinates of the rotation). Its length may exceed π; the zero vector is the identity.
template <std::floating_point T>
struct RotationVector {
    /// Axis times angle (radians).
    Vec3<T> vector{};

    /// Component-wise equality.
    friend constexpr bool operator==(const RotationVector&, const RotationVector&) = default;
};

/// The rotation vector of an axis–angle pair, `axis · angle`, the angle kept as given.
template <std::floating_point T>
[[nodiscard]] constexpr RotationVector<T> to_rotation_vector(const AxisAngle<T>& aa) noexcept {
    return {aa.angle * aa.axis};
}

/// The axis–angle pair of a rotation vector: angle `|r|` (not wrapped), axis `r/|r|`; the
/// zero vector gives angle 0 about x.
template <std::floating_point T>
[[nodiscard]] AxisAngle<T> to_axis_angle(const RotationVector<T>& r) noexcept {
    const T angle = norm(r.vector);
    if (angle == T(0)) return {{T(1), T(0), T(0)}, T(0)};
    return {r.vector / angle, angle};
}

/// Unit quaternion `(cos θ/2, a sin θ/2)`. Requires a unit axis; any angle.
template <std::floating_point T>
[[nodiscard]] Quat<T> to_quat(const AxisAngle<T>& aa) noexcept;

/// Axis and angle of unit quaternion `q`, with the angle in [0, π] (`q` and `−q` give the
/// same answer) computed as `2 atan2(|v|, |w|)`, never `2 acos(w)`. The identity gives
/// angle 0 about x. Accuracy: docs/accuracy.md.
template <std::floating_point T>
[[nodiscard]] AxisAngle<T> to_axis_angle(const Quat<T>& q) noexcept;

/// Rotation matrix of an axis–angle pair (Rodrigues' formula). Requires a unit axis.
template <std::floating_point T>
[[nodiscard]] Mat3<T> to_matrix(const AxisAngle<T>& aa) noexcept;

/// Axis–angle of a rotation matrix (via the accurate matrix → quaternion conversion).
template <std::floating_point T>
[[nodiscard]] AxisAngle<T> to_axis_angle(const Mat3<T>& m) noexcept;

/// Unit quaternion of rotation vector `r` (axis · angle, radians): `exp((0, r/2))`,
/// accurate for tiny `r` (series) and for any length.
template <std::floating_point T>
[[nodiscard]] Quat<T> to_quat(const RotationVector<T>& r) noexcept;

/// Rotation vector (axis · angle, angle in [0, π]) of unit quaternion `q`; `q` and `−q`
/// give the same vector. `2 atan2(|v|, |w|) v/|v|` with the sign of `w` folded in.
template <std::floating_point T>
[[nodiscard]] RotationVector<T> to_rotation_vector(const Quat<T>& q) noexcept;

}  // namespace orient
