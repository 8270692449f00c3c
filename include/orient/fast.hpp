#pragma once
/// \file fast.hpp
/// The scalar fast tier: each function of the default tier that is slower than the faster of
/// Eigen and GLM in the benchmark, again with an `Accuracy` argument (orient/accuracy.hpp, the
/// batch API's tag). `Accuracy::accurate` is the default function itself; `Accuracy::fast`
/// computes float in float with the peers' cheaper algorithms, inline, aiming never to be
/// slower than the faster peer (docs/performance.md measures it and names each case where it
/// is, with the reason) and no less accurate than it (docs/accuracy.md lists where its largest
/// error is above the peer's at all; the accuracy suite allows 10 % + 0.5 ε), with the same
/// conventions and never NaN for valid input. It has no branch on data that random inputs make
/// unpredictable, so its speed does not depend on the order of the inputs. The tag is meant to
/// be a constant at the call, where the choice costs nothing.
///
/// Bounds against the default tier, in ε of T, on unit inputs (tests/unit/test_fast.cpp):
/// components of quaternions and matrices 8 ε; Euler angles 8 ε where the middle angle is at
/// least 0.1 rad from gimbal lock (nearer, the outer angles are ill conditioned in any tier),
/// and the rotation they give within 8 ε of the input's everywhere (at the lock only the sum or
/// difference of the outer angles is defined); rotation vectors 8 ε relative to max(1, |r|);
/// slerp 16 ε (acos of the dot product, as the peers).

#include <orient/accuracy.hpp>
#include <orient/axis_angle.hpp>
#include <orient/detail/axis_quat.hpp>
#include <orient/detail/shepperd.hpp>
#include <orient/euler.hpp>
#include <orient/interpolate.hpp>
#include <orient/quat.hpp>
#include <orient/rotation_matrix.hpp>

#include <cmath>
#include <limits>
#include <numbers>

