// In checked builds (ORIENT_CHECKED: the debug and asan presets), documented preconditions
// abort with a message naming the function; NaN, which is passed through by design, does not.
// Only compiled into checked builds.
#include <orient/orient.hpp>

#include <gtest/gtest.h>

#include <limits>

using namespace orient;

TEST(CheckedDeathTest, NonUnitQuaternionsAreCaught) {
    GTEST_FLAG_SET(death_test_style, "threadsafe");
    const auto bad = Quat<double>::from_wxyz(1, 1, 0, 0);
    const auto id = Quat<double>::identity();
    EXPECT_DEATH((void)slerp(bad, id, 0.5), "slerp: inputs must be unit quaternions");
    EXPECT_DEATH((void)to_euler(bad, intrinsic::ZYX), "to_euler: q must be a unit quaternion");
    EXPECT_DEATH((void)rotate(bad, Vec3<double>{1, 0, 0}), "rotate");
    EXPECT_DEATH((void)to_axis_angle(bad), "to_axis_angle");
    EXPECT_DEATH((void)angular_distance(bad, id), "angular_distance");
    EXPECT_DEATH((void)to_quat(AxisAngle<double>{{0, 0, 2}, 1.0}), "axis must be a unit vector");
    EXPECT_DEATH((void)to_euler(id, EulerOrder{Axis::x, Axis::x, Axis::y, Frame::intrinsic}), "invalid Euler order");
    EXPECT_DEATH((void)lerp_euler(EulerAngles<double>{{0, 0, 0}, intrinsic::ZYX},
                                  EulerAngles<double>{{0, 0, 0}, intrinsic::XYZ}, 0.5),
                 "same convention");
}

TEST(CheckedDeathTest, NanPassesThrough) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    EXPECT_TRUE(std::isnan(slerp(Quat<double>::from_wxyz(nan, 0, 0, 0), Quat<double>::identity(), 0.5).w));
    // Data rounded to a few digits is within the loose bound.
    EXPECT_FALSE(std::isnan(to_euler(Quat<double>::from_wxyz(0.7071, 0, 0.7071, 0), intrinsic::ZYX).euler.angles[0]));
}
