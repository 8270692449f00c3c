// Inverse kinematics (orient/anim/ik.hpp): two-bone, aim, swing–twist limits, CCD and FABRIK,
// as properties over random chains, targets, poles and limits.
#include <orient/anim/ik.hpp>
#include <orient/axis_angle.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "anim_support.hpp"

namespace {

template <class T>
Vec3<T> random_vec(test::Random& rng, double scale = 1) {
    return Vec3<T>{T(rng.uniform(-scale, scale)), T(rng.uniform(-scale, scale)), T(rng.uniform(-scale, scale))};
}

template <class T>
Vec3<T> random_direction(test::Random& rng) {
    for (;;) {
        const Vec3<T> v = random_vec<T>(rng);
        const T n = norm(v);
        if (n > T(0.1) && n <= T(1)) return v / n;
    }
}

// "Reached" for each precision: 1e-9 of the chain's reach in double, 1e-5 in float.
template <class T>
T reach_tolerance() {
    return std::is_same_v<T, double> ? T(1e-9) : T(1e-5);
}

// Lengths are kept to rounding: 1e-12 relative in double (the figure), 1e-6 in float.
template <class T>
T length_tolerance() {
    return std::is_same_v<T, double> ? T(1e-12) : T(1e-6);
}

template <class T>
struct Chain3 {
    Vec3<T> a, b, c;
    T l1, l2;
};

template <class T>
Chain3<T> random_arm(test::Random& rng) {
    Chain3<T> k;
    k.a = random_vec<T>(rng);
    k.l1 = T(rng.uniform(0.3, 1.5));
    k.l2 = T(rng.uniform(0.3, 1.5));
    k.b = k.a + k.l1 * random_direction<T>(rng);
    k.c = k.b + k.l2 * random_direction<T>(rng);
    return k;
}

}  // namespace

TYPED_TEST_SUITE(AnimTest, AnimTypes);

TYPED_TEST(AnimTest, TwoBoneReachesKeepsLengthsAndBendsTowardThePole) {
    using T = TypeParam;
    test::Random rng(301);
    int reached = 0;
    T worst_reach = 0, worst_length = 0;
    for (int trial = 0; trial < 2000; ++trial) {
        const Chain3<T> k = random_arm<T>(rng);
        const T lo = std::abs(k.l1 - k.l2), hi = k.l1 + k.l2;
        const T dist = T(rng.uniform(double(lo) + 0.02 * double(hi), 0.98 * double(hi)));
        TwoBoneGoal<T> goal;
        goal.target = k.a + dist * random_direction<T>(rng);
        goal.pole = k.a + random_vec<T>(rng, 3);
        const TwoBoneSolution<T> s = solve_two_bone(k.a, k.b, k.c, goal);
        const T reach = hi;
        ASSERT_TRUE(s.reachable);
        EXPECT_LE(s.error, reach_tolerance<T>() * reach) << trial;
        worst_reach = std::max(worst_reach, s.error / reach);
        worst_length = std::max({worst_length, std::abs(norm(s.mid - k.a) - k.l1) / k.l1,
                                 std::abs(norm(s.end - s.mid) - k.l2) / k.l2});
        EXPECT_NEAR(norm(s.mid - k.a), k.l1, length_tolerance<T>() * k.l1);
        EXPECT_NEAR(norm(s.end - s.mid), k.l2, length_tolerance<T>() * k.l2);
        // The rotations say where the joints are.
        EXPECT_LE(norm(k.a + rotate(s.root_rotation, k.b - k.a) - s.mid), length_tolerance<T>() * reach * 4);
        // The pole lies in the bend plane, on the mid joint's side of the root→target line.
        const Vec3<T> u = (goal.target - k.a) / norm(goal.target - k.a);
        const Vec3<T> p = *goal.pole - k.a;
        const Vec3<T> p_across = p - dot(p, u) * u, m_across = (s.mid - k.a) - dot(s.mid - k.a, u) * u;
        if (s.ill_conditioned) continue;
        const Vec3<T> normal = cross(s.mid - k.a, s.end - k.a);
        EXPECT_LE(std::abs(dot(normal / norm(normal), p / norm(p))), T(4) * reach_tolerance<T>()) << trial;
        EXPECT_GT(dot(p_across, m_across), T(0)) << trial;
        // The hinge adds no twist: its axis is perpendicular to both bones.
        const Vec3<T> h{s.mid_rotation.x, s.mid_rotation.y, s.mid_rotation.z};
        if (norm(h) > T(1e-3)) {
            EXPECT_LE(std::abs(dot(h / norm(h), (k.b - k.a) / k.l1)), T(1e-4));
            EXPECT_LE(std::abs(dot(h / norm(h), (k.c - k.b) / k.l2)), T(1e-4));
        }
        ++reached;
    }
    EXPECT_GT(reached, 1900);
    std::printf("[orient] two-bone (%s, 2000 reachable targets): largest error %.2e of the reach, bone lengths within %.2e\n",
                sizeof(T) == 4 ? "float" : "double", double(worst_reach), double(worst_length));
}

