// Axis–angle and rotation vectors.
#include "support/support.hpp"

#include <gtest/gtest.h>

using namespace orient;
using orient::test::eps;

template <class T>
class AxisAngleTest : public ::testing::Test {};
using Types = ::testing::Types<float, double>;
TYPED_TEST_SUITE(AxisAngleTest, Types);

TYPED_TEST(AxisAngleTest, RoundTripsAndRanges) {
    using T = TypeParam;
    constexpr T pi = std::numbers::pi_v<T>;
    test::Random rng(30);
    for (int n = 0; n < 2000; ++n) {
        const auto q = rng.unit_quat<T>();
        const auto aa = to_axis_angle(q);
        EXPECT_GE(aa.angle, T(0));
        EXPECT_LE(aa.angle, pi);
        EXPECT_NEAR(norm(aa.axis), 1, 2 * eps<T>);
        EXPECT_LE(test::quat_diff(to_quat(aa), q), 4 * eps<T>);
        EXPECT_EQ(to_axis_angle(-q), aa);
        EXPECT_LE(test::mat_diff(to_matrix(aa), to_matrix(q)), 16 * eps<T>);  // two paths, each a few ε
        const auto back = to_axis_angle(to_matrix(q));
        EXPECT_NEAR(back.angle, aa.angle, 64 * eps<T>);
        const Vec3<T> r = to_rotation_vector(q);
        EXPECT_EQ(to_rotation_vector(-q), r);
        EXPECT_NEAR(norm(r), aa.angle, 8 * eps<T>);
        EXPECT_LE(test::quat_diff(from_rotation_vector(r), q), 4 * eps<T>);
    }
}

TYPED_TEST(AxisAngleTest, SmallAndSpecialAngles) {
    using T = TypeParam;
    constexpr T pi = std::numbers::pi_v<T>;
    EXPECT_EQ(to_axis_angle(Quat<T>::identity()).angle, T(0));
    EXPECT_EQ(to_rotation_vector(Quat<T>::identity()), (Vec3<T>{0, 0, 0}));
    EXPECT_EQ(from_rotation_vector(Vec3<T>{0, 0, 0}), Quat<T>::identity());
    // A tiny rotation vector keeps its full relative precision.
    const Vec3<T> tiny{T(1e-20), T(-2e-20), T(3e-20)};
    const auto qt = from_rotation_vector(tiny);
    EXPECT_EQ(qt.w, T(1));
    EXPECT_NEAR(qt.x, T(0.5e-20), T(1e-20) * eps<T>);
    const Vec3<T> rt = to_rotation_vector(qt);
    EXPECT_NEAR(rt.y, T(-2e-20), T(4e-20) * eps<T>);
    // Half turn: angle π exactly, axis kept.
    const auto half = to_axis_angle(Quat<T>::from_wxyz(0, 0, 1, 0));
    EXPECT_EQ(half.angle, pi);
    EXPECT_EQ(half.axis, (Vec3<T>{0, 1, 0}));
    // A rotation vector longer than π wraps to the same rotation.
    const auto q = from_rotation_vector(Vec3<T>{0, 0, T(1.5) * pi});
    const Vec3<T> r = to_rotation_vector(q);
    EXPECT_NEAR(r.z, T(-0.5) * pi, 8 * eps<T>);
    // Rodrigues at small angles: no loss in 1 − cos.
    const Mat3<T> m = to_matrix(AxisAngle<T>{{0, 0, 1}, T(1e-5)});
    EXPECT_NEAR(m(0, 0), std::cos(T(1e-5)), eps<T>);
    EXPECT_NEAR(m(1, 0), std::sin(T(1e-5)), T(1e-5) * eps<T>);
}
