// Skeletons (anim/skeleton.hpp): validation, forward kinematics by quaternions and by matrices.
#include "anim_support.hpp"

template <class T>
class SkeletonTest : public AnimTest<T> {};
TYPED_TEST_SUITE(SkeletonTest, AnimTypes);

TYPED_TEST(SkeletonTest, SkeletonValidationNamesTheJoint) {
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
    EXPECT_EQ(message({{"a", -1, {}, Quat<T>::from_xyzw(0, 0, 0, 0)}}),
              "joint 0 'a': the rest rotation is zero or not finite");

    const std::vector<J> named{{"hips", -1, {}, Quat<T>::identity()},
                               {"spine", 0, {}, Quat<T>::identity()},
                               {"head", 1, {}, Quat<T>::identity()},
                               {"left leg", 0, {}, Quat<T>::identity()}};
    const auto s = *Skeleton<T>::create(named);
    EXPECT_EQ(s.find("head"), std::optional<std::size_t>(2));
    EXPECT_EQ(s.find("left leg"), std::optional<std::size_t>(3));
    EXPECT_FALSE(s.find("tail").has_value());
    EXPECT_EQ(s.depth(2), 2u);
    EXPECT_EQ(s.depth(0), 0u);
}

TYPED_TEST(SkeletonTest, ForwardKinematicsByQuaternionsEqualsByMatrices) {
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