TYPED_TEST(AnimTest, TwoBoneWithoutAPoleKeepsTheBendPlaneAsFarAsItCan) {
    using T = TypeParam;
    test::Random rng(302);
    for (int trial = 0; trial < 500; ++trial) {
        const Chain3<T> k = random_arm<T>(rng);
        const T hi = k.l1 + k.l2, lo = std::abs(k.l1 - k.l2);
        TwoBoneGoal<T> goal;
        goal.target =
            k.a + T(rng.uniform(double(lo) + 0.05 * double(hi), 0.95 * double(hi))) * random_direction<T>(rng);
        const TwoBoneSolution<T> s = solve_two_bone(k.a, k.b, k.c, goal);
        EXPECT_LE(s.error, reach_tolerance<T>() * hi);
        if (s.ill_conditioned) continue;
        // The new bend axis is the old one with its component along the line removed.
        const Vec3<T> u = (goal.target - k.a) / norm(goal.target - k.a);
        Vec3<T> n0 = cross(k.b - k.a, k.c - k.b);
        n0 = n0 / norm(n0);
        const Vec3<T> wanted = (n0 - dot(n0, u) * u) / norm(n0 - dot(n0, u) * u);
        Vec3<T> n1 = cross(s.mid - k.a, s.end - s.mid);
        n1 = n1 / norm(n1);
        EXPECT_GT(dot(n1, wanted), T(1) - T(1e-4)) << trial;
    }
}

