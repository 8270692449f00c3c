// Euler conventions: parsing, the 24 orders, definitions (intrinsic = product in written
// order, extrinsic = reversed), conversions in both directions, ranges, gimbal lock.
#include "support/support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <iterator>
#include <set>
#include <utility>
#include <string>

using namespace orient;
using orient::test::eps;

TEST(EulerOrder, ParsesScipyStyleStrings) {
    const auto zyx = parse_euler_order("ZYX");
    ASSERT_TRUE(zyx.ok());
    EXPECT_EQ(*zyx, intrinsic::ZYX);
    EXPECT_EQ(zyx->frame, Frame::intrinsic);
    const auto ext = parse_euler_order("zyx");
    ASSERT_TRUE(ext.ok());
    EXPECT_EQ(ext->frame, Frame::extrinsic);
    EXPECT_EQ(ext->first, Axis::z);
    EXPECT_EQ(ext->third, Axis::x);
    EXPECT_TRUE(parse_euler_order("ZXZ")->is_proper());
    EXPECT_FALSE(parse_euler_order("ZXY")->is_proper());
}

TEST(EulerOrder, RejectsBadStringsWithReasons) {
    const auto bad = parse_euler_order("XXY");
    ASSERT_FALSE(bad.ok());
    EXPECT_NE(bad.error().message.find("consecutive axes must differ"), std::string::npos);
    EXPECT_NE(bad.error().message.find("'XXY'"), std::string::npos);
    EXPECT_EQ(bad.error().column, 2u);
    const auto letter = parse_euler_order("XWZ");
    ASSERT_FALSE(letter.ok());
    EXPECT_NE(letter.error().message.find("'W' is not an axis"), std::string::npos);
    EXPECT_EQ(letter.error().column, 2u);
    const auto mixed = parse_euler_order("ZyX");
    ASSERT_FALSE(mixed.ok());
    EXPECT_NE(mixed.error().message.find("mixes upper case"), std::string::npos);
    EXPECT_FALSE(parse_euler_order("ZY").ok());
    EXPECT_FALSE(parse_euler_order("").ok());
    EXPECT_FALSE(parse_euler_order("ZYXZ").ok());
    EXPECT_FALSE(parse_euler_order("zyy").ok());
}

TEST(EulerOrder, AllTwentyFourDistinctAndRoundTripAsText) {
    std::set<std::string> names;
    int proper = 0;
    for (const auto& o : euler_order::all) {
        EXPECT_TRUE(o.is_valid());
        const std::string s = to_string(o);
        names.insert(s);
        const auto back = parse_euler_order(s);
        ASSERT_TRUE(back.ok()) << s;
        EXPECT_EQ(*back, o);
        proper += o.is_proper();
        EXPECT_EQ(reversed(reversed(o)), o);
    }
    EXPECT_EQ(names.size(), 24u);
    EXPECT_EQ(proper, 12);
    EXPECT_EQ(to_string(reversed(intrinsic::XYZ)), "zyx");
}

template <class T>
class EulerTest : public ::testing::Test {};
using Types = ::testing::Types<float, double>;
TYPED_TEST_SUITE(EulerTest, Types);

template <class T>
Mat3<T> axis_rot(Axis a, T angle) {
    const Vec3<T> axis{a == Axis::x ? T(1) : T(0), a == Axis::y ? T(1) : T(0), a == Axis::z ? T(1) : T(0)};
    return to_matrix(AxisAngle<T>{axis, angle});
}

