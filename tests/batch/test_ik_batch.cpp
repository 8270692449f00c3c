// Batched two-bone IK (orient/batch/ik.hpp) against the scalar solver, on every SIMD target
// this machine runs, for random chains: reachable, out of reach, with and without poles,
// softened and weighted, with degenerate and non-finite lanes, and counts that leave a short
// last vector.
#include <orient/anim/ik.hpp>
#include <orient/batch/ik.hpp>

#include <gtest/gtest.h>
#include <hwy/targets.h>

#include <array>
#include <optional>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "support/support.hpp"

using namespace orient;
using namespace orient::anim;

namespace {

struct Problem {
    std::array<std::vector<float>, 3> root, mid, end, target, pole;
    std::size_t count = 0;
};

Problem random_problems(test::Random& rng, std::size_t n) {
    Problem p;
    p.count = n;
    for (auto* a : {&p.root, &p.mid, &p.end, &p.target, &p.pole})
        for (auto& v : *a) v.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const auto point = [&](double s) {
            return Vec3<float>{float(rng.uniform(-s, s)), float(rng.uniform(-s, s)), float(rng.uniform(-s, s))};
        };
        const Vec3<float> a = point(1), b = a + point(1), c = b + point(1);
        Vec3<float> t = a + point(2.5), pole = a + point(3);
        if (i % 17 == 3) t = a;  // on the root
        if (i % 23 == 5) pole = a + 2.0f * (t - a);  // on the target line
        const Vec3<float> pts[] = {a, i % 29 == 7 ? a : b, c, i % 31 == 9 ? Vec3<float>{NAN, 0, 0} : t, pole};
        const std::array arrays{&p.root, &p.mid, &p.end, &p.target, &p.pole};
        for (std::size_t k = 0; k < 5; ++k) {
            (*arrays[k])[0][i] = pts[k].x;
            (*arrays[k])[1][i] = pts[k].y;
            (*arrays[k])[2][i] = pts[k].z;
        }
    }
    return p;
}

Vec3<float> at(const std::array<std::vector<float>, 3>& a, std::size_t i) { return {a[0][i], a[1][i], a[2][i]}; }

}  // namespace

TEST(TwoBoneBatch, EveryTargetMatchesTheScalarSolver) {
    test::Random rng(401);
    for (const std::size_t count : {std::size_t(1), std::size_t(7), std::size_t(1000), std::size_t(1003)}) {
        const Problem p = random_problems(rng, count);
        for (const bool with_pole : {false, true}) {
            for (const auto& [soften, weight] : {std::pair{1.0f, 1.0f}, std::pair{0.9f, 1.0f}, std::pair{1.0f, 0.4f}}) {
                for (const std::int64_t target : hwy::SupportedAndGeneratedTargets()) {
                    hwy::SetSupportedTargetsForTest(target);
                    SCOPED_TRACE(std::string(hwy::TargetName(target)) + " count " + std::to_string(count) +
                                 (with_pole ? " pole" : "") + " soften " + std::to_string(soften) + " weight " +
                                 std::to_string(weight));
                    std::array<std::vector<float>, 4> rr, mr;
                    std::array<std::vector<float>, 3> mo, eo;
                    std::vector<float> error(count);
                    std::vector<std::uint8_t> flags(count);
                    TwoBoneBatch b;
                    b.count = count;
                    for (int k = 0; k < 3; ++k) {
                        b.root[k] = p.root[std::size_t(k)].data();
                        b.mid[k] = p.mid[std::size_t(k)].data();
                        b.end[k] = p.end[std::size_t(k)].data();
                        b.target[k] = p.target[std::size_t(k)].data();
                        if (with_pole) b.pole[k] = p.pole[std::size_t(k)].data();
                        mo[std::size_t(k)].assign(count, -1.0f);
                        eo[std::size_t(k)].assign(count, -1.0f);
                        b.mid_out[k] = mo[std::size_t(k)].data();
                        b.end_out[k] = eo[std::size_t(k)].data();
                    }
                    for (int k = 0; k < 4; ++k) {
                        rr[std::size_t(k)].assign(count, -1.0f);
                        mr[std::size_t(k)].assign(count, -1.0f);
                        b.root_rotation[k] = rr[std::size_t(k)].data();
                        b.mid_rotation[k] = mr[std::size_t(k)].data();
                    }
                    b.error = error.data();
                    b.flags = flags.data();
                    b.soften = soften;
                    b.weight = weight;
                    solve_two_bone(b);
                    int ill_differs = 0;
                    for (std::size_t i = 0; i < count; ++i) {
                        TwoBoneGoal<float> goal;
                        goal.target = at(p.target, i);
                        if (with_pole) goal.pole = at(p.pole, i);
                        goal.soften = soften;
                        goal.weight = weight;
                        const Vec3<float> a = at(p.root, i);
                        const TwoBoneSolution<float> s = solve_two_bone(a, at(p.mid, i), at(p.end, i), goal);
                        const float reach = norm(at(p.mid, i) - a) + norm(at(p.end, i) - at(p.mid, i));
                        const float tol = 2e-5f * std::max(reach, 1.0f);
                        const Quat<float> qr = Quat<float>::from_xyzw(rr[0][i], rr[1][i], rr[2][i], rr[3][i]);
                        const Quat<float> qm = Quat<float>::from_xyzw(mr[0][i], mr[1][i], mr[2][i], mr[3][i]);
                        ASSERT_TRUE(std::isfinite(error[i]) || std::isinf(error[i])) << i;
                        EXPECT_EQ(bool(flags[i] & two_bone_reachable), s.reachable) << i;
                        ill_differs += bool(flags[i] & two_bone_ill_conditioned) != s.ill_conditioned;
                        // Where the answer is ill-conditioned, a float rounding may turn the plane
                        // a lot; the end still reaches the same point.
                        if (!s.ill_conditioned) {
                            EXPECT_LE(norm(at(mo, i) - s.mid), tol) << i;
                            EXPECT_LE(angular_distance(qr, s.root_rotation), 1e-4f) << i;
                        }
                        EXPECT_LE(norm(at(eo, i) - s.end), tol) << i;
                        EXPECT_LE(angular_distance(qm, s.mid_rotation), 1e-4f) << i;
                        if (std::isinf(s.error)) {
                            EXPECT_EQ(error[i], s.error) << i;
                        } else {
                            EXPECT_NEAR(error[i], s.error, tol) << i;
                        }
                    }
                    // A lane right at the 0.01 rad boundary may be flagged on one side only.
                    EXPECT_LE(ill_differs, int(count / 100) + 1);
                }
            }
        }
    }
    hwy::SetSupportedTargetsForTest(0);
}

