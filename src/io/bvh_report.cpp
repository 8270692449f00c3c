// Per-joint report on a BVH's Euler channels: closeness to gimbal lock, and discontinuities
// (where the Euler filter would choose another representation).
#include <orient/euler_filter.hpp>
#include <orient/io/bvh_report.hpp>

#include <cmath>
#include <numbers>

namespace orient::io {

std::vector<BvhJointReport> analyze(const Bvh& bvh, double lock_degrees) {
    constexpr double deg = std::numbers::pi / 180;
    std::vector<BvhJointReport> out(bvh.joints.size());
    for (std::size_t j = 0; j < bvh.joints.size(); ++j) {
        const BvhJoint& b = bvh.joints[j];
        BvhJointReport& r = out[j];
        r.order = rotation_order(b);
        if (!r.order || bvh.frames == 0) continue;
        std::size_t k[3], n = 0;
        for (std::size_t i = 0; i < b.channels.size(); ++i)
            if (b.channels[i] >= BvhChannel::x_rotation) k[n++] = b.first_channel + i;
        std::vector<EulerAngles<double>> angles(bvh.frames), filtered(bvh.frames);
        for (std::size_t f = 0; f < bvh.frames; ++f) {
            const EulerAngles<double> e{{bvh.value(f, k[0]) * deg, bvh.value(f, k[1]) * deg, bvh.value(f, k[2]) * deg},
                                        *r.order};
            angles[f] = e;
            // Distance of the canonical middle angle from the singularity.
            const double beta = to_euler(to_quat(e), *r.order).euler.angles[1] / deg;
            const double dist = r.order->is_proper() ? std::min(beta, 180 - beta) : 90 - std::fabs(beta);
            r.closest_to_lock_degrees = std::min(r.closest_to_lock_degrees, dist);
            if (dist <= lock_degrees) r.near_lock.push_back(f);
        }
        euler_filter<double>(angles, filtered);
        for (std::size_t f = 0; f < bvh.frames; ++f) {
            bool changed = false, jumped = false;
            for (std::size_t a = 0; a < 3; ++a) {
                const double now = angles[f].angles[a] - filtered[f].angles[a];
                changed = changed || std::fabs(now) > 1e-6 * deg;
                // Within a stretch the filter rewrites, the difference moves with the motion (the
                // middle angle of the alternate solution is reflected); at a jump it changes by a
                // half or a whole turn.
                if (f > 0)
                    jumped = jumped || std::fabs(now - (angles[f - 1].angles[a] - filtered[f - 1].angles[a])) > 90 * deg;
            }
            if (changed) r.filter_changes.push_back(f);
            if (jumped) r.discontinuities.push_back(f);
        }
    }
    return out;
}

}  // namespace orient::io
