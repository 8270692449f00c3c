#pragma once
/// \file mrp.hpp
/// Modified Rodrigues parameters (MRP): `p = a tan(θ/4)` for a rotation by θ about the unit
/// axis `a`, which is `v / (1 + w)` for the unit quaternion `(w, v)` (Schaub & Junkins,
/// "Analytical Mechanics of Space Systems", §3.8). A rotation has two sets, `p` and its shadow
/// `−p / |p|²` (the same rotation the other way round); `to_mrp` returns the one with
/// `|p| ≤ 1` (θ ∈ [0, π]), as scipy's `Rotation.as_mrp` does. Units: radians throughout.

#include <orient/quat.hpp>
#include <orient/vec3.hpp>

#include <cmath>
#include <concepts>
#include <type_traits>

namespace orient {

/// Three modified Rodrigues parameters. Any finite vector is a rotation; the zero vector is the
/// identity, |p| = 1 a half turn, and |p| → ∞ tends to the identity again (θ → 2π).
template <std::floating_point T>
struct ModifiedRodrigues {
    /// `axis · tan(angle/4)`.
    Vec3<T> vector{};

    /// Component-wise equality.
    friend constexpr bool operator==(const ModifiedRodrigues&, const ModifiedRodrigues&) = default;
};

/// The MRP of a unit quaternion with |p| ≤ 1: `v / (1 + |w|)`, the sign of `q` chosen so that
/// w ≥ 0 (q and −q give the same parameters). Within 2 ε per component (docs/accuracy.md); no division by a small
/// number (1 + |w| ≥ 1). At exactly 180° (w = 0) both `p` and `−p` have |p| = 1; this returns
/// `v` as given. NaN in gives NaN out.
template <std::floating_point T>
[[nodiscard]] constexpr ModifiedRodrigues<T> to_mrp(const Quat<T>& q) noexcept {
    ORIENT_ASSERT(detail::unit_or_nan(q), "to_mrp: q must be a unit quaternion");
    using C = std::conditional_t<std::is_same_v<T, float>, double, T>;  // float in double: ½ ε
    const C s = q.w < T(0) ? C(-1) : C(1), d = C(1) + s * C(q.w);
    return {Vec3<T>{T(s * C(q.x) / d), T(s * C(q.y) / d), T(s * C(q.z) / d)}};
}

/// The unit quaternion (w ≥ 0 when |p| ≤ 1) of any MRP: `((1 − |p|²), 2p) / (1 + |p|²)`, within
/// 2 ε per component of the exact one (docs/accuracy.md). A shadow set gives the same rotation (the quaternion of the other sign). NaN in
/// gives NaN out; an |p| so large that |p|² overflows gives the identity, its limit.
template <std::floating_point T>
[[nodiscard]] Quat<T> to_quat(const ModifiedRodrigues<T>& mrp) noexcept {
    using C = std::conditional_t<std::is_same_v<T, float>, double, T>;  // float in double: ½ ε
    const Vec3<C> p{C(mrp.vector.x), C(mrp.vector.y), C(mrp.vector.z)};
    const C s = squared_norm(p);
    // |p|² overflows: p is beyond 1e154 (double), a rotation within 4/|p| of a whole turn.
    if (std::isinf(s) && std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z))
        return Quat<T>::from_wxyz(T(-1), T(0), T(0), T(0));
    const C k = C(2) / (C(1) + s);
    return Quat<T>::from_wxyz(T((C(1) - s) / (C(1) + s)), T(k * p.x), T(k * p.y), T(k * p.z));
}

}  // namespace orient
