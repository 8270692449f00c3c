// The three matrices of the lecture orient started from, written for row vectors
// (v' = v M): orient's column-vector matrices, transposed, must equal them at random points.
#include "support/support.hpp"

#include <gtest/gtest.h>

using namespace orient;
using orient::test::eps;

template <class T>
class LectureTest : public ::testing::Test {};
using Types = ::testing::Types<float, double>;
TYPED_TEST_SUITE(LectureTest, Types);

TYPED_TEST(LectureTest, EulerProductAboutFixedAxes) {
    using T = TypeParam;
    test::Random rng(60);
    for (int n = 0; n < 500; ++n) {
        const T x = rng.angle<T>(), y = rng.angle<T>(), z = rng.angle<T>();
        const T cx = std::cos(x), sx = std::sin(x), cy = std::cos(y), sy = std::sin(y), cz = std::cos(z),
                sz = std::sin(z);
        // Row vectors: v' = v Rx Ry Rz, x applied first, all about fixed world axes.
        const auto lecture = Mat3<T>::from_rows(cy * cz, cy * sz, -sy,  //
                                                sx * sy * cz - cx * sz, sx * sy * sz + cx * cz, sx * cy,  //
                                                cx * sy * cz + sx * sz, cx * sy * sz - sx * cz, cx * cy);
        // In orient: extrinsic xyz(x, y, z) = Rz(z) Ry(y) Rx(x) for column vectors.
        const EulerAngles<T> e{{x, y, z}, extrinsic::xyz};
        EXPECT_LE(test::mat_diff(transpose(to_matrix(e)), lecture), 8 * eps<T>);
        EXPECT_LE(test::mat_diff(transpose(to_matrix(to_quat(e))), lecture), 8 * eps<T>);
        // And the same as intrinsic ZYX(z, y, x).
        EXPECT_LE(test::mat_diff(transpose(to_matrix(EulerAngles<T>{{z, y, x}, intrinsic::ZYX})), lecture),
                  8 * eps<T>);
    }
}

TYPED_TEST(LectureTest, AxisAngleMatrix) {
    using T = TypeParam;
    test::Random rng(61);
    for (int n = 0; n < 500; ++n) {
        const Vec3<T> a = rng.unit_vec<T>();
        const T th = rng.angle<T>();
        const T c = std::cos(th), s = std::sin(th), ax = a.x, ay = a.y, az = a.z;
        const auto lecture =
            Mat3<T>::from_rows(ax * ax + c * (1 - ax * ax), ax * ay * (1 - c) + az * s, ax * az * (1 - c) - ay * s,  //
                               ax * ay * (1 - c) - az * s, ay * ay + c * (1 - ay * ay), ay * az * (1 - c) + ax * s,  //
                               ax * az * (1 - c) + ay * s, ay * az * (1 - c) - ax * s, az * az + c * (1 - az * az));
        EXPECT_LE(test::mat_diff(transpose(to_matrix(AxisAngle<T>{a, th})), lecture), 8 * eps<T>);
        EXPECT_LE(test::mat_diff(transpose(to_matrix(to_quat(AxisAngle<T>{a, th}))), lecture), 8 * eps<T>);
    }
}

TYPED_TEST(LectureTest, UnitQuaternionMatrix) {
    using T = TypeParam;
    test::Random rng(62);
    for (int n = 0; n < 500; ++n) {
        const auto q = rng.unit_quat<T>();
        // The lecture's formula holds for exactly unit quaternions: evaluate it in long double
        // on q normalised there, so that it is the exact rotation q denotes.
        using L = long double;
        const auto ql = normalize(Quat<L>::from_wxyz(q.w, q.x, q.y, q.z));
        const L q0 = ql.w, q1 = ql.x, q2 = ql.y, q3 = ql.z;  // q0 is the scalar part
        const auto lecture_l =
            Mat3<L>::from_rows(1 - 2 * q2 * q2 - 2 * q3 * q3, 2 * q1 * q2 + 2 * q0 * q3, 2 * q1 * q3 - 2 * q0 * q2,  //
                               2 * q1 * q2 - 2 * q0 * q3, 1 - 2 * q1 * q1 - 2 * q3 * q3, 2 * q2 * q3 + 2 * q0 * q1,  //
                               2 * q1 * q3 + 2 * q0 * q2, 2 * q2 * q3 - 2 * q0 * q1, 1 - 2 * q1 * q1 - 2 * q2 * q2);
        Mat3<T> lecture;
        for (unsigned i = 0; i < 9; ++i) lecture.data[i] = T(lecture_l.data[i]);
        EXPECT_LE(test::mat_diff(transpose(to_matrix(q)), lecture), 4 * eps<T>);
        // Row-vector use: v M_lecture equals orient's R v.
        const Vec3<T> v = rng.unit_vec<T>();
        const Vec3<T> row{v.x * lecture(0, 0) + v.y * lecture(1, 0) + v.z * lecture(2, 0),
                          v.x * lecture(0, 1) + v.y * lecture(1, 1) + v.z * lecture(2, 1),
                          v.x * lecture(0, 2) + v.y * lecture(1, 2) + v.z * lecture(2, 2)};
        const Vec3<T> col = rotate(q, v);
        EXPECT_NEAR(row.x, col.x, 8 * eps<T>);
        EXPECT_NEAR(row.y, col.y, 8 * eps<T>);
        EXPECT_NEAR(row.z, col.z, 8 * eps<T>);
    }
}
