// Vec3 (vec3.hpp): the small algebra, exact where it can be, and usable at compile time.
#include <orient/vec3.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "support/support.hpp"

using namespace orient;

template <class T>
class Vec3Test : public ::testing::Test {};
using Vec3Types = ::testing::Types<float, double, long double>;
TYPED_TEST_SUITE(Vec3Test, Vec3Types);

TYPED_TEST(Vec3Test, AlgebraAndIndexing) {
    using T = TypeParam;
    constexpr Vec3<T> a{T(1), T(2), T(3)}, b{T(-4), T(5), T(0.5)};
    static_assert(dot(a, b) == T(7.5));  // constexpr, and exact for these values
    static_assert(cross(a, b) == Vec3<T>{T(2 * 0.5 - 3 * 5), T(3 * -4 - 1 * 0.5), T(1 * 5 - 2 * -4)});
    EXPECT_EQ(a + b, (Vec3<T>{T(-3), T(7), T(3.5)}));
    EXPECT_EQ(a - b, (Vec3<T>{T(5), T(-3), T(2.5)}));
    EXPECT_EQ(-a, (Vec3<T>{T(-1), T(-2), T(-3)}));
    EXPECT_EQ(T(2) * a, a * T(2));
    EXPECT_EQ(a / T(2), (Vec3<T>{T(0.5), T(1), T(1.5)}));
    EXPECT_EQ(squared_norm(a), T(14));
    EXPECT_EQ(norm(Vec3<T>{T(3), T(0), T(4)}), T(5));
    // cross is perpendicular to both factors and follows the right-hand rule.
    EXPECT_EQ(dot(cross(a, b), a), T(0));
    EXPECT_EQ(dot(cross(a, b), b), T(0));
    EXPECT_EQ((cross(Vec3<T>{1, 0, 0}, Vec3<T>{0, 1, 0})), (Vec3<T>{0, 0, 1}));
    Vec3<T> c = a;
    c[1] = T(9);
    EXPECT_EQ(c.y, T(9));
    EXPECT_EQ(c[0], T(1));
    EXPECT_EQ(c[2], T(3));
}

TYPED_TEST(Vec3Test, NormWithinItsBoundAndNaNPropagates) {
    using T = TypeParam;
    test::Random rng;
    double worst = 0;
    for (int k = 0; k < 10000; ++k) {
        const Vec3<T> v{T(rng.uniform(-1e3, 1e3)), T(rng.uniform(-1, 1)), T(rng.uniform(-1e-3, 1e-3))};
        using L = long double;
        const L ref = std::sqrt(L(v.x) * L(v.x) + L(v.y) * L(v.y) + L(v.z) * L(v.z));
        worst = std::max(worst, double(std::fabs(L(norm(v)) - ref) / ref));
    }
    EXPECT_LE(worst, 2 * double(test::eps<T>));  // the declaration's bound
    EXPECT_TRUE(std::isnan(norm(Vec3<T>{std::numeric_limits<T>::quiet_NaN(), T(0), T(0)})));
}
