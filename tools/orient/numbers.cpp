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

bool parse_number(std::string_view piece, double& v, std::string& problem) {
    if (piece.empty()) {
        problem = "empty value";
        return false;
    }
    // from_chars takes no leading '+'; accept it as people write it.
    const std::string_view digits = piece.size() > 1 && piece[0] == '+' ? piece.substr(1) : piece;
    v = 0;
    const auto r = detail::from_chars_double(digits.data(), digits.data() + digits.size(), v);
    if (r.ec == std::errc::result_out_of_range) {
        // Underflow to a subnormal or zero is harmless; overflow is not a rotation.
        v = std::strtod(std::string(digits).c_str(), nullptr);
        if (std::isinf(v)) {
            problem = quoted(piece, "is out of range for a double");
            return false;
        }
    } else if (r.ec != std::errc() || r.ptr != digits.data() + digits.size()) {
        problem = quoted(piece, "is not a number");
        return false;
    }
    return true;
}

namespace {

// White space or single commas between fields, none of them empty.
bool split_plain(std::string_view line, std::vector<Token>& out, std::string& problem, std::size_t& column) {
    const std::size_t n = line.size();
    std::size_t i = 0;
    bool after_comma = false;  // a comma was seen since the last field: a value must follow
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
        out.push_back({std::string(line.substr(i, j - i)), i + 1});
        after_comma = false;
        i = j;
    }
    if (after_comma) return fail("empty value after the last ','", n - 1);
    return true;
}

// Comma-separated values (RFC 4180), white space around fields dropped.
bool split_csv(std::string_view line, std::vector<Token>& out, std::string& problem, std::size_t& column) {
    const std::size_t n = line.size();
    std::size_t i = 0;
    while (true) {
        while (i < n && (line[i] == ' ' || line[i] == '\t')) ++i;
        Token t;
        t.column = i + 1;
        if (i < n && line[i] == '"') {
            std::size_t j = i + 1;
            while (true) {
                if (j >= n) {
                    problem = "the quoted field is not closed";
                    column = i + 1;
                    return false;
                }
                if (line[j] == '"') {
                    if (j + 1 < n && line[j + 1] == '"') {
                        t.text += '"', j += 2;
                        continue;
                    }
                    break;
                }
                t.text += line[j++];
            }
            i = j + 1;
            while (i < n && is_space(line[i])) ++i;
            if (i < n && line[i] != ',') {
                problem = "text after a quoted field";
                column = i + 1;
                return false;
            }
        } else {
            std::size_t j = i;
            while (j < n && line[j] != ',') ++j;
            std::size_t e = j;
            while (e > i && is_space(line[e - 1])) --e;
            t.text = std::string(line.substr(i, e - i));
            i = j;
        }
        out.push_back(std::move(t));
        if (i >= n) break;
        ++i;  // the comma
    }
    return true;
}

}  // namespace

bool split_tokens(std::string_view line, bool csv, std::vector<Token>& out, std::string& problem, std::size_t& column) {
    out.clear();
    return csv ? split_csv(line, out, problem, column) : split_plain(line, out, problem, column);
}

bool split_numbers(std::string_view line, std::vector<Field>& out, std::string& problem, std::size_t& column) {
    out.clear();
    std::vector<Token> tokens;
    if (!split_plain(line, tokens, problem, column)) return false;
    for (const Token& t : tokens) {
        double v = 0;
        if (!parse_number(t.text, v, problem)) {
            column = t.column;
            return false;
        }
        out.push_back({v, t.column});
    }
    return true;
}

bool parse_count(std::string_view text, std::size_t& value) {
    if (text.empty() || text.size() > 12 || text.find_first_not_of("0123456789") != std::string_view::npos)
        return false;
    value = 0;
    for (char c : text) value = 10 * value + std::size_t(c - '0');
    return true;
}

std::string_view strip_comment(std::string_view line, bool csv) {
    bool quoted_text = false;
    for (std::size_t i = 0; i < line.size(); ++i) {
        if (csv && line[i] == '"') quoted_text = !quoted_text;
        if (line[i] == '#' && !quoted_text) return line.substr(0, i);
    }
    return line;
}

std::string csv_field(std::string_view text) {
    const bool plain = text.find_first_of(",\"\n\r") == std::string_view::npos &&
        (text.empty() || (!is_space(text.front()) && !is_space(text.back())));
    if (plain) return std::string(text);
    std::string s = "\"";
    for (char c : text) {
        if (c == '"') s += '"';
        s += c;
    }
    return s + '"';
}

}  // namespace orient::cli
