#pragma once
/// \file conventions.hpp
/// Other tools' rotation conventions, as orient's own representations: ROS's roll–pitch–yaw,
/// aerospace 3-2-1, three.js, Blender and Maya Euler angles, Unity's and Unreal's (left-handed
/// frames, carried over by mirroring one axis), GLM's and Eigen's quaternion memory. Each is
/// written down once here (docs/conventions.md, "Other tools' conventions") and used by the CLI,
/// the Python package (`orient.conventions`) and the page. Angles are in radians, as everywhere
/// in orient (Unity's and Unreal's editors show degrees: multiply by π/180 first).

#include <orient/euler.hpp>
#include <orient/quat.hpp>
#include <orient/result.hpp>
#include <orient/vec3.hpp>

#include <array>
#include <concepts>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>

namespace orient::conventions {

/// How another tool holds a rotation: three Euler angles in its own order and frame, or a
/// quaternion's four numbers in `x, y, z, w` memory order (GLM's `value_ptr`, Eigen's `coeffs`).
enum class ToolKind : unsigned char { euler, xyzw };

/// One tool's convention. For Euler angles: the sequence in orient's terms (`order`); which of
/// the tool's three numbers is the sequence's k-th angle (`slots[k]`: three.js, Blender, Maya
/// and Unity store them per axis, ROS and aerospace in sequence order, Unreal as pitch, yaw,
/// roll); the signs that carry a quaternion's vector part between the tool's frame and orient's
/// right-handed one (`quaternion_signs`: Unity and Unreal are left-handed); and the tool's names
/// for its three numbers.
struct ToolConvention {
    std::string name;  ///< as parsed: "ros:rpy", "threejs:ZYX", "unity", …
    /// Euler angles or a quaternion's memory.
    ToolKind kind = ToolKind::euler;
    /// The sequence in orient's terms (Euler conventions).
    EulerOrder order{};
    /// `slots[k]`: which of the tool's numbers is the sequence's k-th angle.
    std::array<std::uint8_t, 3> slots{0, 1, 2};
    /// Signs of a quaternion's x, y, z between the tool's frame and orient's.
    std::array<std::int8_t, 3> quaternion_signs{1, 1, 1};
    /// The tool's names for its numbers (`pitch`, `yaw`, `roll`; `x`, `y`, `z`).
    std::array<std::string_view, 3> names{};
    /// How many numbers the tool has: 3 (Euler) or 4 (`xyzw`).
    [[nodiscard]] std::size_t count() const noexcept { return kind == ToolKind::euler ? 3 : 4; }
};

/// The tool's convention called `name`: `ros:rpy`, `aerospace`, `threejs:ORDER` and
/// `blender:ORDER` (ORDER one of XYZ XZY YXZ YZX ZXY ZYX), `maya:order` (the same in small
/// letters), `unity`, `unreal`, `glm`, `eigen`. The error says what is accepted.
[[nodiscard]] Result<ToolConvention> tool_convention(std::string_view name);

/// The names `tool_convention` takes, with one order for each of three.js, Blender and Maya.
[[nodiscard]] std::span<const std::string_view> tool_convention_examples() noexcept;

/// What `to_tool` gives: the tool's three numbers (in its own order), and whether the rotation
/// is at the sequence's gimbal lock (see `to_euler`).
template <std::floating_point T>
struct ToolAngles {
    /// Radians, in the tool's order.
    std::array<T, 3> angles{};
    /// At the sequence's singularity (see `to_euler`).
    bool gimbal_lock = false;
    /// The tool's number `i`.
    constexpr const T& operator[](std::size_t i) const noexcept { return angles[i]; }
};

/// The rotation, in orient's frame, of the tool's three Euler numbers (radians, in the tool's
/// order). Requires an Euler convention (`kind == ToolKind::euler`) and finite angles.
template <std::floating_point T>
[[nodiscard]] Quat<T> from_tool(const ToolConvention& tool, const std::array<T, 3>& angles) noexcept;

/// The tool's three Euler numbers for unit `q` (orient's frame): what the tool shows for it,
/// with orient's ranges (first and third angle in (−π, π], see `to_euler`). Requires an Euler
/// convention.
template <std::floating_point T>
[[nodiscard]] ToolAngles<T> to_tool(const ToolConvention& tool, const Quat<T>& q) noexcept;

/// A Tait–Bryan rotate order as a tool names it (Maya's `rotateOrder`, Blender's rotation mode,
/// three.js's `Euler.order`); what it means depends on the tool (`from_maya` and the others).
enum class RotateOrder : unsigned char { xyz, xzy, yxz, yzx, zxy, zyx };

// Each tool's calls, by name. Angles are in radians and in the tool's own order; quaternions
// are in orient's (right-handed) frame.

/// ROS tf2 `setRPY(roll, pitch, yaw)`: roll about the fixed x, pitch about the fixed y, yaw about
/// the fixed z (orient's `extrinsic::xyz`).
template <std::floating_point T>
[[nodiscard]] Quat<T> from_ros_rpy(T roll, T pitch, T yaw) noexcept;
/// tf2's `getRPY`: roll, pitch, yaw.
template <std::floating_point T>
[[nodiscard]] ToolAngles<T> to_ros_rpy(const Quat<T>& q) noexcept;

/// Aerospace 3-2-1 (body to NED): yaw, pitch, roll, `Rz(ψ)·Ry(θ)·Rx(φ)` (`intrinsic::ZYX`).
template <std::floating_point T>
[[nodiscard]] Quat<T> from_aerospace(T yaw, T pitch, T roll) noexcept;
/// Yaw, pitch, roll of `q`.
template <std::floating_point T>
[[nodiscard]] ToolAngles<T> to_aerospace(const Quat<T>& q) noexcept;

/// three.js `Euler(x, y, z, order)`: intrinsic in the order named (`'XYZ'` is `Rx·Ry·Rz`).
template <std::floating_point T>
[[nodiscard]] Quat<T> from_threejs(RotateOrder order, T x, T y, T z) noexcept;
/// three.js `Euler.setFromQuaternion(q, order)`: the angles about x, y, z.
template <std::floating_point T>
[[nodiscard]] ToolAngles<T> to_threejs(RotateOrder order, const Quat<T>& q) noexcept;

/// Blender's `rotation_euler` in rotation mode `order`: the rotations applied in the order
/// named about the parent's axes (extrinsic: `'XYZ'` is `Rz·Ry·Rx`, orient's `extrinsic::xyz`).
template <std::floating_point T>
[[nodiscard]] Quat<T> from_blender(RotateOrder order, T x, T y, T z) noexcept;
/// Blender's `rotation_euler` (x, y, z) of `q` in rotation mode `order`.
template <std::floating_point T>
[[nodiscard]] ToolAngles<T> to_blender(RotateOrder order, const Quat<T>& q) noexcept;

/// Maya's rotateX, rotateY, rotateZ in rotate order `order` (extrinsic, as Blender's: `xyz` is
/// orient's `extrinsic::xyz`).
template <std::floating_point T>
[[nodiscard]] Quat<T> from_maya(RotateOrder order, T x, T y, T z) noexcept;
/// Maya's rotateX, rotateY, rotateZ of `q` in rotate order `order`.
template <std::floating_point T>
[[nodiscard]] ToolAngles<T> to_maya(RotateOrder order, const Quat<T>& q) noexcept;

/// Unity's `Quaternion.Euler(x, y, z)` (radians here; Unity's take degrees), carried from
/// Unity's left-handed frame (x right, y up, z forward) into orient's by mirroring z.
template <std::floating_point T>
[[nodiscard]] Quat<T> from_unity(T x, T y, T z) noexcept;
/// Unity's `transform.eulerAngles` of the rotation (x, y, z), in (−π, π] rather than Unity's
/// [0, 2π).
template <std::floating_point T>
[[nodiscard]] ToolAngles<T> to_unity(const Quat<T>& q) noexcept;

/// Unreal's `FRotator(Pitch, Yaw, Roll).Quaternion()` (radians here), carried from Unreal's
/// left-handed frame (x forward, y right, z up) into orient's by mirroring y.
template <std::floating_point T>
[[nodiscard]] Quat<T> from_unreal(T pitch, T yaw, T roll) noexcept;
/// The FRotator of the rotation: pitch, yaw, roll.
template <std::floating_point T>
[[nodiscard]] ToolAngles<T> to_unreal(const Quat<T>& q) noexcept;

/// A left-handed engine's frame as orient sees it: the one axis mirrored between them. A
/// quaternion of the engine (its own x, y, z, w, as `Quaternion` or `FQuat` hold them) and one
/// of orient do the same to vectors mirrored by `to_orient(Vec3)`.
enum class Engine : unsigned char {
    unity,  ///< x right, y up, z forward: z mirrored (orient's x right, y up, z back)
    unreal,  ///< x forward, y right, z up: y mirrored (orient's x forward, y left, z up, as ROS)
};

/// A position or direction of the engine's frame in orient's (the mirrored axis negated).
template <std::floating_point T>
[[nodiscard]] constexpr Vec3<T> to_orient(Engine engine, const Vec3<T>& v) noexcept {
    return engine == Engine::unity ? Vec3<T>{v.x, v.y, -v.z} : Vec3<T>{v.x, -v.y, v.z};
}
/// A vector of orient's frame in the engine's (the mirror is its own inverse).
template <std::floating_point T>
[[nodiscard]] constexpr Vec3<T> from_orient(Engine engine, const Vec3<T>& v) noexcept {
    return to_orient(engine, v);
}
/// The engine's quaternion (its own x, y, z, w) as orient's rotation: a rotation's axis is a
/// pseudovector, so mirroring one axis negates the other two components.
template <std::floating_point T>
[[nodiscard]] constexpr Quat<T> to_orient(Engine engine, const Quat<T>& q) noexcept {
    return engine == Engine::unity ? Quat<T>::from_wxyz(q.w, -q.x, -q.y, q.z) : Quat<T>::from_wxyz(q.w, -q.x, q.y, -q.z);
}
/// orient's rotation as the engine's quaternion.
template <std::floating_point T>
[[nodiscard]] constexpr Quat<T> from_orient(Engine engine, const Quat<T>& q) noexcept {
    return to_orient(engine, q);
}

}  // namespace orient::conventions
