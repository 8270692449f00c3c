#pragma once
/// \file detail/charconv.hpp
/// Doubles to text and back, as `std::to_chars` and `std::from_chars` do them: the shortest
/// text that reads back exactly, `%.Pg`-style text to P significant digits, and parsing in the
/// general format. Where the standard library has floating-point `<charconv>` (GCC's, and
/// Clang with it) these are its functions; the libc++ of Debian's emscripten 3.1.6, which the
/// browser build uses (docs/web.md), has only the integer ones, and there the same results
/// come from the C library's correctly rounded `snprintf` and `strtod`. Not part of the API.

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <system_error>

namespace orient::detail {

#if defined(__cpp_lib_to_chars) && __cpp_lib_to_chars >= 201611L
#define ORIENT_NATIVE_FLOAT_CHARCONV 1
#else
#define ORIENT_NATIVE_FLOAT_CHARCONV 0
#endif

namespace charconv_fallback {

// Text of a non-finite or zero value as to_chars writes it, or nullptr for the others.
inline const char* special(double v) {
    if (std::isnan(v)) return std::signbit(v) ? "-nan" : "nan";
    if (std::isinf(v)) return v < 0 ? "-inf" : "inf";
    if (v == 0) return std::signbit(v) ? "-0" : "0";
    return nullptr;
}

inline std::to_chars_result copy(char* first, char* last, const char* text, std::size_t n) {
    if (static_cast<std::size_t>(last - first) < n) return {last, std::errc::value_too_large};
    std::memcpy(first, text, n);
    return {first + n, std::errc{}};
}

// The shortest round trip: the fewest significant digits P whose correctly rounded text reads
// back to v, then the fixed or the scientific form of those digits, whichever is shorter
// (fixed on a tie), as the standard's plain to_chars(double) chooses.
inline std::to_chars_result shortest(char* first, char* last, double v) {
    if (const char* s = special(v)) return copy(first, last, s, std::strlen(s));
    char sci[40];
    int p = 1;
    for (; p < 17; ++p) {
        std::snprintf(sci, sizeof sci, "%.*e", p - 1, v);
        if (std::strtod(sci, nullptr) == v) break;
    }
    if (p == 17) std::snprintf(sci, sizeof sci, "%.16e", v);
    // sci is [-]d[.ddd]e±XX: the digits and the decimal exponent.
    const char* s = sci;
    const bool negative = *s == '-';
    if (negative) ++s;
    char digits[20];
    int nd = 0;
    for (; *s != 'e'; ++s)
        if (*s != '.') digits[nd++] = *s;
    const int exponent = std::atoi(s + 1);
    char fixed[360];
    int nf = 0;
    if (exponent >= nd - 1) {
        // A whole number: fixed notation writes its exact digits (as printf's %.0f), which the
        // shortest digits padded with zeros need not be; the length is the same.
        nf = std::snprintf(fixed, sizeof fixed, "%.0f", v);
    } else {
        if (negative) fixed[nf++] = '-';
        if (exponent >= 0) {
            for (int i = 0; i < nd; ++i) {
                if (i == exponent + 1) fixed[nf++] = '.';
                fixed[nf++] = digits[i];
            }
        } else {
            fixed[nf++] = '0', fixed[nf++] = '.';
            for (int i = 0; i < -exponent - 1; ++i) fixed[nf++] = '0';
            for (int i = 0; i < nd; ++i) fixed[nf++] = digits[i];
        }
    }
    const std::size_t ns = std::strlen(sci);
    return static_cast<std::size_t>(nf) <= ns ? copy(first, last, fixed, static_cast<std::size_t>(nf))
                                              : copy(first, last, sci, ns);
}

// to_chars(v, general, precision): printf's %.Pg.
inline std::to_chars_result general(char* first, char* last, double v, int precision) {
    if (std::isnan(v) || std::isinf(v)) return shortest(first, last, v);
    char text[400];
    const int n = std::snprintf(text, sizeof text, "%.*g", precision, v);
    return copy(first, last, text, static_cast<std::size_t>(n));
}

// from_chars(first, last, v) in the general format: [-]digits[.digits][e[±]digits], inf,
// infinity or nan (any case); no leading '+' or space, no hexadecimal. The text matched is
// converted by strtod, which rounds correctly.
inline std::from_chars_result parse(const char* first, const char* last, double& value) {
    const char* p = first;
    const auto lower = [](char c) { return static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c); };
    const auto word = [&](const char* at, const char* w) {
        const std::size_t n = std::strlen(w);
        if (static_cast<std::size_t>(last - at) < n) return false;
        for (std::size_t i = 0; i < n; ++i)
            if (lower(at[i]) != w[i]) return false;
        return true;
    };
    const bool negative = p != last && *p == '-';
    if (negative) ++p;
    if (word(p, "infinity") || word(p, "inf")) {
        value = negative ? -HUGE_VAL : HUGE_VAL;
        return {p + (word(p, "infinity") ? 8 : 3), std::errc{}};
    }
    if (word(p, "nan")) {
        value = negative ? -std::nan("") : std::nan("");
        return {p + 3, std::errc{}};
    }
    const auto digit = [](char c) { return c >= '0' && c <= '9'; };
    const char* q = p;
    std::size_t mantissa_digits = 0;
    while (q != last && digit(*q)) ++q, ++mantissa_digits;
    if (q != last && *q == '.') {
        ++q;
        while (q != last && digit(*q)) ++q, ++mantissa_digits;
    }
    if (mantissa_digits == 0) return {first, std::errc::invalid_argument};
    if (q != last && (*q == 'e' || *q == 'E')) {
        const char* e = q + 1;
        if (e != last && (*e == '+' || *e == '-')) ++e;
        if (e != last && digit(*e)) {
            while (e != last && digit(*e)) ++e;
            q = e;
        }
    }
    char buffer[512];
    const std::size_t n = static_cast<std::size_t>(q - first);
    if (n >= sizeof buffer) return {first, std::errc::invalid_argument};  // longer than any double needs here
    std::memcpy(buffer, first, n);
    buffer[n] = '\0';
    errno = 0;
    const double v = std::strtod(buffer, nullptr);
    if (errno == ERANGE && (std::isinf(v) || v == 0)) return {q, std::errc::result_out_of_range};  // not subnormals
    value = v;
    return {q, std::errc{}};
}

}  // namespace charconv_fallback

/// std::to_chars(first, last, v): the shortest text that reads back to exactly v.
inline std::to_chars_result to_chars_shortest(char* first, char* last, double v) {
#if ORIENT_NATIVE_FLOAT_CHARCONV
    return std::to_chars(first, last, v);
#else
    return charconv_fallback::shortest(first, last, v);
#endif
}

/// std::to_chars(first, last, v, std::chars_format::general, precision).
inline std::to_chars_result to_chars_general(char* first, char* last, double v, int precision) {
#if ORIENT_NATIVE_FLOAT_CHARCONV
    return std::to_chars(first, last, v, std::chars_format::general, precision);
#else
    return charconv_fallback::general(first, last, v, precision);
#endif
}

/// std::from_chars(first, last, value) for double, general format.
inline std::from_chars_result from_chars_double(const char* first, const char* last, double& value) {
#if ORIENT_NATIVE_FLOAT_CHARCONV
    return std::from_chars(first, last, value);
#else
    return charconv_fallback::parse(first, last, value);
#endif
}

}  // namespace orient::detail
