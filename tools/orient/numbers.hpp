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

/// A field of a line as text, with the 1-based column where it starts.
struct Token {
    std::string text;
    std::size_t column = 0;
};

/// Splits `line` into fields: as `split_numbers` does (white space or single commas), or with
/// `csv` as comma-separated values (RFC 4180: a field in double quotes may hold commas, and ""
/// for a quote; white space around a field is dropped; a field may be empty). Errors as
/// `split_numbers`'s, and for a quoted field left open or followed by other text.
bool split_tokens(std::string_view line, bool csv, std::vector<Token>& out, std::string& problem, std::size_t& column);

/// Reads one number (a leading '+' allowed); false with the problem ("'x' is not a number",
/// "empty value", out of range).
bool parse_number(std::string_view text, double& value, std::string& problem);

/// Reads a count or index written in decimal digits only (no sign, no spaces, at most 12
/// digits); false otherwise.
bool parse_count(std::string_view text, std::size_t& value);

/// `line` without its comment: from the first '#' (outside double quotes with `csv`) on.
std::string_view strip_comment(std::string_view line, bool csv);

/// `text` as one CSV field: as it is, or in double quotes (with "" for a quote) when it holds a
/// comma, a quote or white space at its ends.
std::string csv_field(std::string_view text);

/// `text` for an error message: at most `limit` characters, non-printable bytes as \xNN.
std::string printable(std::string_view text, std::size_t limit = 40);

}  // namespace orient::cli
