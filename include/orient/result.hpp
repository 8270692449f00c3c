#pragma once
/// \file result.hpp
/// `Result<T>`: a value or an error that says what went wrong and where (file, line, column).
/// Shaped like C++23's `std::expected<T, Error>`, which GCC 12 offers only in C++23 mode.

#include <cstddef>
#include <string>
#include <utility>
#include <variant>

namespace orient {

/// Kinds of error reported at orient's boundaries (text, files, command lines).
enum class ErrorCode {
    invalid_argument,  ///< a value is outside what the operation accepts
    parse_error,  ///< text that could not be read as what was expected
    io_error,  ///< a file could not be opened, read or written
};

/// What went wrong, and where. `line` and `column` are 1-based; 0 means "not applicable".
struct Error {
    ErrorCode code = ErrorCode::invalid_argument;
    std::string message;
    std::size_t line = 0;
    std::size_t column = 0;
};

/// Either a `T` or an `Error`. Test with `ok()` or `operator bool`, then read `value()` or
/// `error()`; reading the wrong one is a precondition violation (it throws
/// `std::bad_variant_access`, never undefined behaviour).
template <class T>
class Result {
public:
    Result(T value) : v_(std::in_place_index<0>, std::move(value)) {}  // NOLINT: implicit by design
    Result(Error error) : v_(std::in_place_index<1>, std::move(error)) {}  // NOLINT: implicit by design

    [[nodiscard]] bool ok() const noexcept { return v_.index() == 0; }
    explicit operator bool() const noexcept { return ok(); }

    [[nodiscard]] const T& value() const& { return std::get<0>(v_); }
    [[nodiscard]] T& value() & { return std::get<0>(v_); }
    [[nodiscard]] T&& value() && { return std::get<0>(std::move(v_)); }
    const T& operator*() const& { return value(); }
    const T* operator->() const { return &value(); }

    [[nodiscard]] const Error& error() const& { return std::get<1>(v_); }

private:
    std::variant<T, Error> v_;
};

}  // namespace orient
