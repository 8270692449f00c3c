// Forward kinematics, local → model: quaternion–translation composition against 3×3 matrices,
// for one typical skeleton (31 joints, the CMU layout's size) and for many characters at once.
// Answers the lecture's question of which is faster. Run: build/release/bench/orient_bench
#include <orient/anim/skeleton.hpp>
#include <orient/axis_angle.hpp>

#include <benchmark/benchmark.h>

#include <random>
#include <vector>

namespace {

using namespace orient;
using namespace orient::anim;

template <class T>
struct Scene {
    Skeleton<T> skeleton;
    std::vector<Pose<T>> poses;
};

// A skeleton of 31 joints shaped like a mocap body (chains off a root), and random poses.
template <class T>
Scene<T> make_scene(std::size_t characters) {
    std::mt19937_64 gen(7);
    std::uniform_real_distribution<double> u(-1, 1);
    std::vector<RawJoint<T>> raw;
    const int parents[31] = {-1, 0,  1,  2,  3,  4,  0,  6,  7,  8,  9,  0,  11, 12, 13, 14,
                             15, 13, 17, 18, 19, 20, 21, 20, 13, 24, 25, 26, 27, 28, 27};
    for (int j = 0; j < 31; ++j) {
        std::string name = "joint";
        name += std::to_string(j);
        raw.push_back({name, parents[j], Vec3<T>{T(u(gen)), T(u(gen)), T(u(gen))}, Quat<T>::identity()});
    }
    Scene<T> s{*Skeleton<T>::create(raw), {}};
    for (std::size_t c = 0; c < characters; ++c) {
        Pose<T> p = Pose<T>::rest(s.skeleton);
        for (auto& q : p.rotations) {
            const Vec3<T> axis{T(u(gen)), T(u(gen)), T(u(gen)) + T(2)};
            q = to_quat(AxisAngle<T>{(T(1) / norm(axis)) * axis, T(u(gen))});
        }
        s.poses.push_back(p);
    }
    return s;
}

template <class T, class Out>
void fk(benchmark::State& state) {
    const std::size_t characters = static_cast<std::size_t>(state.range(0));
    const Scene<T> scene = make_scene<T>(characters);
    std::vector<std::vector<Out>> out(characters, std::vector<Out>(scene.skeleton.size()));
    for (auto _ : state) {
        for (std::size_t c = 0; c < characters; ++c) {
            local_to_model(scene.skeleton, scene.poses[c], std::span<Out>(out[c]));
            benchmark::DoNotOptimize(out[c].data());
        }
        benchmark::ClobberMemory();
    }
    const double joints = double(characters * scene.skeleton.size());
    state.counters["joints/s"] = benchmark::Counter(joints, benchmark::Counter::kIsIterationInvariantRate);
    state.counters["ns/joint"] =
        benchmark::Counter(joints, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

}  // namespace

BENCHMARK(fk<float, Transform<float>>)->Name("fk/quaternion/float")->Arg(1)->Arg(1000);
BENCHMARK(fk<float, Affine<float>>)->Name("fk/matrix/float")->Arg(1)->Arg(1000);
BENCHMARK(fk<double, Transform<double>>)->Name("fk/quaternion/double")->Arg(1)->Arg(1000);
BENCHMARK(fk<double, Affine<double>>)->Name("fk/matrix/double")->Arg(1)->Arg(1000);

BENCHMARK_MAIN();
