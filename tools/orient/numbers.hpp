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

/// Splits `line` at spaces, tabs, commas and line breaks and reads every piece as a number. On failure
/// returns false and sets `bad` to the offending piece and `bad_column` to its column.
bool split_numbers(std::string_view line, std::vector<Field>& out, std::string& bad, std::size_t& bad_column);

}  // namespace orient::cli
