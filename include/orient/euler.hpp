#pragma once
/// \file euler.hpp
/// Euler angles in all 24 conventions: 12 axis sequences, each intrinsic or extrinsic.
///
/// String form (as scipy): upper case is intrinsic (rotating axes), lower case extrinsic
/// (fixed axes). Intrinsic `XYZ(a, b, c)` is `Rx(a) Ry(b) Rz(c)`; extrinsic `xyz(a, b, c)`
/// is `Rz(c) Ry(b) Rx(a)`; so `XYZ(a, b, c) == zyx(c, b, a)`. Angles in radians.

#include <orient/mat3.hpp>
#include <orient/quat.hpp>
#include <orient/result.hpp>

#include <array>
#include <concepts>
#include <string>
#include <string_view>

namespace orient {

/// A coordinate axis.
enum class Axis : unsigned char { x = 0, y = 1, z = 2 };

/// Intrinsic: each rotation about an axis of the frame the previous ones moved.
/// Extrinsic: each rotation about an axis of the fixed (world) frame.
enum class Frame : unsigned char { intrinsic, extrinsic };

/// An Euler convention: three axes, in the order they are written, and the frame.
/// Euler orders are data; one table-driven implementation serves all 24.
struct EulerOrder {
    Axis first = Axis::z;  ///< the first axis written (`ZYX`: z)
    Axis second = Axis::y;  ///< the middle one
    Axis third = Axis::x;  ///< the last one
    /// Intrinsic (upper case) or extrinsic (lower case).
    Frame frame = Frame::intrinsic;

    /// Proper Euler (first axis repeated, `ZXZ`) rather than Tait–Bryan (`ZYX`).
    [[nodiscard]] constexpr bool is_proper() const noexcept { return first == third; }
    /// Consecutive axes differ (the only requirement of a valid sequence).
    [[nodiscard]] constexpr bool is_valid() const noexcept { return first != second && second != third; }
    /// Axis `i` (0, 1, 2) of the sequence.
    [[nodiscard]] constexpr Axis axis(int i) const noexcept { return i == 0 ? first : (i == 1 ? second : third); }

