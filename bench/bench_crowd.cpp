// Animation at scale: 1000 characters of a 31-joint skeleton playing a clip of 61 keys per
// track (1.2 s at 50 Hz), each at its own time. The crowd kernels (orient/batch/crowd.hpp):
// sampling alone, local → model alone, both, and both on two threads; beside them orient's
// scalar path (ClipSampler + local_to_model per character). Counters: joints/s and ns/joint.
#include <orient/batch/crowd.hpp>
#include <orient/axis_angle.hpp>

#include <benchmark/benchmark.h>

#include <random>
#include <string>
#include <vector>

namespace {

using namespace orient;
using namespace orient::anim;

constexpr std::size_t kCharacters = 1000;

struct CrowdScene {
    Skeleton<float> skeleton;
    Clip<float> clip;
    CrowdClip crowd_clip;
    std::vector<float> times;
};

const CrowdScene& scene() {
    static const CrowdScene s = [] {
        std::mt19937_64 gen(5);
        std::uniform_real_distribution<double> u(-1, 1);
        const int parents[31] = {-1, 0,  1,  2,  3,  4,  0,  6,  7,  8,  9,  0,  11, 12, 13, 14,
                                 15, 13, 17, 18, 19, 20, 21, 20, 13, 24, 25, 26, 27, 28, 27};
        std::vector<RawJoint<float>> raw;
        for (int j = 0; j < 31; ++j) {
            std::string name = "j";
            name += std::to_string(j);
            raw.push_back(
                {name, parents[j], Vec3<float>{float(u(gen)), float(u(gen)), float(u(gen))}, Quat<float>::identity()});
        }
        Skeleton<float> skeleton = *Skeleton<float>::create(raw);
        std::vector<float> times;
        for (int k = 0; k <= 60; ++k) times.push_back(float(k) * 0.02f);
        std::vector<JointTracks<float>> tracks(31);
        for (auto& t : tracks) {
            std::vector<Quat<float>> q;
            for (std::size_t k = 0; k < times.size(); ++k) {
                const Vec3<float> axis{float(u(gen)), float(u(gen)), float(u(gen)) + 2.0f};
                q.push_back(to_quat(AxisAngle<float>{(1.0f / norm(axis)) * axis, float(u(gen))}));
            }
            t.rotation = *RotationTrack<float>::create(times, q, Interpolation::slerp);
        }
        std::vector<Vec3<float>> v;
        for (float t : times) v.push_back({t, 0.0f, 2.0f * t});
        tracks[0].translation = *TranslationTrack<float>::create(times, v);
        Clip<float> clip = *Clip<float>::create(skeleton, 1.2f, tracks, {}, true);
        CrowdClip crowd_clip = *CrowdClip::create(skeleton, clip, 50.0);
        std::vector<float> start(kCharacters);
        for (auto& t : start) t = float((u(gen) + 1) * 0.6);
        return CrowdScene{std::move(skeleton), std::move(clip), std::move(crowd_clip), std::move(start)};
    }();
    return s;
}

void counters(benchmark::State& state, std::size_t joints) {
    state.counters["joints/s"] = benchmark::Counter(double(joints), benchmark::Counter::kIsIterationInvariantRate);
    state.counters["ns/joint"] =
        benchmark::Counter(double(joints), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// Playback: every iteration advances each character's time by one 60 Hz frame, wrapped.
void advance(std::vector<float>& times, float duration) {
    for (float& t : times) {
        t += 1.0f / 60.0f;
        if (t > duration) t -= duration;
    }
}

template <int kMode>
void crowd(benchmark::State& state) {
    const CrowdScene& s = scene();
    const auto threads = static_cast<unsigned>(state.range(0));
    Crowd c(s.skeleton, kCharacters, threads);
    std::vector<float> times = s.times;
    c.update(s.crowd_clip, times);
    for (auto _ : state) {
        advance(times, s.crowd_clip.duration());
        if constexpr (kMode == 1) c.sample(s.crowd_clip, times);
        if constexpr (kMode == 2) c.local_to_model();
        if constexpr (kMode == 3) c.update(s.crowd_clip, times);
        benchmark::ClobberMemory();
    }
    counters(state, kCharacters * s.skeleton.size());
}

void scalar_path(benchmark::State& state) {
    const CrowdScene& s = scene();
    std::vector<ClipSampler<float>> samplers(kCharacters, ClipSampler<float>(s.clip));
    std::vector<Pose<float>> poses(kCharacters, Pose<float>::rest(s.skeleton));
    std::vector<std::vector<Transform<float>>> model(kCharacters, std::vector<Transform<float>>(s.skeleton.size()));
    std::vector<float> times = s.times;
    for (auto _ : state) {
        advance(times, s.clip.duration());
        for (std::size_t c = 0; c < kCharacters; ++c) {
            samplers[c].sample(times[c], poses[c]);
            local_to_model(s.skeleton, poses[c], std::span<Transform<float>>(model[c]));
        }
        benchmark::ClobberMemory();
    }
    counters(state, kCharacters * s.skeleton.size());
}

}  // namespace

BENCHMARK(crowd<1>)->Name("crowd/sample")->Arg(1)->UseRealTime();
BENCHMARK(crowd<2>)->Name("crowd/local_to_model")->Arg(1)->UseRealTime();
BENCHMARK(crowd<3>)->Name("crowd/sample+local_to_model")->Arg(1)->Arg(2)->UseRealTime();
BENCHMARK(scalar_path)->Name("crowd/orient_scalar_sampler+local_to_model")->UseRealTime();