TYPED_TEST(EulerTest, DefinitionsOfIntrinsicAndExtrinsic) {
    using T = TypeParam;
    test::Random rng(10);
    for (const auto& o : euler_order::all) {
        for (int n = 0; n < 20; ++n) {
            const auto e = rng.euler<T>(o);
            const Mat3<T> m1 = axis_rot(o.first, e.angles[0]), m2 = axis_rot(o.second, e.angles[1]),
                          m3 = axis_rot(o.third, e.angles[2]);
            const Mat3<T> expect = o.frame == Frame::intrinsic ? m1 * m2 * m3 : m3 * m2 * m1;
            EXPECT_LE(test::mat_diff(to_matrix(e), expect), 8 * eps<T>) << to_string(o);
            EXPECT_LE(test::mat_diff(to_matrix(to_quat(e)), expect), 8 * eps<T>) << to_string(o);
            // XYZ(a, b, c) == zyx(c, b, a): the reversed order with reversed angles.
            const EulerAngles<T> rev{{e.angles[2], e.angles[1], e.angles[0]}, reversed(o)};
            EXPECT_LE(test::quat_diff(to_quat(rev), to_quat(e)), 4 * eps<T>) << to_string(o);
        }
    }
}

TYPED_TEST(EulerTest, RoundTripAllConventionsWithRanges) {
    using T = TypeParam;
    constexpr T pi = std::numbers::pi_v<T>;
    test::Random rng(11);
    for (const auto& o : euler_order::all) {
        for (int n = 0; n < 500; ++n) {
            const auto q = rng.unit_quat<T>();
            const auto r = to_euler(q, o);
            EXPECT_EQ(r.euler.order, o);
            const auto& a = r.euler.angles;
            EXPECT_GT(a[0], -pi);
            EXPECT_LE(a[0], pi);
            EXPECT_GT(a[2], -pi);
            EXPECT_LE(a[2], pi);
            if (o.is_proper()) {
                EXPECT_GE(a[1], T(0));
                EXPECT_LE(a[1], pi);
            } else {
                EXPECT_GE(a[1], -pi / 2);
                EXPECT_LE(a[1], pi / 2);
            }
            const T tol = (sizeof(T) == 4 ? 6 : 4) * eps<T>;
            EXPECT_LE(test::quat_diff(to_quat(r.euler), q), tol) << to_string(o);
            // Angles in range reproduce themselves (away from the lock).
            if (!r.gimbal_lock && std::fabs(std::sin(a[1] * (o.is_proper() ? 1 : 2))) > 0.1) {
                const auto again = to_euler(to_quat(r.euler), o);
                for (int i = 0; i < 3; ++i)
                    EXPECT_NEAR(std::remainder(again.euler.angles[size_t(i)] - a[size_t(i)], 2 * pi), 0, 200 * eps<T>)
                        << to_string(o);
            }
            // From the matrix too.
            EXPECT_LE(test::quat_diff(to_quat(to_euler(to_matrix(q), o).euler), q), 4 * tol) << to_string(o);
        }
    }
}

TYPED_TEST(EulerTest, KnownValues) {
    using T = TypeParam;
    constexpr T pi = std::numbers::pi_v<T>;
    // Intrinsic ZYX (yaw, pitch, roll) = (90°, 0, 0): a quarter turn about z.
    const auto q = to_quat(EulerAngles<T>{{pi / 2, 0, 0}, intrinsic::ZYX});
    EXPECT_NEAR(q.w, std::sqrt(T(0.5)), eps<T>);
    EXPECT_NEAR(q.z, std::sqrt(T(0.5)), eps<T>);
    // Intrinsic XYZ(90°, 90°, 0): first x, then about the new y.
    const Mat3<T> m = to_matrix(EulerAngles<T>{{pi / 2, pi / 2, 0}, intrinsic::XYZ});
    const Vec3<T> v = m * Vec3<T>{1, 0, 0};  // x → Ry: −z → Rx: y
    EXPECT_NEAR(v.x, 0, 4 * eps<T>);
    EXPECT_NEAR(v.y, 1, 4 * eps<T>);
    EXPECT_NEAR(v.z, 0, 4 * eps<T>);
    const auto r = to_euler(q, intrinsic::ZYX);
    EXPECT_NEAR(r.euler.angles[0], pi / 2, 4 * eps<T>);
    EXPECT_NEAR(r.euler.angles[1], 0, 4 * eps<T>);
    EXPECT_NEAR(r.euler.angles[2], 0, 4 * eps<T>);
    EXPECT_FALSE(r.gimbal_lock);
}

