// convert.hpp: every representation reaches every other, through the quaternion, and agrees
// with the direct conversions — for all 24 Euler conventions and the hard rotations.
#include <orient/convert.hpp>
#include <orient/mrp.hpp>

#include <gtest/gtest.h>

#include "support/support.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

using namespace orient;

template <class T>
class ConvertTest : public ::testing::Test {};
using ConvertTypes = ::testing::Types<float, double>;
TYPED_TEST_SUITE(ConvertTest, ConvertTypes);

TYPED_TEST(ConvertTest, EveryPairAgreesWithTheQuaternionPath) {
    using T = TypeParam;
    test::Random rng;
    const T tol = T(32) * test::eps<T>;
    for (int k = 0; k < 200; ++k) {
        const Quat<T> q = rng.unit_quat<T>();
        const Mat3<T> m = to_matrix(q);
        const RotationVector<T> rv = to_rotation_vector(q);
        const AxisAngle<T> aa = to_axis_angle(q);
        for (const EulerOrder order : euler_order::all) {
            const EulerAngles<T> e = to_euler(q, order).euler;
            // From Euler angles to the other representations.
            EXPECT_LT(angular_distance(to_quat(to_axis_angle(e)), q), tol) << to_string(order);
            EXPECT_LT(angular_distance(to_quat(to_rotation_vector(e)), q), tol) << to_string(order);
            // To Euler angles from the other representations: the same angles as from q.
            for (const EulerAngles<T>& f : {to_euler(aa, order).euler, to_euler(rv, order).euler})
                EXPECT_LT(angular_distance(to_quat(f), q), tol) << to_string(order);
        }
        EXPECT_LT(angular_distance(to_quat(to_rotation_vector(m)), q), tol);
        const Mat3<T> mr = to_matrix(rv);
        for (int i = 0; i < 9; ++i) EXPECT_NEAR(double(mr.data[size_t(i)]), double(m.data[size_t(i)]), double(tol));
    }
}

TYPED_TEST(ConvertTest, HalfTurnsAndTheLockKeepTheirFlagsAndAngles) {
    using T = TypeParam;
    // A half turn: the rotation vector has length π whichever way it points.
    const RotationVector<T> half = to_rotation_vector(Mat3<T>::from_rows(1, 0, 0, 0, -1, 0, 0, 0, -1));
    EXPECT_NEAR(double(norm(half.vector)), 3.141592653589793, 8 * double(test::eps<T>));
    EXPECT_NEAR(double(std::abs(half.vector.x)), 3.141592653589793, 8 * double(test::eps<T>));
    // Gimbal lock through the rotation-vector and axis–angle paths: flagged, third angle 0.
    const T h = T(0.7071067811865476);
    const AxisAngle<T> pitch90{{T(0), T(1), T(0)}, T(1.5707963267948966)};
    const auto e = to_euler(pitch90, intrinsic::ZYX);
    EXPECT_TRUE(e.gimbal_lock);
    EXPECT_EQ(e.euler.angles[2], T(0));
    EXPECT_TRUE(to_euler(RotationVector<T>{{T(0), T(1.5707963267948966), T(0)}}, intrinsic::ZYX).gimbal_lock);
    EXPECT_LT(angular_distance(to_quat(e.euler), Quat<T>::from_wxyz(h, 0, h, 0)), T(8) * test::eps<T>);
    // The caller's choice of the zeroed angle reaches through convert.hpp too.
    const auto first = to_euler(pitch90, intrinsic::ZYX, GimbalZero::first);
    EXPECT_EQ(first.euler.angles[0], T(0));
}

TYPED_TEST(ConvertTest, EveryFiniteVectorGivesAFiniteUnitQuaternion) {
    // Rotation vectors, MRPs and Euler angles of any finite size, down to subnormals and up to
    // the largest finite value: a unit quaternion, never NaN (the CLI printed NaN matrices for
    // rotation vectors beyond 1e154, and MRPs of 1e308 — the rows fuzzer's find). A rotation
    // vector's quaternion keeps its axis: the vector part is parallel to the input.
    using T = TypeParam;
    const T big = std::numeric_limits<T>::max();
    const T values[] = {T(0), T(-0.0), std::numeric_limits<T>::denorm_min(), T(1e-30), T(1), T(-3), T(1e10),
                        T(1e18), T(2e19), std::sqrt(big), T(0.5) * big, -big, big};
    const T tol = T(8) * test::eps<T>;
    for (T x : values)
        for (T y : values)
            for (T z : {T(0), T(1), -big, big}) {
                const Vec3<T> v{x, y, z};
                std::vector<std::pair<const char*, Quat<T>>> results{
                    {"rotation vector", to_quat(RotationVector<T>{v})}, {"mrp", to_quat(ModifiedRodrigues<T>{v})}};
                for (const EulerOrder order : euler_order::all)
                    results.emplace_back("euler", to_quat(EulerAngles<T>{{x, y, z}, order}));
                for (const auto& [what, q] : results) {
                    ASSERT_TRUE(std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z))
                        << what << " of " << x << " " << y << " " << z;
                    EXPECT_NEAR(norm(q), T(1), tol) << what << " of " << x << " " << y << " " << z;
                }
                const Quat<T> q = results[0].second;
                const Vec3<T> u = v / std::max({std::fabs(x), std::fabs(y), std::fabs(z), T(1)});
                const Vec3<T> part{q.x, q.y, q.z};
                EXPECT_LE(norm(cross(part, u)), tol * norm(u)) << "axis of " << x << " " << y << " " << z;
            }
}
