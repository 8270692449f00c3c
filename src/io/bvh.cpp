// The BVH data model's small functions (io/bvh.hpp): channel names, rotation orders, and the
// nominal frame rate.
#include <orient/io/bvh.hpp>

#include <cmath>
#include <limits>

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

std::optional<double> nominal_frame_rate(double frame_time, double resolution) noexcept {
    if (!(frame_time > 0) || !std::isfinite(frame_time) || !(resolution >= 0) || !std::isfinite(resolution))
        return std::nullopt;
    const double tolerance = resolution + 4 * std::numeric_limits<double>::epsilon() * frame_time;
    if (frame_time <= tolerance) return std::nullopt;  // any rate above some bound fits
    // The rates whose frame time lies in frame_time ± tolerance: [low, high] frames per second.
    const double low = 1 / (frame_time + tolerance), high = 1 / (frame_time - tolerance);
    // How many whole numbers n have low ≤ n · scale ≤ high, and the first of them.
    const auto fitting = [&](double scale) {
        const double first = std::max(1.0, std::ceil(low / scale)), last = std::floor(high / scale);
        return std::pair{last < first ? 0.0 : last - first + 1, first * scale};
    };
    const auto [whole, rate] = fitting(1);
    if (whole == 1) return rate;
    if (whole > 1) return std::nullopt;
    const auto [ntsc, ntsc_rate] = fitting(1000.0 / 1001.0);
    if (ntsc == 1) return ntsc_rate;
    return std::nullopt;
}

}  // namespace orient::io
