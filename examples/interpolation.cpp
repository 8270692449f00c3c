// Interpolation: slerp along the short arc at constant speed, and Euler angles across ±180°.
#include <orient/orient.hpp>

#include <cstdio>
#include <numbers>

int main() {
    using namespace orient;
    constexpr double deg = std::numbers::pi / 180;

    const Quat<double> a = Quat<double>::identity();
    const Quat<double> b = to_quat(AxisAngle<double>{{0, 0, 1}, 120 * deg});
    for (double t = 0; t <= 1.0001; t += 0.25)
        std::printf("slerp t=%.2f: %6.2f° from a\n", t, angular_distance(a, slerp(a, b, t)) / deg);
    // −b is the same rotation: slerp still takes the short way.
    std::printf("slerp(a, -b, 0.5) is %.2f° from a\n", angular_distance(a, slerp(a, -b, 0.5)) / deg);
    // The long way round, on request.
    std::printf("long path at t=0.5: %.2f° from a\n", angular_distance(a, slerp(a, b, 0.5, Path::longest)) / deg);

    const EulerAngles<double> e0{{170 * deg, 0, 0}, intrinsic::ZYX}, e1{{-170 * deg, 0, 0}, intrinsic::ZYX};
    std::printf("lerp_euler yaw at t=0.5: %.1f° (through 180°, not 0°)\n", lerp_euler(e0, e1, 0.5).angles[0] / deg);
    return 0;
}
