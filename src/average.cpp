// Weighted quaternion mean (Markley et al. 2007) by Jacobi's eigenvalue method, and the
// normalised-sum blend.
#include <orient/average.hpp>

#include "jacobi.hpp"
#include "numeric.hpp"

#include <array>
#include <cmath>
#include <limits>

namespace orient {

namespace {

template <std::floating_point T>
bool weights_ok(std::span<const Quat<T>> quats, std::span<const T> weights) {
    ORIENT_ASSERT(weights.empty() || weights.size() == quats.size(), "average/blend: one weight per quaternion");
    for (T w : weights)
        if (!(w >= T(0)) || !std::isfinite(w)) return false;
    return !quats.empty() && (weights.empty() || weights.size() == quats.size());
}

}  // namespace

template <std::floating_point T>
std::optional<Quat<T>> average(std::span<const Quat<T>> quats, std::span<const T> weights) {
    if (!weights_ok(quats, weights)) return std::nullopt;
    using C = detail::Compute<T>;
    // M is symmetric: its ten distinct entries, accumulated once each (half the arithmetic of
    // all sixteen, and exactly symmetric for Jacobi).
    C s[10]{};
    for (std::size_t n = 0; n < quats.size(); ++n) {
        const C w = weights.empty() ? C(1) : C(weights[n]);
        const C x = C(quats[n].x), y = C(quats[n].y), z = C(quats[n].z), r = C(quats[n].w);
        const C wx = w * x, wy = w * y, wz = w * z, wr = w * r;
        s[0] += wx * x, s[1] += wx * y, s[2] += wx * z, s[3] += wx * r;
        s[4] += wy * y, s[5] += wy * z, s[6] += wy * r;
        s[7] += wz * z, s[8] += wz * r, s[9] += wr * r;
    }
    std::array<std::array<C, 4>, 4> m{
        {{s[0], s[1], s[2], s[3]}, {s[1], s[4], s[5], s[6]}, {s[2], s[5], s[7], s[8]}, {s[3], s[6], s[8], s[9]}}},
        v{};
    for (const auto& row : m)
        for (C e : row)
            if (!std::isfinite(e)) return std::nullopt;
    detail::jacobi(m, v);
    std::size_t best = 0;
    for (std::size_t i = 1; i < 4; ++i)
        if (m[i][i] > m[best][best]) best = i;
    std::size_t second = best == 0 ? 1 : 0;
    for (std::size_t i = 0; i < 4; ++i)
        if (i != best && m[i][i] > m[second][second]) second = i;
    const C top = m[best][best];
    if (!(top > C(0))) return std::nullopt;
    if (top - m[second][second] <= C(64) * std::numeric_limits<C>::epsilon() * top) return std::nullopt;
    Quat<C> q = Quat<C>::from_xyzw(v[0][best], v[1][best], v[2][best], v[3][best]);
    q = canonical(normalize(q));
    return Quat<T>::from_xyzw(T(q.x), T(q.y), T(q.z), T(q.w));
}

template <std::floating_point T>
std::optional<Quat<T>> blend(std::span<const Quat<T>> quats, std::span<const T> weights) {
    if (!weights_ok(quats, weights)) return std::nullopt;
    using C = detail::Compute<T>;
    const Quat<C> first = Quat<C>::from_xyzw(C(quats[0].x), C(quats[0].y), C(quats[0].z), C(quats[0].w));
    Quat<C> sum = Quat<C>::from_xyzw(C(0), C(0), C(0), C(0));
    for (std::size_t n = 0; n < quats.size(); ++n) {
        const C w = weights.empty() ? C(1) : C(weights[n]);
        const Quat<C> q = Quat<C>::from_xyzw(C(quats[n].x), C(quats[n].y), C(quats[n].z), C(quats[n].w));
        sum = sum + (dot(q, first) < C(0) ? -w : w) * q;
    }
    const auto n = try_normalize(sum);
    if (!n) return std::nullopt;
    return Quat<T>::from_xyzw(T(n->x), T(n->y), T(n->z), T(n->w));
}

#define ORIENT_INST(T)                                                                     \
    template std::optional<Quat<T>> average(std::span<const Quat<T>>, std::span<const T>); \
    template std::optional<Quat<T>> blend(std::span<const Quat<T>>, std::span<const T>);
ORIENT_INSTANTIATE(ORIENT_INST)
#undef ORIENT_INST

}  // namespace orient
