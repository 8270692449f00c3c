// Gimbal lock: detected, reported, and answered deterministically.
#include <orient/orient.hpp>

#include <cstdio>
#include <numbers>

int main() {
    using namespace orient;
    constexpr double deg = std::numbers::pi / 180;

    // Pitch 90° in the aerospace sequence: yaw and roll turn about the same axis.
    const Quat<double> q = to_quat(EulerAngles<double>{{50 * deg, 90 * deg, 20 * deg}, intrinsic::ZYX});
    for (GimbalZero zero : {GimbalZero::third, GimbalZero::first}) {
        const EulerResult<double> r = to_euler(q, intrinsic::ZYX, zero);
        std::printf("%s angle zero: (%.6f°, %.6f°, %.6f°)  gimbal_lock=%d  error %.2g rad\n",
                    zero == GimbalZero::third ? "third" : "first", r.euler.angles[0] / deg, r.euler.angles[1] / deg,
                    r.euler.angles[2] / deg, r.gimbal_lock, angular_distance(to_quat(r.euler), q));
        if (!r.gimbal_lock) return 1;
    }
    return 0;
}
