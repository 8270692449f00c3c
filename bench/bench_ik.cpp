// Two-bone IK and FABRIK, solves per second on one core, float. Two-bone: orient's batch solver (SIMD lanes over
// arrays of chains, orient/batch/ik.hpp), its scalar solver in a loop, and the textbook
// two-joint solver written with GLM as engine code often has it (the law of cosines through
// acos, axis–angle corrections: glm::angleAxis, no pole). 100,000 random reachable chains with
// a pole each.
#include <orient/anim/ik.hpp>
#include <orient/batch/ik.hpp>

#include <benchmark/benchmark.h>
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include <array>
#include <optional>
#include <random>
#include <vector>

namespace {

using namespace orient;
using namespace orient::anim;

constexpr std::size_t chains = 100'000;

struct Chains {
    std::array<std::vector<float>, 3> a, b, c, t, p;
    Chains() {
        std::mt19937_64 gen(30);
        std::uniform_real_distribution<float> u(-1, 1);
        for (auto* v : {&a, &b, &c, &t, &p})
            for (auto& x : *v) x.resize(chains);
        for (std::size_t i = 0; i < chains; ++i)
            for (int k = 0; k < 3; ++k) {
                const auto K = std::size_t(k);
                a[K][i] = u(gen);
                b[K][i] = a[K][i] + u(gen);
                c[K][i] = b[K][i] + u(gen);
                t[K][i] = a[K][i] + 0.8f * u(gen);
                p[K][i] = a[K][i] + 2 * u(gen);
            }
    }
    [[nodiscard]] Vec3<float> at(const std::array<std::vector<float>, 3>& v, std::size_t i) const {
        return {v[0][i], v[1][i], v[2][i]};
    }
};
const Chains& data() {
    static const Chains c;
    return c;
}

void BM_TwoBone_orient_batch(benchmark::State& state) {
    const Chains& d = data();
    std::array<std::vector<float>, 4> rr, mr;
    for (auto& v : rr) v.resize(chains);
    for (auto& v : mr) v.resize(chains);
    TwoBoneBatch b;
    b.count = chains;
    for (int k = 0; k < 3; ++k) {
        const auto K = std::size_t(k);
        b.root[k] = d.a[K].data(), b.mid[k] = d.b[K].data(), b.end[k] = d.c[K].data();
        b.target[k] = d.t[K].data(), b.pole[k] = d.p[K].data();
    }
    for (int k = 0; k < 4; ++k)
        b.root_rotation[k] = rr[std::size_t(k)].data(), b.mid_rotation[k] = mr[std::size_t(k)].data();
    for (auto _ : state) {
        solve_two_bone(b);
        benchmark::DoNotOptimize(rr[0].data());
        benchmark::DoNotOptimize(mr[0].data());
    }
    state.SetItemsProcessed(state.iterations() * std::int64_t(chains));
}
BENCHMARK(BM_TwoBone_orient_batch);

void BM_TwoBone_orient_scalar(benchmark::State& state) {
    const Chains& d = data();
    std::vector<Quat<float>> root(chains), mid(chains);
    for (auto _ : state) {
        for (std::size_t i = 0; i < chains; ++i) {
            TwoBoneGoal<float> goal;
            goal.target = d.at(d.t, i);
            goal.pole = d.at(d.p, i);
            const TwoBoneSolution<float> s = solve_two_bone(d.at(d.a, i), d.at(d.b, i), d.at(d.c, i), goal);
            root[i] = s.root_rotation, mid[i] = s.mid_rotation;
        }
        benchmark::DoNotOptimize(root.data());
        benchmark::DoNotOptimize(mid.data());
    }
    state.SetItemsProcessed(state.iterations() * std::int64_t(chains));
}
BENCHMARK(BM_TwoBone_orient_scalar);

// The common two-joint solver: interior angles by acos of the law of cosines, the mid joint
// bent about the current plane's normal, then the root turned onto the target by axis–angle.
void BM_TwoBone_glm_textbook(benchmark::State& state) {
    const Chains& d = data();
    std::vector<glm::quat> root(chains), mid(chains);
    const auto v = [&](const std::array<std::vector<float>, 3>& x, std::size_t i) {
        return glm::vec3(x[0][i], x[1][i], x[2][i]);
    };
    for (auto _ : state) {
        for (std::size_t i = 0; i < chains; ++i) {
            const glm::vec3 a = v(d.a, i), b = v(d.b, i), c = v(d.c, i), t = v(d.t, i);
            const float lab = glm::length(b - a), lcb = glm::length(b - c);
            const float lat = glm::clamp(glm::length(t - a), 1e-4f, lab + lcb - 1e-4f);
            const float ac_ab =
                std::acos(glm::clamp(glm::dot(glm::normalize(c - a), glm::normalize(b - a)), -1.f, 1.f));
            const float ba_bc =
                std::acos(glm::clamp(glm::dot(glm::normalize(a - b), glm::normalize(c - b)), -1.f, 1.f));
            const float ac_at =
                std::acos(glm::clamp(glm::dot(glm::normalize(c - a), glm::normalize(t - a)), -1.f, 1.f));
            const float ac_ab1 =
                std::acos(glm::clamp((lcb * lcb - lab * lab - lat * lat) / (-2 * lab * lat), -1.f, 1.f));
            const float ba_bc1 =
                std::acos(glm::clamp((lat * lat - lab * lab - lcb * lcb) / (-2 * lab * lcb), -1.f, 1.f));
            const glm::vec3 axis0 = glm::normalize(glm::cross(c - a, b - a));
            const glm::vec3 axis1 = glm::normalize(glm::cross(c - a, t - a));
            const glm::quat r0 = glm::angleAxis(ac_ab1 - ac_ab, axis0);
            const glm::quat r1 = glm::angleAxis(ba_bc1 - ba_bc, axis0);
            const glm::quat r2 = glm::angleAxis(ac_at, axis1);
            root[i] = r2 * r0, mid[i] = r1;
        }
        benchmark::DoNotOptimize(root.data());
        benchmark::DoNotOptimize(mid.data());
    }
    state.SetItemsProcessed(state.iterations() * std::int64_t(chains));
}
BENCHMARK(BM_TwoBone_glm_textbook);

// FABRIK, 10⁴ characters sharing a 4-joint chain with two limited joints, 8 sweeps each (a
// frame's budget), float: the batch against the scalar solver chain by chain.
struct Crowd {
    static constexpr std::size_t n = 4, count = 10'000;
    std::vector<float> offsets;
    std::vector<std::optional<SwingTwistLimit<float>>> limits;
    std::array<std::vector<float>, 4> rotations;
    std::array<std::vector<float>, 3> targets;
    Crowd() {
        std::mt19937_64 gen(31);
        std::uniform_real_distribution<float> u(-1, 1);
        for (std::size_t j = 0; j <= n; ++j)
            offsets.insert(offsets.end(), {0.1f * u(gen), 0.4f + 0.1f * u(gen), 0.1f * u(gen)});
        limits.resize(n);
        SwingTwistLimit<float> l;
        l.swing_1 = 1.0f, l.swing_2 = 0.6f, l.twist_min = -0.3f, l.twist_max = 0.3f;
        limits[0] = limits[2] = l;
        for (auto& r : rotations) r.resize(n * count);
        for (std::size_t i = 0; i < n * count; ++i) rotations[3][i] = 1;
        for (auto& t : targets) t.resize(count);
        for (std::size_t i = 0; i < count; ++i)
            targets[0][i] = u(gen), targets[1][i] = 1.0f + u(gen), targets[2][i] = u(gen);
    }
};

void BM_Fabrik_orient_batch(benchmark::State& state) {
    static const Crowd c;
    std::array<std::vector<float>, 4> r;
    ChainBatch b;
    b.count = Crowd::count, b.joints = Crowd::n, b.offsets = c.offsets.data(), b.limits = c.limits.data();
    b.max_iterations = 8;
    b.tolerance = 1e-5f;
    for (int k = 0; k < 3; ++k) b.target[k] = c.targets[std::size_t(k)].data();
    for (auto _ : state) {
        state.PauseTiming();
        r = c.rotations;
        for (int k = 0; k < 4; ++k) b.rotations[k] = r[std::size_t(k)].data();
        state.ResumeTiming();
        solve_fabrik(b);
        benchmark::DoNotOptimize(r[0].data());
    }
    state.SetItemsProcessed(state.iterations() * std::int64_t(Crowd::count));
}
BENCHMARK(BM_Fabrik_orient_batch);

void BM_Fabrik_orient_scalar(benchmark::State& state) {
    static const Crowd c;
    IkChain<float> chain;
    for (std::size_t j = 0; j <= Crowd::n; ++j)
        chain.offsets.push_back({c.offsets[3 * j], c.offsets[3 * j + 1], c.offsets[3 * j + 2]});
    chain.limits = c.limits;
    ChainOptions<float> o;
    o.max_iterations = 8;
    o.tolerance = 1e-5f;
    for (auto _ : state) {
        for (std::size_t i = 0; i < Crowd::count; ++i) {
            chain.rotations.assign(Crowd::n, Quat<float>::identity());
            const auto s = solve_fabrik(chain, Vec3<float>{c.targets[0][i], c.targets[1][i], c.targets[2][i]}, o);
            benchmark::DoNotOptimize(s.error);
        }
    }
    state.SetItemsProcessed(state.iterations() * std::int64_t(Crowd::count));
}
BENCHMARK(BM_Fabrik_orient_scalar);

}  // namespace
