#pragma once
// Reading and writing numbers as text: shortest round-trip output, fixed significant
// digits, and splitting a line into numbers with the column of each.

#include <string>
#include <string_view>
#include <vector>

namespace orient::cli {

/// The shortest text that reads back to exactly `v` (`precision` 0), or `v` to `precision`
/// significant digits. Negative zero prints as 0.
std::string format_number(double v, int precision = 0);

/// Appends `format_number(v, precision)` to `out` (no allocation for the number itself).
void append_number(std::string& out, double v, int precision = 0);

/// A number read from a line, with the 1-based column where its text starts.
struct Field {
    double value = 0;
    std::size_t column = 0;
};

/// Splits `line` into numbers separated by white space or by single commas (with optional
/// white space around them) and reads each. On failure returns false, with `problem` saying
/// what is wrong ("'x' is not a number", "empty value before ','", out of range) and
/// `column` where (1-based).
bool split_numbers(std::string_view line, std::vector<Field>& out, std::string& problem, std::size_t& column);

/// `text` for an error message: at most `limit` characters, non-printable bytes as \xNN.
std::string printable(std::string_view text, std::size_t limit = 40);

}  // namespace orient::cli
