// Modified Rodrigues parameters (mrp.hpp): p = a tan(θ/4), the |p| ≤ 1 set, shadows, half turns.
#include <orient/axis_angle.hpp>
#include <orient/mrp.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "support/support.hpp"

using namespace orient;

template <class T>
class MrpTest : public ::testing::Test {};
using MrpTypes = ::testing::Types<float, double>;
TYPED_TEST_SUITE(MrpTest, MrpTypes);

TYPED_TEST(MrpTest, IsTheAxisTimesTanOfAQuarterAngle) {
    using T = TypeParam;
    test::Random rng;
    for (int k = 0; k < 1000; ++k) {
        const Vec3<T> axis = rng.unit_vec<T>();
        const double angle = rng.uniform(0, 3.14159);
        const Quat<T> q = to_quat(AxisAngle<T>{axis, T(angle)});
        const Vec3<T> p = to_mrp(q).vector, mp = to_mrp(-q).vector;  // q and −q: the same set
        const double t = std::tan(angle / 4);
        for (int c = 0; c < 3; ++c) {
            EXPECT_NEAR(double(p[c]), t * double(axis[c]), 8 * double(test::eps<T>));
            EXPECT_EQ(p[c], mp[c]);
        }
        EXPECT_LE(norm(p), T(1) + test::eps<T>);
        // Back to the rotation, from the set and from its shadow −p/|p|².
        EXPECT_LT(angular_distance(to_quat(to_mrp(q)), q), 8 * test::eps<T>);
        const T s = squared_norm(p);
        if (s > T(1e-6)) {
            EXPECT_LT(angular_distance(to_quat(ModifiedRodrigues<T>{(T(-1) / s) * p}), q), 16 * test::eps<T>);
        }
        const Quat<T> back = to_quat(ModifiedRodrigues<T>{p});
        EXPECT_NEAR(double(norm(back)), 1.0, 3 * double(test::eps<T>));
        EXPECT_GE(back.w, T(0));
    }
}

TYPED_TEST(MrpTest, IdentityHalfTurnsInfinityAndNaN) {
    using T = TypeParam;
    EXPECT_EQ(to_mrp(Quat<T>::identity()).vector, (Vec3<T>{}));
    EXPECT_EQ(to_quat(ModifiedRodrigues<T>{}), Quat<T>::identity());
    // A half turn: |p| = 1 exactly, and the rotation comes back exactly.
    const Quat<T> half = Quat<T>::from_wxyz(T(0), T(0), T(1), T(0));
    EXPECT_EQ(to_mrp(half).vector, (Vec3<T>{T(0), T(1), T(0)}));
    EXPECT_EQ(to_quat(to_mrp(half)), half);
    // |p| beyond the range of |p|²: the limit, the identity (θ → 2π); never NaN.
    const T big = std::numeric_limits<T>::max() / T(2);
    const Quat<T> far = to_quat(ModifiedRodrigues<T>{{big, T(0), T(0)}});
    EXPECT_LT(angular_distance(far, Quat<T>::identity()), test::eps<T>);
    const T nan = std::numeric_limits<T>::quiet_NaN();
    EXPECT_TRUE(std::isnan(to_mrp(Quat<T>::from_wxyz(nan, T(0), T(0), T(0))).vector.x));
    EXPECT_TRUE(std::isnan(to_quat(ModifiedRodrigues<T>{{nan, T(0), T(0)}}).w));
}
