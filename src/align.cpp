// Wahba's problem by Davenport's q-method (align.hpp).
#include <orient/align.hpp>
#include <orient/construct.hpp>
#include <orient/rotation_matrix.hpp>

#include <orient/detail/charconv.hpp>

#include "jacobi.hpp"
#include "numeric.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <string>

namespace orient {

namespace {
std::string shortest(double v) {
    char buf[64];
    return std::string(buf, detail::to_chars_shortest(buf, buf + sizeof buf, v).ptr);
}
}  // namespace

template <std::floating_point T>
Result<Alignment<T>> align_vectors(std::span<const Vec3<T>> a, std::span<const Vec3<T>> b, std::span<const T> weights) {
    using C = detail::Compute<T>;
    using V = Vec3<C>;
    const auto error = [](std::string m) { return Error{ErrorCode::invalid_argument, std::move(m), 0, 0}; };
    if (a.size() != b.size())
        return error("align_vectors: " + std::to_string(a.size()) + " vectors in a but " + std::to_string(b.size()) +
                     " in b");
    if (a.empty()) return error("align_vectors: no vectors");
    if (!weights.empty() && weights.size() != a.size())
        return error("align_vectors: " + std::to_string(weights.size()) + " weights for " + std::to_string(a.size()) +
                     " pairs");
    // B = Σ wᵢ aᵢ bᵢᵀ.
    std::array<std::array<C, 3>, 3> B{};
    C total = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        const C w = weights.empty() ? C(1) : C(weights[i]);
        if (!(w >= 0) || !std::isfinite(w))
            return error("align_vectors: weight at index " + std::to_string(i) + " is " + shortest(double(w)) +
                         ": negative or not finite");
        const V ai{C(a[i].x), C(a[i].y), C(a[i].z)}, bi{C(b[i].x), C(b[i].y), C(b[i].z)};
        if (!std::isfinite(ai.x + ai.y + ai.z + bi.x + bi.y + bi.z))
            return error("align_vectors: the pair at index " + std::to_string(i) + " is not finite");
        const C av[3] = {ai.x, ai.y, ai.z}, bv[3] = {bi.x, bi.y, bi.z};
        for (std::size_t r = 0; r < 3; ++r)
            for (std::size_t c = 0; c < 3; ++c) B[r][c] += w * av[r] * bv[c];
        total += w;
    }
    if (!(total > 0)) return error("align_vectors: every weight is zero");

    // Davenport's K (Shuster's passive convention, whose quaternion is the conjugate of ours):
    // [[S − σI, z], [zᵀ, σ]], S = B + Bᵀ, σ = tr B, z = (B₂₃ − B₃₂, B₃₁ − B₁₃, B₁₂ − B₂₁).
    const C sigma = B[0][0] + B[1][1] + B[2][2];
    const C z[3] = {B[1][2] - B[2][1], B[2][0] - B[0][2], B[0][1] - B[1][0]};
    std::array<std::array<C, 4>, 4> K{}, vecs{};
    for (std::size_t r = 0; r < 3; ++r) {
        for (std::size_t c = 0; c < 3; ++c) K[r][c] = B[r][c] + B[c][r] - (r == c ? sigma : C(0));
        K[r][3] = K[3][r] = z[r];
    }
    K[3][3] = sigma;
    detail::jacobi(K, vecs);
    std::size_t best = 0;
    for (std::size_t i = 1; i < 4; ++i)
        if (K[i][i] > K[best][best]) best = i;
    C second = -std::numeric_limits<C>::infinity();
    for (std::size_t i = 0; i < 4; ++i)
        if (i != best) second = std::max(second, K[i][i]);
    const C top = K[best][best];
    // λ₁ − λ₂ = 2 (s₂ + s₃) in the singular values of B: zero when B has rank ≤ 1.
    const bool unique = top - second > C(64) * std::numeric_limits<C>::epsilon() * std::max(std::abs(top), C(1e-300));

