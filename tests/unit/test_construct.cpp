// Shortest arc between two vectors; swing–twist.
#include "support/support.hpp"

#include <gtest/gtest.h>

using namespace orient;
using orient::test::eps;

template <class T>
class ConstructTest : public ::testing::Test {};
using Types = ::testing::Types<float, double>;
TYPED_TEST_SUITE(ConstructTest, Types);

TYPED_TEST(ConstructTest, FromTwoVectorsShortestArc) {
    using T = TypeParam;
    test::Random rng(40);
    for (int n = 0; n < 1000; ++n) {
        const Vec3<T> a = T(rng.uniform(0.1, 10)) * rng.unit_vec<T>();
        const Vec3<T> b = T(rng.uniform(0.1, 10)) * rng.unit_vec<T>();
        const auto q = from_two_vectors(a, b);
        EXPECT_NEAR(norm(q), 1, 2 * eps<T>);
        const Vec3<T> r = rotate(q, a / norm(a)), ub = b / norm(b);
        EXPECT_NEAR(r.x, ub.x, 16 * eps<T>);
        EXPECT_NEAR(r.y, ub.y, 16 * eps<T>);
        EXPECT_NEAR(r.z, ub.z, 16 * eps<T>);
        // Shortest: the axis is perpendicular to both, the angle is the angle between them.
        const auto aa = to_axis_angle(q);
        EXPECT_NEAR(dot(aa.axis, a / norm(a)), 0, 16 * eps<T>);
        const T between = std::atan2(norm(cross(a, b)), dot(a, b));
        EXPECT_NEAR(aa.angle, between, 16 * eps<T>);
    }
}

TYPED_TEST(ConstructTest, FromTwoVectorsParallelAndAntiparallel) {
    using T = TypeParam;
    test::Random rng(41);
    for (int n = 0; n < 200; ++n) {
        const Vec3<T> a = rng.unit_vec<T>();
        // Scaled copies are parallel only up to rounding of the normalisation.
        EXPECT_LE(test::quat_diff(from_two_vectors(a, T(3) * a), Quat<T>::identity()), 2 * eps<T>);
        EXPECT_EQ(from_two_vectors(a, a), Quat<T>::identity());
        const auto q = from_two_vectors(a, T(-2) * a);
        EXPECT_FALSE(std::isnan(q.w));
        EXPECT_NEAR(norm(q), 1, 2 * eps<T>);
        EXPECT_LE(std::fabs(q.w), 2 * eps<T>);
        EXPECT_EQ(from_two_vectors(a, -a).w, T(0));
        const Vec3<T> r = rotate(q, a);
        EXPECT_NEAR(r.x, -a.x, 8 * eps<T>);
        EXPECT_NEAR(r.y, -a.y, 8 * eps<T>);
        EXPECT_NEAR(r.z, -a.z, 8 * eps<T>);
    }
    const auto q = from_two_vectors(Vec3<T>{1, 0, 0}, Vec3<T>{-1, 0, 0});
    EXPECT_NEAR(std::fabs(angular_distance(q, Quat<T>::identity())), std::numbers::pi_v<T>, 4 * eps<T>);
    EXPECT_TRUE(std::isnan(from_two_vectors(Vec3<T>{0, 0, 0}, Vec3<T>{1, 0, 0}).w));
}

TYPED_TEST(ConstructTest, SwingTwistRecomposes) {
    using T = TypeParam;
    test::Random rng(42);
    for (int n = 0; n < 1000; ++n) {
        const auto q = rng.unit_quat<T>();
        const Vec3<T> axis = rng.unit_vec<T>();
        const auto st = swing_twist(q, axis);
        EXPECT_LE(test::quat_diff(st.swing * st.twist, q), 4 * eps<T>);
        EXPECT_GE(st.twist.w, T(0));
        // Twist rotates about the axis; swing's axis is perpendicular to it.
        const Vec3<T> tv = st.twist.vec();
        EXPECT_LE(norm(cross(tv, axis)), 8 * eps<T>);
        EXPECT_NEAR(dot(st.swing.vec(), axis), 0, 8 * eps<T>);
    }
    // Pure twist and pure swing.
    const Vec3<T> z{0, 0, 1};
    const auto twist = to_quat(AxisAngle<T>{z, T(0.7)});
    const auto st = swing_twist(twist, z);
    EXPECT_LE(test::quat_diff(st.twist, twist), eps<T>);
    EXPECT_LE(test::quat_diff(st.swing, Quat<T>::identity()), eps<T>);
    const auto swing = to_quat(AxisAngle<T>{{1, 0, 0}, T(0.7)});
    const auto st2 = swing_twist(swing, z);
    EXPECT_LE(test::quat_diff(st2.swing, swing), eps<T>);
    EXPECT_EQ(st2.twist, Quat<T>::identity());
    // Half turn perpendicular to the axis: twist undefined → identity.
    const auto st3 = swing_twist(Quat<T>::from_wxyz(0, 1, 0, 0), z);
    EXPECT_EQ(st3.twist, Quat<T>::identity());
}
