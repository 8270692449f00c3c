// Blending (anim/blend.hpp): weights, masks, additive layers, crossfades.
#include "anim_support.hpp"

template <class T>
class BlendTest : public AnimTest<T> {};
TYPED_TEST_SUITE(BlendTest, AnimTypes);

TYPED_TEST(BlendTest, LayersAndOutputsAsTheCallerHoldsThem) {
    // What a caller holds goes in as it is: layers in braces, a std::array, a fixed-size span, a
    // vector; local_to_model into a vector or an array. Each is the span form's result, bit for bit.
    using T = TypeParam;
    test::Random rng(28);
    const auto s = random_skeleton<T>(rng, 6);
    const auto a = random_pose(rng, s, 1), b = random_pose(rng, s, 1);
    Pose<T> expect = Pose<T>::rest(s, 1), out = expect;
    const std::array<BlendLayer<T>, 2> held = {{{&a, T(0.3), {}}, {&b, T(0.7), {}}}};
    blend_poses(std::span<const BlendLayer<T>>(held.data(), held.size()), expect);
    const auto check = [&](const Pose<T>& got) {
        EXPECT_EQ(got.rotations, expect.rotations);
        EXPECT_EQ(got.translations, expect.translations);
        EXPECT_EQ(got.scalars, expect.scalars);
    };
    blend_poses({{&a, T(0.3)}, {&b, T(0.7)}}, out);
    check(out);
    out = Pose<T>::rest(s, 1);
    blend_poses(held, out);
    check(out);
    out = Pose<T>::rest(s, 1);
    blend_poses(std::span(held), out);  // std::span<const BlendLayer<T>, 2>
    check(out);
    out = Pose<T>::rest(s, 1);
    blend_poses(std::vector<BlendLayer<T>>(held.begin(), held.end()), out);
    check(out);

    std::vector<Transform<T>> by_span(s.size()), by_vector(s.size());
    local_to_model(s, expect, std::span<Transform<T>>(by_span));
    local_to_model(s, expect, by_vector);
    std::array<Affine<T>, 6> by_array;
    std::vector<Affine<T>> affine(s.size());
    local_to_model(s, expect, std::span<Affine<T>>(affine));
    local_to_model(s, expect, by_array);
    for (std::size_t j = 0; j < s.size(); ++j) {
        EXPECT_EQ(by_vector[j].rotation, by_span[j].rotation);
        EXPECT_EQ(by_vector[j].translation, by_span[j].translation);
        EXPECT_EQ(by_array[j].linear, affine[j].linear);
    }
}

TYPED_TEST(BlendTest, BlendWeightsMasksAndAdditive) {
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
        blend_poses<T>(l, out);
    }
    counting = false;
    EXPECT_EQ(allocations.load(), 0);
    same(out, a, tol);
    {
        const BlendLayer<T> l[2] = {{&a, T(0), {}}, {&b, T(2), {}}};
        blend_poses<T>(l, out);
        same(out, b, tol);
        EXPECT_NEAR(out.scalars[1], b.scalars[1], tol);
    }
    // A mask that keeps b off joints 0–3: those stay a, the rest is the half blend.
    std::vector<T> mask(s.size(), T(1));
    for (std::size_t j = 0; j < 4; ++j) mask[j] = T(0);
    {
        const BlendLayer<T> l[2] = {{&a, T(0.5), {}}, {&b, T(0.5), mask}};
        blend_poses<T>(l, out);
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
        blend_poses<T>(l1, out);
        blend_poses<T>(l2, out2);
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
        EXPECT_NEAR(angular_distance(add.rotations[j], b.rotations[j]),
                    angular_distance(a.rotations[j], b.rotations[j]) / 2, tol * 100);
}

TYPED_TEST(BlendTest, CrossfadeGoesFromOneClipToTheOther) {
    using T = TypeParam;
    test::Random rng(204);
    const auto s = random_skeleton<T>(rng, 4);
    const auto make = [&](Quat<T> q0) {
        std::vector<JointTracks<T>> tr(s.size());
        const std::vector<T> times{T(0), T(2)};
        const std::vector<Quat<T>> q{q0, q0 * to_quat(AxisAngle<T>{Vec3<T>{0, 0, 1}, T(0.5)})};
        tr[1].rotation = *RotationTrack<T>::create(times, q, Interpolation::slerp);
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
