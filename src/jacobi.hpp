#pragma once
// Eigenvalues and eigenvectors of small symmetric matrices, for the quaternion mean
// (average.cpp) and Davenport's q-method (align.cpp).

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>

namespace orient::detail {

// Cyclic Jacobi for a symmetric 4×4 matrix (Golub & Van Loan, "Matrix Computations",
// §8.5): plane rotations zero each off-diagonal entry in turn until the off-diagonal mass
// is negligible. On return a is diagonal (the eigenvalues) and the columns of v are the
// eigenvectors.
template <class C>
void jacobi(std::array<std::array<C, 4>, 4>& a, std::array<std::array<C, 4>, 4>& v) {
    for (std::size_t i = 0; i < 4; ++i)
        for (std::size_t j = 0; j < 4; ++j) v[i][j] = i == j ? C(1) : C(0);
    for (int sweep = 0; sweep < 64; ++sweep) {
        C off = 0, diag = 0;
        for (std::size_t p = 0; p < 4; ++p) {
            diag += a[p][p] * a[p][p];
            for (std::size_t q = p + 1; q < 4; ++q) off += a[p][q] * a[p][q];
        }
        if (!(off > std::numeric_limits<C>::epsilon() * std::numeric_limits<C>::epsilon() * diag * C(1e-4))) return;
        for (std::size_t p = 0; p < 4; ++p)
            for (std::size_t q = p + 1; q < 4; ++q) {
                if (a[p][q] == C(0)) continue;
                // Rotation by φ with cot 2φ = θ zeroes a[p][q]; t = tan φ, the smaller root.
                const C theta = (a[q][q] - a[p][p]) / (C(2) * a[p][q]);
                const C t = (theta >= C(0) ? C(1) : C(-1)) / (std::fabs(theta) + std::sqrt(theta * theta + C(1)));
                const C c = C(1) / std::sqrt(t * t + C(1)), s = t * c;
                for (std::size_t k = 0; k < 4; ++k) {  // columns p and q
                    const C akp = a[k][p], akq = a[k][q];
                    a[k][p] = c * akp - s * akq;
                    a[k][q] = s * akp + c * akq;
                }
                for (std::size_t k = 0; k < 4; ++k) {  // rows p and q
                    const C apk = a[p][k], aqk = a[q][k];
                    a[p][k] = c * apk - s * aqk;
                    a[q][k] = s * apk + c * aqk;
                }
                for (std::size_t k = 0; k < 4; ++k) {
                    const C vkp = v[k][p], vkq = v[k][q];
                    v[k][p] = c * vkp - s * vkq;
                    v[k][q] = s * vkp + c * vkq;
                }
            }
    }
}

}  // namespace orient::detail
