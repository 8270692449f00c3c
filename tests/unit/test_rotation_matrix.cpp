// Matrices: quaternion ↔ matrix (accurate and fast), 180° cases, is_rotation, orthonormalize.
#include "support/support.hpp"

#include <gtest/gtest.h>

using namespace orient;
using orient::test::eps;

template <class T>
class MatrixTest : public ::testing::Test {};
using Types = ::testing::Types<float, double>;
TYPED_TEST_SUITE(MatrixTest, Types);

TYPED_TEST(MatrixTest, Mat3Basics) {
    using T = TypeParam;
    const auto m = Mat3<T>::from_rows(1, 2, 3, 4, 5, 6, 7, 8, 10);
    EXPECT_EQ(m(1, 2), T(6));
    EXPECT_EQ(m.data[5], T(6));
    EXPECT_EQ(transpose(m)(2, 1), T(6));
    EXPECT_EQ(determinant(m), T(-3));
    EXPECT_EQ(m * Mat3<T>::identity(), m);
    const Vec3<T> v = m * Vec3<T>{1, 0, 0};
    EXPECT_EQ(v, (Vec3<T>{1, 4, 7}));
    EXPECT_EQ(column(m, 1), (Vec3<T>{2, 5, 8}));
}

TYPED_TEST(MatrixTest, QuaternionRoundTrip) {
    using T = TypeParam;
    test::Random rng(20);
    for (int n = 0; n < 2000; ++n) {
        const auto q = rng.unit_quat<T>();
        const auto m = to_matrix(q);
        EXPECT_TRUE(is_rotation(m, 16 * eps<T>));  // measured max 12 ε over 10⁵ inputs
        const auto back = to_quat(m);
        EXPECT_GE(back.w, T(0));
        EXPECT_LE(test::quat_diff(back, q), 3 * eps<T>);
        EXPECT_LE(test::quat_diff(to_quat_fast(m), q), 4 * eps<T>);
        EXPECT_LE(std::fabs(norm(back) - 1), 2 * eps<T>);
    }
}

TYPED_TEST(MatrixTest, ExactlyAndNearlyHalfTurns) {
    using T = TypeParam;
    test::Random rng(21);
    for (int n = 0; n < 500; ++n) {
        const Vec3<T> axis = rng.unit_vec<T>();
        for (T delta : {T(0), T(1e-7), T(-1e-7), T(1e-4)}) {
            const auto q = normalize(Quat<T>::from_scalar_vector(delta, axis));
            const auto m = to_matrix(q);
            EXPECT_LE(test::quat_diff(to_quat(m), q), 3 * eps<T>) << "delta " << delta;
            EXPECT_LE(test::quat_diff(to_quat_fast(m), q), 4 * eps<T>) << "delta " << delta;
        }
    }
    // Exact half turns about the coordinate axes and a diagonal.
    const auto hx = Mat3<T>::from_rows(1, 0, 0, 0, -1, 0, 0, 0, -1);
    EXPECT_EQ(to_quat(hx), Quat<T>::from_wxyz(0, 1, 0, 0));
    const auto hz = Mat3<T>::from_rows(-1, 0, 0, 0, -1, 0, 0, 0, 1);
    EXPECT_EQ(to_quat(hz), Quat<T>::from_wxyz(0, 0, 0, 1));
    const auto hxy = Mat3<T>::from_rows(0, 1, 0, 1, 0, 0, 0, 0, -1);  // π about (1,1,0)/√2
    EXPECT_LE(test::quat_diff(to_quat(hxy), Quat<T>::from_wxyz(0, std::sqrt(T(0.5)), std::sqrt(T(0.5)), 0)), eps<T>);
    EXPECT_EQ(to_quat(Mat3<T>::identity()), Quat<T>::identity());
}

TYPED_TEST(MatrixTest, IsRotation) {
    using T = TypeParam;
    EXPECT_TRUE(is_rotation(Mat3<T>::identity(), T(0)));
    EXPECT_FALSE(is_rotation(Mat3<T>::from_rows(-1, 0, 0, 0, 1, 0, 0, 0, 1), T(0.1)));  // reflection
    EXPECT_FALSE(is_rotation(Mat3<T>::from_rows(2, 0, 0, 0, 1, 0, 0, 0, 1), T(0.1)));
    EXPECT_TRUE(is_rotation(Mat3<T>::from_rows(T(1.001), 0, 0, 0, 1, 0, 0, 0, 1), T(0.01)));
    EXPECT_FALSE(is_rotation(Mat3<T>::from_rows(T(1.001), 0, 0, 0, 1, 0, 0, 0, 1), T(0.001)));
    const T nan = std::numeric_limits<T>::quiet_NaN();
    EXPECT_FALSE(is_rotation(Mat3<T>::from_rows(nan, 0, 0, 0, 1, 0, 0, 0, 1), T(1)));
    EXPECT_NEAR(orthonormality_error(Mat3<T>::from_rows(2, 0, 0, 0, 1, 0, 0, 0, 1)), T(3), eps<T>);
}

TYPED_TEST(MatrixTest, OrthonormalizeFindsNearestRotation) {
    using T = TypeParam;
    test::Random rng(22);
    for (int n = 0; n < 300; ++n) {
        const auto q = rng.unit_quat<T>();
        Mat3<T> m = to_matrix(q);
        // Noise, and a uniform scale: the polar factor ignores the scale.
        const T scale = T(rng.uniform(0.5, 3));
        for (auto& v : m.data) v = scale * (v + T(rng.uniform(-1e-3, 1e-3)));
        const auto r = orthonormalize(m);
        ASSERT_TRUE(r);
        EXPECT_LE(orthonormality_error(r.rotation), 8 * eps<T>);
        EXPECT_GT(determinant(r.rotation), T(0));
        EXPECT_LE(angular_distance(to_quat(r.rotation), q), T(4e-3));
        // The polar factor R of m makes Rᵀm symmetric.
        const Mat3<T> s = transpose(r.rotation) * m;
        EXPECT_LE(test::mat_diff(s, transpose(s)), 64 * eps<T> * scale);
    }
    // A rotation is its own nearest rotation.
    const auto q = rng.unit_quat<T>();
    EXPECT_LE(test::mat_diff(orthonormalize(to_matrix(q)).rotation, to_matrix(q)), 4 * eps<T>);
}

TYPED_TEST(MatrixTest, OrthonormalizeReportsReflectionsAndSingularities) {
    using T = TypeParam;
    const auto refl = orthonormalize(Mat3<T>::from_rows(-1, 0, 0, 0, 1, 0, 0, 0, 1));
    EXPECT_FALSE(refl);
    EXPECT_EQ(refl.status, OrthonormalizeStatus::reflection);
    EXPECT_EQ(orthonormalize(Mat3<T>::from_rows(1, 0, 0, 0, 1, 0, 0, 0, 0)).status, OrthonormalizeStatus::singular);
    EXPECT_EQ(orthonormalize(Mat3<T>{}).status, OrthonormalizeStatus::singular);
    EXPECT_EQ(orthonormalize(Mat3<T>::from_rows(1, 2, 3, 2, 4, 6, 0, 0, 1)).status, OrthonormalizeStatus::singular);
    const T inf = std::numeric_limits<T>::infinity();
    EXPECT_EQ(orthonormalize(Mat3<T>::from_rows(inf, 0, 0, 0, 1, 0, 0, 0, 1)).status, OrthonormalizeStatus::singular);
}
