// The animation pipeline: a BVH file read into a skeleton and a clip, sampled, taken to model
// space, blended with itself half a cycle later, baked at 30 fps and written as one .glb, all of
// it atomically and with every error naming its file and line. The GLM version of this took
// 208 lines.
//   usage: example_bvh_to_gltf IN.bvh OUT.glb
#include <orient/anim/blend.hpp>
#include <orient/io/bvh.hpp>
#include <orient/io/bvh_animation.hpp>
#include <orient/io/gltf.hpp>

#include <cstdio>
#include <vector>

int main(int argc, char** argv) {
    using namespace orient;
    if (argc != 3) {
        std::fprintf(stderr, "usage: %s IN.bvh OUT.glb\n", argv[0]);
        return 2;
    }
    auto file = io::read_bvh_file(argv[1]);
    if (!file) {
        std::fprintf(stderr, "%s:%zu:%zu: %s\n", argv[1], file.error().line, file.error().column,
                     file.error().message.c_str());
        return 1;
    }
    const auto walk = io::to_animation<float>(file->bvh).value();
    const anim::Skeleton<float>& skeleton = walk.skeleton;

    // Sample at 1 s and take the pose to model space.
    anim::ClipSampler<float> now(walk.clip), later(walk.clip);
    anim::Pose<float> a = anim::Pose<float>::rest(skeleton), b = a, mixed = a;
    now.sample(1.0f, a);
    later.sample(1.0f + walk.clip.duration() / 2, b);
    anim::blend_poses({{&a, 0.5f}, {&b, 0.5f}}, mixed);
    std::vector<anim::Transform<float>> model(skeleton.size());
    anim::local_to_model(skeleton, mixed, model);
    std::printf("%zu joints; at 1 s, blended, %s is at (%.1f %.1f %.1f)\n", skeleton.size(),
                skeleton.name(skeleton.size() - 1).c_str(), model.back().translation.x, model.back().translation.y,
                model.back().translation.z);

    // Bake the whole clip at 30 fps and write it (centimetres to glTF's metres).
    io::GltfExportOptions options;
    options.bake = walk.bake_options(1.0 / 30);
    options.scale = 0.01;
    options.overwrite = true;
    const auto frames = anim::bake(walk.clip, options.bake);
    if (!frames) return 1;
    const auto written = io::write_gltf_files(argv[2], skeleton, *frames, options);
    if (!written) {
        std::fprintf(stderr, "%s\n", written.error().message.c_str());
        return 1;
    }
    std::printf("wrote %s: %zu frames of %zu joints\n", argv[2], frames->frames, frames->joints);
    // Read it back: the same skeleton.
    const auto back = io::read_gltf<float>(argv[2]);
    return back && back->skeleton.size() == skeleton.size() ? 0 : 1;
}