TYPED_TEST(EulerTest, GimbalLockFlaggedAndDeterministicInAllConventions) {
    using T = TypeParam;
    test::Random rng(12);
    const T tol = (sizeof(T) == 4 ? 6 : 4) * eps<T>;
    for (const auto& o : euler_order::all) {
        for (double mid : test::lock_angles(o)) {
            for (int n = 0; n < 50; ++n) {
                const EulerAngles<T> e{{rng.angle<T>(), T(mid), rng.angle<T>()}, o};
                const auto q = to_quat(e);
                for (GimbalZero z : {GimbalZero::third, GimbalZero::first}) {
                    const auto r = to_euler(q, o, z);
                    EXPECT_TRUE(r.gimbal_lock) << to_string(o) << " mid " << mid;
                    EXPECT_EQ(r.euler.angles[z == GimbalZero::third ? 2 : 0], T(0)) << to_string(o);
                    EXPECT_FALSE(std::signbit(r.euler.angles[z == GimbalZero::third ? 2 : 0]));
                    EXPECT_LE(test::quat_diff(to_quat(r.euler), q), tol) << to_string(o) << " mid " << mid;
                }
            }
            // Close to the lock (1e-3 rad) but not at it: not flagged, still exact.
            const EulerAngles<T> near{{T(0.3), T(mid + (mid > 0 ? -1e-3 : 1e-3)), T(-0.7)}, o};
            const auto r = to_euler(to_quat(near), o);
            EXPECT_FALSE(r.gimbal_lock) << to_string(o);
            EXPECT_LE(test::quat_diff(to_quat(r.euler), to_quat(near)), tol) << to_string(o);
        }
    }
}

TYPED_TEST(EulerTest, EulerToEulerBetweenAnyTwoConventions) {
    using T = TypeParam;
    test::Random rng(13);
    for (const auto& from : euler_order::all)
        for (const auto& to : euler_order::all) {
            const auto e = rng.euler<T>(from);
            const auto r = to_euler(e, to);
            EXPECT_EQ(r.euler.order, to);
            EXPECT_LE(test::quat_diff(to_quat(r.euler), to_quat(e)), 12 * eps<T>)
                << to_string(from) << " -> " << to_string(to);
        }
    // Intrinsic XYZ(a,b,c) is extrinsic zyx(c,b,a) exactly.
    const EulerAngles<T> e{{T(0.1), T(0.2), T(0.3)}, intrinsic::XYZ};
    const auto r = to_euler(e, extrinsic::zyx);
    EXPECT_NEAR(r.euler.angles[0], T(0.3), 8 * eps<T>);
    EXPECT_NEAR(r.euler.angles[1], T(0.2), 8 * eps<T>);
    EXPECT_NEAR(r.euler.angles[2], T(0.1), 8 * eps<T>);
}

TYPED_TEST(EulerTest, NanInNanOut) {
    using T = TypeParam;
    const T nan = std::numeric_limits<T>::quiet_NaN();
    for (const auto& o : euler_order::all) {
        const auto r = to_euler(Quat<T>::from_wxyz(nan, 0, 0, 0), o);
        EXPECT_TRUE(std::isnan(r.euler.angles[0]) || std::isnan(r.euler.angles[1]) || std::isnan(r.euler.angles[2]));
        EXPECT_TRUE(std::isnan(to_quat(EulerAngles<T>{{nan, 0, 0}, o}).w));
    }
}

