#pragma once
// `orient convert`: one rotation from the command line, or one per line of standard input,
// from one representation to others.

#include "representation.hpp"

#include <cstdio>
#include <optional>
#include <string>
#include <vector>

namespace orient::cli {

struct ConvertOptions {
    std::string from;
    std::string to;  // comma-separated list
    bool degrees = false;
    int precision = 0;  // 0: shortest round-trip text
    bool json = false;
    bool canonical = false;
    bool orthonormalize = false;
    double tolerance = 1e-6;
    bool quiet_lock = false;  // no stderr note for text output at (or near) gimbal lock
    // flag Euler outputs whose middle angle is within this many degrees of its singularity
    std::optional<double> lock_degrees;
    // Rows of standard input (docs: README, "Logs and pipelines"):
    std::string on_error = "skip";  // skip (report, no row), nan (report, a row of nan), fail (stop)
    bool line_numbers = false;  // the input line number first (JSON: "line")
    int keep = 0;  // the first N fields copied to the output as text (JSON: "keep")
    std::string columns;  // the rotation's fields, 1-based: "5-8" or "5,6,7,8" (default: after --keep)
    bool header = false;  // the input's first row names its fields; print a header of the output's
    bool csv = false;  // comma-separated values in and out, fields in double quotes allowed
    std::vector<std::string> values;  // empty: read standard input
};

/// Runs the conversion; returns the exit status (0 ok, 2 bad input or usage). Errors go to
/// `err` as `<where>: error: message`.
int run_convert(const ConvertOptions& options, std::FILE* in, std::FILE* out, std::FILE* err);

}  // namespace orient::cli