TYPED_TEST(AnimTest, TwoBoneOutOfReachStretchesTowardTheTargetNeverNaN) {
    using T = TypeParam;
    test::Random rng(303);
    for (int trial = 0; trial < 500; ++trial) {
        const Chain3<T> k = random_arm<T>(rng);
        const T hi = k.l1 + k.l2;
        TwoBoneGoal<T> goal;
        const Vec3<T> dir = random_direction<T>(rng);
        goal.target = k.a + T(rng.uniform(1.01, 10)) * hi * dir;
        if (trial % 2) goal.pole = k.a + random_vec<T>(rng, 2);
        const TwoBoneSolution<T> s = solve_two_bone(k.a, k.b, k.c, goal);
        EXPECT_FALSE(s.reachable);
        // Fully extended along the line to the target.
        EXPECT_LE(norm(s.end - (k.a + hi * dir)), T(8) * reach_tolerance<T>() * hi) << trial;
        EXPECT_NEAR(s.error, norm(goal.target - k.a) - hi, T(8) * reach_tolerance<T>() * norm(goal.target - k.a));
    }
    // Too close (inside |l1 − l2|), on the root, and degenerate or non-finite input: finite.
    const Vec3<T> a{0, 0, 0}, b{1, 0, 0}, c{1, T(0.5), 0};
    for (const Vec3<T> t : {Vec3<T>{T(0.1), 0, 0}, Vec3<T>{0, 0, 0}, Vec3<T>{T(0.5), T(0.5), 0}}) {
        TwoBoneGoal<T> goal;
        goal.target = t;
        const TwoBoneSolution<T> s = solve_two_bone(a, b, c, goal);
        EXPECT_TRUE(std::isfinite(s.error) && std::isfinite(s.end.x) && std::isfinite(s.mid.y));
        EXPECT_NEAR(norm(s.end - s.mid), T(0.5), T(1e-6));
    }
    TwoBoneGoal<T> bad;
    bad.target = {std::numeric_limits<T>::quiet_NaN(), 0, 0};
    const TwoBoneSolution<T> s = solve_two_bone(a, b, c, bad);
    EXPECT_FALSE(s.reachable);
    EXPECT_TRUE(s.ill_conditioned);
    EXPECT_EQ(s.root_rotation, Quat<T>::identity());
    EXPECT_TRUE(std::isfinite(s.end.x));
    const TwoBoneSolution<T> z = solve_two_bone(a, a, c, TwoBoneGoal<T>{});
    EXPECT_FALSE(z.reachable);
    EXPECT_EQ(z.mid_rotation, Quat<T>::identity());
}

// Moving the target along a line through the pole's direction: the joints move continuously
// (halving the step halves the largest jump), and the solver says when it is near that line.
TYPED_TEST(AnimTest, TwoBoneMovesContinuouslyAcrossThePoleLine) {
    using T = TypeParam;
    const Vec3<T> a{0, 0, 0}, b{0, -1, T(0.2)}, c{0, -2, 0};
    TwoBoneGoal<T> goal;
    goal.pole = Vec3<T>{0, 0, 5};
    const auto largest_jump = [&](int steps, bool& flagged) {
        T largest = 0;
        Vec3<T> last{};
        for (int i = 0; i <= steps; ++i) {
            // From below-behind to below-in-front, through the pole line (the z axis) at i = steps/2.
            const T s = T(-1) + T(2) * T(i) / T(steps);
            goal.target = Vec3<T>{T(0.3) * s, T(0.05) * s, T(1.5)};
            const TwoBoneSolution<T> sol = solve_two_bone(a, b, c, goal);
            flagged = flagged || sol.ill_conditioned;
            if (i > 0) largest = std::max(largest, norm(sol.mid - last));
            last = sol.mid;
        }
        return largest;
    };
    bool flagged = false;
    const T coarse = largest_jump(2000, flagged), fine = largest_jump(4000, flagged);
    EXPECT_TRUE(flagged);
    EXPECT_LT(fine, T(0.6) * coarse);
    EXPECT_LT(coarse, T(0.05));
}

TYPED_TEST(AnimTest, TwoBoneWeightAndSoften) {
    using T = TypeParam;
    const Vec3<T> a{0, 0, 0}, b{1, 0, 0}, c{1, 1, 0};
    TwoBoneGoal<T> goal;
    goal.target = {0, 0, T(1.2)};
    goal.weight = 0;
    const TwoBoneSolution<T> none = solve_two_bone(a, b, c, goal);
    EXPECT_EQ(none.root_rotation, Quat<T>::identity());
    EXPECT_LE(norm(none.end - c), T(1e-6));
    goal.weight = T(0.5);
    const TwoBoneSolution<T> half = solve_two_bone(a, b, c, goal);
    goal.weight = 1;
    const TwoBoneSolution<T> full = solve_two_bone(a, b, c, goal);
    EXPECT_LE(full.error, reach_tolerance<T>());
    EXPECT_GT(half.error, T(0.1));
    EXPECT_NEAR(angular_distance(Quat<T>::identity(), half.root_rotation),
                angular_distance(Quat<T>::identity(), full.root_rotation) / 2, T(1e-5));
    // Soft IK: the reach approaches full extension smoothly; below the soft zone, exact.
    goal.soften = T(0.8);
    T last = 0;
    for (int i = 0; i <= 400; ++i) {
        goal.target = {0, T(0.5) + T(i) * T(0.01), 0};
        const TwoBoneSolution<T> s = solve_two_bone(a, b, c, goal);
        const T d = norm(s.end - a);
        if (goal.target.y <= T(1.6)) {
            EXPECT_LE(s.error, T(1e-5));
        }
        if (goal.target.y > T(1.61)) {
            EXPECT_LT(d, goal.target.y);
        }
        EXPECT_LE(d, T(2) + T(1e-6));
        if (i > 0) {
            EXPECT_GE(d, last - T(1e-6));
            EXPECT_LE(d - last, T(0.0101));
        }
        last = d;
    }
}

