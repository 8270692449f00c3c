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
        const RotationVector<T> r = to_rotation_vector(q);
        EXPECT_EQ(to_rotation_vector(-q), r);
        EXPECT_NEAR(norm(r.vector), aa.angle, 8 * eps<T>);
        EXPECT_LE(test::quat_diff(to_quat(r), q), 4 * eps<T>);
    }
}

TYPED_TEST(AxisAngleTest, SmallAndSpecialAngles) {
    using T = TypeParam;
    constexpr T pi = std::numbers::pi_v<T>;
    EXPECT_EQ(to_axis_angle(Quat<T>::identity()).angle, T(0));
    EXPECT_EQ(to_rotation_vector(Quat<T>::identity()).vector, (Vec3<T>{0, 0, 0}));
    EXPECT_EQ(to_quat(RotationVector<T>{}), Quat<T>::identity());
    // A tiny rotation vector keeps its full relative precision.
    const Vec3<T> tiny{T(1e-20), T(-2e-20), T(3e-20)};
    const auto qt = to_quat(RotationVector<T>{tiny});
    EXPECT_EQ(qt.w, T(1));
    EXPECT_NEAR(qt.x, T(0.5e-20), T(1e-20) * eps<T>);
    const Vec3<T> rt = to_rotation_vector(qt).vector;
    EXPECT_NEAR(rt.y, T(-2e-20), T(4e-20) * eps<T>);
    // Half turn: angle π exactly, axis kept.
    const auto half = to_axis_angle(Quat<T>::from_wxyz(0, 0, 1, 0));
    EXPECT_EQ(half.angle, pi);
    EXPECT_EQ(half.axis, (Vec3<T>{0, 1, 0}));
    // A rotation vector longer than π wraps to the same rotation.
    const auto q = to_quat(RotationVector<T>{{0, 0, T(1.5) * pi}});
    const Vec3<T> r = to_rotation_vector(q).vector;
    EXPECT_NEAR(r.z, T(-0.5) * pi, 8 * eps<T>);
    // Rodrigues at small angles: no loss in 1 − cos.
    const Mat3<T> m = to_matrix(AxisAngle<T>{{0, 0, 1}, T(1e-5)});
    EXPECT_NEAR(m(0, 0), std::cos(T(1e-5)), eps<T>);
    EXPECT_NEAR(m(1, 0), std::sin(T(1e-5)), T(1e-5) * eps<T>);
}

TYPED_TEST(AxisAngleTest, EveryPairOfRepresentations) {
    using T = TypeParam;
    test::Random rng(31);
    const T tol = 16 * eps<T>;
    for (int n = 0; n < 300; ++n) {
        const auto q = rng.unit_quat<T>();
        const Mat3<T> m = to_matrix(q);
        const AxisAngle<T> aa = to_axis_angle(q);
        const RotationVector<T> rv = to_rotation_vector(q);
        const EulerOrder o = euler_order::all[std::size_t(n) % 24];
        const EulerAngles<T> e = to_euler(q, o).euler;
        // Each representation converted to each other one denotes the same rotation.
        EXPECT_LT(angular_distance(to_quat(to_matrix(rv)), q), tol);
        EXPECT_LT(angular_distance(to_quat(to_matrix(aa)), q), tol);
        EXPECT_LT(angular_distance(to_quat(to_axis_angle(m)), q), tol);
        EXPECT_LT(angular_distance(to_quat(to_axis_angle(rv)), q), tol);
        EXPECT_LT(angular_distance(to_quat(to_axis_angle(e)), q), tol);
        EXPECT_LT(angular_distance(to_quat(to_rotation_vector(m)), q), tol);
        EXPECT_LT(angular_distance(to_quat(to_rotation_vector(aa)), q), tol);
        EXPECT_LT(angular_distance(to_quat(to_rotation_vector(e)), q), tol);
        EXPECT_LT(angular_distance(to_quat(to_euler(m, o).euler), q), tol);
        EXPECT_LT(angular_distance(to_quat(to_euler(aa, o).euler), q), tol);
        EXPECT_LT(angular_distance(to_quat(to_euler(rv, o).euler), q), tol);
        EXPECT_LT(angular_distance(to_quat(to_euler(e, o).euler), q), tol);
        EXPECT_LE(test::mat_diff(to_matrix(e), m), tol);
        // Axis–angle ↔ rotation vector directly: exact up to one rounding.
        const auto back = to_axis_angle(to_rotation_vector(aa));
        EXPECT_NEAR(back.angle, aa.angle, 4 * eps<T>);
        EXPECT_NEAR(back.axis.y, aa.axis.y, 4 * eps<T>);
    }
    // The direct axis–angle ↔ rotation vector pair keeps angles beyond π as given.
    const RotationVector<T> big{{0, 0, T(4)}};
    EXPECT_EQ(to_axis_angle(big).angle, T(4));
    EXPECT_EQ(to_axis_angle(RotationVector<T>{}).angle, T(0));
    EXPECT_EQ(to_rotation_vector(AxisAngle<T>{{0, 1, 0}, T(4)}).vector, (Vec3<T>{0, 4, 0}));
}
