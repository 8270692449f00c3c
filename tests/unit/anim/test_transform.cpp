// Transforms with scale (anim/transform.hpp): composition and inverse against 4×4 matrices,
// both memory layouts against GLM's, look_rotation against its definition and GLM's
// quatLookAt, forward kinematics with scales, and scales through clips, baking and blending.
#include "anim_support.hpp"

#include <orient/construct.hpp>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <array>

namespace {
using M4 = std::array<long double, 16>;  // column-major, as to_mat4's default

template <class T>
M4 wide(const std::array<T, 16>& m) {
    M4 w;
    for (std::size_t i = 0; i < 16; ++i) w[i] = m[i];
    return w;
}
M4 mul(const M4& a, const M4& b) {
    M4 c{};
    for (int col = 0; col < 4; ++col)
        for (int row = 0; row < 4; ++row)
            for (int k = 0; k < 4; ++k) c[std::size_t(4 * col + row)] += a[std::size_t(4 * k + row)] * b[std::size_t(4 * col + k)];
    return c;
}
long double max_diff(const M4& a, const M4& b) {
    long double d = 0;
    for (std::size_t i = 0; i < 16; ++i) d = std::max(d, std::fabs(a[i] - b[i]));
    return d;
}
template <class T>
Transform<T> random_transform(test::Random& rng, bool uniform) {
    const T s = T(rng.uniform(0.3, 3));
    const Vec3<T> scale = uniform ? Vec3<T>{s, s, s}
                                  : Vec3<T>{T(rng.uniform(0.3, 3)), T(rng.uniform(-3, -0.3)), T(rng.uniform(0.3, 3))};
    return {rng.unit_quat<T>(), Vec3<T>{T(rng.uniform(-2, 2)), T(rng.uniform(-2, 2)), T(rng.uniform(-2, 2))}, scale};
}
}  // namespace

template <class T>
class TransformTest : public AnimTest<T> {};
TYPED_TEST_SUITE(TransformTest, AnimTypes);

TYPED_TEST(TransformTest, ComposeApplyAndInverseAreTheMatrices) {
    using T = TypeParam;
    test::Random rng(28);
    const long double tol = 64 * eps<T>;
    for (int n = 0; n < 200; ++n) {
        const auto a = random_transform<T>(rng, true), b = random_transform<T>(rng, n % 2 == 0);
        // Composition is the matrix product when a's scale is uniform (b's may be anything).
        EXPECT_LT(max_diff(wide(to_mat4(compose(a, b))), mul(wide(to_mat4(a)), wide(to_mat4(b)))), tol) << n;
        EXPECT_EQ(a * b, compose(a, b));
        // apply is the matrix times (p, 1).
        const Vec3<T> p{T(rng.uniform(-1, 1)), T(rng.uniform(-1, 1)), T(rng.uniform(-1, 1))};
        const auto m = to_mat4(b);
        const Vec3<T> q = apply(b, p);
        for (int r = 0; r < 3; ++r)
            EXPECT_NEAR(q[r], m[std::size_t(r)] * p.x + m[std::size_t(4 + r)] * p.y + m[std::size_t(8 + r)] * p.z + m[std::size_t(12 + r)],
                        16 * eps<T>);
        // The inverse of a uniformly scaled transform, both ways round.
        const M4 id = wide(to_mat4(Transform<T>{}));
        EXPECT_LT(max_diff(wide(to_mat4(compose(inverse(a), a))), id), tol) << n;
        EXPECT_LT(max_diff(wide(to_mat4(compose(a, inverse(a)))), id), tol) << n;
        EXPECT_LT(norm(apply(inverse(a), apply(a, p)) - p), T(32) * eps<T>) << n;
    }
    // A non-uniform scale's inverse still inverts the rotation and the scale.
    const auto c = random_transform<T>(rng, false);
    EXPECT_EQ(inverse(c).rotation, conjugate(c.rotation));
    EXPECT_NEAR(inverse(c).scale.y * c.scale.y, T(1), 2 * eps<T>);
}