TYPED_TEST(EulerTest, WrapAngle) {
    using T = TypeParam;
    constexpr T pi = std::numbers::pi_v<T>;
    EXPECT_EQ(wrap_angle(pi), pi);
    EXPECT_EQ(wrap_angle(-pi), pi);
    EXPECT_EQ(wrap_angle(T(0.5)), T(0.5));
    EXPECT_NEAR(wrap_angle(T(0.5) + 2 * pi), T(0.5), 4 * eps<T>);
    EXPECT_NEAR(wrap_angle(T(-0.5) - 20 * pi), T(-0.5), 64 * eps<T>);
    EXPECT_NEAR(wrap_angle(T(3 * pi)), pi, 8 * eps<T>);
    EXPECT_TRUE(std::isnan(wrap_angle(std::numeric_limits<T>::infinity())));
    test::Random rng(14);
    for (int n = 0; n < 1000; ++n) {
        const T a = T(rng.uniform(-100, 100));
        const T w = wrap_angle(a);
        EXPECT_GT(w, -pi);
        EXPECT_LE(w, pi);
        EXPECT_NEAR(std::sin(w), std::sin(a), 64 * eps<T>);
        EXPECT_NEAR(std::cos(w), std::cos(a), 64 * eps<T>);
    }
}

TEST(EulerNames, AllTwentyFourAreNamedAndEachIsItsStringForm) {
    // intrinsic::YXZ did not exist (7 of the 24 had names); each name is its parse_euler_order
    // string, and the 24 are distinct and are euler_order::all.
    const std::pair<EulerOrder, const char*> named[] = {
        {intrinsic::XYZ, "XYZ"}, {intrinsic::XZY, "XZY"}, {intrinsic::YXZ, "YXZ"}, {intrinsic::YZX, "YZX"},
        {intrinsic::ZXY, "ZXY"}, {intrinsic::ZYX, "ZYX"}, {intrinsic::XYX, "XYX"}, {intrinsic::XZX, "XZX"},
        {intrinsic::YXY, "YXY"}, {intrinsic::YZY, "YZY"}, {intrinsic::ZXZ, "ZXZ"}, {intrinsic::ZYZ, "ZYZ"},
        {extrinsic::xyz, "xyz"}, {extrinsic::xzy, "xzy"}, {extrinsic::yxz, "yxz"}, {extrinsic::yzx, "yzx"},
        {extrinsic::zxy, "zxy"}, {extrinsic::zyx, "zyx"}, {extrinsic::xyx, "xyx"}, {extrinsic::xzx, "xzx"},
        {extrinsic::yxy, "yxy"}, {extrinsic::yzy, "yzy"}, {extrinsic::zxz, "zxz"}, {extrinsic::zyz, "zyz"}};
    for (std::size_t i = 0; i < std::size(named); ++i) {
        const auto& [order, text] = named[i];
        EXPECT_EQ(*parse_euler_order(text), order) << text;
        EXPECT_EQ(to_string(order), text);
        EXPECT_EQ(order.frame, i < 12 ? Frame::intrinsic : Frame::extrinsic) << text;
        EXPECT_NE(std::find(euler_order::all.begin(), euler_order::all.end(), order), euler_order::all.end()) << text;
        for (std::size_t j = 0; j < i; ++j) EXPECT_NE(named[j].first, order) << text << " and " << named[j].second;
    }
    // Extrinsic xyz is intrinsic ZYX with the angles reversed (Maya's and Blender's "XYZ").
    const Quat<double> a = to_quat(EulerAngles<double>{{0.1, 0.2, 0.3}, extrinsic::xyz});
    const Quat<double> b = to_quat(EulerAngles<double>{{0.3, 0.2, 0.1}, intrinsic::ZYX});
    EXPECT_LT(angular_distance(a, b), 1e-15);
}

TEST(EulerNames, AResultIsIndexedWithoutReachingThroughIt) {
    // to_euler(q, o)[1] and .angles() are the angles of .euler, for every order.
    test::Random rng(28);
    for (const EulerOrder order : euler_order::all)
        for (int n = 0; n < 20; ++n) {
            const auto r = to_euler(rng.unit_quat<double>(), order);
            const auto [a, b, c] = r.angles();
            EXPECT_EQ(a, r.euler.angles[0]);
            EXPECT_EQ(r[1], r.euler.angles[1]);
            EXPECT_EQ(b, r[1]);
            EXPECT_EQ(c, r.euler[2]);
            EulerAngles<double> e = r.euler;
            e[2] = 0.5;
            EXPECT_EQ(e.angles[2], 0.5);
        }
}
