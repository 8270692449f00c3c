// Playback of one character, as a game with a handful of them does it: the CMU walk
// (data/bvh/cmu_walk.bvh, 31 joints, 344 frames at 120 Hz) read as float tracks with slerp,
// nlerp or step, sampled by one ClipSampler at 60 Hz (each iteration one frame later, wrapped)
// and taken to model space by local_to_model. Sampling alone, local → model alone, and both;
// the counter ns/joint is what issue 28's target (≤ 17 ns per joint for slerp, ozz-animation's
// sampling plus local-to-model on this machine) is about. The crowd's figures are beside these
// (bench_crowd.cpp).
#include <orient/anim/clip.hpp>
#include <orient/io/bvh.hpp>
#include <orient/io/bvh_animation.hpp>

#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace {

using namespace orient;
using namespace orient::anim;

const io::Animation<float>& walk(Interpolation mode) {
    static std::vector<std::pair<Interpolation, io::Animation<float>>> cache;
    for (const auto& [m, a] : cache)
        if (m == mode) return a;
    const std::string path = std::string(ORIENT_SOURCE_DIR) + "/data/bvh/cmu_walk.bvh";
    auto file = io::read_bvh_file(path);
    if (!file) {
        std::fprintf(stderr, "%s: %s\n", path.c_str(), file.error().message.c_str());
        std::exit(1);
    }
    cache.emplace_back(mode, io::to_animation<float>(file->bvh, mode).value());
    return cache.back().second;
}

template <int kMode>
void playback(benchmark::State& state) {
    const auto mode = static_cast<Interpolation>(state.range(0));
    const io::Animation<float>& a = walk(mode);
    ClipSampler<float> sampler(a.clip);
    Pose<float> pose = Pose<float>::rest(a.skeleton);
    std::vector<Transform<float>> model(a.skeleton.size());
    float t = 0;
    const float duration = a.clip.duration();
    sampler.sample(t, pose);
    for (auto _ : state) {
        t += 1.0f / 60.0f;
        if (t > duration) t -= duration;
        if constexpr (kMode != 2) sampler.sample(t, pose);
        if constexpr (kMode != 1) local_to_model(a.skeleton, pose, model);
        benchmark::DoNotOptimize(model.data());
        benchmark::DoNotOptimize(pose.rotations.data());
        benchmark::ClobberMemory();
    }
    const double joints = double(a.skeleton.size());
    state.counters["joints/s"] = benchmark::Counter(joints, benchmark::Counter::kIsIterationInvariantRate);
    state.counters["ns/joint"] =
        benchmark::Counter(joints, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void modes(benchmark::internal::Benchmark* b) {
    for (const Interpolation m : {Interpolation::slerp, Interpolation::nlerp, Interpolation::step})
        b->Arg(static_cast<int>(m));
}

}  // namespace

// Arg: the interpolation (0 step, 1 slerp, 2 nlerp: orient::Interpolation's values).
BENCHMARK(playback<1>)->Name("playback/one_character/sample")->Apply(modes);
BENCHMARK(playback<2>)->Name("playback/one_character/local_to_model")->Arg(1);
BENCHMARK(playback<3>)->Name("playback/one_character/sample+local_to_model")->Apply(modes);
