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
    std::vector<std::string> values;  // empty: read standard input
};

/// Runs the conversion; returns the exit status (0 ok, 2 bad input or usage). Errors go to
/// `err` as `<where>: error: message`.
int run_convert(const ConvertOptions& options, std::FILE* in, std::FILE* out, std::FILE* err);

}  // namespace orient::cli
