#pragma once
/// \file quat.hpp
/// Unit quaternions for rotations, with Hamilton's algebra (i² = j² = k² = ijk = −1).

#include <orient/detail/assert.hpp>
#include <orient/vec3.hpp>

#include <cmath>
#include <concepts>
#include <optional>
#include <type_traits>

namespace orient {

/// A quaternion `w + x i + y j + z k`, stored `x, y, z, w` (as Eigen, glTF, scipy, Unity and
/// ROS store it). A rotation by θ about unit axis `a` is `(cos θ/2, a sin θ/2)`; `q` and `−q`
/// are the same rotation. There is deliberately no positional 4-number constructor: say
/// which order you mean with `from_wxyz` or `from_xyzw` (four numbers in braces or parentheses
/// stop the build with a message that says so).
template <std::floating_point T>
struct Quat {
    T x{};  ///< the vector part's x
    T y{};  ///< its y
    T z{};  ///< its z
    T w{1};  ///< the scalar part

    /// The quaternion with these components, scalar first.
    static constexpr Quat from_wxyz(T w_, T x_, T y_, T z_) noexcept { return Quat(Raw{}, x_, y_, z_, w_); }
    /// The quaternion with these components, scalar last.
    static constexpr Quat from_xyzw(T x_, T y_, T z_, T w_) noexcept { return Quat(Raw{}, x_, y_, z_, w_); }
    /// Reads four numbers in `w, x, y, z` order from `p[0..3]`.
    static constexpr Quat from_wxyz(const T* p) noexcept { return Quat(Raw{}, p[1], p[2], p[3], p[0]); }
    /// Reads four numbers in `x, y, z, w` order from `p[0..3]`.
    static constexpr Quat from_xyzw(const T* p) noexcept { return Quat(Raw{}, p[0], p[1], p[2], p[3]); }
    /// `(w, v)` from a scalar part and a vector part.
    static constexpr Quat from_scalar_vector(T w_, const Vec3<T>& v) noexcept { return Quat(Raw{}, v.x, v.y, v.z, w_); }
    /// The identity rotation (0, 0, 0, 1).
    static constexpr Quat identity() noexcept { return Quat(Raw{}, T(0), T(0), T(0), T(1)); }

    /// Writes `w, x, y, z` to `p[0..3]`.
    constexpr void to_wxyz(T* p) const noexcept { p[0] = w, p[1] = x, p[2] = y, p[3] = z; }
    /// Writes `x, y, z, w` to `p[0..3]`.
    constexpr void to_xyzw(T* p) const noexcept { p[0] = x, p[1] = y, p[2] = z, p[3] = w; }

    /// The vector part `(x, y, z)`.
    constexpr Vec3<T> vec() const noexcept { return {x, y, z}; }

    /// Identity rotation.
    constexpr Quat() noexcept = default;

    /// Not a constructor: `Quat<float>{0, 0, 0, 1}` is `w` last in Eigen's storage and `w` first
    /// in Eigen's and GLM's constructors, so orient makes you name the order. Any four
    /// arguments stop the build here, with the message below.
    template <class A, class B, class C, class D>
    constexpr Quat(A, B, C, D) noexcept {
        static_assert(sizeof(A) == 0,
                      "orient::Quat has no positional constructor: write Quat<T>::from_wxyz(w, x, y, z) or "
                      "Quat<T>::from_xyzw(x, y, z, w)");
    }

    /// Composes in place: `q *= r` is `q = q * r` (`r` applied first, then the old `q`).
    constexpr Quat& operator*=(const Quat& r) noexcept;