    /// The same axes in the same frame.
    friend constexpr bool operator==(const EulerOrder&, const EulerOrder&) = default;
};

/// Parses `"ZYX"` (intrinsic) or `"zyx"` (extrinsic). Errors name the problem: wrong length,
/// a letter other than x/y/z, mixed case, or repeated consecutive axes (`"XXY"`). The
/// error's `column` is the 1-based position of the offending character, when there is one.
[[nodiscard]] Result<EulerOrder> parse_euler_order(std::string_view text);

/// `"ZYX"` for intrinsic, `"zyx"` for extrinsic.
[[nodiscard]] std::string to_string(EulerOrder order);

/// The same axis sequence reversed, in the other frame: the convention that describes the
/// same rotations with the angles reversed (`XYZ` ↔ `zyx`).
[[nodiscard]] constexpr EulerOrder reversed(EulerOrder o) noexcept {
    return {o.third, o.second, o.first, o.frame == Frame::intrinsic ? Frame::extrinsic : Frame::intrinsic};
}

namespace euler_order {
namespace detail {
constexpr std::array<EulerOrder, 24> make_all() noexcept {
    std::array<EulerOrder, 24> all{};
    constexpr Axis seq[12][3] = {{Axis::x, Axis::y, Axis::z}, {Axis::x, Axis::z, Axis::y}, {Axis::y, Axis::x, Axis::z},
                                 {Axis::y, Axis::z, Axis::x}, {Axis::z, Axis::x, Axis::y}, {Axis::z, Axis::y, Axis::x},
                                 {Axis::x, Axis::y, Axis::x}, {Axis::x, Axis::z, Axis::x}, {Axis::y, Axis::x, Axis::y},
                                 {Axis::y, Axis::z, Axis::y}, {Axis::z, Axis::x, Axis::z}, {Axis::z, Axis::y, Axis::z}};
    unsigned n = 0;
    for (Frame f : {Frame::intrinsic, Frame::extrinsic})
        for (const auto& s : seq) all[n++] = EulerOrder{s[0], s[1], s[2], f};
    return all;
}
}  // namespace detail

/// All 24 conventions: the 6 Tait–Bryan then the 6 proper sequences, intrinsic then extrinsic.
inline constexpr std::array<EulerOrder, 24> all = detail::make_all();

}  // namespace euler_order

/// The 12 intrinsic conventions by name: rotations about the moving (body) axes, the first
/// letter applied first (`intrinsic::ZYX` is yaw, pitch, roll). Upper case, as in the string
/// form `parse_euler_order("ZYX")`.
namespace intrinsic {
/// "XYZ": about x, then the new y, then the newest z (Rx·Ry·Rz).
inline constexpr EulerOrder XYZ{Axis::x, Axis::y, Axis::z, Frame::intrinsic};
/// "XZY": about x, then the new z, then the newest y (Rx·Rz·Ry).
inline constexpr EulerOrder XZY{Axis::x, Axis::z, Axis::y, Frame::intrinsic};
/// "YXZ": about y, then the new x, then the newest z (Ry·Rx·Rz).
inline constexpr EulerOrder YXZ{Axis::y, Axis::x, Axis::z, Frame::intrinsic};
/// "YZX": about y, then the new z, then the newest x (Ry·Rz·Rx).
inline constexpr EulerOrder YZX{Axis::y, Axis::z, Axis::x, Frame::intrinsic};
/// "ZXY": about z, then the new x, then the newest y (Rz·Rx·Ry).
inline constexpr EulerOrder ZXY{Axis::z, Axis::x, Axis::y, Frame::intrinsic};
/// "ZYX": about z, then the new y, then the newest x (Rz·Ry·Rx).
inline constexpr EulerOrder ZYX{Axis::z, Axis::y, Axis::x, Frame::intrinsic};
/// "XYX": about x, then the new y, then the newest x (Rx·Ry·Rx).
inline constexpr EulerOrder XYX{Axis::x, Axis::y, Axis::x, Frame::intrinsic};
/// "XZX": about x, then the new z, then the newest x (Rx·Rz·Rx).
inline constexpr EulerOrder XZX{Axis::x, Axis::z, Axis::x, Frame::intrinsic};
/// "YXY": about y, then the new x, then the newest y (Ry·Rx·Ry).
inline constexpr EulerOrder YXY{Axis::y, Axis::x, Axis::y, Frame::intrinsic};
/// "YZY": about y, then the new z, then the newest y (Ry·Rz·Ry).
inline constexpr EulerOrder YZY{Axis::y, Axis::z, Axis::y, Frame::intrinsic};
/// "ZXZ": about z, then the new x, then the newest z (Rz·Rx·Rz).
inline constexpr EulerOrder ZXZ{Axis::z, Axis::x, Axis::z, Frame::intrinsic};
/// "ZYZ": about z, then the new y, then the newest z (Rz·Ry·Rz).
inline constexpr EulerOrder ZYZ{Axis::z, Axis::y, Axis::z, Frame::intrinsic};
}  // namespace intrinsic

/// The 12 extrinsic conventions by name: rotations about the fixed (world) axes, the first
/// letter applied first (`extrinsic::xyz` is Maya's and Blender's "XYZ"). Lower case, as in
/// the string form `parse_euler_order("xyz")`; `extrinsic::xyz` is `intrinsic::ZYX` read in
/// reverse.
namespace extrinsic {
/// "xyz": about the fixed x, then y, then z (Rz·Ry·Rx).
inline constexpr EulerOrder xyz{Axis::x, Axis::y, Axis::z, Frame::extrinsic};
/// "xzy": about the fixed x, then z, then y (Ry·Rz·Rx).
inline constexpr EulerOrder xzy{Axis::x, Axis::z, Axis::y, Frame::extrinsic};
/// "yxz": about the fixed y, then x, then z (Rz·Rx·Ry).
inline constexpr EulerOrder yxz{Axis::y, Axis::x, Axis::z, Frame::extrinsic};
/// "yzx": about the fixed y, then z, then x (Rx·Rz·Ry).
inline constexpr EulerOrder yzx{Axis::y, Axis::z, Axis::x, Frame::extrinsic};
/// "zxy": about the fixed z, then x, then y (Ry·Rx·Rz).
inline constexpr EulerOrder zxy{Axis::z, Axis::x, Axis::y, Frame::extrinsic};
/// "zyx": about the fixed z, then y, then x (Rx·Ry·Rz).
inline constexpr EulerOrder zyx{Axis::z, Axis::y, Axis::x, Frame::extrinsic};
/// "xyx": about the fixed x, then y, then x (Rx·Ry·Rx).
inline constexpr EulerOrder xyx{Axis::x, Axis::y, Axis::x, Frame::extrinsic};
/// "xzx": about the fixed x, then z, then x (Rx·Rz·Rx).
inline constexpr EulerOrder xzx{Axis::x, Axis::z, Axis::x, Frame::extrinsic};
/// "yxy": about the fixed y, then x, then y (Ry·Rx·Ry).
inline constexpr EulerOrder yxy{Axis::y, Axis::x, Axis::y, Frame::extrinsic};
/// "yzy": about the fixed y, then z, then y (Ry·Rz·Ry).
inline constexpr EulerOrder yzy{Axis::y, Axis::z, Axis::y, Frame::extrinsic};
/// "zxz": about the fixed z, then x, then z (Rz·Rx·Rz).
inline constexpr EulerOrder zxz{Axis::z, Axis::x, Axis::z, Frame::extrinsic};
/// "zyz": about the fixed z, then y, then z (Rz·Ry·Rz).
inline constexpr EulerOrder zyz{Axis::z, Axis::y, Axis::z, Frame::extrinsic};
}  // namespace extrinsic

// The seven names of earlier releases, which differ only in case between intrinsic and
// extrinsic (intrinsic::XYZ against extrinsic::xyz): deprecated for one release.
namespace euler_order {
/// Deprecated: `orient::intrinsic::XYZ`.
[[deprecated("use orient::intrinsic::XYZ")]] inline constexpr EulerOrder XYZ = intrinsic::XYZ;
/// Deprecated: `orient::intrinsic::ZYX`.
[[deprecated("use orient::intrinsic::ZYX")]] inline constexpr EulerOrder ZYX = intrinsic::ZYX;
/// Deprecated: `orient::intrinsic::ZXY`.
[[deprecated("use orient::intrinsic::ZXY")]] inline constexpr EulerOrder ZXY = intrinsic::ZXY;
/// Deprecated: `orient::intrinsic::ZXZ`.
[[deprecated("use orient::intrinsic::ZXZ")]] inline constexpr EulerOrder ZXZ = intrinsic::ZXZ;
/// Deprecated: `orient::intrinsic::ZYZ`.
[[deprecated("use orient::intrinsic::ZYZ")]] inline constexpr EulerOrder ZYZ = intrinsic::ZYZ;
/// Deprecated: `orient::extrinsic::xyz`.
[[deprecated("use orient::extrinsic::xyz")]] inline constexpr EulerOrder xyz = extrinsic::xyz;
/// Deprecated: `orient::extrinsic::zyx`.
[[deprecated("use orient::extrinsic::zyx")]] inline constexpr EulerOrder zyx = extrinsic::zyx;
}  // namespace euler_order

/// Three angles (radians) and the convention they are written in: `angles[0]` goes with
/// `order.first`, and so on.
template <std::floating_point T>
struct EulerAngles {
    /// Radians, in the order of the sequence.
    std::array<T, 3> angles{};
    /// Their convention.
    EulerOrder order{};

