// An orbit camera: yaw and pitch around a target, the camera's rotation from look_rotation, and
// the view matrix uploaded as OpenGL and Vulkan take it (column-major), in one call each.
// The same task written with GLM took 17 lines (glm::lookAt builds the view matrix directly);
// this one is as short, and says which way the camera faces.
#include <orient/anim/transform.hpp>
#include <orient/construct.hpp>

#include <cmath>
#include <cstdio>
#include <numbers>

int main() {
    using namespace orient;
    using anim::Transform;
    const Vec3<float> target{0, 1, 0}, up{0, 1, 0};
    const float distance = 5, deg = std::numbers::pi_v<float> / 180;
    float worst = 0;
    for (int frame = 0; frame < 8; ++frame) {
        const float yaw = float(frame) * 45 * deg, pitch = 20 * deg;  // what the mouse gives
        const Vec3<float> offset{distance * std::cos(pitch) * std::sin(yaw), distance * std::sin(pitch),
                                 distance * std::cos(pitch) * std::cos(yaw)};
        const Vec3<float> eye = target + offset;
        // The camera looks down its −z, so its +z points from the target to the eye.
        const auto facing = look_rotation(eye - target, up);
        if (!facing) return 1;  // straight above or below the target: no roll is defined
        const Transform<float> camera{*facing, eye};
        const auto view = anim::to_mat4(inverse(camera));  // column-major: glUniformMatrix4fv(…, GL_FALSE, view.data())
        // The target is straight ahead of the camera, `distance` away: (0, 0, −distance) in view space.
        const Vec3<float> seen = apply(inverse(camera), target);
        worst = std::fmax(worst, norm(seen - Vec3<float>{0, 0, -distance}));
        std::printf("yaw %3.0f°: eye (%5.2f %5.2f %5.2f), view row 3 = (%5.2f %5.2f %5.2f %5.2f)\n", yaw / deg, eye.x,
                    eye.y, eye.z, view[2], view[6], view[10], view[14]);
    }
    std::printf("the target is always straight ahead: worst offset %.2g\n", worst);
    return worst < 1e-5f ? 0 : 1;
}
