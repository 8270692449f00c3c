// The core is usable with long double (the accuracy suite's reference type).
#include <orient/orient.hpp>

#include <gtest/gtest.h>

#include <limits>

using namespace orient;

TEST(LongDouble, CoreWorks) {
    using T = long double;
    constexpr T e = std::numeric_limits<T>::epsilon();
    const auto q = normalize(Quat<T>::from_wxyz(1, 2, 3, 4));
    EXPECT_LE(std::fabs(norm(to_quat(to_matrix(q)) - q)), 4 * e);
    for (const auto& o : euler_order::all) {
        const auto r = to_euler(q, o);
        const auto back = to_quat(r.euler);
        const T d = std::fmin(norm(back - q), norm(back + q));
        EXPECT_LE(d, 8 * e) << to_string(o);
    }
    const auto s = slerp(q, Quat<T>::identity(), T(0.5));
    EXPECT_LE(std::fabs(norm(s) - 1), 4 * e);
    EXPECT_LE(norm(exp(log(q)) - q), 8 * e);
}
