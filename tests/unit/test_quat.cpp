// Quaternion type and algebra: factories, product, conjugate, inverse, norm, normalize,
// try_normalize, dot, rotate, canonical, exp/log/pow, angular distance, approx_equal.
#include "support/support.hpp"

#include <gtest/gtest.h>

using namespace orient;
using orient::test::eps;

template <class T>
class QuatTest : public ::testing::Test {};
using Types = ::testing::Types<float, double>;
TYPED_TEST_SUITE(QuatTest, Types);

TYPED_TEST(QuatTest, FactoriesNameTheOrder) {
    using T = TypeParam;
    const auto a = Quat<T>::from_wxyz(1, 2, 3, 4);
    EXPECT_EQ(a.w, T(1));
    EXPECT_EQ(a.x, T(2));
    EXPECT_EQ(a.z, T(4));
    const auto b = Quat<T>::from_xyzw(1, 2, 3, 4);
    EXPECT_EQ(b.x, T(1));
    EXPECT_EQ(b.w, T(4));
    const T wxyz[4] = {5, 6, 7, 8};
    EXPECT_EQ(Quat<T>::from_wxyz(wxyz), Quat<T>::from_wxyz(5, 6, 7, 8));
    EXPECT_EQ(Quat<T>::from_xyzw(wxyz), Quat<T>::from_xyzw(5, 6, 7, 8));
    T out[4];
    a.to_xyzw(out);
    EXPECT_EQ(out[0], T(2));
    EXPECT_EQ(out[3], T(1));
    a.to_wxyz(out);
    EXPECT_EQ(out[0], T(1));
    EXPECT_EQ(Quat<T>{}, Quat<T>::identity());
    // Memory layout is x, y, z, w.
    static_assert(sizeof(Quat<T>) == 4 * sizeof(T));
    EXPECT_EQ(reinterpret_cast<const T*>(&b)[0], T(1));
    EXPECT_EQ(reinterpret_cast<const T*>(&b)[3], T(4));
}

TYPED_TEST(QuatTest, OperatorsPeopleTypeAreTheNamedFunctions) {
    // q * v rotates (as in GLM and Eigen), q *= r composes in place, and q * s scales from either
    // side: each is the same bits as the function or product it stands for.
    using T = TypeParam;
    test::Random rng(28);
    for (int n = 0; n < 200; ++n) {
        const auto q = rng.unit_quat<T>(), r = rng.unit_quat<T>();
        const auto v = rng.unit_vec<T>();
        EXPECT_EQ(q * v, rotate(q, v));
        auto c = q;
        c *= r;
        EXPECT_EQ(c, q * r);
        const T s = T(rng.uniform(-3, 3));
        EXPECT_EQ(q * s, s * q);
        EXPECT_EQ((q * s).w, s * q.w);
    }
    // The order of application: (a *= b) applies b first.
    const auto qx = Quat<T>::from_wxyz(std::sqrt(T(0.5)), std::sqrt(T(0.5)), 0, 0);  // quarter turn about x
    const auto qz = Quat<T>::from_wxyz(std::sqrt(T(0.5)), 0, 0, std::sqrt(T(0.5)));  // quarter turn about z
    auto c = qx;
    c *= qz;
    const Vec3<T> y = c * Vec3<T>{1, 0, 0};  // z takes x to y, then x takes y to z
    EXPECT_NEAR(y.z, T(1), 4 * eps<T>);
    static_assert(!std::is_aggregate_v<Quat<T>>);
}

TYPED_TEST(QuatTest, HamiltonUnits) {
    using T = TypeParam;
    const auto i = Quat<T>::from_wxyz(0, 1, 0, 0), j = Quat<T>::from_wxyz(0, 0, 1, 0),
               k = Quat<T>::from_wxyz(0, 0, 0, 1), m1 = Quat<T>::from_wxyz(-1, 0, 0, 0);
    EXPECT_EQ(i * i, m1);
    EXPECT_EQ(j * j, m1);
    EXPECT_EQ(k * k, m1);
    EXPECT_EQ(i * j * k, m1);
    EXPECT_EQ(i * j, k);
    EXPECT_EQ(j * i, -k);
}