namespace orient {

namespace detail::fast {

// Unit q: the products twice over, as GLM and Eigen (no division by |q|²).
template <std::floating_point T>
[[nodiscard]] inline Mat3<T> to_matrix(const Quat<T>& q) noexcept {
    const T x2 = q.x + q.x, y2 = q.y + q.y, z2 = q.z + q.z;
    const T xx = q.x * x2, yy = q.y * y2, zz = q.z * z2, xy = q.x * y2, xz = q.x * z2, yz = q.y * z2;
    const T wx = q.w * x2, wy = q.w * y2, wz = q.w * z2;
    return Mat3<T>::from_rows(T(1) - (yy + zz), xy - wz, xz + wy, xy + wz, T(1) - (xx + zz), yz - wx, xz - wy, yz + wx,
                              T(1) - (xx + yy));
}

// The product of the three axis rotations, the half-angle sines and cosines in T: the first
// two in four multiplications, the third in eight (as the default tier, in T's libm). For
// double the default tier is faster already (its own sine series): it is used.
template <std::floating_point T>
[[nodiscard]] inline Quat<T> to_quat(const EulerAngles<T>& e) noexcept {
    if constexpr (sizeof(T) > 4) {
        return orient::to_quat(e);
    } else {
        const bool right = e.order.frame == Frame::intrinsic;
        const T h0 = e.angles[0] * T(0.5), h1 = e.angles[1] * T(0.5), h2 = e.angles[2] * T(0.5);
        const Quat<T> p =
            axis_pair(e.order.first, e.order.second, std::cos(h0), std::sin(h0), std::cos(h1), std::sin(h1), right);
        return times_axis(p, e.order.third, std::cos(h2), std::sin(h2), right);
    }
}

// Bernardes & Viollet's direct method (PLoS ONE, 2022) in T, as the default tier's but with
// T's functions: the outer angles each from one atan2 of products; the middle one, for
// Tait–Bryan sequences, from its sine 2(w q_j − ± q_i q_k) by asin within 64° (as GLM, where
// asin is well conditioned) and by atan2 beyond, for proper ones as 2 atan2 of the half-norms.
// The lock is told from the squared half-norms, which cost no square root.
template <std::floating_point T>
[[nodiscard]] inline EulerResult<T> to_euler(const Quat<T>& q, EulerOrder order, GimbalZero zero) noexcept {
    const bool intrinsic = order.frame == Frame::intrinsic;
    const int i = static_cast<int>(intrinsic ? order.third : order.first), j = static_cast<int>(order.second);
    int k = static_cast<int>(intrinsic ? order.first : order.third);
    const bool proper = i == k;
    if (proper) k = 3 - i - j;
    const T sign = T((i - j) * (j - k) * (k - i) / 2);
    const T v[3] = {q.x, q.y, q.z};
    T a, b, c, d;
    if (proper)
        a = q.w, b = v[i], c = v[j], d = v[k] * sign;
    else
        a = q.w - v[j], b = v[i] + v[k] * sign, c = v[j] + q.w, d = v[k] * sign - v[i];
    const T ab2 = a * a + b * b, cd2 = c * c + d * d;
    constexpr T lock_tol2 = T(16) * std::numeric_limits<T>::epsilon() * std::numeric_limits<T>::epsilon();
    const bool at_zero = cd2 <= lock_tol2 * ab2, at_pi = ab2 <= lock_tol2 * cd2;
    const bool zero_first_slot = intrinsic == (zero == GimbalZero::third);
    constexpr T pi = std::numbers::pi_v<T>;
    T t1, t3, t2;
    if (at_zero || at_pi) {
        T w = at_zero ? T(2) * std::atan2(b, a) : T(2) * std::atan2(d, c);
        w = w > pi ? w - T(2) * pi : (w <= -pi ? w + T(2) * pi : w);
        if (at_pi) w = -w;
        t1 = zero_first_slot ? T(0) : w;
        t3 = zero_first_slot ? (at_zero ? w : -w) : T(0);
        t2 = proper ? (at_zero ? T(0) : pi) : (at_zero ? -pi / T(2) : pi / T(2));
    } else {
        t1 = std::atan2(b * c - a * d, a * c + b * d);
        t3 = std::atan2(b * c + a * d, a * c - b * d);
        if (proper) {
            t2 = T(2) * std::atan2(std::sqrt(cd2), std::sqrt(ab2));
        } else {
            // sin β; asin where it is well conditioned (|β| ≤ 64°: its error at most 2.3 times
            // that of sin β), else atan2 over cos β = |ab||cd|, accurate up to the lock. 90 % of
            // random rotations take the first way, so the branch is mostly predicted.
            const T s = T(2) * (q.w * v[j] - sign * v[i] * v[k]);
            t2 = std::fabs(s) <= T(0.9) ? std::asin(s) : std::atan2(s, std::sqrt(ab2 * cd2));
        }
    }
    if (!proper && sign < T(0)) t3 = -t3;
    const auto to_range = [](T x) { return x <= -pi ? pi : x + T(0); };
    EulerResult<T> r;
    r.euler.order = order;
    r.euler.angles =
        intrinsic ? std::array<T, 3>{to_range(t3), t2, to_range(t1)} : std::array<T, 3>{to_range(t1), t2, to_range(t3)};
    r.gimbal_lock = at_zero || at_pi;
    return r;
}

// exp((0, r/2)): the sine and cosine of half the angle in T; for θ² below √ε, their series
// (the first terms left out are below θ⁴/384 < ε).
template <std::floating_point T>
[[nodiscard]] inline Quat<T> to_quat(const RotationVector<T>& rv) noexcept {
    const Vec3<T>& r = rv.vector;
    const T t2 = r.x * r.x + r.y * r.y + r.z * r.z;
    T w, s;
    if (t2 < std::sqrt(std::numeric_limits<T>::epsilon())) {
        w = T(1) - t2 * T(0.125), s = T(0.5) - t2 * T(1.0 / 48);
    } else {
        const T t = std::sqrt(t2), h = T(0.5) * t;
        w = std::cos(h), s = std::sin(h) / t;
    }
    return Quat<T>::from_wxyz(w, s * r.x, s * r.y, s * r.z);
}

// The angle 2 atan2(|v|, |w|) as 2 asin |v| where |v| < ½ and 2 acos |w| elsewhere (as GLM;
// each well conditioned where it is used, its error at most 2.1 times its argument's, and
// cheaper than atan2; few random rotations take the first way, so the branch is mostly
// predicted), times v/|v|; 2 v (1 + |v|²/6) for tiny |v|. The sign of w is folded in by
// copysign, not by a branch: for random rotations it is a coin toss. (+ 0 makes w = −0 count as
// positive, as `w < 0` in the default tier.)
template <std::floating_point T>
[[nodiscard]] inline RotationVector<T> to_rotation_vector(const Quat<T>& q) noexcept {
    const T n2 = q.x * q.x + q.y * q.y + q.z * q.z;
    const T sw = std::copysign(T(1), q.w + T(0));
    if (n2 < std::numeric_limits<T>::epsilon()) {
        const T f = sw * T(2) * (T(1) + n2 / T(6));
        return {Vec3<T>{f * q.x, f * q.y, f * q.z}};
    }
    // The axis (times 2) before the angle's call, so that its division runs beside it.
    const T n = std::sqrt(n2), s = T(2) / n;
    const T ax = s * q.x, ay = s * q.y, az = s * q.z;
    const T angle = sw * (n2 < T(0.25) ? std::asin(n) : std::acos(std::fabs(q.w)));
    return {Vec3<T>{angle * ax, angle * ay, angle * az}};
}

// Shoemake's slerp from the angle θ = acos |d| of the dot product d, the weights written with
// one sine and cosine pair (one sincos call, where the peers call sin three times):
// sin((1 − t)θ)/sin θ = cos tθ − cos θ · sin tθ / sin θ, with cos θ = |d| itself and
// sin θ = √((1 − |d|)(1 + |d|)) (1 − |d| exact for |d| ≥ ½; below, well conditioned). Measured:
// 1.66 / 1.63 ε, float / double, where Eigen's three sines give 1.78 and GLM's 1.93 / 1.86
// (docs/accuracy.md). nlerp when |d| is within ε of 1 (θ below √(2ε), where nlerp is exact to ε
// and sin θ would be rounding). The shorter arc: b's weight takes the sign of d by copysign (+ 0
// as in nlerp), not by a branch on what random pairs make a coin toss; d is summed in order, as
// the default tier's `dot`, which decides near-orthogonal pairs as it does.
template <std::floating_point T>
[[nodiscard]] inline Quat<T> slerp(const Quat<T>& a, const Quat<T>& b, T t) noexcept {
    const T dot_ab = dot(a, b) + T(0), d = std::fabs(dot_ab);
    if (d > T(1) - std::numeric_limits<T>::epsilon()) {
        const T wa = T(1) - t, wb = std::copysign(t, dot_ab);
        const Quat<T> l = wa * a + wb * b;
        return (T(1) / std::sqrt(dot(l, l))) * l;
    }
    const T theta = std::acos(d), sin_theta = std::sqrt((T(1) - d) * (T(1) + d));
    const T s = std::sin(t * theta), c = std::cos(t * theta);  // one sincos
    const T wb = s / sin_theta, wa = c - d * wb;
    return wa * a + std::copysign(wb, dot_ab) * b;
}

// nlerp with the hemisphere taken by the sign of t's weight (copysign, no branch: for
// unrelated pairs the sign of the dot product is a coin toss, and a mispredicted branch makes
// each element wait for its inputs from memory). Without the branch each element is one chain
// of dependent operations, kept short by summing the dot products as trees.
template <std::floating_point T>
[[nodiscard]] inline Quat<T> nlerp(const Quat<T>& a, const Quat<T>& b, T t) noexcept {
    // + 0 makes a dot product of −0 positive, as `dot < 0` in the default tier.
    const T d = (a.x * b.x + a.y * b.y) + (a.z * b.z + a.w * b.w) + T(0);
    const T wa = T(1) - t, wb = std::copysign(t, d);
    const T x = wa * a.x + wb * b.x, y = wa * a.y + wb * b.y, z = wa * a.z + wb * b.z, w = wa * a.w + wb * b.w;
    // Divided by the norm, not multiplied by its inverse: one rounding fewer, Eigen's 1.09 ε
    // where the inverse gave 1.29.
    const T n = std::sqrt((x * x + y * y) + (z * z + w * w));
    return Quat<T>::from_xyzw(x / n, y / n, z / n, w / n);
}

}  // namespace detail::fast

/// The tiers of the Hamilton product `a * b`: both are the default product, whose pairing of
/// the sums (quat.hpp) gives Eigen's accuracy and is the fastest of the forms measured. A
/// lane-by-lane form that GCC's SLP vectoriser packs ran no faster in cache and 17 % slower from
/// memory, and an out-of-line product with SSE2 intrinsics pays more for the call than it saves
/// (bench/call_overhead.cpp, docs/performance.md "What a call costs").
template <std::floating_point T>
[[nodiscard]] inline Quat<T> multiply(const Quat<T>& a, const Quat<T>& b, Accuracy) noexcept {
    return a * b;
}
/// The tiers of `to_matrix(q)`: fast assumes a unit `q` (as the peers).
template <std::floating_point T>
[[nodiscard]] inline Mat3<T> to_matrix(const Quat<T>& q, Accuracy a) noexcept {
    return a == Accuracy::fast ? detail::fast::to_matrix(q) : to_matrix(q);
}
/// The tiers of `to_quat(m)`: fast is Shepperd's method in T without a branch on the pivot
/// (detail/shepperd.hpp, as `to_quat_fast`; a branch, as GLM's, is faster where the same inputs
/// repeat and it is learnt, and mispredicts on random matrices). w ≥ 0.
template <std::floating_point T>
[[nodiscard]] inline Quat<T> to_quat(const Mat3<T>& m, Accuracy a) noexcept {
    return a == Accuracy::fast ? detail::shepperd(m) : to_quat(m);
}
/// The tiers of `to_quat(e)`, any of the 24 conventions.
template <std::floating_point T>
[[nodiscard]] inline Quat<T> to_quat(const EulerAngles<T>& e, Accuracy a) noexcept {
    return a == Accuracy::fast ? detail::fast::to_quat(e) : to_quat(e);
}
/// The tiers of `to_euler(q, order, zero)`: the same angles and gimbal-lock convention.
template <std::floating_point T>
[[nodiscard]] inline EulerResult<T> to_euler(const Quat<T>& q, EulerOrder order, Accuracy a,
                                             GimbalZero zero = GimbalZero::third) noexcept {
    return a == Accuracy::fast ? detail::fast::to_euler(q, order, zero) : to_euler(q, order, zero);
}
/// The tiers of `to_quat(r)` for a rotation vector.
template <std::floating_point T>
[[nodiscard]] inline Quat<T> to_quat(const RotationVector<T>& r, Accuracy a) noexcept {
    return a == Accuracy::fast ? detail::fast::to_quat(r) : to_quat(r);
}
/// The tiers of `to_rotation_vector(q)` (angle in [0, π]).
template <std::floating_point T>
[[nodiscard]] inline RotationVector<T> to_rotation_vector(const Quat<T>& q, Accuracy a) noexcept {
    return a == Accuracy::fast ? detail::fast::to_rotation_vector(q) : to_rotation_vector(q);
}
/// The tiers of `slerp(a, b, t)` along the shorter arc.
template <std::floating_point T>
[[nodiscard]] inline Quat<T> slerp(const Quat<T>& a, const Quat<T>& b, T t, Accuracy acc) noexcept {
    return acc == Accuracy::fast ? detail::fast::slerp(a, b, t) : slerp(a, b, t);
}
/// The tiers of `nlerp(a, b, t)`.
template <std::floating_point T>
[[nodiscard]] inline Quat<T> nlerp(const Quat<T>& a, const Quat<T>& b, T t, Accuracy acc) noexcept {
    return acc == Accuracy::fast ? detail::fast::nlerp(a, b, t) : nlerp(a, b, t);
}

}  // namespace orient
