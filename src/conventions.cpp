// Other tools' rotation conventions (orient/conventions.hpp; docs/conventions.md says where each
// is checked against the tool's own formula).
#include <orient/conventions.hpp>

#include "numeric.hpp"

namespace orient::conventions {

namespace {
using Slots = std::array<std::uint8_t, 3>;
using Signs = std::array<std::int8_t, 3>;
using Names = std::array<std::string_view, 3>;

constexpr Names per_axis{"x", "y", "z"};

ToolConvention euler(std::string name, EulerOrder order, Names names, Slots slots, Signs signs = {1, 1, 1}) {
    ToolConvention t;
    t.name = std::move(name), t.kind = ToolKind::euler, t.order = order, t.slots = slots;
    t.quaternion_signs = signs, t.names = names;
    return t;
}
// Stored per axis: the k-th angle of the sequence is the number of its axis.
Slots slots_per_axis(EulerOrder o) {
    return {std::uint8_t(o.first), std::uint8_t(o.second), std::uint8_t(o.third)};
}

constexpr std::array<const char*, 6> kOrderNames{"xyz", "xzy", "yxz", "yzx", "zxy", "zyx"};

// The Tait–Bryan order a tool names, in the frame it means.
EulerOrder order_of(RotateOrder r, Frame frame) {
    const char* s = kOrderNames[std::size_t(r)];
    const auto axis = [](char c) { return Axis(c - 'x'); };
    return EulerOrder{axis(s[0]), axis(s[1]), axis(s[2]), frame};
}
ToolConvention per_axis_tool(std::string tool, RotateOrder r, Frame frame) {
    const EulerOrder o = order_of(r, frame);
    return euler(std::move(tool), o, per_axis, slots_per_axis(o));
}
// The order's name in capitals (three.js's and Blender's spelling) or as it is (Maya's).
std::string spelled(RotateOrder r, bool capitals) {
    std::string n = kOrderNames[std::size_t(r)];
    if (capitals)
        for (char& c : n) c = char(c - 'a' + 'A');
    return n;
}
ToolConvention threejs(RotateOrder r) { return per_axis_tool("threejs:" + spelled(r, true), r, Frame::intrinsic); }
ToolConvention blender(RotateOrder r) { return per_axis_tool("blender:" + spelled(r, true), r, Frame::extrinsic); }
ToolConvention maya(RotateOrder r) { return per_axis_tool("maya:" + spelled(r, false), r, Frame::extrinsic); }
// Built once for the named calls (`from_maya` and the others), which are made per frame.
template <ToolConvention (*Make)(RotateOrder)>
const ToolConvention& of_order(RotateOrder r) {
    static const std::array<ToolConvention, 6> table = [] {
        std::array<ToolConvention, 6> t;
        for (std::size_t i = 0; i < t.size(); ++i) t[i] = Make(RotateOrder(i));
        return t;
    }();
    return table[std::size_t(r)];
}
// roll, pitch, yaw about the fixed x, y, z
ToolConvention ros_rpy() { return euler("ros:rpy", extrinsic::xyz, {"roll", "pitch", "yaw"}, {0, 1, 2}); }
// yaw, pitch, roll (3-2-1)
ToolConvention aerospace() { return euler("aerospace", intrinsic::ZYX, {"yaw", "pitch", "roll"}, {0, 1, 2}); }
// Unity (left-handed, y up, z forward): Quaternion.Euler(x, y, z) = Qy·Qx·Qz in Unity's numbers;
// orient's frame mirrors z (x right, y up, z back), which negates x and y of a quaternion.
ToolConvention unity() {
    return euler("unity", intrinsic::YXZ, per_axis, slots_per_axis(intrinsic::YXZ), {-1, -1, 1});
}
// Unreal (left-handed, x forward, y right, z up): FRotator(pitch, yaw, roll)'s quaternion is the
// z-mirror of intrinsic ZYX (yaw, pitch, roll); orient's frame mirrors y (x forward, y left, z up,
// as ROS): together a half turn about x, which negates y and z.
ToolConvention unreal() { return euler("unreal", intrinsic::ZYX, {"pitch", "yaw", "roll"}, {1, 0, 2}, {1, -1, -1}); }

template <ToolConvention (*Make)()>
const ToolConvention& once() {
    static const ToolConvention t = Make();
    return t;
}

// A quaternion carried between a tool's frame and orient's (the same signs both ways).
template <class T>
Quat<T> in_frame(const ToolConvention& t, const Quat<T>& q) noexcept {
    const auto& s = t.quaternion_signs;
    return Quat<T>::from_wxyz(q.w, T(s[0]) * q.x, T(s[1]) * q.y, T(s[2]) * q.z);
}

constexpr std::string_view kExamples[] = {"ros:rpy",  "aerospace", "threejs:XYZ", "blender:XYZ", "maya:xyz",
                                          "unity",    "unreal",    "glm",         "eigen"};
}  // namespace

Result<ToolConvention> tool_convention(std::string_view text) {
    const std::string name(text);
    if (text == "ros:rpy") return ros_rpy();
    if (text == "aerospace") return aerospace();
    if (text == "unity") return unity();
    if (text == "unreal") return unreal();
    if (text == "glm" || text == "eigen") {
        ToolConvention t;
        t.name = name, t.kind = ToolKind::xyzw, t.names = per_axis;
        return t;
    }
    const std::size_t colon = text.find(':');
    const std::string_view tool = text.substr(0, colon);
    if (colon != std::string_view::npos && (tool == "threejs" || tool == "blender" || tool == "maya")) {
        const bool capitals = tool != "maya";
        const std::string_view order = text.substr(colon + 1);
        for (std::size_t r = 0; r < kOrderNames.size(); ++r) {
            const auto ro = RotateOrder(r);
            if (order != spelled(ro, capitals)) continue;
            return tool == "threejs" ? threejs(ro) : tool == "blender" ? blender(ro) : maya(ro);
        }
        return Error{ErrorCode::invalid_argument,
                     "'" + name + "': " + std::string(tool) + " takes an order of the three axes " +
                         (capitals ? "in capitals, such as " : "in small letters, such as ") + std::string(tool) +
                         (capitals ? ":XYZ" : ":xyz"),
                     0, 0};
    }
    return Error{ErrorCode::invalid_argument,
                 "unknown tool convention '" + name +
                     "': use ros:rpy, aerospace, threejs:XYZ, blender:XYZ, maya:xyz (any order of the three axes), "
                     "unity, unreal, glm or eigen",
                 0, 0};
}

std::span<const std::string_view> tool_convention_examples() noexcept { return kExamples; }

template <std::floating_point T>
Quat<T> from_tool(const ToolConvention& t, const std::array<T, 3>& v) noexcept {
    ORIENT_ASSERT(t.kind == ToolKind::euler, "from_tool: the convention must be one of Euler angles");
    const Quat<T> q = to_quat(EulerAngles<T>{{v[t.slots[0]], v[t.slots[1]], v[t.slots[2]]}, t.order});
    return in_frame(t, q);
}

template <std::floating_point T>
ToolAngles<T> to_tool(const ToolConvention& t, const Quat<T>& q) noexcept {
    ORIENT_ASSERT(t.kind == ToolKind::euler, "to_tool: the convention must be one of Euler angles");
    const auto e = to_euler(in_frame(t, q), t.order);
    ToolAngles<T> out;
    out.gimbal_lock = e.gimbal_lock;
    for (std::size_t k = 0; k < 3; ++k) out.angles[t.slots[k]] = e[k];
    return out;
}

template <std::floating_point T>
Quat<T> from_ros_rpy(T roll, T pitch, T yaw) noexcept {
    return from_tool<T>(once<ros_rpy>(), {roll, pitch, yaw});
}
template <std::floating_point T>
ToolAngles<T> to_ros_rpy(const Quat<T>& q) noexcept {
    return to_tool(once<ros_rpy>(), q);
}
template <std::floating_point T>
Quat<T> from_aerospace(T yaw, T pitch, T roll) noexcept {
    return from_tool<T>(once<aerospace>(), {yaw, pitch, roll});
}
template <std::floating_point T>
ToolAngles<T> to_aerospace(const Quat<T>& q) noexcept {
    return to_tool(once<aerospace>(), q);
}
template <std::floating_point T>
Quat<T> from_threejs(RotateOrder order, T x, T y, T z) noexcept {
    return from_tool<T>(of_order<threejs>(order), {x, y, z});
}
template <std::floating_point T>
ToolAngles<T> to_threejs(RotateOrder order, const Quat<T>& q) noexcept {
    return to_tool(of_order<threejs>(order), q);
}
template <std::floating_point T>
Quat<T> from_blender(RotateOrder order, T x, T y, T z) noexcept {
    return from_tool<T>(of_order<blender>(order), {x, y, z});
}
template <std::floating_point T>
ToolAngles<T> to_blender(RotateOrder order, const Quat<T>& q) noexcept {
    return to_tool(of_order<blender>(order), q);
}
template <std::floating_point T>
Quat<T> from_maya(RotateOrder order, T x, T y, T z) noexcept {
    return from_tool<T>(of_order<maya>(order), {x, y, z});
}
template <std::floating_point T>
ToolAngles<T> to_maya(RotateOrder order, const Quat<T>& q) noexcept {
    return to_tool(of_order<maya>(order), q);
}
template <std::floating_point T>
Quat<T> from_unity(T x, T y, T z) noexcept {
    return from_tool<T>(once<unity>(), {x, y, z});
}
template <std::floating_point T>
ToolAngles<T> to_unity(const Quat<T>& q) noexcept {
    return to_tool(once<unity>(), q);
}
template <std::floating_point T>
Quat<T> from_unreal(T pitch, T yaw, T roll) noexcept {
    return from_tool<T>(once<unreal>(), {pitch, yaw, roll});
}
template <std::floating_point T>
ToolAngles<T> to_unreal(const Quat<T>& q) noexcept {
    return to_tool(once<unreal>(), q);
}

#define ORIENT_INST(T)                                                                    \
    template Quat<T> from_tool(const ToolConvention&, const std::array<T, 3>&) noexcept;   \
    template ToolAngles<T> to_tool(const ToolConvention&, const Quat<T>&) noexcept;        \
    template Quat<T> from_ros_rpy(T, T, T) noexcept;                                       \
    template ToolAngles<T> to_ros_rpy(const Quat<T>&) noexcept;                            \
    template Quat<T> from_aerospace(T, T, T) noexcept;                                     \
    template ToolAngles<T> to_aerospace(const Quat<T>&) noexcept;                          \
    template Quat<T> from_threejs(RotateOrder, T, T, T) noexcept;                          \
    template ToolAngles<T> to_threejs(RotateOrder, const Quat<T>&) noexcept;               \
    template Quat<T> from_blender(RotateOrder, T, T, T) noexcept;                          \
    template ToolAngles<T> to_blender(RotateOrder, const Quat<T>&) noexcept;               \
    template Quat<T> from_maya(RotateOrder, T, T, T) noexcept;                             \
    template ToolAngles<T> to_maya(RotateOrder, const Quat<T>&) noexcept;                  \
    template Quat<T> from_unity(T, T, T) noexcept;                                         \
    template ToolAngles<T> to_unity(const Quat<T>&) noexcept;                              \
    template Quat<T> from_unreal(T, T, T) noexcept;                                        \
    template ToolAngles<T> to_unreal(const Quat<T>&) noexcept;
ORIENT_INSTANTIATE(ORIENT_INST)
#undef ORIENT_INST

}  // namespace orient::conventions