    /// Component-wise equality: `q == -q` is false although they are one rotation (`approx_equal` says that).
    friend constexpr bool operator==(const Quat&, const Quat&) = default;

private:
    struct Raw {};
    constexpr Quat(Raw, T x_, T y_, T z_, T w_) noexcept : x(x_), y(y_), z(z_), w(w_) {}
};

/// Hamilton product: as rotations, `a * b` applies `b` first, then `a`. Each component's four
/// products are summed in two pairs, paired as in Eigen 3.4's SSE product (Geometry_SIMD.h; the
/// float and double pairings differ). On the accuracy suite's inputs its largest error is
/// Eigen's, about 0.1 ε below the sum in order's (docs/accuracy.md), and of the forms measured
/// these are the ones GCC vectorises best in a loop of products (docs/performance.md).
template <std::floating_point T>
constexpr Quat<T> operator*(const Quat<T>& a, const Quat<T>& b) noexcept {
    if constexpr (std::is_same_v<T, float>)
        return Quat<T>::from_xyzw(
            (a.x * b.w - a.z * b.y) + (a.y * b.z + a.w * b.x), (a.y * b.w - a.x * b.z) + (a.z * b.x + a.w * b.y),
            (a.z * b.w - a.y * b.x) + (a.x * b.y + a.w * b.z), (a.w * b.w - a.x * b.x) - (a.z * b.z + a.y * b.y));
    else
        return Quat<T>::from_xyzw(
            (a.w * b.x + a.y * b.z) - (a.z * b.y - a.x * b.w), (a.w * b.y + a.y * b.w) + (a.z * b.x - a.x * b.z),
            (a.w * b.z - a.y * b.x) + (a.z * b.w + a.x * b.y), (a.w * b.w - a.y * b.y) - (a.z * b.z + a.x * b.x));
}

template <std::floating_point T>
constexpr Quat<T>& Quat<T>::operator*=(const Quat<T>& r) noexcept {
    return *this = *this * r;
}

/// Negation: the same rotation.
template <std::floating_point T>
constexpr Quat<T> operator-(const Quat<T>& q) noexcept {
    return Quat<T>::from_xyzw(-q.x, -q.y, -q.z, -q.w);
}
/// Component-wise sum (not a rotation in general).
template <std::floating_point T>
constexpr Quat<T> operator+(const Quat<T>& a, const Quat<T>& b) noexcept {
    return Quat<T>::from_xyzw(a.x + b.x, a.y + b.y, a.z + b.z, a.w + b.w);
}
/// \overload
template <std::floating_point T>
constexpr Quat<T> operator-(const Quat<T>& a, const Quat<T>& b) noexcept {
    return Quat<T>::from_xyzw(a.x - b.x, a.y - b.y, a.z - b.z, a.w - b.w);
}
/// Scaling by `s`.
template <std::floating_point T>
constexpr Quat<T> operator*(T s, const Quat<T>& q) noexcept {
    return Quat<T>::from_xyzw(s * q.x, s * q.y, s * q.z, s * q.w);
}
/// \overload
template <std::floating_point T>
constexpr Quat<T> operator*(const Quat<T>& q, T s) noexcept {
    return s * q;
}

/// Conjugate `(w, −v)`: for a unit quaternion, the inverse rotation.
template <std::floating_point T>
constexpr Quat<T> conjugate(const Quat<T>& q) noexcept {
    return Quat<T>::from_xyzw(-q.x, -q.y, -q.z, q.w);
}

/// Four-dimensional dot product.
template <std::floating_point T>
constexpr T dot(const Quat<T>& a, const Quat<T>& b) noexcept {
    return a.x * b.x + a.y * b.y + a.z * b.z + a.w * b.w;
}

/// Squared norm `w² + x² + y² + z²`.
template <std::floating_point T>
constexpr T squared_norm(const Quat<T>& q) noexcept {
    return dot(q, q);
}

/// Norm `sqrt(w² + x² + y² + z²)`.
template <std::floating_point T>
T norm(const Quat<T>& q) noexcept {
    return std::sqrt(dot(q, q));
}

/// Multiplicative inverse `conj(q) / |q|²`. Requires a non-zero `q` (zero gives inf/NaN).
template <std::floating_point T>
constexpr Quat<T> inverse(const Quat<T>& q) noexcept {
    return (T(1) / squared_norm(q)) * conjugate(q);
}

/// `q / |q|`. Requires a non-zero finite `q`; zero or NaN in gives NaN out (use
/// `try_normalize` for values of unknown quality). Unit length within 1.5 ε.
template <std::floating_point T>
Quat<T> normalize(const Quat<T>& q) noexcept {
    return (T(1) / norm(q)) * q;
}

/// `q / |q|`, or `std::nullopt` when `q` is zero or not finite. Scales before squaring, so
/// tiny and huge (but finite) inputs normalise correctly.
template <std::floating_point T>
std::optional<Quat<T>> try_normalize(const Quat<T>& q) noexcept {
    const T m = std::fmax(std::fmax(std::fabs(q.x), std::fabs(q.y)), std::fmax(std::fabs(q.z), std::fabs(q.w)));
    if (!(m > T(0)) || !std::isfinite(m) || std::isnan(q.x + q.y + q.z + q.w)) return std::nullopt;
    // Divide (not multiply by 1/m, which overflows for subnormal m).
    return normalize(Quat<T>::from_xyzw(q.x / m, q.y / m, q.z / m, q.w / m));
}

/// The same rotation with `w ≥ 0`; when `w == 0`, the first non-zero of `x, y, z` is made
/// positive, so that `canonical(q) == canonical(-q)` always. NaN in gives NaN out.
template <std::floating_point T>
constexpr Quat<T> canonical(const Quat<T>& q) noexcept {
    if (q.w < T(0)) return -q;
    if (q.w > T(0)) return q;
    if (q.x < T(0) || (q.x == T(0) && (q.y < T(0) || (q.y == T(0) && q.z < T(0))))) return -q;
    return q;
}

namespace detail {
/// For ORIENT_ASSERT: squared norm within 2e-3 of 1 — loose enough for data rounded to a
/// few digits, tight enough to catch a forgotten normalisation — or NaN, which is passed
/// through by design.
template <std::floating_point T>
constexpr bool unit_or_nan(const Quat<T>& q) noexcept {
    const T n = squared_norm(q);
    return !(n < T(0.998) || n > T(1.002));
}
template <std::floating_point T>
constexpr bool unit_or_nan(const Vec3<T>& v) noexcept {
    const T n = squared_norm(v);
    return !(n < T(0.998) || n > T(1.002));
}
}  // namespace detail

/// Rotates `v` by unit quaternion `q` (`q v q*`) with the cross-product form
/// `v + w t + u × t`, `t = 2 u × v` (15 multiplications, 15 additions).
template <std::floating_point T>
constexpr Vec3<T> rotate(const Quat<T>& q, const Vec3<T>& v) noexcept {
    ORIENT_ASSERT(detail::unit_or_nan(q), "rotate: q must be a unit quaternion");
    const Vec3<T> u = q.vec();
    // The same operations in two orders (the doubling is exact either way, so the results are
    // identical): GCC 12 vectorises loops of the first better for float and of the second for
    // double (docs/performance.md).
    if constexpr (sizeof(T) <= 4) {
        const Vec3<T> uv = cross(u, v);
        return v + T(2) * (q.w * uv + cross(u, uv));
    } else {
        const Vec3<T> t = T(2) * cross(u, v);
        return v + q.w * t + cross(u, t);
    }
}

/// `q * v` rotates `v` by unit `q`, as in GLM and Eigen: the same as `rotate(q, v)`.
template <std::floating_point T>
constexpr Vec3<T> operator*(const Quat<T>& q, const Vec3<T>& v) noexcept {
    return rotate(q, v);
}

/// Quaternion exponential `exp(w + v) = e^w (cos|v|, v sin|v|/|v|)`. For a pure
/// quaternion `(0, a θ/2)` it is the unit quaternion of the rotation by θ about `a`.
/// Accurate near `v = 0` (series for sin|v|/|v|); error ≤ 2 ε (docs/accuracy.md).
template <std::floating_point T>
[[nodiscard]] Quat<T> exp(const Quat<T>& q) noexcept;

/// Principal quaternion logarithm `(ln|q|, v/|v| · atan2(|v|, w))`, angle in [0, π]. For a
/// unit quaternion of the rotation θ about `a` it is `(0, a θ/2)` when `w ≥ 0`. A negative
/// real `q` (no defined axis) gives the angle π about x. Requires non-zero `q`.
/// Uses atan2, never acos; error ≤ 2 ε (docs/accuracy.md).
template <std::floating_point T>
[[nodiscard]] Quat<T> log(const Quat<T>& q) noexcept;

/// Power `q^t = exp(t log q)` for unit `q`: the rotation by t·θ about the same axis, where
/// θ ∈ [0, 2π] is the angle of `q` as given (so `pow(-q, t)` differs from `pow(q, t)` as
/// a path; use `canonical` first for the shorter one).
template <std::floating_point T>
[[nodiscard]] Quat<T> pow(const Quat<T>& q, T t) noexcept;

/// Angle in [0, π] of the rotation that takes `a` to `b` (`q` and `−q` are equal, so the
/// angular distance between them is 0). Requires unit inputs. Computed as
/// `4 atan(|a − b'| / |a + b'|)` with `b' = ±b` on `a`'s side (never acos), accurate at 0 and at π.
template <std::floating_point T>
[[nodiscard]] T angular_distance(const Quat<T>& a, const Quat<T>& b) noexcept;

/// True when `a` and `b` are the same rotation within `tolerance` radians
/// (`angular_distance(a, b) <= tolerance`); `q` and `−q` compare equal. NaN compares unequal.
template <std::floating_point T>
[[nodiscard]] bool approx_equal(const Quat<T>& a, const Quat<T>& b, T tolerance) noexcept;

}  // namespace orient
