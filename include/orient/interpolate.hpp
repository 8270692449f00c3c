#pragma once
/// \file interpolate.hpp
/// Interpolation between two orientations: lerp, nlerp, slerp, and Euler angles.

#include <orient/euler.hpp>
#include <orient/quat.hpp>

#include <concepts>

namespace orient {

/// Which way around the great circle `slerp` goes.
enum class Path : unsigned char {
    shortest,  ///< the shorter arc (rotation angle ≤ π): what animation wants
    longest,  ///< the other way round (the rotation by the complementary angle)
};

/// Component-wise linear interpolation `(1 − t) a + t b`, without hemisphere alignment or
/// normalisation: not a unit quaternion in general. For blending code that normalises later.
template <std::floating_point T>
[[nodiscard]] constexpr Quat<T> lerp(const Quat<T>& a, const Quat<T>& b, T t) noexcept {
    return (T(1) - t) * a + t * b;
}

/// Normalised linear interpolation along the shorter arc (b is flipped to a's hemisphere).
/// Unit length; not constant angular speed. Requires unit inputs; NaN in gives NaN out.
template <std::floating_point T>
[[nodiscard]] Quat<T> nlerp(const Quat<T>& a, const Quat<T>& b, T t) noexcept {
    ORIENT_ASSERT(detail::unit_or_nan(a) && detail::unit_or_nan(b), "nlerp: inputs must be unit quaternions");
    const Quat<T> bb = dot(a, b) < T(0) ? -b : b;
    return normalize(lerp(a, bb, t));
}

/// Spherical linear interpolation from `a` (t = 0) to `b` (t = 1), constant angular speed
/// (Shoemake, "Animating rotation with quaternion curves", SIGGRAPH 1985). The angle ω
/// between the 4-vectors comes from the half chords `|b − a|/2 = sin(ω/2)` and
/// `|b + a|/2 = cos(ω/2)` (never from acos of the dot product); the weights are
/// `sin((1 − t) ω)/sin ω` and `sin(t ω)/sin ω`, as `t·sinc(tω)/sinc(ω)` for small ω so that
/// identical inputs need no division by sin 0; one Newton step then restores unit length.
/// Shortest arc by default (`b` flipped to `a`'s
/// hemisphere, which also makes antipodal inputs identical); `Path::longest` goes the other
/// way, and when that way is undefined (identical inputs: every great circle is a longest
/// path) turns about the axis of `a`'s vector part (x if none). Requires unit inputs;
/// error ≤ 3 ε and unit length within 3 ε (docs/accuracy.md); NaN in gives NaN out.
/// `t` outside [0, 1] extrapolates along the same great circle.
template <std::floating_point T>
[[nodiscard]] Quat<T> slerp(const Quat<T>& a, const Quat<T>& b, T t, Path path = Path::shortest) noexcept;

/// Interpolates Euler angles angle by angle, each along the shorter way round the circle,
/// so that 179° → −179° passes through 180°, not through 0°. `a` and `b` must use the same
/// convention (precondition). Results are wrapped to (−π, π]. This is what curve editors do;
/// for the shortest rotation between two orientations convert and use `slerp`.
template <std::floating_point T>
[[nodiscard]] EulerAngles<T> lerp_euler(const EulerAngles<T>& a, const EulerAngles<T>& b, T t) noexcept;

}  // namespace orient
