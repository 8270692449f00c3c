#pragma once
/// \file rotation_matrix.hpp
/// Rotation matrices: conversion to and from quaternions, checks, and the nearest rotation.

#include <orient/mat3.hpp>
#include <orient/quat.hpp>

#include <concepts>
#include <type_traits>

namespace orient {

/// Rotation matrix of the rotation `q` denotes (`to_matrix(a * b) == to_matrix(a) *
/// to_matrix(b)`). Scaled by `2/|q|²` rather than 2, so that a quaternion normalised in T
/// (unit only to within an ε or two) still gives a matrix within ~2 ε of the exact rotation,
/// and any non-zero `q` gives a rotation. Zero gives NaN.
template <std::floating_point T>
[[nodiscard]] constexpr Mat3<T> to_matrix(const Quat<T>& qt) noexcept {
    // float is computed in double (the result is then correctly rounded).
    using C = std::conditional_t<sizeof(T) <= 4, double, T>;
    const C x = qt.x, y = qt.y, z = qt.z, w = qt.w;
    // 2/|q|², as 2(1 − e) when |q|² = 1 + e is as close to 1 as a quaternion normalised in T
    // is (|e| ≤ 2⁻¹⁶ for float, 2⁻²⁸ for double: the dropped 2e² is below 2⁻³² resp. 2⁻⁵⁶),
    // which skips the division.
    const C n = x * x + y * y + z * z + w * w, e = n - C(1);
    constexpr C near = sizeof(T) <= 4 ? C(1) / C(65536) : C(1) / C(268435456);
    const C s = e * e <= near * near ? C(2) - C(2) * e : C(2) / n;
    // The products do not wait for the scale; it is applied last (shorter dependency chains:
    // a loop over many quaternions keeps more of them in flight).
    const C xx = x * x, yy = y * y, zz = z * z;
    const C xy = x * y, xz = x * z, yz = y * z;
    const C wx = w * x, wy = w * y, wz = w * z;
    return Mat3<T>::from_rows(T(C(1) - s * (yy + zz)), T(s * (xy - wz)), T(s * (xz + wy)),  //
                              T(s * (xy + wz)), T(C(1) - s * (xx + zz)), T(s * (yz - wx)),  //
                              T(s * (xz - wy)), T(s * (yz + wx)), T(C(1) - s * (xx + yy)));
}

/// Unit quaternion (with `w ≥ 0`) of rotation matrix `m`. Magnitudes of all four components
/// by Sarabandi & Thomas, "Accurate computation of quaternions from rotation matrices"
/// (ARK 2018), which uses the off-diagonal sums and differences where `1 ± trace` terms
/// would cancel; signs relative to the largest component, as in Shepperd's method (J.
/// Guidance & Control 1(3), 1978), so that they stay right at and near 180°. The diagonal
/// form is used for components above 0.35 (threshold measured, see the source). Error
/// ≤ 0.75 ε for rotation matrices (measured 0.59 ε, docs/accuracy.md). A non-rotation gives an unspecified
/// unit quaternion; check with `is_rotation` or project with `orthonormalize` first.
template <std::floating_point T>
[[nodiscard]] Quat<T> to_quat(const Mat3<T>& m) noexcept;

/// Faster, less accurate matrix → quaternion (Shepperd): the largest component from the
/// diagonal, the others from one row of sums/differences, one normalisation. Error ≤ 2 ε.
template <std::floating_point T>
[[nodiscard]] Quat<T> to_quat_fast(const Mat3<T>& m) noexcept;

/// The largest entry of `|mᵀm − I|`: how far `m` is from orthonormal.
template <std::floating_point T>
[[nodiscard]] T orthonormality_error(const Mat3<T>& m) noexcept;

/// True when `m` is orthonormal within `tolerance` (`orthonormality_error(m) <= tolerance`)
/// and has determinant +1 (not a reflection). NaN gives false.
template <std::floating_point T>
[[nodiscard]] bool is_rotation(const Mat3<T>& m, T tolerance) noexcept;

/// Outcome of `orthonormalize`.
enum class OrthonormalizeStatus : unsigned char {
    ok,  ///< `rotation` is the nearest rotation to the input
    reflection,  ///< the input has det < 0: its nearest orthogonal matrix is a reflection
    singular,  ///< the input is (numerically) singular or not finite: no nearest rotation
};

/// The nearest rotation to a matrix (`orthonormalize`), and whether there is one.
template <std::floating_point T>
struct Orthonormalized {
    Mat3<T> rotation = Mat3<T>::identity();  ///< valid only when `status == ok`
    /// Whether `rotation` is the nearest rotation, or why there is none.
    OrthonormalizeStatus status = OrthonormalizeStatus::ok;
    /// Whether `status` is `ok`.
    [[nodiscard]] explicit operator bool() const noexcept { return status == OrthonormalizeStatus::ok; }
};

/// The rotation nearest to `m` in the Frobenius norm: the orthogonal factor of the polar
/// decomposition `m = R S`, by Newton's iteration `X ← (ζX + (ζX)⁻ᵀ)/2` with determinant
/// scaling (Higham, "Computing the polar decomposition — with applications", SIAM J. Sci.
/// Stat. Comput. 7(4), 1986). A reflection (det m < 0) is reported, never silently turned
/// into a rotation; so is a singular or non-finite input.
template <std::floating_point T>
[[nodiscard]] Orthonormalized<T> orthonormalize(const Mat3<T>& m) noexcept;

}  // namespace orient
