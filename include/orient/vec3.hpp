#pragma once
/// \file vec3.hpp
/// A 3-vector of floating-point numbers with the small algebra rotations need.

#include <cmath>
#include <concepts>

namespace orient {

/// Three components `x, y, z`, stored in that order. An aggregate: `Vec3<double>{1, 2, 3}`.
template <std::floating_point T>
struct Vec3 {
    T x{};  ///< the first component
    T y{};  ///< the second
    T z{};  ///< the third

    /// Component `i` (0: x, 1: y, 2: z).
    constexpr T& operator[](int i) noexcept { return i == 0 ? x : (i == 1 ? y : z); }
    /// \overload
    constexpr const T& operator[](int i) const noexcept { return i == 0 ? x : (i == 1 ? y : z); }

    /// Component-wise equality.
    friend constexpr bool operator==(const Vec3&, const Vec3&) = default;
};

/// Component-wise sum.
template <std::floating_point T>
constexpr Vec3<T> operator+(const Vec3<T>& a, const Vec3<T>& b) noexcept {
    return {a.x + b.x, a.y + b.y, a.z + b.z};
}
/// Component-wise difference.
template <std::floating_point T>
constexpr Vec3<T> operator-(const Vec3<T>& a, const Vec3<T>& b) noexcept {
    return {a.x - b.x, a.y - b.y, a.z - b.z};
}
/// Negation.
template <std::floating_point T>
constexpr Vec3<T> operator-(const Vec3<T>& a) noexcept {
    return {-a.x, -a.y, -a.z};
}
/// Scaling by `s`.
template <std::floating_point T>
constexpr Vec3<T> operator*(T s, const Vec3<T>& a) noexcept {
    return {s * a.x, s * a.y, s * a.z};
}
/// \overload
template <std::floating_point T>
constexpr Vec3<T> operator*(const Vec3<T>& a, T s) noexcept {
    return {s * a.x, s * a.y, s * a.z};
}
/// Division by `s`.
template <std::floating_point T>
constexpr Vec3<T> operator/(const Vec3<T>& a, T s) noexcept {
    return {a.x / s, a.y / s, a.z / s};
}

/// Dot product.
template <std::floating_point T>
constexpr T dot(const Vec3<T>& a, const Vec3<T>& b) noexcept {
    return a.x * b.x + a.y * b.y + a.z * b.z;
}

/// Cross product `a × b` (right-handed).
template <std::floating_point T>
constexpr Vec3<T> cross(const Vec3<T>& a, const Vec3<T>& b) noexcept {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

/// Euclidean length `sqrt(x² + y² + z²)` (relative error ≤ 2 ε; squares may overflow
/// beyond ~1e154 in double, far outside the range of rotation data).
template <std::floating_point T>
T norm(const Vec3<T>& a) noexcept {
    return std::sqrt(dot(a, a));
}

/// Squared length.
template <std::floating_point T>
constexpr T squared_norm(const Vec3<T>& a) noexcept {
    return dot(a, a);
}

}  // namespace orient
