// The names that read as something they are not, kept one release as deprecated aliases: each
// use is a diagnostic that names the new spelling. One case per name (ORIENT_CASE).
#include <orient/anim/blend.hpp>
#include <orient/batch.hpp>
#include <orient/euler.hpp>
#include <orient/track.hpp>

void uses(const orient::anim::Pose<float>& a, orient::anim::Pose<float>& out) {
    const orient::anim::BlendLayer<float> layers[1] = {{&a, 1.f, {}}};
#if defined(ORIENT_ACCEPTED)
    (void)orient::Interpolation::slerp;
    orient::batch::set_kernels(orient::batch::Kernels::scalar);
    (void)orient::batch::kernels();
    orient::anim::blend_poses<float>(layers, out);
    (void)orient::intrinsic::ZYX;
#elif ORIENT_CASE == 1
    (void)orient::Interpolation::linear;  // "Interpolation::linear is slerp"
#elif ORIENT_CASE == 2
    (void)orient::batch::Path::scalar;  // "batch::Path is batch::Kernels"
#elif ORIENT_CASE == 3
    orient::batch::set_path(orient::batch::Kernels::scalar);
#elif ORIENT_CASE == 4
    (void)orient::batch::path();
#elif ORIENT_CASE == 5
    orient::anim::blend<float>(layers, out);  // "anim::blend is anim::blend_poses"
#elif ORIENT_CASE == 6
    (void)orient::euler_order::ZYX;
#endif
    (void)layers;
}