TYPED_TEST(TransformTest, BothLayoutsAreGlmsMatrix) {
    // GLM's translate · mat4_cast · scale, read through value_ptr (column-major), is to_mat4's
    // default; the row-major layout is its transpose.
    using T = TypeParam;
    using G = glm::qua<T, glm::defaultp>;
    using GV = glm::vec<3, T, glm::defaultp>;
    test::Random rng(281);
    for (int n = 0; n < 50; ++n) {
        const auto x = random_transform<T>(rng, n % 2 == 0);
        const G gq(x.rotation.w, x.rotation.x, x.rotation.y, x.rotation.z);
        const auto g = glm::scale(glm::translate(glm::mat<4, 4, T, glm::defaultp>(T(1)), GV(x.translation.x, x.translation.y, x.translation.z)) *
                                      glm::mat4_cast(gq),
                                  GV(x.scale.x, x.scale.y, x.scale.z));
        const T* gp = glm::value_ptr(g);
        const auto col = to_mat4(x), row = to_mat4(x, MatrixLayout::row_major);
        for (int i = 0; i < 4; ++i)
            for (int j = 0; j < 4; ++j) {
                EXPECT_NEAR(col[std::size_t(4 * j + i)], gp[4 * j + i], 16 * eps<T>) << i << j;
                EXPECT_EQ(row[std::size_t(4 * i + j)], col[std::size_t(4 * j + i)]);
            }
        EXPECT_EQ(col[15], T(1));
        EXPECT_EQ(col[3], T(0));
    }
}

TYPED_TEST(TransformTest, LookRotationFacesForwardWithUpInItsPlane) {
    using T = TypeParam;
    test::Random rng(282);
    for (int n = 0; n < 200; ++n) {
        const Vec3<T> f = T(rng.uniform(0.1, 10)) * rng.unit_vec<T>(), up = rng.unit_vec<T>();
        const auto q = look_rotation(f, up);
        ASSERT_TRUE(q) << n;
        const Vec3<T> z = rotate(*q, Vec3<T>{0, 0, 1}), y = rotate(*q, Vec3<T>{0, 1, 0});
        EXPECT_LT(norm(z - f / norm(f)), 16 * eps<T>) << n;
        EXPECT_NEAR(dot(y, cross(f, up)), T(0), 16 * eps<T>) << n;  // y in the plane of forward and up
        EXPECT_GT(dot(y, up), T(0)) << n;  // and on up's side
        // GLM's quatLookAt(direction, up) turns −z onto direction (a camera): the same rotation
        // as look_rotation(−direction, up).
        const Vec3<T> d = f / norm(f);
        const auto g = glm::quatLookAt(glm::vec<3, T, glm::defaultp>(d.x, d.y, d.z),
                                       glm::vec<3, T, glm::defaultp>(up.x, up.y, up.z));
        const auto camera = look_rotation(-d, up);
        EXPECT_LT(angular_distance(*camera, Quat<T>::from_wxyz(g.w, g.x, g.y, g.z)), T(64) * eps<T>) << n;
    }
    EXPECT_FALSE(look_rotation(Vec3<T>{0, 2, 0}, Vec3<T>{0, 1, 0}));  // parallel: no roll defined
    EXPECT_FALSE(look_rotation(Vec3<T>{}, Vec3<T>{0, 1, 0}));
    EXPECT_FALSE(look_rotation(Vec3<T>{T(NAN), 0, 1}, Vec3<T>{0, 1, 0}));
    EXPECT_EQ(*look_rotation(Vec3<T>{0, 0, 3}, Vec3<T>{0, 5, 0}), Quat<T>::identity());
}

