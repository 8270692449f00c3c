// Euler angles as the tools show them: one rotation read from Maya's rotate order xyz, shown as
// Blender, three.js, Unity and Unreal would show it, and back again, with gimbal lock reported
// instead of a silent jump. Maya's and Blender's "XYZ" is orient's extrinsic xyz; three.js's is
// intrinsic XYZ. (GLM's eulerAngles has one fixed order and lost 3.14 rad at 90° of pitch.)
#include <orient/conventions.hpp>

#include <cmath>
#include <cstdio>
#include <numbers>

int main() {
    using namespace orient;
    using namespace orient::conventions;
    constexpr double deg = std::numbers::pi / 180;
    double worst = 0;
    int locks = 0;
    for (const double pitch : {10.0, 45.0, 89.0, 90.0}) {
        const Quat<double> q = from_maya(RotateOrder::xyz, 30 * deg, pitch * deg, -15 * deg);
        const auto blender = to_blender(RotateOrder::xyz, q);
        const auto three = to_threejs(RotateOrder::xyz, q);
        const auto unity = to_unity(q);
        const auto unreal = to_unreal(q);
        std::printf("maya xyz (30, %g, -15): blender (%.2f %.2f %.2f), three.js XYZ (%.2f %.2f %.2f), "
                    "unity (%.2f %.2f %.2f), unreal pitch/yaw/roll (%.2f %.2f %.2f)%s\n",
                    pitch, blender[0] / deg, blender[1] / deg, blender[2] / deg, three[0] / deg, three[1] / deg,
                    three[2] / deg, unity[0] / deg, unity[1] / deg, unity[2] / deg, unreal[0] / deg, unreal[1] / deg,
                    unreal[2] / deg, blender.gimbal_lock ? "  ⚠ gimbal lock in xyz" : "");
        locks += blender.gimbal_lock;
        // Every tool's numbers give the same rotation back, at the lock too.
        for (const double d : {angular_distance(from_blender(RotateOrder::xyz, blender[0], blender[1], blender[2]), q),
                               angular_distance(from_threejs(RotateOrder::xyz, three[0], three[1], three[2]), q),
                               angular_distance(from_unity(unity[0], unity[1], unity[2]), q),
                               angular_distance(from_unreal(unreal[0], unreal[1], unreal[2]), q)})
            worst = std::fmax(worst, d);
    }
    std::printf("worst round trip: %.1e rad; gimbal lock reported %d time(s)\n", worst, locks);
    return worst < 1e-14 && locks == 1 ? 0 : 1;
}
