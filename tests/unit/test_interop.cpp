// orient/eigen.hpp and orient/glm.hpp: the same rotation on both sides, for each type, and
// the documented mapping of Euler conventions (docs/conventions.md) holds in practice.
#include "support/support.hpp"

#include <orient/eigen.hpp>
#include <orient/glm.hpp>

#include <glm/gtx/euler_angles.hpp>
#include <gtest/gtest.h>

using namespace orient;
using orient::test::eps;

template <class T>
class InteropTest : public ::testing::Test {};
using Types = ::testing::Types<float, double>;
TYPED_TEST_SUITE(InteropTest, Types);

TYPED_TEST(InteropTest, EigenRoundTripsAndAgrees) {
    using T = TypeParam;
    test::Random rng(90);
    for (int n = 0; n < 200; ++n) {
        const auto q = rng.unit_quat<T>();
        const auto e = to_eigen(q);
        EXPECT_EQ(e.w(), q.w);
        EXPECT_EQ(e.coeffs()[0], q.x);  // Eigen's storage is x, y, z, w
        EXPECT_EQ(from_eigen(e), q);
        const Vec3<T> v = rng.unit_vec<T>();
        const Vec3<T> ev = from_eigen(Eigen::Matrix<T, 3, 1>(e * to_eigen(v)));
        const Vec3<T> ov = rotate(q, v);
        EXPECT_NEAR(ev.x, ov.x, 8 * eps<T>);
        EXPECT_NEAR(ev.z, ov.z, 8 * eps<T>);
        EXPECT_LE(test::mat_diff(from_eigen(Eigen::Matrix<T, 3, 3>(e.toRotationMatrix())), to_matrix(q)), 8 * eps<T>);
        EXPECT_EQ(from_eigen(to_eigen(to_matrix(q))), to_matrix(q));
        // eulerAngles(2, 1, 0) is intrinsic ZYX.
        const Eigen::Matrix<T, 3, 1> a = e.toRotationMatrix().eulerAngles(2, 1, 0);
        EXPECT_LT(angular_distance(to_quat(EulerAngles<T>{{a[0], a[1], a[2]}, intrinsic::ZYX}), q), 32 * eps<T>);
    }
}

TYPED_TEST(InteropTest, GlmRoundTripsAndAgrees) {
    using T = TypeParam;
    test::Random rng(91);
    for (int n = 0; n < 200; ++n) {
        const auto q = rng.unit_quat<T>();
        const auto g = to_glm(q);
        EXPECT_EQ(g.w, q.w);
        EXPECT_EQ(from_glm(g), q);
        const Vec3<T> v = rng.unit_vec<T>();
        const Vec3<T> gv = from_glm(glm::vec<3, T>(g * to_glm(v)));
        const Vec3<T> ov = rotate(q, v);
        EXPECT_NEAR(gv.x, ov.x, 8 * eps<T>);
        EXPECT_NEAR(gv.y, ov.y, 8 * eps<T>);
        EXPECT_LE(test::mat_diff(from_glm(glm::mat3_cast(g)), to_matrix(q)), 8 * eps<T>);
        EXPECT_EQ(from_glm(to_glm(to_matrix(q))), to_matrix(q));
        // GLM's quat(vec3(x, y, z)) is extrinsic xyz; eulerAngleXYZ is intrinsic XYZ.
        const T x = rng.angle<T>(), y = rng.angle<T>(), z = rng.angle<T>();
        EXPECT_LT(angular_distance(from_glm(glm::qua<T>(glm::vec<3, T>(x, y, z))),
                                   to_quat(EulerAngles<T>{{x, y, z}, extrinsic::xyz})),
                  32 * eps<T>);
        const glm::mat<4, 4, T> m4 = glm::eulerAngleXYZ(x, y, z);
        EXPECT_LE(
            test::mat_diff(from_glm(glm::mat<3, 3, T>(m4)), to_matrix(EulerAngles<T>{{x, y, z}, intrinsic::XYZ})),
            16 * eps<T>);
    }
}