TYPED_TEST(QuatTest, ProductComposesRotationsRightFirst) {
    using T = TypeParam;
    test::Random rng(1);
    for (int n = 0; n < 200; ++n) {
        const auto a = rng.unit_quat<T>(), b = rng.unit_quat<T>();
        const auto v = rng.unit_vec<T>();
        const Vec3<T> lhs = rotate(a * b, v), rhs = rotate(a, rotate(b, v));
        // Each rotate rounds to within ~6 ε and the product adds ~2 ε per side: 16 ε between
        // the two paths (8 ε was exceeded at one seed in 30).
        EXPECT_NEAR(lhs.x, rhs.x, 16 * eps<T>);
        EXPECT_NEAR(lhs.y, rhs.y, 16 * eps<T>);
        EXPECT_NEAR(lhs.z, rhs.z, 16 * eps<T>);
        EXPECT_LE(test::mat_diff(to_matrix(a * b), to_matrix(a) * to_matrix(b)), 8 * eps<T>);
    }
}

TYPED_TEST(QuatTest, RotateMatchesSandwichAndMatrix) {
    using T = TypeParam;
    test::Random rng(2);
    for (int n = 0; n < 200; ++n) {
        const auto q = rng.unit_quat<T>();
        const auto v = rng.unit_vec<T>();
        const auto s = q * Quat<T>::from_scalar_vector(0, v) * conjugate(q);
        const Vec3<T> r = rotate(q, v), m = to_matrix(q) * v;
        EXPECT_NEAR(r.x, s.x, 8 * eps<T>);
        EXPECT_NEAR(r.y, s.y, 8 * eps<T>);
        EXPECT_NEAR(r.z, s.z, 8 * eps<T>);
        EXPECT_NEAR(r.x, m.x, 8 * eps<T>);
        EXPECT_NEAR(r.z, m.z, 8 * eps<T>);
    }
    // A quarter turn about z takes x to y.
    const auto qz = to_quat(AxisAngle<T>{{0, 0, 1}, std::numbers::pi_v<T> / 2});
    const Vec3<T> y = rotate(qz, Vec3<T>{1, 0, 0});
    EXPECT_NEAR(y.x, 0, 2 * eps<T>);
    EXPECT_NEAR(y.y, 1, 2 * eps<T>);
}

TYPED_TEST(QuatTest, ConjugateInverseNormDot) {
    using T = TypeParam;
    const auto q = Quat<T>::from_wxyz(1, 2, 3, 4);
    EXPECT_EQ(conjugate(q), Quat<T>::from_wxyz(1, -2, -3, -4));
    EXPECT_EQ(squared_norm(q), T(30));
    EXPECT_NEAR(norm(q), std::sqrt(T(30)), eps<T> * 8);
    EXPECT_EQ(dot(q, Quat<T>::from_wxyz(1, 1, 1, 1)), T(10));
    const auto p = q * inverse(q);
    EXPECT_NEAR(p.w, 1, 4 * eps<T>);
    EXPECT_NEAR(p.x, 0, 4 * eps<T>);
    EXPECT_NEAR(p.y, 0, 4 * eps<T>);
    EXPECT_NEAR(p.z, 0, 4 * eps<T>);
}

TYPED_TEST(QuatTest, NormalizeAndTryNormalize) {
    using T = TypeParam;
    const auto n = normalize(Quat<T>::from_wxyz(0, 3, 0, 4));
    EXPECT_NEAR(n.x, T(0.6), eps<T>);
    EXPECT_NEAR(n.z, T(0.8), eps<T>);
    EXPECT_FALSE(try_normalize(Quat<T>::from_wxyz(0, 0, 0, 0)).has_value());
    EXPECT_FALSE(try_normalize(Quat<T>::from_wxyz(std::numeric_limits<T>::quiet_NaN(), 0, 0, 0)).has_value());
    EXPECT_FALSE(try_normalize(Quat<T>::from_wxyz(std::numeric_limits<T>::infinity(), 0, 0, 0)).has_value());
    // Tiny and huge finite inputs normalise (no underflow or overflow in the squares).
    const T tiny = std::numeric_limits<T>::denorm_min();
    const auto t = try_normalize(Quat<T>::from_wxyz(tiny, tiny, 0, 0));
    ASSERT_TRUE(t.has_value());
    EXPECT_NEAR(t->w, std::sqrt(T(0.5)), 2 * eps<T>);
    const T huge = std::numeric_limits<T>::max();
    const auto h = try_normalize(Quat<T>::from_wxyz(huge, 0, huge, 0));
    ASSERT_TRUE(h.has_value());
    EXPECT_NEAR(h->y, std::sqrt(T(0.5)), 2 * eps<T>);
    // normalize of zero is NaN, never identity.
    EXPECT_TRUE(std::isnan(normalize(Quat<T>::from_wxyz(0, 0, 0, 0)).w));
}

