#pragma once
/// \file construct.hpp
/// Building rotations from geometry, and splitting them: shortest arc between two vectors, the
/// rotation that looks along a direction, swing–twist decomposition.

#include <orient/quat.hpp>
#include <orient/vec3.hpp>

#include <concepts>
#include <optional>

namespace orient {

/// The shortest-arc rotation taking the direction of `from` to the direction of `to`
/// (neither needs unit length). Angle `atan2(|a × b|, a · b)`, computed in a wider type
/// without normalising first, so it is accurate (≈ ¼ ε, docs/accuracy.md) also for nearly
/// parallel and nearly antiparallel inputs. Exactly antiparallel inputs give a
/// rotation by π about an axis perpendicular to `from` (deterministic: the coordinate axis
/// least aligned with `from`, crossed with it). A zero or non-finite input gives NaN.
template <std::floating_point T>
[[nodiscard]] Quat<T> from_two_vectors(const Vec3<T>& from, const Vec3<T>& to) noexcept;

/// The rotation that turns +z onto the direction of `forward` and +y as near `up` as it can go
/// (into the plane of `forward` and `up`): the front of a glTF model or a Unity object facing
/// `forward`. A camera looks down its −z (OpenGL, Vulkan's usual setup, glTF, GLM's
/// `quatLookAt`), so a camera at `eye` looking at `target` is `look_rotation(eye − target, up)`.
/// Neither needs unit length. None when either is zero or not finite, or when they are parallel
/// (within 16 ε): then no roll is defined, and the caller keeps its last one.
template <std::floating_point T>
[[nodiscard]] std::optional<Quat<T>> look_rotation(const Vec3<T>& forward, const Vec3<T>& up) noexcept;

/// `q == swing * twist`, where `twist` rotates about the axis and `swing` about an axis
/// perpendicular to it.
template <std::floating_point T>
struct SwingTwist {
    /// The rotation about an axis perpendicular to the twist axis.
    Quat<T> swing;
    /// The rotation about the twist axis (w ≥ 0).
    Quat<T> twist;
};

/// Swing–twist decomposition of unit quaternion `q` about unit `axis`: `twist` is the
/// normalised projection of `q` onto the rotations about `axis`, `swing = q · twist⁻¹`.
/// When `q` turns `axis` by exactly π the twist is undefined and identity is returned.
/// `twist` has `w ≥ 0` (angle in [−π, π]).
template <std::floating_point T>
[[nodiscard]] SwingTwist<T> swing_twist(const Quat<T>& q, const Vec3<T>& axis) noexcept;

}  // namespace orient
