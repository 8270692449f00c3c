// Checked is the build's property: a file that does not see ORIENT_CHECKED (undefined here
// before any header) still checks inline functions, as the compiled library checks its own.
// Only compiled into checked builds.
#undef ORIENT_CHECKED
#include <orient/orient.hpp>

#include <gtest/gtest.h>

using namespace orient;

TEST(CheckedDeathTest, TheBuildChecksInlineAndCompiledWhateverTheFileDefines) {
    GTEST_FLAG_SET(death_test_style, "threadsafe");
    const auto bad = Quat<double>::from_wxyz(1, 1, 0, 0);
    EXPECT_DEATH((void)rotate(bad, Vec3<double>{1, 0, 0}), "rotate: q must be a unit quaternion");  // inline
    EXPECT_DEATH((void)(bad * Vec3<double>{1, 0, 0}), "rotate: q must be a unit quaternion");  // inline, by operator
    EXPECT_DEATH((void)slerp(bad, Quat<double>::identity(), 0.5), "slerp: inputs must be unit quaternions");  // compiled
}
