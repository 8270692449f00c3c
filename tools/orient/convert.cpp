#include "convert.hpp"

#include "common.hpp"
#include "numbers.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <cstdlib>
#include <string_view>

namespace orient::cli {

namespace {

// Rounds to `precision` significant digits (for JSON, whose writer prints shortest text).
double rounded(double v, int precision) {
    if (precision <= 0) return v + 0.0;
    return std::strtod(format_number(v, precision).c_str(), nullptr) + 0.0;
}

struct Converter {
    const ConvertOptions& opt;
    std::vector<Representation> outputs;
    ReadOptions read;
    std::string buffer;  // text output, flushed in large blocks
    std::FILE* out;

    std::FILE* err;

    // Converts one input (`where` names it in notes); appends its output, or returns the error
    // with `field`, the 1-based index of the number to blame (0: none).
    std::optional<Error> convert(const Representation& from, std::span<const double> values, const std::string& where,
                                 std::size_t& field) {
        auto q = to_rotation(from, values, read, &field);
        if (!q) return q.error();
        if (opt.json) {
            nlohmann::ordered_json j;
            bool any_lock = false, has_euler = false;
            nlohmann::json locked = nlohmann::json::array(), near = nlohmann::json::array();
            nlohmann::ordered_json distance = nlohmann::ordered_json::object();
            for (const auto& rep : outputs) {
                bool lock = false;
                double d = 0;
                const auto nums = from_rotation(rep, *q, opt.degrees, opt.canonical, &lock, &d);
                nlohmann::json arr = nlohmann::json::array();
                for (double v : nums) arr.push_back(rounded(v, opt.precision));
                j[rep.name()] = std::move(arr);
                if (rep.kind == RepKind::euler) {
                    has_euler = true;
                    any_lock = any_lock || lock;
                    if (lock) locked.push_back(rep.name());
                    if (opt.lock_degrees && (lock || d <= *opt.lock_degrees)) near.push_back(rep.name());
                    distance[rep.name()] = d;
                }
            }
            if (has_euler) {  // both keys with every Euler output, locked or not
                j["gimbal_lock"] = any_lock;
                j["gimbal_lock_in"] = locked;
                if (opt.lock_degrees) {  // and with --lock-degrees, the three near-lock keys
                    j["near_gimbal_lock"] = !near.empty();
                    j["near_gimbal_lock_in"] = near;
                    j["lock_distance_degrees"] = distance;
                }
            }
            buffer += j.dump();
            buffer += '\n';
        } else {
            bool first = true;
            std::string locked, near;
            for (const auto& rep : outputs) {
                bool lock = false;
                double d = 0;
                for (double v : from_rotation(rep, *q, opt.degrees, opt.canonical, &lock, &d)) {
                    if (!first) buffer += ' ';
                    first = false;
                    append_number(buffer, v, opt.precision);
                }
                if (lock) locked += (locked.empty() ? "" : ", ") + rep.name();
                if (!lock && rep.kind == RepKind::euler && opt.lock_degrees && d <= *opt.lock_degrees)
                    near += (near.empty() ? "" : ", ") + rep.name() + " (" + format_number(d, 4) + "°)";
            }
            buffer += '\n';
            // On stderr, once per line: the angles printed are one choice among many.
            if (!locked.empty() && !opt.quiet_lock) {
                flush();
                std::fprintf(err,
                             "%s: note: gimbal lock in %s: the middle angle is at its singularity, only the sum or "
                             "difference of the other two is defined, and the third is set to 0 (--quiet-lock to "
                             "silence)\n",
                             where.c_str(), locked.c_str());
            }
            if (!near.empty() && !opt.quiet_lock) {
                flush();
                std::fprintf(err,
                             "%s: note: near gimbal lock in %s: the middle angle is within %s° of its singularity, "
                             "where small changes of the rotation move the other two angles a lot\n",
                             where.c_str(), near.c_str(), format_number(*opt.lock_degrees).c_str());
            }
        }
        if (buffer.size() > (1u << 16)) flush();
        return std::nullopt;
    }

    void flush() {
        std::fwrite(buffer.data(), 1, buffer.size(), out);
        buffer.clear();
    }
};

}  // namespace

int run_convert(const ConvertOptions& opt, std::FILE* in, std::FILE* out, std::FILE* err) {
    auto from = parse_representation(opt.from);
    if (!from) {
        report(err, "--from", from.error().message);
        return 2;
    }
    Converter conv{opt, {}, {opt.degrees, opt.orthonormalize, opt.tolerance}, {}, out, err};
    for (const std::string& item : split_list(opt.to)) {
        auto rep = parse_representation(item);
        if (!rep) {
            report(err, "--to", rep.error().message);
            return 2;
        }
        conv.outputs.push_back(*rep);
    }
    if (!(opt.tolerance > 0)) {
        report(err, "--tolerance", "must be positive, got " + format_number(opt.tolerance));
        return 2;
    }
    if (opt.lock_degrees && !(*opt.lock_degrees >= 0 && *opt.lock_degrees <= 90)) {
        report(err, "--lock-degrees", "must be between 0 and 90 degrees, got " + format_number(*opt.lock_degrees));
        return 2;
    }
    if (opt.precision < 0 || opt.precision > 17) {
        report(err, "--precision", "must be 1 to 17 significant digits, got " + std::to_string(opt.precision));
        return 2;
    }

    std::vector<Field> fields;
    std::vector<double> values;
    std::string problem;
    std::size_t problem_col = 0;
    int status = 0;

    if (!opt.values.empty()) {
        // Values from the command line: each argument may itself hold several numbers.
        values.clear();
        for (std::size_t a = 0; a < opt.values.size(); ++a) {
            if (!split_numbers(opt.values[a], fields, problem, problem_col)) {
                report(err, "argument " + std::to_string(a + 1), problem);
                return 2;
            }
            for (const Field& f : fields) values.push_back(f.value);
        }
        std::size_t field = 0;
        if (auto e = conv.convert(*from, values, "input", field)) {
            report(err, field ? "input value " + std::to_string(field) : std::string("input"), e->message);
            status = 2;
        }
        conv.flush();
        return status;
    }

    // One rotation per line of standard input.
    char* line = nullptr;
    std::size_t cap = 0;
    std::size_t line_no = 0;
    ssize_t len;
    while ((len = ::getline(&line, &cap, in)) >= 0) {
        ++line_no;
        std::string_view text(line, static_cast<std::size_t>(len));
        while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.remove_suffix(1);
        const std::size_t start = text.find_first_not_of(" \t");
        if (start == std::string_view::npos || text[start] == '#') continue;
        const std::string where = "<stdin>:" + std::to_string(line_no);
        if (!split_numbers(text, fields, problem, problem_col)) {
            report(err, where + ":" + std::to_string(problem_col), problem);
            status = 2;
            continue;
        }
        values.clear();
        for (const Field& f : fields) values.push_back(f.value);
        std::size_t field = 0;
        if (auto e = conv.convert(*from, values, where, field)) {
            // Point at the number to blame, or at the line's first number.
            const std::size_t col =
                field && field <= fields.size() ? fields[field - 1].column : (fields.empty() ? 1 : fields[0].column);
            report(err, where + ":" + std::to_string(col), e->message);
            status = 2;
        }
    }
    std::free(line);
    conv.flush();
    return status;
}

}  // namespace orient::cli
