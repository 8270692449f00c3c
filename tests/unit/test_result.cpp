// Result (result.hpp): a value or an error with its position; reading the wrong side throws.
#include <orient/result.hpp>

#include <gtest/gtest.h>

#include <string>
#include <variant>

using namespace orient;

// GCC 12 sees the Error alternative's string "maybe uninitialized" on the throwing path of
// std::get inside EXPECT_THROW (it is never constructed there): a false positive.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

TEST(Result, HoldsAValueOrAnError) {
    const Result<int> ok = 42;
    ASSERT_TRUE(ok.ok());
    EXPECT_TRUE(bool(ok));
    EXPECT_EQ(*ok, 42);
    EXPECT_EQ(ok.value(), 42);
    EXPECT_THROW((void)ok.error(), std::bad_variant_access);

    const Result<std::string> bad = Error{ErrorCode::parse_error, "expected ROOT", 3, 7};
    ASSERT_FALSE(bad.ok());
    EXPECT_FALSE(bool(bad));
    EXPECT_EQ(bad.error().code, ErrorCode::parse_error);
    EXPECT_EQ(bad.error().message, "expected ROOT");
    EXPECT_EQ(bad.error().line, 3u);
    EXPECT_EQ(bad.error().column, 7u);
    // The wrong side is a precondition violation that throws, never undefined behaviour.
    EXPECT_THROW((void)bad.value(), std::bad_variant_access);
    EXPECT_THROW((void)bad->size(), std::bad_variant_access);
}

TEST(Result, MovesItsValueOut) {
    Result<std::string> r = std::string(1000, 'x');
    const std::string s = std::move(r).value();
    EXPECT_EQ(s.size(), 1000u);
    Result<std::string> m = std::string("abc");
    m.value() += "d";
    EXPECT_EQ(*m, "abcd");
    // A default Error means "no position": line and column 0.
    const Error e{};
    EXPECT_EQ(e.line, 0u);
    EXPECT_EQ(e.column, 0u);
    EXPECT_EQ(e.code, ErrorCode::invalid_argument);
}
