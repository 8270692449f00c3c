#pragma once
/// \file result.hpp
/// `Result<T>`: a value or an error that says what went wrong and where (file, line, column).
/// Shaped like C++23's `std::expected<T, Error>` (`value`, `error`, `value_or`, `and_then`,
/// `transform`), which GCC 12 offers only in C++23 mode; orient is C++20 (docs/design.md §4).

#include <cstddef>
#include <string>
#include <type_traits>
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
    /// What kind of error.
    ErrorCode code = ErrorCode::invalid_argument;
    /// What went wrong, naming the value.
    std::string message;
    /// 1-based line in the text, 0 when it does not apply.
    std::size_t line = 0;
    /// 1-based column in the text, 0 when it does not apply.
    std::size_t column = 0;
};

/// Thrown by `Result::value()` on an error (and by `error()` on a value): it carries the
/// `Error`, and `what()` is its message with its line and column ("3:7: expected ROOT"). A
/// `std::bad_variant_access`, so that code catching that still catches it.
class BadResultAccess : public std::bad_variant_access {
public:
    /// Carries `error`.
    explicit BadResultAccess(Error error) : error_(std::move(error)) {
        if (error_.line) what_ = std::to_string(error_.line) + ":" + std::to_string(error_.column) + ": ";
        what_ += error_.message;
    }
    /// "line:column: message" (or the message alone).
    [[nodiscard]] const char* what() const noexcept override { return what_.c_str(); }
    /// The error that was read as a value.
    [[nodiscard]] const Error& error() const noexcept { return error_; }

private:
    Error error_;
    std::string what_;
};

/// Either a `T` or an `Error`. Test with `ok()` or `operator bool`, then read `value()` (or
/// `*`, `->`) or `error()`; reading the wrong one throws `BadResultAccess`, never undefined
/// behaviour. A discarded `Result` is a warning (`[[nodiscard]]`): an error would be lost.
template <class T>
class [[nodiscard]] Result {
public:
    /// The value's type.
    using value_type = T;

    /// A value.
    Result(T value) : v_(std::in_place_index<0>, std::move(value)) {}  // NOLINT: implicit by design
    /// \overload
    Result(Error error) : v_(std::in_place_index<1>, std::move(error)) {}  // NOLINT: implicit by design

    /// Whether it holds a value.
    [[nodiscard]] bool ok() const noexcept { return v_.index() == 0; }
    /// Whether it holds a value (`std::expected`'s name).
    [[nodiscard]] bool has_value() const noexcept { return ok(); }
    /// Whether it holds a value.
    explicit operator bool() const noexcept { return ok(); }

    /// The value; throws `BadResultAccess` (with the error) when there is none.
    [[nodiscard]] const T& value() const& { return checked(), std::get<0>(v_); }
    /// \overload
    [[nodiscard]] T& value() & { return checked(), std::get<0>(v_); }
    /// \overload
    [[nodiscard]] T&& value() && { return checked(), std::get<0>(std::move(v_)); }
    /// The value (`value()`).
    const T& operator*() const& { return value(); }
    /// \overload
    T& operator*() & { return value(); }
    /// \overload
    T&& operator*() && { return std::move(*this).value(); }
    /// The value's members (`value()`).
    const T* operator->() const { return &value(); }
    /// \overload
    T* operator->() { return &value(); }

    /// The value, or `fallback` converted to T where this is an error.
    template <class U>
    [[nodiscard]] T value_or(U&& fallback) const& {
        return ok() ? value() : static_cast<T>(std::forward<U>(fallback));
    }
    /// \overload
    template <class U>
    [[nodiscard]] T value_or(U&& fallback) && {
        return ok() ? std::move(*this).value() : static_cast<T>(std::forward<U>(fallback));
    }

    /// The error; throws `BadResultAccess` when there is a value.
    [[nodiscard]] const Error& error() const& {
        if (ok()) throw BadResultAccess(Error{ErrorCode::invalid_argument, "Result::error() of a value", 0, 0});
        return std::get<1>(v_);
    }

    /// `f(value)` where that is a `Result<U>` itself; the error passed on unchanged otherwise.
    template <class F>
    auto and_then(F&& f) const& {
        using R = std::remove_cvref_t<std::invoke_result_t<F, const T&>>;
        return ok() ? R(std::forward<F>(f)(value())) : R(error());
    }
    /// \overload
    template <class F>
    auto and_then(F&& f) && {
        using R = std::remove_cvref_t<std::invoke_result_t<F, T&&>>;
        return ok() ? R(std::forward<F>(f)(std::move(*this).value())) : R(error());
    }

    /// `Result<U>` of `f(value)` where `f` returns a plain `U`; the error passed on unchanged otherwise.
    template <class F>
    auto transform(F&& f) const& {
        using U = std::remove_cvref_t<std::invoke_result_t<F, const T&>>;
        return ok() ? Result<U>(std::forward<F>(f)(value())) : Result<U>(error());
    }
    /// \overload
    template <class F>
    auto transform(F&& f) && {
        using U = std::remove_cvref_t<std::invoke_result_t<F, T&&>>;
        return ok() ? Result<U>(std::forward<F>(f)(std::move(*this).value())) : Result<U>(error());
    }

private:
    void checked() const {
        if (!ok()) throw BadResultAccess(std::get<1>(v_));
    }
    std::variant<T, Error> v_;
};

}  // namespace orient