    Quat<C> q;
    V line{C(1), C(0), C(0)};  // for rank ≤ 1: the direction all the aᵢ lie along
    if (unique) {
        q = Quat<C>::from_xyzw(-vecs[0][best], -vecs[1][best], -vecs[2][best], vecs[3][best]);
    } else {
        // B = σ u vᵀ: the shortest arc from v to u. u from the pair that contributes most.
        std::size_t k = 0;
        C most = -1;
        for (std::size_t i = 0; i < a.size(); ++i) {
            const C w = weights.empty() ? C(1) : C(weights[i]);
            const C c = w * norm(V{C(a[i].x), C(a[i].y), C(a[i].z)}) * norm(V{C(b[i].x), C(b[i].y), C(b[i].z)});
            if (c > most) most = c, k = i;
        }
        const V u{C(a[k].x), C(a[k].y), C(a[k].z)};
        if (norm(u) > 0) line = u;
        const V v{B[0][0] * u.x + B[1][0] * u.y + B[2][0] * u.z, B[0][1] * u.x + B[1][1] * u.y + B[2][1] * u.z,
                  B[0][2] * u.x + B[1][2] * u.y + B[2][2] * u.z};  // Bᵀu ∝ v
        q = (norm(u) > 0 && norm(v) > 0) ? from_two_vectors(v, u) : Quat<C>::identity();
    }
    q = canonical(normalize(q));

    Alignment<T> out;
    out.rotation = Quat<T>::from_xyzw(T(q.x), T(q.y), T(q.z), T(q.w));
    out.unique = unique;
    C sum = 0;
    if (unique) {
        for (std::size_t i = 0; i < a.size(); ++i) {
            const C w = weights.empty() ? C(1) : C(weights[i]);
            const V r = V{C(a[i].x), C(a[i].y), C(a[i].z)} - rotate(q, V{C(b[i].x), C(b[i].y), C(b[i].z)});
            sum += w * dot(r, r);
        }
    } else {
        // Every aᵢ = αᵢ u and bᵢ = βᵢ v with C v = u: the residuals are (αᵢ − βᵢ) u, from the
        // norms alone (a perfect fit of one pair then gives 0 exactly, not the rounding of C bᵢ).
        for (std::size_t i = 0; i < a.size(); ++i) {
            const C w = weights.empty() ? C(1) : C(weights[i]);
            const V ai{C(a[i].x), C(a[i].y), C(a[i].z)}, bi{C(b[i].x), C(b[i].y), C(b[i].z)};
            const C alpha = dot(ai, line) < 0 ? -norm(ai) : norm(ai);
            const C beta = dot(rotate(q, bi), line) < 0 ? -norm(bi) : norm(bi);
            sum += w * (alpha - beta) * (alpha - beta);
        }
    }
    out.rssd = T(std::sqrt(sum));

    // Covariance (tr(M) I − M)⁻¹ with M = B Cᵀ, by the adjugate.
    const Mat3<C> R = to_matrix(q);
    std::array<std::array<C, 3>, 3> M{}, A{};
    for (std::size_t r = 0; r < 3; ++r)
        for (std::size_t c = 0; c < 3; ++c)
            for (std::size_t k = 0; k < 3; ++k) M[r][c] += B[r][k] * R(static_cast<int>(c), static_cast<int>(k));
    const C tr = M[0][0] + M[1][1] + M[2][2];
    for (std::size_t r = 0; r < 3; ++r)
        for (std::size_t c = 0; c < 3; ++c) A[r][c] = (r == c ? tr : C(0)) - C(0.5) * (M[r][c] + M[c][r]);
    const C c00 = A[1][1] * A[2][2] - A[1][2] * A[2][1], c01 = A[1][2] * A[2][0] - A[1][0] * A[2][2],
            c02 = A[1][0] * A[2][1] - A[1][1] * A[2][0];
    const C det = A[0][0] * c00 + A[0][1] * c01 + A[0][2] * c02;
    const C inv = unique ? C(1) / det : std::numeric_limits<C>::infinity();
    const C adj[9] = {c00, A[0][2] * A[2][1] - A[0][1] * A[2][2], A[0][1] * A[1][2] - A[0][2] * A[1][1],
                      c01, A[0][0] * A[2][2] - A[0][2] * A[2][0], A[0][2] * A[1][0] - A[0][0] * A[1][2],
                      c02, A[0][1] * A[2][0] - A[0][0] * A[2][1], A[0][0] * A[1][1] - A[0][1] * A[1][0]};
    for (unsigned k = 0; k < 9; ++k) out.covariance.data[k] = T(adj[k] * inv);
    return out;
}

#define ORIENT_INST(T) \
    template Result<Alignment<T>> align_vectors(std::span<const Vec3<T>>, std::span<const Vec3<T>>, std::span<const T>);
ORIENT_INSTANTIATE(ORIENT_INST)
#undef ORIENT_INST

}  // namespace orient
