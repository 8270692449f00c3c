// The BVH data model's small functions (io/bvh.hpp): channel names, rotation orders, and the
// nominal frame rate.
#include <orient/io/bvh.hpp>

#include <algorithm>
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

std::optional<double> even_key_rate(const std::vector<std::vector<double>>& channel_times, double precision) {
    double spacing = 0, resolution = 0;  // of the channel with the most keys
    std::size_t most = 0;
    std::vector<std::pair<double, double>> found;  // (spacing, resolution) per channel
    for (const auto& t : channel_times) {
        const std::size_t n = t.size();
        if (n < 2) continue;
        const double d = (t.back() - t.front()) / double(n - 1);
        if (!(d > 0)) return std::nullopt;
        double deviation = 0;
        for (std::size_t k = 0; k < n; ++k)
            deviation = std::max(deviation, std::abs(t[k] - (t.front() + double(k) * d)));
        if (deviation > 1e-3 * d) return std::nullopt;
        // The times carry a relative error of `precision`; the deviation bounds the rest.
        const double r = ((std::abs(t.front()) + std::abs(t.back())) * precision + 2 * deviation) / double(n - 1);
        found.push_back({d, r});
        if (n > most) most = n, spacing = d, resolution = r;
    }
    if (found.empty()) return std::nullopt;
    for (const auto& [d, r] : found)
        if (std::abs(d - spacing) > r + resolution) return std::nullopt;
    return nominal_frame_rate(spacing, resolution).value_or(1 / spacing);
}

}  // namespace orient::io