TYPED_TEST(TransformTest, ScalesGoThroughKinematicsClipsBakingAndBlending) {
    using T = TypeParam;
    test::Random rng(283);
    std::vector<RawJoint<T>> raw;
    for (int i = 0; i < 6; ++i) {
        const T s = T(rng.uniform(0.5, 2));
        std::string name = "j";  // appended, not "j" + …: GCC 12's -Wrestrict false positive
        name += std::to_string(i);
        raw.push_back({name, i - 1,
                       Vec3<T>{T(rng.uniform(-1, 1)), T(rng.uniform(-1, 1)), T(rng.uniform(-1, 1))}, rng.unit_quat<T>(),
                       i == 5 ? Vec3<T>{T(2), T(0.5), T(1)} : Vec3<T>{s, s, s}});
    }
    const auto s = *Skeleton<T>::create(raw);
    EXPECT_EQ(s.rest(5).scale, (Vec3<T>{T(2), T(0.5), T(1)}));
    auto pose = Pose<T>::rest(s);
    ASSERT_EQ(pose.scales.size(), s.size());
    // FK with scales: both roads are the chained 4×4 matrices (the last joint's non-uniform scale
    // has no child, so both hold it exactly).
    std::vector<Transform<T>> q(s.size());
    std::vector<Affine<T>> m(s.size());
    local_to_model(s, pose, q);
    local_to_model(s, pose, m);
    M4 chain = wide(to_mat4(Transform<T>{}));
    for (std::size_t j = 0; j < s.size(); ++j) {
        chain = mul(chain, wide(to_mat4(pose.local(j))));
        EXPECT_LT(max_diff(wide(to_mat4(q[j])), chain), 256 * eps<T>) << j;
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c)
                EXPECT_NEAR(double(m[j].linear(r, c)), double(chain[std::size_t(4 * c + r)]), 256 * eps<T>);
    }
    // A clip with a scale track: sampled, baked, resampled.
    std::vector<JointTracks<T>> tracks(s.size());
    const T times[] = {0, 1};
    const Vec3<T> scales[] = {{1, 1, 1}, {3, 2, 1}};
    tracks[2].scale = *ScaleTrack<T>::create(times, scales);
    const auto clip = *Clip<T>::create(s, T(1), std::move(tracks));
    EXPECT_TRUE(clip.scaled());
    ClipSampler<T> sampler(clip);
    sampler.sample(T(0.5), pose);
    EXPECT_EQ(pose.scales[2], (Vec3<T>{2, T(1.5), 1}));
    EXPECT_EQ(pose.scales[5], s.rest(5).scale);
    BakeOptions bo;
    bo.frame_time = 0.25;
    const auto baked = *bake(clip, bo);
    ASSERT_EQ(baked.scales.size(), baked.frames * baked.joints);
    EXPECT_EQ(baked.scale(4, 2), (Vec3<T>{3, 2, 1}));
    const auto again = *resample(s, clip, bo);
    ASSERT_TRUE(again.joint(2).scale);
    EXPECT_EQ(again.joint(2).scale->evaluate(T(0.25)), baked.scale(1, 2));
    // An unscaled clip bakes no scales, and reads 1.
    const auto plain = *Clip<T>::create(s, T(1), std::vector<JointTracks<T>>(s.size()));
    EXPECT_TRUE(plain.scaled());  // the rest scales are not 1
    // Blending: the weighted mean; additive: the ratio, applied as a power of one.
    Pose<T> a = Pose<T>::rest(s), b = a, out = a, delta = a;
    a.scales[1] = {1, 1, 1}, b.scales[1] = {3, 1, 2};
    blend_poses({{&a, T(0.5)}, {&b, T(0.5)}}, out);
    EXPECT_EQ(out.scales[1], (Vec3<T>{2, 1, T(1.5)}));
    difference(b, a, delta);
    EXPECT_EQ(delta.scales[1], (Vec3<T>{3, 1, 2}));
    apply_additive(a, delta, T(1), out);
    EXPECT_EQ(out.scales[1], b.scales[1]);
    apply_additive(a, delta, T(0.5), out);
    EXPECT_EQ(out.scales[1], (Vec3<T>{2, 1, T(1.5)}));
}

TEST(TransformSkeleton, ANonFiniteRestScaleNamesTheJoint) {
    const std::vector<RawJoint<double>> raw{{"a", -1, {}, Quat<double>::identity(), {1, NAN, 1}}};
    EXPECT_EQ(Skeleton<double>::create(raw).error().message, "joint 0 'a': the rest scale is not finite");
}