// FABRIK over a batch of characters sharing one chain (offsets, limits) against the scalar
// solver on each: one sweep agrees to float rounding; run to the end, both reach the reachable
// targets, and the batch keeps every limit and every bone length.
TEST(FabrikBatch, EveryTargetMatchesTheScalarSolver) {
    test::Random rng(402);
    const std::size_t n = 4, count = 203;
    std::vector<float> offsets;
    std::vector<Vec3<float>> o;
    for (std::size_t j = 0; j <= n; ++j) {
        const Vec3<float> v{float(rng.uniform(-1, 1)), float(rng.uniform(-1, 1)), float(rng.uniform(-1, 1))};
        o.push_back(float(rng.uniform(0.3, 1)) / norm(v) * v);
        offsets.insert(offsets.end(), {o.back().x, o.back().y, o.back().z});
    }
    std::vector<std::optional<SwingTwistLimit<float>>> limits(n);
    for (std::size_t j : {std::size_t(0), std::size_t(2)}) {
        SwingTwistLimit<float> l;
        l.twist_axis = o[j + 1] / norm(o[j + 1]);
        l.swing_1 = 0.9f, l.swing_2 = 0.5f, l.twist_min = -0.3f, l.twist_max = 0.3f;
        limits[j] = l;
    }
    std::array<std::vector<float>, 4> base_q, q0;
    std::array<std::vector<float>, 3> base_t, target;
    for (auto& v : base_q) v.resize(count);
    for (auto& v : q0) v.resize(count * n);
    for (auto& v : base_t) v.resize(count);
    for (auto& v : target) v.resize(count);
    std::vector<IkChain<float>> chains(count);
    for (std::size_t i = 0; i < count; ++i) {
        IkChain<float>& c = chains[i];
        c.base.rotation = rng.unit_quat<float>();
        c.base.translation = {float(rng.uniform(-1, 1)), float(rng.uniform(-1, 1)), float(rng.uniform(-1, 1))};
        c.offsets = o;
        c.limits = limits;
        for (std::size_t j = 0; j < n; ++j) c.rotations.push_back(rng.unit_quat<float>());
        // Reachable (another pose's effector) for two in three, anywhere for the rest.
        IkChain<float> other = c;
        for (auto& q : other.rotations) q = rng.unit_quat<float>();
        std::vector<Vec3<float>> x(n + 1);
        chain_positions(other, std::span<Vec3<float>>(x));
        const Vec3<float> t = i % 3 ? x[n] : c.base.translation + Vec3<float>{float(rng.uniform(-3, 3)), 0.5f, 0.2f};
        const Quat<float> b = c.base.rotation;
        base_q[0][i] = b.x, base_q[1][i] = b.y, base_q[2][i] = b.z, base_q[3][i] = b.w;
        for (int k = 0; k < 3; ++k) base_t[std::size_t(k)][i] = c.base.translation[k], target[std::size_t(k)][i] = t[k];
        for (std::size_t j = 0; j < n; ++j) {
            const Quat<float>& q = c.rotations[j];
            q0[0][j * count + i] = q.x, q0[1][j * count + i] = q.y, q0[2][j * count + i] = q.z,
                              q0[3][j * count + i] = q.w;
        }
    }
    for (const std::size_t iterations : {std::size_t(1), std::size_t(64)}) {
        // The scalar solver, chain by chain.
        std::vector<IkChain<float>> scalar = chains;
        std::vector<ChainSolution<float>> solved;
        ChainOptions<float> options;
        options.max_iterations = iterations;
        options.tolerance = 1e-5f;
        for (auto& c : scalar) solved.push_back(solve_fabrik(c, Vec3<float>{}, options));
        for (std::size_t i = 0; i < count; ++i) {
            scalar[i] = chains[i];
            solved[i] = solve_fabrik(scalar[i], Vec3<float>{target[0][i], target[1][i], target[2][i]}, options);
        }
        for (const std::int64_t simd : hwy::SupportedAndGeneratedTargets()) {
            hwy::SetSupportedTargetsForTest(simd);
            SCOPED_TRACE(std::string(hwy::TargetName(simd)) + " iterations " + std::to_string(iterations));
            std::array<std::vector<float>, 4> q = q0;
            std::vector<float> error(count, -1);
            ChainBatch b;
            b.count = count, b.joints = n, b.offsets = offsets.data(), b.limits = limits.data();
            for (int k = 0; k < 4; ++k)
                b.base_rotation[k] = base_q[std::size_t(k)].data(), b.rotations[k] = q[std::size_t(k)].data();
            for (int k = 0; k < 3; ++k)
                b.base_position[k] = base_t[std::size_t(k)].data(), b.target[k] = target[std::size_t(k)].data();
            b.max_iterations = iterations;
            b.tolerance = 1e-5f;
            b.error = error.data();
            solve_fabrik(b);
            std::size_t both = 0, reachable = 0, scalar_reached = 0, batch_reached = 0;
            for (std::size_t i = 0; i < count; ++i) {
                IkChain<float> mine = chains[i];
                for (std::size_t j = 0; j < n; ++j)
                    mine.rotations[j] = Quat<float>::from_xyzw(q[0][j * count + i], q[1][j * count + i],
                                                               q[2][j * count + i], q[3][j * count + i]);
                std::vector<Vec3<float>> x(n + 1);
                chain_positions(mine, std::span<Vec3<float>>(x));
                const Vec3<float> t{target[0][i], target[1][i], target[2][i]};
                EXPECT_NEAR(error[i], norm(x[n] - t), 1e-5f) << i;
                for (std::size_t j = 0; j < n; ++j) {
                    EXPECT_NEAR(norm(x[j + 1] - x[j]), norm(o[j + 1]), 2e-6f) << i << " joint " << j;
                    if (limits[j]) {
                        EXPECT_LE(violation(*limits[j], mine.rotations[j]), 1e-5f) << i << " joint " << j;
                    }
                }
                if (iterations == 1) {
                    // One sweep: the same steps, to float rounding.
                    for (std::size_t j = 0; j < n; ++j)
                        EXPECT_LE(angular_distance(mine.rotations[j], scalar[i].rotations[j]), 2e-3f)
                            << i << " joint " << j;
                    both += std::abs(error[i] - solved[i].error) < 1e-3f;
                } else if (i % 3) {
                    ++reachable;
                    scalar_reached += solved[i].converged;
                    batch_reached += error[i] <= 1e-5f * (norm(o[1]) + norm(o[2]) + norm(o[3]) + norm(o[4])) * 1.01f;
                }
            }
            if (iterations == 1) {
                EXPECT_GE(both, count * 98 / 100);
            } else {
                if (simd == hwy::SupportedAndGeneratedTargets().front())
                    std::printf(
                        "[orient] FABRIK batch (%s): %zu of %zu reachable targets reached, the scalar solver %zu\n",
                        hwy::TargetName(simd), batch_reached, reachable, scalar_reached);
                // The limits may leave a target out of reach; the two reach as many, within a few.
                EXPECT_GE(batch_reached + 3, scalar_reached)
                    << batch_reached << " and " << scalar_reached << " of " << reachable;
            }
        }
    }
    hwy::SetSupportedTargetsForTest(0);
}