TYPED_TEST(AnimTest, TwoBoneOnAPoseWritesLocalRotations) {
    using T = TypeParam;
    std::vector<RawJoint<T>> raw{{"hips", -1, {0, 1, 0}},
                                 {"thigh", 0, {T(0.2), 0, 0}, to_quat(AxisAngle<T>{{0, 0, 1}, T(0.3)})},
                                 {"knee", 1, {0, T(-0.45), 0}},
                                 {"ankle", 2, {0, T(-0.42), T(0.02)}},
                                 {"toe", 3, {0, T(-0.05), T(0.15)}}};
    const Skeleton<T> skeleton = *Skeleton<T>::create(raw);
    test::Random rng(304);
    for (int trial = 0; trial < 200; ++trial) {
        Pose<T> pose = random_pose(rng, skeleton);
        for (std::size_t j = 0; j < skeleton.size(); ++j) pose.translations[j] = skeleton.rest(j).translation;
        std::vector<Transform<T>> before(skeleton.size()), after(skeleton.size());
        local_to_model(skeleton, pose, before);
        TwoBoneGoal<T> goal;
        goal.target = before[1].translation + T(rng.uniform(0.2, 0.8)) * random_direction<T>(rng);
        goal.pole = before[2].translation + random_vec<T>(rng);
        const auto s = two_bone_ik(skeleton, pose, TwoBoneJoints{1, 2, 3}, goal, trial % 2 == 0);
        ASSERT_TRUE(s) << s.error().message;
        local_to_model(skeleton, pose, after);
        EXPECT_LE(norm(after[3].translation - goal.target), T(4) * reach_tolerance<T>()) << trial;
        EXPECT_LE(norm(after[2].translation - s->mid), T(4) * reach_tolerance<T>());
        EXPECT_LE(norm(after[1].translation - before[1].translation), T(1e-6));
        if (trial % 2 == 0) {
            EXPECT_LE(angular_distance(after[3].rotation, before[3].rotation), T(1e-5));
        }
    }
    Pose<T> pose = Pose<T>::rest(skeleton);
    EXPECT_FALSE(two_bone_ik(skeleton, pose, TwoBoneJoints{2, 1, 3}, TwoBoneGoal<T>{}));
    EXPECT_FALSE(two_bone_ik(skeleton, pose, TwoBoneJoints{1, 2, 9}, TwoBoneGoal<T>{}));
    const auto e = two_bone_ik(skeleton, pose, TwoBoneJoints{1, 3, 2}, TwoBoneGoal<T>{});
    ASSERT_FALSE(e);
    EXPECT_NE(e.error().message.find("'knee' is not below 'ankle'"), std::string::npos) << e.error().message;
}

