// lerp, nlerp, slerp (short and long arc, identical, antipodal, constant speed), Euler lerp.
#include "support/support.hpp"

#include <gtest/gtest.h>

using namespace orient;
using orient::test::eps;

template <class T>
class InterpolateTest : public ::testing::Test {};
using Types = ::testing::Types<float, double>;
TYPED_TEST_SUITE(InterpolateTest, Types);

TYPED_TEST(InterpolateTest, LerpAndNlerp) {
    using T = TypeParam;
    const auto a = Quat<T>::identity(), b = Quat<T>::from_wxyz(0, 0, 0, 1);
    EXPECT_EQ(lerp(a, b, T(0.5)), Quat<T>::from_wxyz(T(0.5), 0, 0, T(0.5)));
    const auto n = nlerp(a, b, T(0.5));
    EXPECT_NEAR(n.w, std::sqrt(T(0.5)), eps<T>);
    // nlerp takes the short way: −c gives the same result.
    const auto c = Quat<T>::from_wxyz(std::sqrt(T(0.5)), 0, 0, std::sqrt(T(0.5)));
    EXPECT_LE(test::quat_diff(nlerp(a, -c, T(0.25)), nlerp(a, c, T(0.25))), eps<T>);
    EXPECT_GT(nlerp(a, -c, T(0.25)).w, T(0.9));
    EXPECT_NEAR(norm(nlerp(a, -b, T(0.3))), 1, 2 * eps<T>);
}

TYPED_TEST(InterpolateTest, SlerpEndpointsSpeedAndShortestArc) {
    using T = TypeParam;
    test::Random rng(50);
    for (int n = 0; n < 300; ++n) {
        const auto a = rng.unit_quat<T>();
        const T angle = T(rng.uniform(0.01, 3.1));
        const Vec3<T> axis = rng.unit_vec<T>();
        const auto b = (dot(a, a) > 0 ? a : a) * to_quat(AxisAngle<T>{axis, angle});
        for (const auto& bb : {b, -b}) {
            EXPECT_LE(test::quat_diff(slerp(a, bb, T(0)), a), 2 * eps<T>);
            EXPECT_LE(test::quat_diff(slerp(a, bb, T(1)), bb), 4 * eps<T>);
            for (T t : {T(0.1), T(0.25), T(0.5), T(0.9)}) {
                const auto s = slerp(a, bb, t);
                EXPECT_NEAR(norm(s), 1, 3 * eps<T>);
                // Constant angular speed along the shorter arc: the rotation from a is t·angle
                // about the same axis.
                EXPECT_LE(test::quat_diff(s, a * to_quat(AxisAngle<T>{axis, t * angle})), 16 * eps<T>);
                EXPECT_NEAR(angular_distance(a, s), t * angle, 64 * eps<T>);
            }
        }
    }
}

TYPED_TEST(InterpolateTest, SlerpLongPath) {
    using T = TypeParam;
    constexpr T pi = std::numbers::pi_v<T>;
    const Vec3<T> z{0, 0, 1};
    const auto a = Quat<T>::identity(), b = to_quat(AxisAngle<T>{z, T(1)});
    // The long way round: from angle 0 to angle 1 − 2π about z.
    const auto mid = slerp(a, b, T(0.5), Path::longest);
    EXPECT_LE(test::quat_diff(mid, to_quat(AxisAngle<T>{z, T(0.5) * (T(1) - 2 * pi)})), 8 * eps<T>);
    EXPECT_LE(test::quat_diff(slerp(a, b, T(1), Path::longest), b), 8 * eps<T>);
    // Identical inputs on the long path: a full turn, never NaN.
    const auto q = to_quat(AxisAngle<T>{Vec3<T>{1, 0, 0}, T(0.4)});
    for (T t : {T(0), T(0.25), T(0.5), T(1)}) {
        const auto s = slerp(q, q, t, Path::longest);
        EXPECT_FALSE(std::isnan(s.w));
        EXPECT_NEAR(norm(s), 1, 4 * eps<T>);
    }
    EXPECT_LE(test::quat_diff(slerp(q, q, T(1), Path::longest), q), 8 * eps<T>);
    EXPECT_NEAR(angular_distance(slerp(q, q, T(0.5), Path::longest), q), pi, 64 * eps<T>);
    const auto id = slerp(a, a, T(0.5), Path::longest);
    EXPECT_FALSE(std::isnan(id.w));
}

TYPED_TEST(InterpolateTest, SlerpIdenticalAndAntipodalAreExact) {
    using T = TypeParam;
    test::Random rng(51);
    for (auto q : test::hard_quats<T>()) {
        for (T t : {T(0), T(0.3), T(0.5), T(1), T(-0.5), T(1.5)}) {
            const auto s = slerp(q, q, t);
            EXPECT_LE(test::quat_diff(s, q), 2 * eps<T>);
            const auto s2 = slerp(q, -q, t);
            EXPECT_LE(test::quat_diff(s2, q), 2 * eps<T>);
        }
    }
    // Nearly identical: no loss of the small difference.
    const auto a = Quat<T>::identity();
    const auto b = to_quat(AxisAngle<T>{{0, 1, 0}, T(1e-6)});
    EXPECT_NEAR(slerp(a, b, T(0.5)).y, std::sin(T(0.25e-6)), T(1e-6) * eps<T>);
    const T nan = std::numeric_limits<T>::quiet_NaN();
    EXPECT_TRUE(std::isnan(slerp(a, Quat<T>::from_wxyz(nan, 0, 0, 0), T(0.5)).w));
}

TYPED_TEST(InterpolateTest, EulerLerpTakesTheShortWayAcross180) {
    using T = TypeParam;
    constexpr T pi = std::numbers::pi_v<T>;
    const T d = pi / 180;
    const EulerAngles<T> a{{170 * d, 10 * d, -175 * d}, intrinsic::ZYX};
    const EulerAngles<T> b{{-170 * d, 20 * d, 175 * d}, intrinsic::ZYX};
    const auto m = lerp_euler(a, b, T(0.5));
    EXPECT_NEAR(std::fabs(m.angles[0]), pi, 8 * eps<T>);  // through 180°, not 0°
    EXPECT_NEAR(m.angles[1], 15 * d, 8 * eps<T>);
    EXPECT_NEAR(std::fabs(m.angles[2]), pi, 8 * eps<T>);
    const auto q = lerp_euler(a, b, T(0.25));
    EXPECT_NEAR(q.angles[0], 175 * d, 16 * eps<T>);
    EXPECT_NEAR(q.angles[2], -177.5 * d, 16 * eps<T>);
    EXPECT_EQ(m.order, intrinsic::ZYX);
    // The naive lerp would sweep through 0: the rotations differ greatly.
    const EulerAngles<T> naive{{0, 15 * d, 0}, intrinsic::ZYX};
    EXPECT_GT(angular_distance(to_quat(m), to_quat(naive)), T(2));
    // Each step of the short-way interpolation is a small rotation.
    EulerAngles<T> prev = a;
    for (int i = 1; i <= 20; ++i) {
        const auto e = lerp_euler(a, b, T(i) / 20);
        EXPECT_LT(angular_distance(to_quat(prev), to_quat(e)), 3 * d);
        prev = e;
    }
}
