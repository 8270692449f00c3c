// The editing view's half of orient's JavaScript API (docs/web.md): `orient ik two-bone`,
// `orient ik chain` and `orient bvh retarget --json`, run on the page's input and on files in
// the module's in-memory file system.
#include "bvh.hpp"
#include "ik.hpp"
#include "run.hpp"

#include <emscripten/bind.h>

#include <string>

namespace {

using orient::web::Run;
using orient::web::run_on;

// `orient ik two-bone --root R --mid M --end E --target T [--pole P] --soften S --weight W --json`
// (P empty: no pole).
Run ik_two_bone(const std::string& root, const std::string& mid, const std::string& end, const std::string& target,
                const std::string& pole, double soften, double weight) {
    orient::cli::IkTwoBoneOptions o;
    o.root = root, o.mid = mid, o.end = end, o.target = target, o.pole = pole;
    o.soften = soften, o.weight = weight, o.json = true;
    return run_on("", [&](std::FILE*, std::FILE* out, std::FILE* err) { return run_ik_two_bone(o, out, err); });
}

// `orient ik chain --solver S --offsets O --target T [--limit L]… --degrees --cones N --json`,
// the limits separated by '|'.
Run ik_chain(const std::string& solver, const std::string& offsets, const std::string& target, const std::string& limits,
             int cones) {
    orient::cli::IkChainOptions o;
    o.solver = solver, o.offsets = offsets, o.target = target, o.degrees = true, o.cones = cones, o.json = true;
    for (std::size_t at = 0; !limits.empty() && at <= limits.size();) {
        const std::size_t bar = limits.find('|', at);
        o.limits.push_back(limits.substr(at, bar == std::string::npos ? std::string::npos : bar - at));
        if (bar == std::string::npos) break;
        at = bar + 1;
    }
    return run_on("", [&](std::FILE*, std::FILE* out, std::FILE* err) { return run_ik_chain(o, out, err); });
}

// `orient bvh retarget --json --force SOURCE --onto TARGET OUTPUT` on files in memory.
Run bvh_retarget(const std::string& source, const std::string& onto, const std::string& output) {
    orient::cli::BvhRetargetOptions o;
    o.input.path = source, o.onto = onto, o.output = {output, true}, o.json = true;
    return run_on("", [&](std::FILE*, std::FILE* out, std::FILE* err) { return run_bvh_retarget(o, out, err); });
}

}  // namespace

EMSCRIPTEN_BINDINGS(orient_edit) {
    namespace em = emscripten;
    em::function("ik_two_bone", &ik_two_bone);
    em::function("ik_chain", &ik_chain);
    em::function("bvh_retarget", &bvh_retarget);
}
