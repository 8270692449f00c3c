// Batched two-bone IK (orient/batch/ik.hpp) against the scalar solver, on every SIMD target
// this machine runs, for random chains: reachable, out of reach, with and without poles,
// softened and weighted, with degenerate and non-finite lanes, and counts that leave a short
// last vector.
#include <orient/anim/ik.hpp>
#include <orient/batch/ik.hpp>

#include <gtest/gtest.h>
#include <hwy/targets.h>

#include <array>
#include <cmath>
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
