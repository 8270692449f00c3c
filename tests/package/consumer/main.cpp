// A program outside orient's tree, built against an installed orient: the core, and (unless
// CORE_ONLY) orient::gltf and orient::batch.
#include <orient/orient.hpp>
#ifdef CONSUMER_ALL
#include <orient/batch.hpp>
#include <orient/batch/crowd.hpp>
#include <orient/io/gltf.hpp>
#endif

#include <cmath>
#include <cstdio>
#include <vector>

int main() {
    const auto q = orient::to_quat(orient::EulerAngles<double>{{0.5, 0.25, -0.125}, orient::intrinsic::ZYX});
    const auto e = orient::to_euler(orient::to_matrix(q), orient::intrinsic::ZYX);
    const double err = orient::angular_distance(orient::to_quat(e.euler), q);
    std::printf("orient %s, round-trip error %g rad\n", ORIENT_VERSION_STRING, err);
    if (!(err < 1e-14)) return 1;
#ifdef CONSUMER_ALL
    // orient::batch: one rotation through the SIMD path, as the scalar one.
    std::vector<double> x{q.x}, y{q.y}, z{q.z}, w{q.w}, a(1), b(1), c(1);
    orient::batch::to_euler(orient::batch::ConstQuats<double>{x, y, z, w}, orient::intrinsic::ZYX,
                            orient::batch::Vecs<double>{a, b, c});
    if (!(std::abs(a[0] - 0.5) < 1e-12 && std::abs(b[0] - 0.25) < 1e-12 && std::abs(c[0] + 0.125) < 1e-12)) return 2;
    // orient::gltf: a one-joint clip exported in memory.
    const auto skeleton = orient::anim::Skeleton<double>::create(
        std::vector<orient::anim::RawJoint<double>>{{"root", -1, {0, 1, 0}, orient::Quat<double>::identity()}});
    if (!skeleton) return 3;
    const auto clip =
        orient::anim::Clip<double>::create(*skeleton, 1.0, std::vector<orient::anim::JointTracks<double>>(1));
    if (!clip) return 3;
    const auto files = orient::io::to_gltf(*skeleton, *clip, "one.glb");
    if (!files || files->size() != 1 || files->front().bytes.compare(0, 4, "glTF") != 0) return 4;
    std::printf("batch and gltf: ok\n");
#endif
    std::printf("consumer: ok\n");
    return 0;
}
