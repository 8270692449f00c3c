// The private elementary functions of src/numeric.hpp that float results (and double atan2) are
// computed with: their stated error bounds against long double, and IEEE special cases against libm.
#include "numeric.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

namespace {

using namespace orient::detail;

constexpr long double kPi = std::numbers::pi_v<long double>;

TEST(NumericForFloat, SineAndCosineWithinTheirTruncationBounds) {
    // Sine relative error below 7·10⁻¹⁰ (the series' truncation at π/2), cosine absolute
    // below 7·10⁻¹¹, on a dense grid of [−π/2, π/2] and at its ends.
    double worst_sin = 0, worst_cos = 0;
    const int n = 400000;
    for (int i = -n; i <= n; ++i) {
        const double x = double(kPi / 2 * i / n);
        double s, c;
        sin_cos_for_float(x, s, c);
        EXPECT_EQ(s, sin_for_float(x));
        if (x != 0) worst_sin = std::max(worst_sin, double(std::fabs((s - sinl(x)) / sinl(x))));
        worst_cos = std::max(worst_cos, double(std::fabs(c - cosl(x))));
    }
    std::printf("[orient] numeric: sine series largest relative error %.2e, cosine absolute %.2e\n", worst_sin,
                worst_cos);
    EXPECT_LT(worst_sin, 7e-10);
    EXPECT_LT(worst_cos, 7e-11);
    double s, c;
    sin_cos_for_float(0.0, s, c);
    EXPECT_EQ(s, 0.0);
    EXPECT_EQ(c, 1.0);
}

TEST(NumericForFloat, SincSeriesWithinItsTruncationBound) {
    // sin x / x from x² alone: relative error below 7·10⁻¹⁰ on [0, π/2] (the truncation,
    // largest at π/2), exactly 1 at 0.
    double worst = 0;
    const int n = 400000;
    for (int i = 1; i <= n; ++i) {
        const long double x = kPi / 2 * i / n;
        const double x2 = double(x * x);
        worst = std::max(worst, double(std::fabs((sinc_series(x2) - sinl(x) / x) / (sinl(x) / x))));
    }
    std::printf("[orient] numeric: sinc series largest relative error %.2e\n", worst);
    EXPECT_LT(worst, 7e-10);
    EXPECT_EQ(sinc_series(0.0), 1.0);
}

TEST(NumericForFloat, CosineAndSincOfALengthOnBothSidesOfHalfPi) {
    // Up to π/2 from the series in θ² (no square root), beyond from θ; float results within
    // one rounding of the long double values either way, and 1, 1 at the zero vector.
    std::mt19937_64 g(11);
    std::normal_distribution<double> nd;
    std::uniform_real_distribution<double> len(0, 3);
    int beyond = 0;
    for (int i = 0; i < 100000; ++i) {
        const double a = nd(g), b = nd(g), c = nd(g), l = len(g) / std::sqrt(a * a + b * b + c * c);
        const float x = float(a * l), y = float(b * l), z = float(c * l);
        const long double lx = x, ly = y, lz = z, theta = sqrtl(lx * lx + ly * ly + lz * lz);
        beyond += theta > kPi / 2;
        float co, si;
        cos_sinc_of_length(x, y, z, co, si);
        const float eps = std::numeric_limits<float>::epsilon();
        EXPECT_LE(std::fabs(co - cosl(theta)), 0.51 * eps) << theta;
        EXPECT_LE(std::fabs(si - sinl(theta) / theta), 0.51 * eps * (sinl(theta) / theta)) << theta;
    }
    EXPECT_GT(beyond, 10000);
    float co, si;
    cos_sinc_of_length(0.f, 0.f, 0.f, co, si);
    EXPECT_EQ(co, 1.f);
    EXPECT_EQ(si, 1.f);
}

TEST(NumericForFloat, BeyondHalfPiTheLibraryFunctionsAnswer) {
    for (const double x : {1.5708, -1.6, 3.0, -3.14159, 100.0, 1e9}) {
        double s, c;
        sin_cos_any_for_float(x, s, c);
        EXPECT_EQ(s, std::sin(x)) << x;
        EXPECT_EQ(c, std::cos(x)) << x;
        EXPECT_EQ(sin_for_float(x), std::sin(x)) << x;
    }
    double s, c;
    sin_cos_any_for_float(std::numeric_limits<double>::quiet_NaN(), s, c);
    EXPECT_TRUE(std::isnan(s) && std::isnan(c));
}

TEST(NumericForFloat, ArctangentOfTheUnitIntervalWithinItsFit) {
    double worst = 0;
    const int n = 400000;
    for (int i = 1; i <= n; ++i) {
        const double r = double(i) / n;
        worst = std::max(worst, double(std::fabs((atan_unit_for_float(r) - atanl(r)) / atanl(r))));
    }
    std::printf("[orient] numeric: atan polynomial largest relative error %.2e\n", worst);
    EXPECT_LT(worst, 4.5e-10);  // scripts/fit_atan.py
    EXPECT_EQ(atan_unit_for_float(0.0), 0.0);
}

TEST(NumericForFloat, Atan2InEveryOctantAndScale) {
    std::mt19937_64 g(7);
    std::uniform_real_distribution<double> u(-1, 1);
    std::uniform_int_distribution<int> e(-60, 60);
    double worst = 0;
    for (int i = 0; i < 200000; ++i) {
        const double y = std::ldexp(u(g), e(g)), x = std::ldexp(u(g), e(g));
        if (y == 0 && x == 0) continue;
        const long double want = atan2l(y, x);
        worst = std::max(worst, double(std::fabs((atan2_for_float(y, x) - want) / want)));
    }
    std::printf("[orient] numeric: atan2 largest relative error %.2e\n", worst);
    EXPECT_LT(worst, 1e-9);
    // On the axes exactly (the polynomial of 0 is 0); on the diagonal within the bound.
    EXPECT_NEAR(atan2_for_float(1.0, 1.0), std::numbers::pi / 4, 1e-9);
    EXPECT_NEAR(atan2_for_float(-2.0, -2.0), -3 * std::numbers::pi / 4, 3e-9);
    EXPECT_EQ(atan2_for_float(1.0, 0.0), std::numbers::pi / 2);
    EXPECT_EQ(atan2_for_float(0.0, -1.0), std::numbers::pi);
    EXPECT_EQ(atan2_for_float(-0.0, -1.0), -std::numbers::pi);
}

TEST(NumericForFloat, Atan2OverItsFirstArgumentInTheFirstQuadrant) {
    // atan2(y, x)/y for x, y ≥ 0 with one division: relative error below 10⁻⁹ across 120
    // binades, on both sides of the diagonal, and 1/x at y = 0.
    std::mt19937_64 g(8);
    std::uniform_real_distribution<double> u(0, 1);
    std::uniform_int_distribution<int> e(-60, 60);
    double worst = 0;
    int above = 0;
    for (int i = 0; i < 200000; ++i) {
        const double y = std::ldexp(u(g), e(g)), x = std::ldexp(u(g), e(g));
        if (y == 0) continue;
        above += y > x;
        const long double want = atan2l(y, x) / y;
        worst = std::max(worst, double(std::fabs((atan2_over_y_for_float(y, x) - want) / want)));
    }
    std::printf("[orient] numeric: atan2(y, x)/y largest relative error %.2e\n", worst);
    EXPECT_LT(worst, 1e-9);
    EXPECT_GT(above, 50000);
    EXPECT_NEAR(atan2_over_y_for_float(0.0, 0.5), 2.0, 2e-9);
    EXPECT_NEAR(atan2_over_y_for_float(1.0, 0.0), std::numbers::pi / 2, 1e-9);
}

TEST(NumericForFloat, Atan2SpecialCasesAreLibms) {
    const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
    const double values[] = {0.0, -0.0, 1.0, -1.0, 1e-300, -1e300, inf, -inf, nan};
    for (const double y : values)
        for (const double x : values) {
            const double got = atan2_for_float(y, x), want = std::atan2(y, x);
            if (std::isnan(want)) {
                EXPECT_TRUE(std::isnan(got)) << y << ", " << x;
            } else {
                // Finite, non-zero pairs are within the stated error; the rest are libm's exactly.
                const bool special = !std::isfinite(y) || !std::isfinite(x) || (y == 0 && x == 0);
                if (special) {
                    EXPECT_EQ(got, want) << y << ", " << x;
                } else {
                    EXPECT_NEAR(got, want, 1e-9 * std::fabs(want)) << y << ", " << x;
                }
                EXPECT_EQ(std::signbit(got), std::signbit(want)) << y << ", " << x;
            }
        }
}

// Error of a double against a long double reference, in ulps of the reference.
double ulps(double got, long double want) {
    int exponent;
    std::frexp(double(want), &exponent);
    return double(std::fabs(got - want) / std::ldexp(1.0L, exponent - 53));
}

TEST(NumericForDouble, Atan2WithinThreeQuartersOfAnUlp) {
    // Every octant and scale; ratios on both sides of the table's edges (2⁻⁸ and 2⁻²⁷, where the
    // method changes, and each entry's start) and near the diagonal, where the octant turns.
    std::mt19937_64 g(9);
    std::uniform_real_distribution<double> u(-1, 1);
    std::uniform_int_distribution<int> e(-40, 40), small(0, 45);
    double worst = 0, sum = 0;
    int count = 0;
    const auto check = [&](double y, double x) {
        const double err = ulps(atan2_double(y, x), atan2l(y, x));
        worst = std::max(worst, err), sum += err * err, ++count;
    };
    for (int i = 0; i < 400000; ++i) {
        check(std::ldexp(u(g), e(g)), std::ldexp(u(g), e(g)));
        const double x = u(g);
        check(x * std::ldexp(u(g), -small(g)), x);  // small ratios
        check(x * (1 + std::ldexp(u(g), -small(g))), x);  // near the diagonal
        check(x, x * std::ldexp(1 + std::ldexp(u(g), -40), -(i % 9)));  // at 2⁻ᵏ, a table edge
    }
    std::printf("[orient] numeric: double atan2 largest error %.3f ulp, rms %.3f\n", worst, std::sqrt(sum / count));
    EXPECT_LT(worst, 0.75);
    // Exact where the value is a representable constant's rounding: the axes and the diagonal.
    EXPECT_EQ(atan2_double(1.0, 0.0), std::numbers::pi / 2);
    EXPECT_EQ(atan2_double(-3.0, 0.0), -std::numbers::pi / 2);
    EXPECT_EQ(atan2_double(0.0, -1.0), std::numbers::pi);
    EXPECT_EQ(atan2_double(-0.0, -1.0), -std::numbers::pi);
    EXPECT_EQ(atan2_double(2.0, 2.0), std::numbers::pi / 4);
    EXPECT_EQ(atan2_double(-2.0, -2.0), -3 * std::numbers::pi / 4);
}

TEST(NumericForDouble, Atan2SpecialCasesAndExtremeScalesAreLibms) {
    const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
    const double values[] = {0.0, -0.0, 1.0, -1.0, 1e-300, -1e300, 4.9e-324, inf, -inf, nan};
    for (const double y : values)
        for (const double x : values) {
            const double got = atan2_double(y, x), want = std::atan2(y, x);
            if (std::isnan(want)) {
                EXPECT_TRUE(std::isnan(got)) << y << ", " << x;
            } else {
                EXPECT_LT(ulps(got, atan2l(y, x)), 0.75) << y << ", " << x;
                EXPECT_EQ(std::signbit(got), std::signbit(want)) << y << ", " << x;
            }
        }
}

TEST(NumericForDouble, SineAndCosineWithinTheirBounds) {
    // Small arguments (the table's first entry, where the sine's relative error counts) and the
    // whole range of the table, both signs.
    std::mt19937_64 g(10);
    std::uniform_real_distribution<double> u(-101.5 / 64, 101.5 / 64);
    double sin_abs = 0, cos_abs = 0, sin_rel = 0, cos_rel = 0;
    for (int i = 0; i < 1000000; ++i) {
        const double x = i % 4 == 0 ? std::ldexp(u(g), -(i % 60)) : u(g);
        double s, c;
        sin_cos_double(x, s, c);
        const long double want_s = sinl(x), want_c = cosl(x);
        sin_abs = std::max(sin_abs, double(std::fabs(s - want_s) / 0x1p-53L));
        cos_abs = std::max(cos_abs, double(std::fabs(c - want_c) / 0x1p-53L));
        if (x != 0) sin_rel = std::max(sin_rel, ulps(s, want_s));
        if (std::fabs(x) <= 1.5) cos_rel = std::max(cos_rel, ulps(c, want_c));
        double s_neg, c_neg;
        sin_cos_double(-x, s_neg, c_neg);
        ASSERT_EQ(s_neg, -s) << x;  // odd and even exactly
        ASSERT_EQ(c_neg, c) << x;
    }
    std::printf("[orient] numeric: double sine %.3f, cosine %.3f (2⁻⁵³ absolute); %.3f / %.3f ulp\n", sin_abs, cos_abs,
                sin_rel, cos_rel);
    EXPECT_LT(sin_abs, 0.55);
    EXPECT_LT(cos_abs, 0.55);
    EXPECT_LT(sin_rel, 1.4);
    EXPECT_LT(cos_rel, 0.65);
    double s, c;
    sin_cos_double(0.0, s, c);
    EXPECT_EQ(s, 0.0);
    EXPECT_EQ(c, 1.0);
    sin_cos_double(-0.0, s, c);
    EXPECT_TRUE(std::signbit(s));
    // Beyond the table, and NaN, libm's.
    for (const double x :
         {1.6, -2.0, 100.0, std::numeric_limits<double>::infinity(), std::numeric_limits<double>::quiet_NaN()}) {
        sin_cos_double(x, s, c);
        if (std::isnan(x)) {
            EXPECT_TRUE(std::isnan(s) && std::isnan(c));
        } else if (std::isfinite(x)) {
            EXPECT_EQ(s, std::sin(x)) << x;
            EXPECT_EQ(c, std::cos(x)) << x;
        }
    }
}

TEST(NumericForFloat, Atan2ForPicksByResultType) {
    // Float results take the polynomials, double results atan2_double and sin_cos_double, long
    // double libm's functions.
    EXPECT_EQ(atan2_for<float>(0.3, 0.7), atan2_for_float(0.3, 0.7));
    EXPECT_EQ(atan2_for<double>(0.3, 0.7), atan2_double(0.3, 0.7));
    EXPECT_EQ(atan2_for<long double>(0.3L, 0.7L), std::atan2(0.3L, 0.7L));
    EXPECT_EQ(sin_for<float>(0.3), sin_for_float(0.3));
    double s, c, sf, cf, sd, cd;
    sin_cos_double(0.3, sd, cd);
    EXPECT_EQ(sin_for<double>(0.3), sd);
    sin_cos_for<double>(0.3, s, c);
    EXPECT_EQ(s, sd);
    EXPECT_EQ(c, cd);
    EXPECT_EQ(sin_for<long double>(0.3L), std::sin(0.3L));
    sin_cos_for<float>(0.3, s, c);
    sin_cos_for_float(0.3, sf, cf);
    EXPECT_EQ(s, sf);
    EXPECT_EQ(c, cf);
}

}  // namespace
