// Uniform random rotations (random.hpp): unit, canonical (w ≥ 0), and distributed as the Haar
// measure says — checked on moments that a non-uniform sampler (normalised uniform cube,
// uniform Euler angles) gets wrong.
#include <orient/axis_angle.hpp>
#include <orient/random.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "support/support.hpp"

using namespace orient;

TEST(RandomRotation, UnitAndUniform) {
    std::mt19937_64 g(20261217);
    const int n = 200000;
    double sum_w = 0, sum_w2 = 0, sum_x2 = 0, sum_angle = 0, sum_cos = 0, worst_norm = 0;
    int negative_w = 0;
    for (int k = 0; k < n; ++k) {
        const Quat<double> q = random_rotation<double>(g);
        worst_norm = std::max(worst_norm, std::fabs(norm(q) - 1));
        sum_w += q.w, sum_w2 += q.w * q.w, sum_x2 += q.x * q.x;
        negative_w += q.w < 0;
        const double angle = to_axis_angle(q).angle;  // in [0, π]
        sum_angle += angle, sum_cos += std::cos(angle);
    }
    EXPECT_LE(worst_norm, test::eps<double>);
    // Uniform on the 3-sphere folded onto w ≥ 0: E[w] = E|w| = 4/(3π), E[w²] = E[x²] = ¼.
    const double tol = 5 / std::sqrt(double(n));  // five standard errors, or less
    EXPECT_NEAR(sum_w / n, 4 / (3 * std::numbers::pi), tol);
    EXPECT_NEAR(sum_w2 / n, 0.25, tol);
    EXPECT_NEAR(sum_x2 / n, 0.25, tol);
    EXPECT_EQ(negative_w, 0);
    // The rotation angle has density (1 − cos θ)/π on [0, π]: E[θ] = π/2 + 2/π, E[cos θ] = −½.
    EXPECT_NEAR(sum_angle / n, std::numbers::pi / 2 + 2 / std::numbers::pi, 2 * tol);
    EXPECT_NEAR(sum_cos / n, -0.5, tol);
}

TEST(RandomRotation, FloatIsUnitAndTheSeedRepeats) {
    std::mt19937 a(7), b(7);
    for (int k = 0; k < 1000; ++k) {
        const Quat<float> q = random_rotation<float>(a);
        EXPECT_NEAR(double(norm(q)), 1.0, 2 * double(test::eps<float>));
        EXPECT_EQ(q, random_rotation<float>(b));
    }
}
