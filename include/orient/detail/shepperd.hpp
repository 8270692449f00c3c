#pragma once
/// \file detail/shepperd.hpp
/// Shepperd's matrix → quaternion (J. Guidance & Control 1(3), 1978) without a branch, in T.
/// Shared by `to_quat_fast`, the default float `to_quat` (in double; src/rotation_matrix.cpp)
/// and the fast tier (orient/fast.hpp).

#include <orient/quat.hpp>
#include <orient/rotation_matrix.hpp>

#include <cmath>

namespace orient::detail {

/// The largest of p = 1 + trace, 1 + 2 m_ii − trace (4w², 4x², 4y², 4z²) is the pivot; row k of
/// the symmetric table {p0 d32 d13 d21; d32 p1 s12 s13; d13 s12 p2 s23; d21 s13 s23 p3} (d, s the
/// off-diagonal differences and sums) is 4 q_k q, so one normalisation of it gives q; w ≥ 0.
/// It is scaled by 1 / (2 √pivot), its norm for a rotation (the square root then starts before
/// the row is known), or with `by_row_norm` by 1 / |row|, which costs a dependent square root
/// and gives a unit quaternion also for a matrix orthonormal only to its rounding (the default
/// float `to_quat`, in double: 0.42 ε against 0.48 ε the other way).
///
/// No branch: for random rotations a branch on the pivot mispredicts, and then each element
/// waits for its matrix to arrive from memory (measured 2.5× slower at 4·10⁶ elements,
/// docs/performance.md). GCC turns float comparisons that select values into branches, so the
/// pivot's index is built from sign bits of differences, and the row is read by index from the
/// ten distinct entries (the indices packed four bits each in one constant).
template <std::floating_point T, bool by_row_norm = false>
[[nodiscard]] inline Quat<T> shepperd(const Mat3<T>& m) noexcept {
    const T r11 = m(0, 0), r22 = m(1, 1), r33 = m(2, 2);
    // 4w² … 4z² as the diagonal's sum or differences plus one (as GLM: adding the one last is
    // 1.10 ε against 1.19 ε adding it first).
    const T sum12 = r11 + r22, diff12 = r11 - r22;
    const T v[10] = {(sum12 + r33) + T(1), (diff12 - r33) + T(1), T(1) - (diff12 + r33), (r33 - sum12) + T(1),
                     m(2, 1) - m(1, 2),    m(0, 2) - m(2, 0),     m(1, 0) - m(0, 1),     m(0, 1) + m(1, 0),
                     m(0, 2) + m(2, 0),    m(1, 2) + m(2, 1)};
    const auto negative = [](T a) { return unsigned(std::signbit(a)); };
    const unsigned k01 = negative(v[0] - v[1]), k23 = 2u + negative(v[2] - v[3]);
    const T b01 = v[0] < v[1] ? v[1] : v[0], b23 = v[2] < v[3] ? v[3] : v[2], pivot = b01 < b23 ? b23 : b01;
    const unsigned k = k01 + negative(b01 - b23) * (k23 - k01);
    // Row k's (w, x, y, z) as positions in v: k = 0 (0 4 5 6), 1 (4 1 7 8), 2 (5 7 2 9), 3 (6 8 9 3).
    const auto row = unsigned(0x3986'9275'8714'6540ULL >> (16u * k));
    const T w = v[row & 15u], x = v[(row >> 4) & 15u], y = v[(row >> 8) & 15u], z = v[(row >> 12) & 15u];
    const T norm = by_row_norm ? std::sqrt(w * w + x * x + y * y + z * z) : T(2) * std::sqrt(pivot);
    const T scale = std::copysign(T(1), w) / norm;  // copysign: GCC may turn a select into a branch
    return Quat<T>::from_wxyz(scale * w, scale * x, scale * y, scale * z);
}

}  // namespace orient::detail
