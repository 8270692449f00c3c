#pragma once
/// \file detail/axis_quat.hpp
/// A quaternion times the rotation about a coordinate axis, in eight multiplications instead of
/// a full product's sixteen (six of its terms are zero). Shared by the Euler conversions of both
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

}  // namespace orient::detail
