// orient/detail/charconv.hpp's fallback (what the browser build uses, where the standard
// library has no floating-point <charconv>) against the standard library's own functions on
// this build: the same text for the shortest and the %.Pg forms, the same values and end
// positions when parsing, on random bit patterns, ordinary numbers and the edge cases.
#include <orient/detail/charconv.hpp>

#include <gtest/gtest.h>

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <string>

using namespace orient::detail;

namespace {

std::string std_shortest(double v) {
    char b[64];
    return {b, std::to_chars(b, b + sizeof b, v).ptr};
}
std::string ours_shortest(double v) {
    char b[64];
    return {b, charconv_fallback::shortest(b, b + sizeof b, v).ptr};
}
std::string std_general(double v, int p) {
    char b[512];
    return {b, std::to_chars(b, b + sizeof b, v, std::chars_format::general, p).ptr};
}
std::string ours_general(double v, int p) {
    char b[512];
    return {b, charconv_fallback::general(b, b + sizeof b, v, p).ptr};
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0 || (std::isnan(a) && std::isnan(b)); }

void expect_same(double v) {
    const std::string s = std_shortest(v);
    ASSERT_EQ(ours_shortest(v), s) << "shortest of " << s;
    for (const int p : {1, 6, 17}) ASSERT_EQ(ours_general(v, p), std_general(v, p)) << p << " digits of " << s;
    double a = -7, b = -7;
    const auto ra = std::from_chars(s.data(), s.data() + s.size(), a);
    const auto rb = charconv_fallback::parse(s.data(), s.data() + s.size(), b);
    ASSERT_EQ(rb.ptr, ra.ptr) << s;
    ASSERT_EQ(rb.ec, ra.ec) << s;
    ASSERT_TRUE(same_bits(a, b)) << s;
}

}  // namespace

TEST(Charconv, FallbackWritesWhatToCharsWrites) {
    std::mt19937_64 g(2026);
    std::uniform_real_distribution<double> u(-10, 10);
    for (int i = 0; i < 30000; ++i) {
        expect_same(std::bit_cast<double>(g()));
        expect_same(u(g));
        expect_same(std::round(u(g) * 1000) / 1000);
        expect_same(std::ldexp(u(g), static_cast<int>(g() % 200) - 100));
    }
    for (const double v : {0.0,
                           -0.0,
                           1.0,
                           -1.0,
                           0.1,
                           0.5,
                           2.5,
                           100.0,
                           1234.5,
                           1e-4,
                           1e-5,
                           1e15,
                           1e16,
                           1e17,
                           1e21,
                           1e22,
                           123456789012345678.0,
                           5e-324,
                           2.2250738585072014e-308,
                           1.7976931348623157e308,
                           std::numeric_limits<double>::infinity(),
                           -std::numeric_limits<double>::infinity(),
                           std::numeric_limits<double>::quiet_NaN()})
        expect_same(v);
}

TEST(Charconv, FallbackReadsWhatFromCharsReads) {
    for (const char* t : {"+1",
                          " 1",
                          "1e",
                          "1e+",
                          "1e-x",
                          ".5",
                          "5.",
                          "-.5",
                          "0x1p3",
                          "inf",
                          "-Infinity",
                          "INF",
                          "nan",
                          "-nan",
                          "1.5e-3x",
                          "e5",
                          "-",
                          ".",
                          "1..2",
                          "00012",
                          "1E5",
                          "1e400",
                          "-1e400",
                          "1e-400",
                          "4e-320",
                          "12abc",
                          "",
                          "--1",
                          "0.000000000000000000000000000001"}) {
        double a = -7, b = -7;
        const std::size_t n = std::strlen(t);
        const auto ra = std::from_chars(t, t + n, a);
        const auto rb = charconv_fallback::parse(t, t + n, b);
        EXPECT_EQ(rb.ptr - t, ra.ptr - t) << '"' << t << '"';
        EXPECT_EQ(rb.ec, ra.ec) << '"' << t << '"';
        if (ra.ec == std::errc{}) {
            EXPECT_TRUE(same_bits(a, b)) << '"' << t << '"' << a << " " << b;
        }
    }
}

TEST(Charconv, NativeFunctionsAreTheStandardOnesHere) {
    // On this build (GCC's or Clang's standard library) the wrappers call <charconv> itself.
    EXPECT_EQ(ORIENT_NATIVE_FLOAT_CHARCONV, 1);
    char b[64];
    EXPECT_EQ(std::string(b, to_chars_shortest(b, b + sizeof b, 0.1).ptr), "0.1");
}
