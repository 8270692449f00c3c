// Result (result.hpp): a value or an error with its position; reading the wrong side throws
// BadResultAccess, which keeps the error; value_or, and_then and transform as std::expected's.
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

TEST(Result, ReadingAnErrorAsAValueThrowsTheErrorItself) {
    // value() on an error used to throw std::get's "wrong index for variant", losing the message.
    const Result<int> bad = Error{ErrorCode::parse_error, "expected ROOT", 3, 7};
    try {
        (void)bad.value();
        FAIL() << "no exception";
    } catch (const BadResultAccess& e) {
        EXPECT_STREQ(e.what(), "3:7: expected ROOT");
        EXPECT_EQ(e.error().message, "expected ROOT");
        EXPECT_EQ(e.error().line, 3u);
        EXPECT_EQ(e.error().column, 7u);
        EXPECT_EQ(e.error().code, ErrorCode::parse_error);
    }
    // Without a position, the message alone; and still a bad_variant_access for older catches.
    const Result<std::string> plain = Error{ErrorCode::io_error, "cannot open x.bvh", 0, 0};
    try {
        (void)*plain;
        FAIL() << "no exception";
    } catch (const std::bad_variant_access& e) {
        EXPECT_STREQ(e.what(), "cannot open x.bvh");
    }
    EXPECT_THROW((void)Result<int>(1).error(), BadResultAccess);
    Result<std::string> moved = Error{ErrorCode::invalid_argument, "no", 0, 0};
    EXPECT_THROW((void)std::move(moved).value(), BadResultAccess);
}

TEST(Result, ValueOrAndThenAndTransformPassTheErrorOn) {
    const Result<int> ok = 20, bad = Error{ErrorCode::invalid_argument, "negative", 1, 2};
    EXPECT_EQ(ok.value_or(-1), 20);
    EXPECT_EQ(bad.value_or(-1), -1);
    EXPECT_EQ(Result<std::string>(Error{}).value_or("fallback"), "fallback");

    const auto half = [](int x) -> Result<int> {
        if (x % 2) return Error{ErrorCode::invalid_argument, "odd", 0, 0};
        return x / 2;
    };
    EXPECT_EQ(*ok.and_then(half), 10);
    EXPECT_EQ(*ok.and_then(half).and_then(half), 5);
    EXPECT_EQ(ok.and_then(half).and_then(half).and_then(half).error().message, "odd");  // 20 → 10 → 5 → odd
    EXPECT_EQ(bad.and_then(half).error().message, "negative");           // the first error, unchanged
    EXPECT_EQ(bad.and_then(half).error().column, 2u);

    const Result<std::string> text = ok.transform([](int x) { return std::to_string(x) + " frames"; });
    EXPECT_EQ(*text, "20 frames");
    EXPECT_EQ(bad.transform([](int x) { return x * 2.0; }).error().line, 1u);
    // Moving through: the value is moved, not copied.
    Result<std::string> big = std::string(100, 'x');
    const Result<std::size_t> size = std::move(big).transform([](std::string&& s) { return std::move(s).size(); });
    EXPECT_EQ(*size, 100u);
}

TEST(Result, NonConstAccessReachesTheValue) {
    Result<std::string> r = std::string("walk");
    *r += ".bvh";
    r->append("!");
    EXPECT_EQ(r.value(), "walk.bvh!");
    const std::string taken = *std::move(r);
    EXPECT_EQ(taken, "walk.bvh!");
    EXPECT_TRUE(r.has_value());
}
