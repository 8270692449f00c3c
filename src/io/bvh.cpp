// The BVH data model's small functions (io/bvh.hpp): channel names and rotation orders.
#include <orient/io/bvh.hpp>

namespace orient::io {

std::string_view to_string(BvhChannel c) noexcept {
    static constexpr std::string_view names[] = {"Xposition", "Yposition", "Zposition",
                                                 "Xrotation", "Yrotation", "Zrotation"};
    return names[static_cast<std::size_t>(c)];
}

std::optional<EulerOrder> rotation_order(const BvhJoint& joint) noexcept {
    Axis axes[3];
    std::size_t n = 0;
    for (BvhChannel c : joint.channels) {
        if (c < BvhChannel::x_rotation) continue;
        if (n == 3) return std::nullopt;
        axes[n++] = static_cast<Axis>(static_cast<int>(c) - static_cast<int>(BvhChannel::x_rotation));
    }
    if (n != 3) return std::nullopt;
    const EulerOrder o{axes[0], axes[1], axes[2], Frame::intrinsic};
    return o.is_valid() ? std::optional<EulerOrder>(o) : std::nullopt;
}

}  // namespace orient::io