    /// Angle `i` (0: first, 1: middle, 2: third): `e[1]` for `e.angles[1]`.
    constexpr T& operator[](std::size_t i) noexcept { return angles[i]; }
    /// \overload
    constexpr const T& operator[](std::size_t i) const noexcept { return angles[i]; }

    /// The same numbers in the same convention.
    friend constexpr bool operator==(const EulerAngles&, const EulerAngles&) = default;
};

/// At gimbal lock only the sum or difference of the first and third angles is defined;
/// this says which of them is set to zero (the other carries the whole rotation).
enum class GimbalZero : unsigned char { third, first };

/// Euler angles extracted from a rotation, and whether the middle angle sits on its
/// singularity (0 or π for proper sequences, ±π/2 for Tait–Bryan) to within what the
/// input's precision can resolve.
template <std::floating_point T>
struct EulerResult {
    /// The angles and their convention.
    EulerAngles<T> euler;
    /// Whether the middle angle is at its singularity.
    bool gimbal_lock = false;

    /// Angle `i` of the result: `to_euler(q, o)[1]` for `to_euler(q, o).euler.angles[1]`.
    constexpr const T& operator[](std::size_t i) const noexcept { return euler.angles[i]; }
    /// The three angles: `auto [a, b, c] = to_euler(q, o).angles();`.
    [[nodiscard]] constexpr const std::array<T, 3>& angles() const noexcept { return euler.angles; }
};

/// Rotation of the angles as a unit quaternion (product of the three axis rotations).
template <std::floating_point T>
[[nodiscard]] Quat<T> to_quat(const EulerAngles<T>& e) noexcept;

/// Rotation of the angles as a matrix (product of the three axis matrices).
template <std::floating_point T>
[[nodiscard]] Mat3<T> to_matrix(const EulerAngles<T>& e) noexcept;

/// Euler angles of unit quaternion `q` in convention `order`, by the direct method of
/// Bernardes & Viollet, "Quaternion to Euler angles conversion: a direct, general and
/// computationally efficient method", PLoS ONE 17(11), 2022: one table-driven code path
/// for all 24 conventions. Output ranges: first and third angle in (−π, π]; middle in
/// [−π/2, π/2] (Tait–Bryan) or [0, π] (proper). Gimbal lock is when the middle angle is
/// within rounding (about ε) of its singularity: then `gimbal_lock` is set, the middle
/// angle is the singular value exactly, the angle named by `zero` is exactly 0 and the other
/// carries the sum or difference. No threshold costs accuracy: the round trip
/// `to_quat(to_euler(q))` is within 4 ε (double) / 6 ε (float) of `q` everywhere, measured
/// 1.7 ε / 1.0 ε (docs/accuracy.md). Requires a unit `q` and a valid `order`; NaN in gives
/// NaN angles.
template <std::floating_point T>
[[nodiscard]] EulerResult<T> to_euler(const Quat<T>& q, EulerOrder order, GimbalZero zero = GimbalZero::third) noexcept;

/// Euler angles of rotation matrix `m` (via the accurate matrix → quaternion conversion).
template <std::floating_point T>
[[nodiscard]] EulerResult<T> to_euler(const Mat3<T>& m, EulerOrder order, GimbalZero zero = GimbalZero::third) noexcept;

/// The same rotation written in another convention.
template <std::floating_point T>
[[nodiscard]] EulerResult<T> to_euler(const EulerAngles<T>& e, EulerOrder order,
                                      GimbalZero zero = GimbalZero::third) noexcept;

/// Wraps an angle to (−π, π].
template <std::floating_point T>
[[nodiscard]] T wrap_angle(T angle) noexcept;

}  // namespace orient
