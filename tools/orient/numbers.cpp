#include "numbers.hpp"

#include <orient/detail/charconv.hpp>

#include <charconv>
#include <cmath>
#include <cstdio>

namespace orient::cli {

void append_number(std::string& out, double v, int precision) {
    if (v == 0) v = 0;  // −0 → 0
    char buf[64];
    const auto r = precision > 0 ? detail::to_chars_general(buf, buf + sizeof buf, v, precision)
                                 : detail::to_chars_shortest(buf, buf + sizeof buf, v);
    out.append(buf, r.ptr);
}

std::string format_number(double v, int precision) {
    std::string s;
    append_number(s, v, precision);
    return s;
}

std::string printable(std::string_view text, std::size_t limit) {
    std::string s;
    for (std::size_t i = 0; i < text.size(); ++i) {
        if (s.size() >= limit) {
            s += "…";
            break;
        }
        const auto c = static_cast<unsigned char>(text[i]);
        if (c >= 0x20 && c < 0x7f) {
            s += static_cast<char>(c);
        } else {
            char b[8];
            std::snprintf(b, sizeof b, "\\x%02x", c);
            s += b;
        }
    }
    return s;
}

namespace {
constexpr bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

// "'piece' what", built by appending (GCC 12's -Wrestrict misfires on "'" + s + "'").
std::string quoted(std::string_view piece, const char* what) {
    std::string m(1, '\'');
    m += printable(piece);
    m += "' ";
    m += what;
    return m;
}
}  // namespace

bool split_numbers(std::string_view line, std::vector<Field>& out, std::string& problem, std::size_t& column) {
    out.clear();
    const std::size_t n = line.size();
    std::size_t i = 0;
    bool after_comma = false;  // a comma was seen since the last number: a value must follow
    auto fail = [&](std::string message, std::size_t at) {
        problem = std::move(message);
        column = at + 1;
        return false;
    };
    while (true) {
        while (i < n && is_space(line[i])) ++i;
        if (i >= n) break;
        if (line[i] == ',') {
            if (out.empty() || after_comma) return fail("empty value before ','", i);
            after_comma = true;
            ++i;
            continue;
        }
        std::size_t j = i;
        while (j < n && !is_space(line[j]) && line[j] != ',') ++j;
        const std::string_view piece = line.substr(i, j - i);
        // from_chars takes no leading '+'; accept it as people write it.
        const std::string_view digits = piece.size() > 1 && piece[0] == '+' ? piece.substr(1) : piece;
        double v = 0;
        const auto r = detail::from_chars_double(digits.data(), digits.data() + digits.size(), v);
        if (r.ec == std::errc::result_out_of_range) {
            // Underflow to a subnormal or zero is harmless; overflow is not a rotation.
            v = std::strtod(std::string(digits).c_str(), nullptr);
            if (std::isinf(v)) return fail(quoted(piece, "is out of range for a double"), i);
        } else if (r.ec != std::errc() || r.ptr != digits.data() + digits.size()) {
            return fail(quoted(piece, "is not a number"), i);
        }
        out.push_back({v, i + 1});
        after_comma = false;
        i = j;
    }
    if (after_comma) return fail("empty value after the last ','", n - 1);
    return true;
}

}  // namespace orient::cli
