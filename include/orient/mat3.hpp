#pragma once
/// \file mat3.hpp
/// A 3×3 matrix, row-major, for column vectors (`v' = M v`).

#include <orient/vec3.hpp>

#include <array>
#include <concepts>

namespace orient {

/// 3×3 matrix stored row-major: `m(row, col)`, `m.data[3 * row + col]`. Column-vector
/// semantics: `M * v` transforms `v`, and `(A * B) * v == A * (B * v)`.
template <std::floating_point T>
struct Mat3 {
    /// Row-major: `data[3 * row + col]`.
    std::array<T, 9> data{};

    /// Element (row, col), 0-based.
    constexpr T& operator()(int row, int col) noexcept { return data[static_cast<unsigned>(3 * row + col)]; }
    /// \overload
    constexpr const T& operator()(int row, int col) const noexcept {
        return data[static_cast<unsigned>(3 * row + col)];
    }

    /// The identity matrix.
    static constexpr Mat3 identity() noexcept { return {{T(1), T(0), T(0), T(0), T(1), T(0), T(0), T(0), T(1)}}; }

    /// Builds a matrix from nine numbers given row by row.
    static constexpr Mat3 from_rows(T m00, T m01, T m02, T m10, T m11, T m12, T m20, T m21, T m22) noexcept {
        return {{m00, m01, m02, m10, m11, m12, m20, m21, m22}};
    }

    /// Element-wise equality.
    friend constexpr bool operator==(const Mat3&, const Mat3&) = default;
};

/// The matrix product.
template <std::floating_point T>
constexpr Mat3<T> operator*(const Mat3<T>& a, const Mat3<T>& b) noexcept {
    Mat3<T> r;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) r(i, j) = a(i, 0) * b(0, j) + a(i, 1) * b(1, j) + a(i, 2) * b(2, j);
    return r;
}

/// \overload
template <std::floating_point T>
constexpr Vec3<T> operator*(const Mat3<T>& m, const Vec3<T>& v) noexcept {
    return {m(0, 0) * v.x + m(0, 1) * v.y + m(0, 2) * v.z, m(1, 0) * v.x + m(1, 1) * v.y + m(1, 2) * v.z,
            m(2, 0) * v.x + m(2, 1) * v.y + m(2, 2) * v.z};
}

/// Transpose (for a rotation, its inverse).
template <std::floating_point T>
constexpr Mat3<T> transpose(const Mat3<T>& m) noexcept {
    return Mat3<T>::from_rows(m(0, 0), m(1, 0), m(2, 0), m(0, 1), m(1, 1), m(2, 1), m(0, 2), m(1, 2), m(2, 2));
}

/// Determinant.
template <std::floating_point T>
constexpr T determinant(const Mat3<T>& m) noexcept {
    return m(0, 0) * (m(1, 1) * m(2, 2) - m(1, 2) * m(2, 1)) - m(0, 1) * (m(1, 0) * m(2, 2) - m(1, 2) * m(2, 0)) +
        m(0, 2) * (m(1, 0) * m(2, 1) - m(1, 1) * m(2, 0));
}

/// Column `c` as a vector.
template <std::floating_point T>
constexpr Vec3<T> column(const Mat3<T>& m, int c) noexcept {
    return {m(0, c), m(1, c), m(2, c)};
}

}  // namespace orient
