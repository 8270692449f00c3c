// orient's JavaScript API (docs/web.md): the command line's own subcommands, run in the page
// on text in memory instead of files and pipes. Every number the page shows is therefore
// exactly what `orient convert` prints for the same input; the page computes nothing itself.
#include "convert.hpp"
#include "interpolate.hpp"
#include "run.hpp"

#include <orient/euler.hpp>

#include <emscripten/bind.h>

#include <string>
#include <vector>

namespace {

using orient::web::Run;
using orient::web::run_on;

// `orient convert --from FROM --to TO [--degrees] [--json]`, one rotation per line of `input`
// (its standard input).
Run convert(const std::string& from, const std::string& to, const std::string& input, bool degrees, bool json) {
    orient::cli::ConvertOptions o;
    o.from = from, o.to = to, o.degrees = degrees, o.json = json;
    return run_on(input, [&](std::FILE* in, std::FILE* out, std::FILE* err) {
        return orient::cli::run_convert(o, in, out, err);
    });
}

// `orient interpolate --method METHOD --from FROM --keys - --samples N [--degrees] [--json]`,
// the keys (one per line: time, rotation, and for hermite the angular velocity) as its
// standard input.
Run interpolate(const std::string& method, const std::string& from, const std::string& keys, int samples, bool degrees,
                bool json) {
    orient::cli::InterpolateOptions o;
    o.method = method, o.from = from, o.keys = "-", o.samples = samples, o.degrees = degrees, o.json = json;
    return run_on(keys, [&](std::FILE* in, std::FILE* out, std::FILE* err) {
        return orient::cli::run_interpolate(o, in, out, err);
    });
}

// The 24 Euler conventions, as the command line spells them (XYZ intrinsic, xyz extrinsic).
std::vector<std::string> conventions() {
    std::vector<std::string> names;
    for (const orient::EulerOrder& order : orient::euler_order::all) names.push_back(orient::to_string(order));
    return names;
}

}  // namespace

EMSCRIPTEN_BINDINGS(orient) {
    namespace em = emscripten;
    em::value_object<Run>("Run").field("status", &Run::status).field("out", &Run::out).field("err", &Run::err);
    em::register_vector<std::string>("Strings");
    em::function("convert", &convert);
    em::function("interpolate", &interpolate);
    em::function("conventions", &conventions);
}
