#pragma once
/// \file davenport.hpp
/// Davenport angles: three rotations about arbitrary axes, the second perpendicular to the
/// first and the third (Davenport, "Rotations about nonorthogonal axes", AIAA J. 11(6), 1973).
/// Euler angles are the case of coordinate axes; a spacecraft's roll–pitch–yaw about its own
/// body axes, or a gimbal whose axes are not the coordinate axes, are the general case.

#include <orient/euler.hpp>
#include <orient/quat.hpp>
#include <orient/result.hpp>
#include <orient/vec3.hpp>

#include <array>
#include <concepts>

namespace orient {

/// Three axes (unit vectors) and the frame: intrinsic `(e₁, e₂, e₃)(a, b, c)` is
/// `R(e₁, a) R(e₂, b) R(e₃, c)`, extrinsic is `R(e₃, c) R(e₂, b) R(e₁, a)`, as for Euler angles.
template <std::floating_point T>
struct DavenportAxes {
    /// The three unit axes, in order.
    std::array<Vec3<T>, 3> axes{};
    /// About the moving axes (intrinsic) or the fixed ones.
    Frame frame = Frame::intrinsic;

    /// Normalises the axes and checks them: finite, non-zero, and e₁ ⟂ e₂, e₂ ⟂ e₃ (to 1e-7 in
    /// the cosine for double, 1e-4 for float). Errors name the axis.
    static Result<DavenportAxes> create(const std::array<Vec3<T>, 3>& axes, Frame frame);
};

/// The rotation of three Davenport angles (radians) about `axes`.
template <std::floating_point T>
[[nodiscard]] Quat<T> to_quat(const DavenportAxes<T>& axes, const std::array<T, 3>& angles) noexcept;

/// Davenport angles of a unit quaternion, and whether the middle angle is at its singularity
/// (gimbal lock: then the third angle is 0, exactly, and the first carries the rotation).
template <std::floating_point T>
struct DavenportResult {
    /// Radians, one per axis.
    std::array<T, 3> angles{};
    /// At the sequence's singularity.
    bool gimbal_lock = false;
};

/// The angles of unit quaternion `q` about `axes`. With λ the angle from e₁ to e₃ about e₂, the
/// rotation `q R(e₂, −λ)` is a proper Euler rotation about (e₁, e₂, e₁); carried into the frame
/// whose x and y axes are e₁ and e₂, its X–Y–X angles come from `to_euler` (Bernardes & Viollet),
/// and the middle angle is that one plus λ. Ranges: first and third angle in (−π, π]; middle in
/// [λ − π, λ] when λ > 0, otherwise [λ, λ + π] — so for coordinate axes the same as `to_euler`
/// ([−π/2, π/2] Tait–Bryan, [0, π] proper). The round trip `to_quat(axes, to_davenport(q, axes))`
/// is within 8 ε of q (tests/unit/test_align.cpp: about 4.5 ε with coordinate axes, where the
/// change of frame costs about 1 ε over `to_euler`'s round trip).
template <std::floating_point T>
[[nodiscard]] DavenportResult<T> to_davenport(const Quat<T>& q, const DavenportAxes<T>& axes) noexcept;

}  // namespace orient