TYPED_TEST(QuatTest, CanonicalPicksOneOfEachPair) {
    using T = TypeParam;
    test::Random rng(3);
    for (auto q : test::hard_quats<T>()) {
        const auto c = canonical(q);
        EXPECT_EQ(c, canonical(-q));
        EXPECT_TRUE(c == q || c == -q);
        EXPECT_GE(c.w, T(0));
    }
    EXPECT_EQ(canonical(Quat<T>::from_wxyz(0, -1, 0, 0)), Quat<T>::from_wxyz(0, 1, 0, 0));
    EXPECT_EQ(canonical(Quat<T>::from_wxyz(0, 0, -1, 1)), Quat<T>::from_wxyz(0, 0, 1, -1));
}

TYPED_TEST(QuatTest, ExpLogInverse) {
    using T = TypeParam;
    test::Random rng(4);
    for (int n = 0; n < 500; ++n) {
        auto q = rng.unit_quat<T>();
        const auto l = log(q);
        EXPECT_NEAR(l.w, 0, 2 * eps<T>);
        EXPECT_LE(test::quat_diff(exp(l), q), 4 * eps<T>);
        // For w ≥ 0 log(q) = (0, a θ/2).
        q = canonical(q);
        const auto aa = to_axis_angle(q);
        const auto l2 = log(q);
        EXPECT_NEAR(l2.x, aa.axis.x * aa.angle / 2, 4 * eps<T>);
        EXPECT_NEAR(l2.y, aa.axis.y * aa.angle / 2, 4 * eps<T>);
    }
    // Identity, −1, and a non-unit real quaternion.
    EXPECT_EQ(log(Quat<T>::identity()), Quat<T>::from_wxyz(0, 0, 0, 0));
    const auto lm = log(Quat<T>::from_wxyz(-1, 0, 0, 0));
    EXPECT_NEAR(lm.x, std::numbers::pi_v<T>, eps<T> * 4);
    EXPECT_NEAR(exp(lm).w, -1, 4 * eps<T>);
    EXPECT_NEAR(log(Quat<T>::from_wxyz(std::exp(T(2)), 0, 0, 0)).w, 2, 8 * eps<T>);
    // exp of a tiny vector: no 0/0.
    const auto e = exp(Quat<T>::from_wxyz(0, T(1e-30), 0, 0));
    EXPECT_EQ(e.w, T(1));
    EXPECT_EQ(e.x, T(1e-30));
    EXPECT_TRUE(std::isnan(exp(Quat<T>::from_wxyz(std::numeric_limits<T>::quiet_NaN(), 0, 0, 0)).w));
}

TYPED_TEST(QuatTest, PowScalesTheAngle) {
    using T = TypeParam;
    test::Random rng(5);
    for (int n = 0; n < 200; ++n) {
        const auto q = canonical(rng.unit_quat<T>());
        const T t = T(rng.uniform(-2, 2));
        const auto aa = to_axis_angle(q);
        const auto expect = to_quat(AxisAngle<T>{aa.axis, aa.angle * t});
        EXPECT_LE(test::quat_diff(pow(q, t), expect), 16 * eps<T>);
    }
    const auto q = rng.unit_quat<T>();
    EXPECT_LE(test::quat_diff(pow(q, T(0)), Quat<T>::identity()), 2 * eps<T>);
    EXPECT_LE(test::quat_diff(pow(q, T(1)), q), 4 * eps<T>);
    EXPECT_LE(test::quat_diff(pow(q, T(2)), q * q), 8 * eps<T>);
}

TYPED_TEST(QuatTest, AngularDistanceTreatsSignsAsEqual) {
    using T = TypeParam;
    test::Random rng(6);
    for (int n = 0; n < 300; ++n) {
        const auto a = rng.unit_quat<T>();
        const T angle = T(rng.uniform(0, 3.14159));
        const auto d = to_quat(AxisAngle<T>{rng.unit_vec<T>(), angle});
        const auto b = a * d;
        EXPECT_NEAR(angular_distance(a, b), angle, 16 * eps<T>);
        EXPECT_NEAR(angular_distance(a, -b), angle, 16 * eps<T>);
        EXPECT_EQ(angular_distance(a, -a), T(0));
        EXPECT_TRUE(approx_equal(a, -a, T(0)));
        EXPECT_TRUE(approx_equal(a, b, angle + 32 * eps<T>));
        EXPECT_FALSE(approx_equal(a, b, angle * T(0.9) - 32 * eps<T>));
    }
    // Exactly π apart.
    EXPECT_NEAR(angular_distance(Quat<T>::identity(), Quat<T>::from_wxyz(0, 0, 1, 0)), std::numbers::pi_v<T>,
                2 * eps<T>);
    const T nan = std::numeric_limits<T>::quiet_NaN();
    EXPECT_FALSE(approx_equal(Quat<T>::identity(), Quat<T>::from_wxyz(nan, 0, 0, 0), T(10)));
}