TYPED_TEST(AnimTest, AimPointsTheOffsetRayAtTheTargetAndKeepsUpTowardThePole) {
    using T = TypeParam;
    test::Random rng(305);
    int reached = 0;
    for (int trial = 0; trial < 2000; ++trial) {
        Transform<T> joint;
        joint.rotation = rng.unit_quat<T>();
        joint.translation = random_vec<T>(rng);
        AimGoal<T> goal;
        goal.forward = random_direction<T>(rng);
        goal.up = random_direction<T>(rng);
        goal.pole = random_direction<T>(rng);
        goal.offset = trial % 3 == 0 ? Vec3<T>{} : random_vec<T>(rng, 0.2);
        goal.target = joint.translation + T(rng.uniform(0.5, 3)) * random_direction<T>(rng);
        const AimSolution<T> s = solve_aim(joint, goal);
        ASSERT_TRUE(s.reached);
        const Quat<T> r = joint.rotation * s.correction;
        const Vec3<T> origin = joint.translation + rotate(r, goal.offset);
        const Vec3<T> f = rotate(r, goal.forward);
        const Vec3<T> to = goal.target - origin;
        // The target is on the ray (ahead of its origin).
        EXPECT_LE(norm(to - dot(to, f) * f), T(4) * reach_tolerance<T>()) << trial;
        EXPECT_GT(dot(to, f), T(0));
        if (s.ill_conditioned) continue;
        // Up lies in the plane of the joint→target line and the pole, on the pole's side.
        const Vec3<T> line = (goal.target - joint.translation) / norm(goal.target - joint.translation);
        const Vec3<T> up = rotate(r, goal.up);
        const Vec3<T> up_across = up - dot(up, line) * line, pole_across = goal.pole - dot(goal.pole, line) * line;
        EXPECT_GT(dot(up_across / norm(up_across), pole_across / norm(pole_across)), T(1) - T(1e-4)) << trial;
        ++reached;
    }
    EXPECT_GT(reached, 1800);
    // Inside the offset's sphere: the axis itself is aimed, and it says so.
    AimGoal<T> inside;
    inside.offset = {0, 0, 1};
    inside.target = {T(0.2), 0, 0};
    const AimSolution<T> s = solve_aim(Transform<T>{}, inside);
    EXPECT_FALSE(s.reached);
    EXPECT_GT(dot(rotate(s.correction, inside.forward), Vec3<T>{1, 0, 0}), T(1) - T(1e-5));
    inside.weight = 0;
    EXPECT_EQ(solve_aim(Transform<T>{}, inside).correction, Quat<T>::identity());
}

namespace {
template <class T>
SwingTwistLimit<T> random_limit(test::Random& rng) {
    SwingTwistLimit<T> l;
    l.reference = rng.unit_quat<T>();
    l.twist_axis = random_direction<T>(rng);
    l.swing_axis = random_direction<T>(rng);
    l.swing_1 = T(rng.uniform(0, 2));
    l.swing_2 = rng.uniform(0, 1) < 0.3 ? l.swing_1 : T(rng.uniform(0, 2));
    l.twist_min = T(rng.uniform(-2, 0));
    l.twist_max = T(rng.uniform(0, 2));
    return l;
}
}  // namespace

