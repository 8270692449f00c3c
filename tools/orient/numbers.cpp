#include "numbers.hpp"

#include <charconv>
#include <cmath>

namespace orient::cli {

void append_number(std::string& out, double v, int precision) {
    if (v == 0) v = 0;  // −0 → 0
    char buf[64];
    const auto r = precision > 0 ? std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, precision)
                                 : std::to_chars(buf, buf + sizeof buf, v);
    out.append(buf, r.ptr);
}

std::string format_number(double v, int precision) {
    std::string s;
    append_number(s, v, precision);
    return s;
}

bool split_numbers(std::string_view line, std::vector<Field>& out, std::string& bad, std::size_t& bad_column) {
    out.clear();
    std::size_t i = 0;
    const std::size_t n = line.size();
    auto is_sep = [](char c) { return c == ' ' || c == '\t' || c == ',' || c == '\r' || c == '\n'; };
    while (i < n) {
        while (i < n && is_sep(line[i])) ++i;
        if (i >= n) break;
        std::size_t j = i;
        while (j < n && !is_sep(line[j])) ++j;
        const std::string_view piece = line.substr(i, j - i);
        // from_chars takes no leading '+'; accept it as people write it.
        const std::string_view digits = piece.size() > 1 && piece[0] == '+' ? piece.substr(1) : piece;
        double v = 0;
        const auto r = std::from_chars(digits.data(), digits.data() + digits.size(), v);
        if (r.ec == std::errc::result_out_of_range) {
            v = std::strtod(std::string(digits).c_str(), nullptr);  // ±inf or a subnormal: reported later
        } else if (r.ec != std::errc() || r.ptr != digits.data() + digits.size()) {
            bad = std::string(piece);
            bad_column = i + 1;
            return false;
        }
        out.push_back({v, i + 1});
        i = j;
    }
    return true;
}

}  // namespace orient::cli
