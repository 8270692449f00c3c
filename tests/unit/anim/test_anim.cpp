// Skeletons, forward kinematics (quaternions and matrices agree), value tracks, clips and
// their sampling (without allocation), resampling, and blending.
#include <orient/anim/blend.hpp>
#include <orient/anim/clip.hpp>
#include <orient/anim/skeleton.hpp>
#include <orient/rotation_matrix.hpp>

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "support/support.hpp"

// Counting allocations while a flag is set, to check that sampling and blending allocate nothing.
namespace {
std::atomic<bool> counting{false};
std::atomic<long> allocations{0};
}  // namespace
// The replacements pair malloc with free, which GCC cannot see through the inlining.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpragmas"
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t n) {
    if (counting) ++allocations;
    if (void* p = std::malloc(n ? n : 1)) return p;
    throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop

using namespace orient;
using namespace orient::anim;
using orient::test::eps;

template <class T>
class AnimTest : public ::testing::Test {};
using Types = ::testing::Types<float, double>;
TYPED_TEST_SUITE(AnimTest, Types);

namespace {
template <class T>
Skeleton<T> random_skeleton(test::Random& rng, std::size_t n) {
    std::vector<RawJoint<T>> raw;
    for (std::size_t i = 0; i < n; ++i) {
        const int parent = i == 0 ? -1 : int(rng.uniform(0, double(i) - 1e-9));
        std::string name = "j";  // appended, not "j" + …: GCC 12's -Wrestrict false positive
        name += std::to_string(i);
        raw.push_back({name, parent,
                       Vec3<T>{T(rng.uniform(-1, 1)), T(rng.uniform(-1, 1)), T(rng.uniform(-1, 1))},
                       rng.unit_quat<T>()});
    }
    return *Skeleton<T>::create(raw);
}
template <class T>
Pose<T> random_pose(test::Random& rng, const Skeleton<T>& s, std::size_t scalars = 0) {
    Pose<T> p = Pose<T>::rest(s, scalars);
    for (std::size_t j = 0; j < s.size(); ++j) {
        p.rotations[j] = rng.unit_quat<T>();
        p.translations[j] = Vec3<T>{T(rng.uniform(-1, 1)), T(rng.uniform(-1, 1)), T(rng.uniform(-1, 1))};
    }
    for (auto& v : p.scalars) v = T(rng.uniform(-1, 1));
    return p;
}
}  // namespace

TYPED_TEST(AnimTest, SkeletonValidationNamesTheJoint) {
    using T = TypeParam;
    using J = RawJoint<T>;
    const auto message = [](std::vector<J> joints) {
        auto s = Skeleton<T>::create(joints);
        return s.ok() ? std::string("ok") : s.error().message;
    };
    EXPECT_EQ(message({{"hips", -1, {}, Quat<T>::identity()}, {"spine", 0, {}, Quat<T>::identity()}}), "ok");
    EXPECT_EQ(message({{"hips", -1, {}, Quat<T>::identity()}, {"", 0, {}, Quat<T>::identity()}}),
              "joint 1: the name is empty");
    EXPECT_EQ(message({{"hips", -1, {}, Quat<T>::identity()}, {"hips", 0, {}, Quat<T>::identity()}}),
              "joint 1 'hips': the name is already used by joint 0");
    EXPECT_EQ(message({{"hips", -1, {}, Quat<T>::identity()}, {"leg", 5, {}, Quat<T>::identity()}}),
              "joint 1 'leg': parent index 5 is not a joint (there are 2)");
    EXPECT_EQ(message({{"a", 1, {}, Quat<T>::identity()}, {"b", 0, {}, Quat<T>::identity()}}),
              "joint 0 'a': its parents form a cycle");
    EXPECT_EQ(message({{"a", 1, {}, Quat<T>::identity()}, {"b", -1, {}, Quat<T>::identity()}}),
              "joint 0 'a': its parent (joint 1) comes after it; list parents before children");
    EXPECT_EQ(message({{"a", -1, {T(0), T(NAN), T(0)}, Quat<T>::identity()}}), "joint 0 'a': the offset is not finite");
    EXPECT_EQ(message({{"a", -1, {}, Quat<T>::from_xyzw(0, 0, 0, 0)}}), "joint 0 'a': the rest rotation is zero or not finite");

    const std::vector<J> named{{"hips", -1, {}, Quat<T>::identity()}, {"spine", 0, {}, Quat<T>::identity()},
                               {"head", 1, {}, Quat<T>::identity()}, {"left leg", 0, {}, Quat<T>::identity()}};
    const auto s = *Skeleton<T>::create(named);
    EXPECT_EQ(s.find("head"), std::optional<std::size_t>(2));
    EXPECT_EQ(s.find("left leg"), std::optional<std::size_t>(3));
    EXPECT_FALSE(s.find("tail").has_value());
    EXPECT_EQ(s.depth(2), 2u);
    EXPECT_EQ(s.depth(0), 0u);
}

TYPED_TEST(AnimTest, ForwardKinematicsByQuaternionsEqualsByMatrices) {
    using T = TypeParam;
    test::Random rng(201);
    const T tol = sizeof(T) == 4 ? T(2e-5) : T(1e-13);
    for (int n = 0; n < 20; ++n) {
        const auto s = random_skeleton<T>(rng, 31);
        const auto pose = random_pose(rng, s);
        std::vector<Transform<T>> q(s.size());
        std::vector<Affine<T>> m(s.size());
        local_to_model(s, pose, std::span<Transform<T>>(q));
        local_to_model(s, pose, std::span<Affine<T>>(m));
        for (std::size_t j = 0; j < s.size(); ++j) {
            EXPECT_LT(test::mat_diff(to_matrix(q[j].rotation), m[j].linear), tol * T(1 + s.depth(j))) << j;
            EXPECT_LT(norm(q[j].translation - m[j].translation), tol * T(1 + s.depth(j)) * 4) << j;
            // And by the definition: a joint's model transform maps its local frame through
            // every ancestor in turn.
            Vec3<T> p{};
            for (int k = int(j); k >= 0; k = s.parent(std::size_t(k))) p = apply(pose.local(std::size_t(k)), p);
            EXPECT_LT(norm(p - q[j].translation), tol * T(1 + s.depth(j)) * 4) << j;
        }
    }
}

TYPED_TEST(AnimTest, ValueTracksStepLinearCubic) {
    using T = TypeParam;
    const std::vector<T> times{T(0), T(0.5), T(2), T(2.25), T(3)};
    std::vector<T> quad;
    for (T t : times) quad.push_back(T(1) + T(2) * t - T(0.75) * t * t);
    const auto step = *ScalarTrack<T>::create(times, quad, ValueInterpolation::step);
    const auto lin = *ScalarTrack<T>::create(times, quad, ValueInterpolation::linear);
    const auto cub = *ScalarTrack<T>::create(times, quad, ValueInterpolation::cubic);
    const T tol = sizeof(T) == 4 ? T(1e-5) : T(1e-13);
    for (std::size_t i = 0; i < times.size(); ++i)
        for (const auto* tr : {&step, &lin, &cub}) EXPECT_NEAR(tr->evaluate(times[i]), quad[i], tol);
    EXPECT_EQ(step.evaluate(T(1.9)), quad[1]);
    EXPECT_NEAR(lin.evaluate(T(1.25)), (quad[1] + quad[2]) / 2, tol);
    // Inner segments of the cubic reproduce a quadratic exactly (the tangents are exact there).
    for (T t = T(0.5); t <= T(2.25); t += T(0.0625))
        EXPECT_NEAR(cub.evaluate(t), T(1) + T(2) * t - T(0.75) * t * t, tol * 4) << t;
    EXPECT_EQ(lin.evaluate(T(-1)), quad.front());
    EXPECT_EQ(lin.evaluate(T(9)), quad.back());
    const std::vector<T> bad{T(0), T(0)};
    EXPECT_EQ(ScalarTrack<T>::create(bad, std::vector<T>{T(1), T(2)}).error().message,
              "key 1: time 0 is not after key 0's 0");
    EXPECT_FALSE(ScalarTrack<T>::create(std::vector<T>{T(0)}, std::vector<T>{T(NAN)}).ok());
}

TYPED_TEST(AnimTest, ClipSamplingLoopingAndResampling) {
    using T = TypeParam;
    test::Random rng(202);
    const auto s = random_skeleton<T>(rng, 6);
    std::vector<T> times;
    for (int k = 0; k <= 10; ++k) times.push_back(T(k) * T(0.1));
    std::vector<JointTracks<T>> tracks(s.size());
    std::vector<Quat<T>> q{rng.unit_quat<T>()};
    std::vector<Vec3<T>> v;
    for (std::size_t k = 1; k < times.size(); ++k)
        q.push_back(q.back() * to_quat(AxisAngle<T>{rng.unit_vec<T>(), T(0.3)}));
    for (T t : times) v.push_back(Vec3<T>{t, T(2) * t, T(-1)});
    tracks[1].rotation = *RotationTrack<T>::create(times, q, Interpolation::spline);
    tracks[2].translation = *TranslationTrack<T>::create(times, v, ValueInterpolation::linear);
    std::vector<T> sv{T(1), T(3)};
    std::vector<NamedScalarTrack<T>> scalars;
    scalars.push_back({"blink", *ScalarTrack<T>::create(std::vector<T>{T(0), T(1)}, sv)});
    const auto clip = *Clip<T>::create(s, T(1), tracks, scalars, true);
    ClipSampler<T> sampler(clip);
    Pose<T> pose = Pose<T>::rest(s, 1);
    const T tol = sizeof(T) == 4 ? T(2e-6) : T(1e-14);
    std::vector<Transform<T>> model(s.size());
    allocations = 0;
    counting = true;
    for (T t = T(0); t < T(3); t += T(0.05)) {
        sampler.sample(t, pose);
        local_to_model(s, pose, std::span<Transform<T>>(model));
    }
    sampler.sample(T(0.25), pose);
    counting = false;
    EXPECT_EQ(allocations.load(), 0) << "sampling or forward kinematics allocated";
    EXPECT_LT(angular_distance(pose.rotations[1], tracks[1].rotation->sample(T(0.25))), tol);
    EXPECT_LT(norm(pose.translations[2] - Vec3<T>{T(0.25), T(0.5), T(-1)}), tol);
    EXPECT_NEAR(pose.scalars[0], T(1.5), tol);
    EXPECT_EQ(pose.rotations[0], s.rest(0).rotation);  // un-animated joints at rest
    EXPECT_EQ(pose.translations[3], s.rest(3).translation);
    // Looping: t and t + duration give the same pose.
    sampler.sample(T(1.25), pose);
    EXPECT_LT(angular_distance(pose.rotations[1], tracks[1].rotation->sample(T(0.25))), tol * 4);
    EXPECT_EQ(clip.clip_time(T(-0.25)), T(0.75));

    // Resampling at 40 fps: the values at the new frames are the clip's.
    const auto r = *resample(s, clip, T(40));
    EXPECT_NEAR(r.duration(), T(1), tol);
    ClipSampler<T> rs(r);
    Pose<T> rp = Pose<T>::rest(s, 1);
    for (int k = 0; k <= 40; ++k) {
        const T t = T(k) / T(40);
        rs.sample(t, rp);
        sampler.sample(t, pose);
        EXPECT_LT(angular_distance(rp.rotations[1], pose.rotations[1]), tol * 8) << k;
        EXPECT_LT(norm(rp.translations[2] - pose.translations[2]), tol * 4) << k;
    }
    EXPECT_FALSE(resample(s, clip, T(0)).ok());
    EXPECT_FALSE(Clip<T>::create(s, T(1), std::vector<JointTracks<T>>(2)).ok());
}

TYPED_TEST(AnimTest, BlendWeightsMasksAndAdditive) {
    using T = TypeParam;
    test::Random rng(203);
    const auto s = random_skeleton<T>(rng, 8);
    const auto a = random_pose(rng, s, 2), b = random_pose(rng, s, 2);
    Pose<T> out = Pose<T>::rest(s, 2);
    const T tol = sizeof(T) == 4 ? T(4e-7) : T(1e-15);
    const auto same = [&](const Pose<T>& x, const Pose<T>& y, T t) {
        for (std::size_t j = 0; j < s.size(); ++j) {
            EXPECT_LE(test::quat_diff(canonical(x.rotations[j]), canonical(y.rotations[j])), t) << j;
            EXPECT_LE(norm(x.translations[j] - y.translations[j]), t * 4) << j;
        }
    };
    allocations = 0;
    counting = true;
    {
        const BlendLayer<T> l[2] = {{&a, T(1), {}}, {&b, T(0), {}}};
        blend<T>(l, out);
    }
    counting = false;
    EXPECT_EQ(allocations.load(), 0);
    same(out, a, tol);
    {
        const BlendLayer<T> l[2] = {{&a, T(0), {}}, {&b, T(2), {}}};
        blend<T>(l, out);
        same(out, b, tol);
        EXPECT_NEAR(out.scalars[1], b.scalars[1], tol);
    }
    // A mask that keeps b off joints 0–3: those stay a, the rest is the half blend.
    std::vector<T> mask(s.size(), T(1));
    for (std::size_t j = 0; j < 4; ++j) mask[j] = T(0);
    {
        const BlendLayer<T> l[2] = {{&a, T(0.5), {}}, {&b, T(0.5), mask}};
        blend<T>(l, out);
        for (std::size_t j = 0; j < s.size(); ++j) {
            const Quat<T> bj = dot(a.rotations[j], b.rotations[j]) < 0 ? -b.rotations[j] : b.rotations[j];
            const Quat<T> expect = j < 4 ? a.rotations[j] : normalize(a.rotations[j] + bj);
            EXPECT_LE(test::quat_diff(canonical(out.rotations[j]), canonical(expect)), 4 * eps<T>) << j;
        }
    }
    // Signs do not matter: −q is the same rotation.
    Pose<T> neg = b;
    for (auto& r : neg.rotations) r = -r;
    Pose<T> out2 = out;
    {
        const BlendLayer<T> l1[2] = {{&a, T(0.3), {}}, {&b, T(0.7), {}}};
        const BlendLayer<T> l2[2] = {{&a, T(0.3), {}}, {&neg, T(0.7), {}}};
        blend<T>(l1, out);
        blend<T>(l2, out2);
        same(out, out2, 4 * eps<T>);
    }
    // Additive: weight 0 is the base, weight 1 of (b − a) on a is b.
    Pose<T> delta = Pose<T>::rest(s, 2), add = Pose<T>::rest(s, 2);
    difference(b, a, delta);
    apply_additive(a, delta, T(0), add);
    same(add, a, 0);
    apply_additive(a, delta, T(1), add);
    same(add, b, tol * 8);
    apply_additive(b, delta, T(0.5), add);  // half of the difference: the halfway rotation from b
    for (std::size_t j = 0; j < s.size(); ++j)
        EXPECT_NEAR(angular_distance(add.rotations[j], b.rotations[j]), angular_distance(a.rotations[j], b.rotations[j]) / 2,
                    tol * 100);
}

TYPED_TEST(AnimTest, CrossfadeGoesFromOneClipToTheOther) {
    using T = TypeParam;
    test::Random rng(204);
    const auto s = random_skeleton<T>(rng, 4);
    const auto make = [&](Quat<T> q0) {
        std::vector<JointTracks<T>> tr(s.size());
        const std::vector<T> times{T(0), T(2)};
        const std::vector<Quat<T>> q{q0, q0 * to_quat(AxisAngle<T>{Vec3<T>{0, 0, 1}, T(0.5)})};
        tr[1].rotation = *RotationTrack<T>::create(times, q, Interpolation::linear);
        return *Clip<T>::create(s, T(2), tr);
    };
    const auto a = make(rng.unit_quat<T>()), b = make(rng.unit_quat<T>());
    Crossfade<T> x(s, a, b, T(0.5), T(1));
    ClipSampler<T> sa(a), sb(b);
    Pose<T> out = Pose<T>::rest(s), pa = out, pb = out;
    const T tol = sizeof(T) == 4 ? T(1e-6) : T(1e-14);
    for (T t : {T(0.2), T(0.5), T(1.0), T(1.5), T(1.9)}) {
        x.sample(t, out);
        sa.sample(t, pa);
        sb.sample(t, pb);
        const T w = x.weight(t);
        if (t <= T(0.5)) {
            EXPECT_LT(angular_distance(out.rotations[1], pa.rotations[1]), tol);
        }
        if (t >= T(1.5)) {
            EXPECT_LT(angular_distance(out.rotations[1], pb.rotations[1]), tol);
        }
        if (t == T(1.0)) {
            EXPECT_NEAR(w, T(0.5), tol);
        }
    }
    EXPECT_EQ(x.weight(T(0)), T(0));
    EXPECT_EQ(x.weight(T(2)), T(1));
    EXPECT_LT(x.weight(T(0.6)), T(0.1));  // smoothstep starts slowly
}