TYPED_TEST(AnimTest, SwingTwistLimitsHoldAndLeaveTheInsideAlone) {
    using T = TypeParam;
    test::Random rng(306);
    int outside = 0;
    for (int trial = 0; trial < 5000; ++trial) {
        const SwingTwistLimit<T> l = random_limit<T>(rng);
        const Quat<T> q = rng.unit_quat<T>();
        const Quat<T> c = clamp(l, q);
        EXPECT_EQ(violation(l, c), T(0)) << trial;
        EXPECT_NEAR(norm(Vec3<T>{c.x, c.y, c.z}) * norm(Vec3<T>{c.x, c.y, c.z}) + c.w * c.w, T(1), T(1e-5));
        if (violation(l, q) == T(0)) {
            EXPECT_EQ(c, q);
        } else {
            ++outside;
            // Clamping twice changes nothing more.
            EXPECT_LE(angular_distance(clamp(l, c), c), T(1e-5));
        }
    }
    EXPECT_GT(outside, 1000);
    // A rotation inside a circular cone by construction stays; the same beyond the edge is
    // brought to it.
    SwingTwistLimit<T> cone;
    cone.swing_1 = cone.swing_2 = T(0.5);
    cone.twist_min = T(-0.1);
    cone.twist_max = T(0.1);
    const Quat<T> in = to_quat(AxisAngle<T>{{1, 0, 0}, T(0.4)});
    EXPECT_EQ(clamp(cone, in), in);
    const Quat<T> out = to_quat(AxisAngle<T>{{0, 0, 1}, T(0.9)});
    EXPECT_NEAR(angular_distance(clamp(cone, out), to_quat(AxisAngle<T>{{0, 0, 1}, T(0.5)})), T(0), T(1e-5));
    const Quat<T> twisted = to_quat(AxisAngle<T>{{0, 1, 0}, T(0.3)});
    EXPECT_NEAR(violation(cone, twisted), T(0.2), T(1e-5));
    EXPECT_NEAR(angular_distance(clamp(cone, twisted), to_quat(AxisAngle<T>{{0, 1, 0}, T(0.1)})), T(0), T(1e-5));
}

namespace {
template <class T>
IkChain<T> random_chain(test::Random& rng, std::size_t n) {
    IkChain<T> chain;
    chain.base.rotation = rng.unit_quat<T>();
    chain.base.translation = random_vec<T>(rng);
    for (std::size_t i = 0; i <= n; ++i) chain.offsets.push_back(T(rng.uniform(0.2, 1)) * random_direction<T>(rng));
    for (std::size_t i = 0; i < n; ++i) chain.rotations.push_back(rng.unit_quat<T>());
    return chain;
}

template <class T>
void expect_lengths_kept(const IkChain<T>& chain) {
    std::vector<Vec3<T>> x(chain.offsets.size());
    chain_positions(chain, std::span<Vec3<T>>(x));
    for (std::size_t i = 0; i + 1 < x.size(); ++i) {
        const T l = norm(chain.offsets[i + 1]);
        EXPECT_NEAR(norm(x[i + 1] - x[i]), l, T(4) * length_tolerance<T>() * l);
    }
}

template <class T, class Solve>
void check_chain_solver(Solve solve, unsigned seed) {
    test::Random rng(seed);
    ChainOptions<T> options;
    options.max_iterations = 2000;
    options.tolerance = std::is_same_v<T, double> ? T(1e-10) : T(2e-6);
    int converged = 0, trials = 0;
    for (std::size_t n = 2; n <= 8; ++n) {
        for (int trial = 0; trial < 40; ++trial, ++trials) {
            IkChain<T> chain = random_chain<T>(rng, n);
            // A reachable target: where the effector is in another random pose.
            IkChain<T> other = chain;
            for (auto& q : other.rotations) q = rng.unit_quat<T>();
            std::vector<Vec3<T>> x(n + 1);
            chain_positions(other, std::span<Vec3<T>>(x));
            const ChainSolution<T> s = solve(chain, x[n], options);
            std::vector<Vec3<T>> y(n + 1);
            chain_positions(chain, std::span<Vec3<T>>(y));
            EXPECT_NEAR(s.error, norm(y[n] - x[n]), T(1e-6));
            expect_lengths_kept(chain);
            T reach = 0;
            for (std::size_t i = 1; i <= n; ++i) reach += norm(chain.offsets[i]);
            if (s.error <= reach_tolerance<T>() * reach) ++converged;
            EXPECT_EQ(s.converged, s.error <= options.tolerance * reach);
        }
    }
    // Reachable targets are reached; the rare miss is a local minimum of the method, reported.
    EXPECT_GE(converged, trials * 95 / 100) << converged << " of " << trials;
    std::printf("[orient] chain solver %u (%s): %d of %d random reachable targets reached within %.0e of the reach\n",
                seed, sizeof(T) == 4 ? "float" : "double", converged, trials, double(reach_tolerance<T>()));
    // With limits: every limit holds afterwards, whatever the target.
    for (int trial = 0; trial < 200; ++trial) {
        IkChain<T> chain = random_chain<T>(rng, 2 + std::size_t(trial % 6));
        for (std::size_t i = 0; i < chain.rotations.size(); ++i) chain.limits.push_back(random_limit<T>(rng));
        const Vec3<T> target = chain.base.translation + random_vec<T>(rng, 4);
        options.max_iterations = 50;
        const ChainSolution<T> s = solve(chain, target, options);
        EXPECT_TRUE(std::isfinite(s.error));
        for (std::size_t i = 0; i < chain.rotations.size(); ++i)
            EXPECT_EQ(violation(*chain.limits[i], chain.rotations[i]), T(0)) << trial << " joint " << i;
        expect_lengths_kept(chain);
    }
    // Out of reach: stretched towards the target.
    IkChain<T> chain = random_chain<T>(rng, 4);
    T reach = 0;
    for (std::size_t i = 1; i < chain.offsets.size(); ++i) reach += norm(chain.offsets[i]);
    const Vec3<T> far =
        chain.base.translation + rotate(chain.base.rotation, chain.offsets[0]) + Vec3<T>{3 * reach, 0, 0};
    options.max_iterations = 500;
    const ChainSolution<T> s = solve(chain, far, options);
    EXPECT_FALSE(s.converged);
    EXPECT_NEAR(s.error, 2 * reach, T(1e-3) * reach);
    // Invalid chains give an infinite error, not NaN.
    IkChain<T> broken = chain;
    broken.offsets.pop_back();
    EXPECT_EQ(solve(broken, far, options).error, std::numeric_limits<T>::infinity());
}
}  // namespace

