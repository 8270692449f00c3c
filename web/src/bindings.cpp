// orient's JavaScript API (docs/web.md): the command line's own subcommands, run in the page
// on text in memory instead of files and pipes. Every number the page shows is therefore
// exactly what `orient convert` prints for the same input; the page computes nothing itself.
#include "common.hpp"
#include "convert.hpp"
#include "interpolate.hpp"
#include "numbers.hpp"
#include "representation.hpp"
#include "run.hpp"

#include <orient/construct.hpp>
#include <orient/euler.hpp>

#include <emscripten/bind.h>

#include <cmath>
#include <string>
#include <vector>

namespace {

using orient::web::Run;
using orient::web::run_on;

// `orient convert --from FROM --to TO [--degrees] [--json] [--lock-degrees D]`, one rotation
// per line of `input` (its standard input); D NaN leaves the option out.
Run convert(const std::string& from, const std::string& to, const std::string& input, bool degrees, bool json,
            double lock_degrees) {
    orient::cli::ConvertOptions o;
    o.from = from, o.to = to, o.degrees = degrees, o.json = json;
    if (!std::isnan(lock_degrees)) o.lock_degrees = lock_degrees;
    return run_on(input, [&](std::FILE* in, std::FILE* out, std::FILE* err) {
        return orient::cli::run_convert(o, in, out, err);
    });
}

// `orient interpolate --method METHOD --from FROM --keys - --samples N [--degrees] [--json]
// [--start-velocity S] [--end-velocity E] [--show-construction T]`, the keys (one per line:
// time, rotation, and for hermite the angular velocity) as its standard input. S and E empty
// and T NaN leave those options out.
Run interpolate(const std::string& method, const std::string& from, const std::string& keys, int samples, bool degrees,
                bool json, const std::string& start_velocity, const std::string& end_velocity, double construction) {
    orient::cli::InterpolateOptions o;
    o.method = method, o.from = from, o.keys = "-", o.samples = samples, o.degrees = degrees, o.json = json;
    o.start_velocity = start_velocity, o.end_velocity = end_velocity;
    if (!std::isnan(construction)) o.construction = construction;
    return run_on(keys, [&](std::FILE* in, std::FILE* out, std::FILE* err) {
        return orient::cli::run_interpolate(o, in, out, err);
    });
}

// A key dragged on the sphere: the rotation `values` (its numbers in the representation
// `from`, as a key line has them) turned by the shortest arc taking the direction a to b (world
// frame), `from_two_vectors(a, b) · q`; `out` has the new numbers in the same representation,
// printed as `orient convert` prints them.
Run turn_key(const std::string& from, bool degrees, const std::string& values, double ax, double ay, double az,
             double bx, double by, double bz) {
    namespace cli = orient::cli;
    Run r;
    const auto fail = [&](const std::string& where, const std::string& message) {
        r.status = 2;
        r.err = where + ": error: " + message + "\n";
        return r;
    };
    auto rep = cli::parse_representation(from);
    if (!rep) return fail("--from", rep.error().message);
    std::vector<cli::Field> fields;
    std::string problem;
    std::size_t column = 0;
    if (!cli::split_numbers(values, fields, problem, column)) return fail("key:" + std::to_string(column), problem);
    std::vector<double> v;
    for (const cli::Field& f : fields) v.push_back(f.value);
    cli::ReadOptions read;
    read.degrees = degrees;
    auto q = cli::to_rotation(*rep, v, read);
    if (!q) return fail("key", q.error().message);
    const orient::Vec3<double> a{ax, ay, az}, b{bx, by, bz};
    if (!(orient::norm(a) > 0) || !(orient::norm(b) > 0) || !std::isfinite(orient::norm(a) + orient::norm(b)))
        return fail("drag", "the directions must be finite and non-zero");
    const auto turned = orient::normalize(orient::from_two_vectors(a, b) * *q);
    for (double x : cli::from_rotation(*rep, turned, degrees, false)) {
        if (!r.out.empty()) r.out += ' ';
        cli::append_number(r.out, x);
    }
    return r;
}

// The 24 Euler conventions, as the command line spells them (XYZ intrinsic, xyz extrinsic).
std::vector<std::string> conventions() {
    std::vector<std::string> names;
    for (const orient::EulerOrder& order : orient::euler_order::all) names.push_back(orient::to_string(order));
    return names;
}

// Other tools' Euler conventions (orient/conventions.hpp), each as "name|its numbers' names":
// "unreal|pitch yaw roll". GLM's and Eigen's are the xyzw row the page already shows.
std::vector<std::string> tool_conventions() {
    std::vector<std::string> out;
    for (const std::string_view name : orient::conventions::tool_convention_examples()) {
        const auto t = orient::conventions::tool_convention(name);
        if (!t || t->kind != orient::conventions::ToolKind::euler) continue;
        std::string entry = t->name + "|";
        for (std::size_t k = 0; k < 3; ++k) entry.append(k ? " " : "").append(t->names[k]);
        out.push_back(std::move(entry));
    }
    return out;
}

}  // namespace

EMSCRIPTEN_BINDINGS(orient) {
    namespace em = emscripten;
    em::value_object<Run>("Run").field("status", &Run::status).field("out", &Run::out).field("err", &Run::err);
    em::register_vector<std::string>("Strings");
    em::function("convert", &convert);
    em::function("interpolate", &interpolate);
    em::function("conventions", &conventions);
    em::function("tool_conventions", &tool_conventions);
    em::function("turn_key", &turn_key);
}
