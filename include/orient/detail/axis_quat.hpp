#pragma once
/// \file detail/axis_quat.hpp
/// A quaternion times the rotation about a coordinate axis, in eight multiplications instead of
/// a full product's sixteen (six of its terms are zero), and the product of two axis rotations in
/// four. Shared by the Euler conversions of both
/// tiers (src/euler.cpp, orient/fast.hpp).

#include <orient/euler.hpp>
#include <orient/quat.hpp>

namespace orient::detail {

/// q ⊗ (c + s·e) (`right`) or (c + s·e) ⊗ q for the unit axis quaternion e of `axis`.
template <std::floating_point T>
[[nodiscard]] inline Quat<T> times_axis(const Quat<T>& q, Axis axis, T c, T s, bool right) noexcept {
    const T g = right ? s : -s;  // the sign of the terms that differ between the two sides
    switch (axis) {
        case Axis::x:
            return Quat<T>::from_wxyz(c * q.w - s * q.x, c * q.x + s * q.w, c * q.y + g * q.z, c * q.z - g * q.y);
        case Axis::y:
            return Quat<T>::from_wxyz(c * q.w - s * q.y, c * q.x - g * q.z, c * q.y + s * q.w, c * q.z + g * q.x);
        default: return Quat<T>::from_wxyz(c * q.w - s * q.z, c * q.x + g * q.y, c * q.y - g * q.x, c * q.z + s * q.w);
    }
}

/// (c0 + s0·e_i) ⊗ (c1 + s1·e_j) (`right`) or (c1 + s1·e_j) ⊗ (c0 + s0·e_i) for i ≠ j: four
/// multiplications. e_i e_j = ±e_k, + when (i, j, k) is cyclic; e_j e_i = −e_i e_j.
template <std::floating_point T>
[[nodiscard]] inline Quat<T> axis_pair(Axis i, Axis j, T c0, T s0, T c1, T s1, bool right) noexcept {
    const int a = static_cast<int>(i), b = static_cast<int>(j);
    const bool cyclic = (b - a + 3) % 3 == 1;
    const T si = s0 * c1, sj = c0 * s1, sk = cyclic == right ? s0 * s1 : -(s0 * s1);
    const auto part = [&](int axis) { return axis == a ? si : axis == b ? sj : sk; };
    return Quat<T>::from_wxyz(c0 * c1, part(0), part(1), part(2));
}

}  // namespace orient::detail
