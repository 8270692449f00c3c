// Reading motion files, on the largest FBX fixture and the BVH it was made from: the CMU walk
// (data/fbx/cmu_walk.fbx, made by Blender 3.4 from data/bvh/cmu_walk.bvh: 32 nodes animated,
// 344 frames, a rotation, position and scaling key per node and frame) against the same clip as
// BVH text. Side by side: orient's FBX import (assimp's reader, then orient's scene conversion),
// assimp's reader alone (what the conversion adds is the difference), and orient's BVH reader
// with its conversion to a clip. The counter keys/s counts the keys the file holds (FBX: the
// take's rotation, position and scaling keys; BVH: a rotation key per joint and a position key
// per root, each frame).
#include <orient/io/assimp.hpp>
#include <orient/io/bvh.hpp>
#include <orient/io/bvh_animation.hpp>

#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/scene.h>

#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <string>

namespace {

using namespace orient;

const std::string fbx_path = std::string(ORIENT_SOURCE_DIR) + "/data/fbx/cmu_walk.fbx";
const std::string bvh_path = std::string(ORIENT_SOURCE_DIR) + "/data/bvh/cmu_walk.bvh";

double fbx_keys() {
    static const double keys = [] {
        auto g = io::read_scene<double>(fbx_path);
        if (!g) {
            std::fprintf(stderr, "%s: %s\n", fbx_path.c_str(), g.error().message.c_str());
            std::exit(1);
        }
        const auto& t = g->take_info;
        return double(t.rotation_keys + t.position_keys + t.scaling_keys);
    }();
    return keys;
}

void keys_per_second(benchmark::State& state, double keys) {
    state.counters["keys/s"] = benchmark::Counter(keys, benchmark::Counter::kIsIterationInvariantRate);
}

void import_fbx_orient(benchmark::State& state) {
    for (auto _ : state) {
        auto g = io::read_scene<float>(fbx_path);
        benchmark::DoNotOptimize(g);
    }
    keys_per_second(state, fbx_keys());
}
BENCHMARK(import_fbx_orient)->Unit(benchmark::kMillisecond);

// assimp's reader alone, with the settings orient reads with.
void import_fbx_assimp_reader_only(benchmark::State& state) {
    for (auto _ : state) {
        Assimp::Importer importer;
        importer.SetPropertyBool(AI_CONFIG_IMPORT_FBX_PRESERVE_PIVOTS, true);
        importer.SetPropertyBool(AI_CONFIG_IMPORT_FBX_READ_MATERIALS, false);
        importer.SetPropertyBool(AI_CONFIG_IMPORT_FBX_READ_TEXTURES, false);
        const aiScene* s = importer.ReadFile(fbx_path, 0);
        benchmark::DoNotOptimize(s);
    }
    keys_per_second(state, fbx_keys());
}
BENCHMARK(import_fbx_assimp_reader_only)->Unit(benchmark::kMillisecond);

void import_bvh_orient(benchmark::State& state) {
    double keys = 0;
    for (auto _ : state) {
        auto file = io::read_bvh_file(bvh_path);
        auto a = io::to_animation<float>(file->bvh);
        benchmark::DoNotOptimize(a);
        std::size_t roots = 0;
        for (const auto& j : file->bvh.joints) roots += j.parent < 0 ? 1u : 0u;
        keys = double(file->bvh.frames * (file->bvh.joints.size() + roots));
    }
    keys_per_second(state, keys);
}
BENCHMARK(import_bvh_orient)->Unit(benchmark::kMillisecond);

}  // namespace
