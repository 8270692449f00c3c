#pragma once
/// \file eigen.hpp
/// Conversions between orient's types and Eigen's (Eigen 3.4). Optional: include it only
/// where Eigen is available; the rest of orient does not depend on Eigen.
///
/// Component orders are the trap this header removes: Eigen's `Quaternion(w, x, y, z)`
/// constructor takes w first while its storage (`coeffs()`) is x, y, z, w. Both libraries
/// use column vectors and Hamilton quaternions, so matrices and rotations carry over as is.

#include <orient/mat3.hpp>
#include <orient/quat.hpp>
#include <orient/vec3.hpp>

#include <Eigen/Geometry>

namespace orient {

/// As Eigen's quaternion (the same rotation; Eigen's constructor takes w first).
template <std::floating_point T>
[[nodiscard]] Eigen::Quaternion<T> to_eigen(const Quat<T>& q) {
    return Eigen::Quaternion<T>(q.w, q.x, q.y, q.z);
}
/// From Eigen's quaternion.
template <std::floating_point T>
[[nodiscard]] Quat<T> from_eigen(const Eigen::Quaternion<T>& q) {
    return Quat<T>::from_wxyz(q.w(), q.x(), q.y(), q.z());
}

/// \overload
template <std::floating_point T>
[[nodiscard]] Eigen::Matrix<T, 3, 3> to_eigen(const Mat3<T>& m) {
    Eigen::Matrix<T, 3, 3> r;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) r(i, j) = m(i, j);
    return r;
}
/// From Eigen's 3×3 matrix (element by element: the same matrix).
template <std::floating_point T>
[[nodiscard]] Mat3<T> from_eigen(const Eigen::Matrix<T, 3, 3>& m) {
    Mat3<T> r;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) r(i, j) = m(i, j);
    return r;
}

/// As Eigen's 3-vector.
template <std::floating_point T>
[[nodiscard]] Eigen::Matrix<T, 3, 1> to_eigen(const Vec3<T>& v) {
    return Eigen::Matrix<T, 3, 1>(v.x, v.y, v.z);
}
/// From Eigen's 3-vector.
template <std::floating_point T>
[[nodiscard]] Vec3<T> from_eigen(const Eigen::Matrix<T, 3, 1>& v) {
    return {v[0], v[1], v[2]};
}

}  // namespace orient
