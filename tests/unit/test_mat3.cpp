// Mat3 (mat3.hpp): row-major storage, column-vector products, transpose, determinant, columns.
#include <orient/mat3.hpp>

#include <gtest/gtest.h>

#include "support/support.hpp"

using namespace orient;

template <class T>
class Mat3Test : public ::testing::Test {};
using Mat3Types = ::testing::Types<float, double>;
TYPED_TEST_SUITE(Mat3Test, Mat3Types);

TYPED_TEST(Mat3Test, RowMajorForColumnVectors) {
    using T = TypeParam;
    constexpr auto m = Mat3<T>::from_rows(1, 2, 3, 4, 5, 6, 7, 8, 10);
    static_assert(m(0, 1) == T(2) && m(1, 0) == T(4) && m.data[5] == T(6));  // m(row, col) = data[3 row + col]
    // M v: row r of M dotted with v.
    EXPECT_EQ((m * Vec3<T>{1, 0, 0}), (Vec3<T>{1, 4, 7}));  // the first column
    EXPECT_EQ((m * Vec3<T>{1, 1, 1}), (Vec3<T>{6, 15, 25}));
    EXPECT_EQ(column(m, 2), (Vec3<T>{3, 6, 10}));
    EXPECT_EQ(transpose(m), Mat3<T>::from_rows(1, 4, 7, 2, 5, 8, 3, 6, 10));
    EXPECT_EQ(determinant(m), T(-3));
    EXPECT_EQ(determinant(Mat3<T>::identity()), T(1));
    EXPECT_EQ(m * Mat3<T>::identity(), m);
    EXPECT_EQ(Mat3<T>::identity() * m, m);
}

TYPED_TEST(Mat3Test, ProductsComposeAsColumnVectorsDo) {
    using T = TypeParam;
    test::Random rng;
    for (int k = 0; k < 100; ++k) {
        Mat3<T> a, b;
        for (auto& x : a.data) x = T(rng.uniform(-2, 2));
        for (auto& x : b.data) x = T(rng.uniform(-2, 2));
        const Vec3<T> v{T(rng.uniform(-1, 1)), T(rng.uniform(-1, 1)), T(rng.uniform(-1, 1))};
        // (A B) v = A (B v), and (A B)ᵀ = Bᵀ Aᵀ, det(A B) = det A det B — to rounding.
        const Vec3<T> d = (a * b) * v - a * (b * v);
        EXPECT_LT(norm(d), T(64) * test::eps<T>);
        const Mat3<T> e = transpose(a * b), f = transpose(b) * transpose(a);
        for (int i = 0; i < 9; ++i)
            EXPECT_NEAR(double(e.data[size_t(i)]), double(f.data[size_t(i)]), 64 * double(test::eps<T>));
        EXPECT_NEAR(double(determinant(a * b)), double(determinant(a)) * double(determinant(b)),
                    2048 * double(test::eps<T>));
    }
}