TYPED_TEST(AnimTest, CcdReachesKeepsLengthsAndHoldsLimits) {
    check_chain_solver<TypeParam>([](IkChain<TypeParam>& c, const Vec3<TypeParam>& t,
                                     const ChainOptions<TypeParam>& o) { return solve_ccd(c, t, o); },
                                  307);
}

TYPED_TEST(AnimTest, FabrikReachesKeepsLengthsAndHoldsLimits) {
    check_chain_solver<TypeParam>([](IkChain<TypeParam>& c, const Vec3<TypeParam>& t,
                                     const ChainOptions<TypeParam>& o) { return solve_fabrik(c, t, o); },
                                  308);
}

TYPED_TEST(AnimTest, ChainsFromPosesFollowTheSkeleton) {
    using T = TypeParam;
    test::Random rng(309);
    const Skeleton<T> skeleton = random_skeleton<T>(rng, 12);
    const Pose<T> pose = random_pose(rng, skeleton);
    const auto path = joint_path(skeleton, 0, 11);
    ASSERT_TRUE(path);
    EXPECT_EQ(path->front(), 0u);
    EXPECT_EQ(path->back(), 11u);
    const auto chain = chain_from_pose(skeleton, pose, *path);
    ASSERT_TRUE(chain) << chain.error().message;
    std::vector<Transform<T>> model(skeleton.size());
    local_to_model(skeleton, pose, model);
    std::vector<Vec3<T>> x(path->size());
    chain_positions(*chain, std::span<Vec3<T>>(x));
    for (std::size_t i = 0; i < path->size(); ++i) EXPECT_LE(norm(x[i] - model[(*path)[i]].translation), T(1e-5)) << i;
    const std::size_t bad[] = {0, 5};
    if (skeleton.parent(5) != 0) {
        EXPECT_FALSE(chain_from_pose(skeleton, pose, std::span<const std::size_t>(bad)));
    }
    EXPECT_FALSE(chain_from_pose(skeleton, pose, std::span<const std::size_t>(bad, 1)));
}
