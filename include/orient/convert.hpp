#pragma once
/// \file convert.hpp
/// Every pair of representations. The direct conversions live with their types
/// (rotation_matrix.hpp, axis_angle.hpp, euler.hpp); the rest go through the unit
/// quaternion, whose conversions are the accurate ones, so that each `to_X(y)` exists for
/// every representation `y`: `to_quat`, `to_matrix`, `to_axis_angle`, `to_rotation_vector`,
/// `to_euler`.

#include <orient/axis_angle.hpp>
#include <orient/euler.hpp>
#include <orient/mat3.hpp>
#include <orient/quat.hpp>
#include <orient/rotation_matrix.hpp>

#include <concepts>

namespace orient {

/// Rotation matrix of a rotation vector.
template <std::floating_point T>
[[nodiscard]] Mat3<T> to_matrix(const RotationVector<T>& r) noexcept {
    return to_matrix(to_quat(r));
}

/// Axis and angle (in [0, π]) of Euler angles.
template <std::floating_point T>
[[nodiscard]] AxisAngle<T> to_axis_angle(const EulerAngles<T>& e) noexcept {
    return to_axis_angle(to_quat(e));
}

/// Rotation vector (angle in [0, π]) of a rotation matrix.
template <std::floating_point T>
[[nodiscard]] RotationVector<T> to_rotation_vector(const Mat3<T>& m) noexcept {
    return to_rotation_vector(to_quat(m));
}

/// Rotation vector (angle in [0, π]) of Euler angles.
template <std::floating_point T>
[[nodiscard]] RotationVector<T> to_rotation_vector(const EulerAngles<T>& e) noexcept {
    return to_rotation_vector(to_quat(e));
}

/// Euler angles of an axis–angle pair (unit axis).
template <std::floating_point T>
[[nodiscard]] EulerResult<T> to_euler(const AxisAngle<T>& aa, EulerOrder order,
                                      GimbalZero zero = GimbalZero::third) noexcept {
    return to_euler(to_quat(aa), order, zero);
}

/// Euler angles of a rotation vector.
template <std::floating_point T>
[[nodiscard]] EulerResult<T> to_euler(const RotationVector<T>& r, EulerOrder order,
                                      GimbalZero zero = GimbalZero::third) noexcept {
    return to_euler(to_quat(r), order, zero);
}

}  // namespace orient
