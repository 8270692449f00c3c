// The motion-capture view's half of orient's JavaScript API (docs/web.md): `orient bvh`'s own
// subcommands, run on files in the module's in-memory file system. A file dropped on the page
// is written there under its own name, so that every message reads as the command line's
// would for a file of that name (`walk.bvh:12:5: error: …`).
#include "bvh.hpp"
#include "run.hpp"

#include <orient/io/bvh.hpp>
#include <orient/io/bvh_report.hpp>

#include <emscripten/bind.h>
#include <emscripten/val.h>

#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace {

using emscripten::val;
using orient::web::Run;
using orient::web::run_on;

Run failed(std::string message) { return {1, "", "orient: error: " + message + "\n"}; }

// A name the page may use for a file: one path component, printable.
bool plain_name(const std::string& name) {
    if (name.empty() || name == "." || name == ".." || name.size() > 255) return false;
    for (char c : name)
        if (c == '/' || static_cast<unsigned char>(c) < 0x20) return false;
    return true;
}

// Writes `bytes` to the file `name` (replacing it): what the page was given, as it was given.
Run put_file(const std::string& name, const std::string& bytes) {
    if (!plain_name(name)) return failed("'" + name + "' is not a plain file name");
    std::ofstream f(name, std::ios::binary | std::ios::trunc);
    f.write(bytes.data(), std::streamsize(bytes.size()));
    f.close();
    if (!f) return failed(name + ": could not be written to memory");
    return {};
}

// The bytes of the file `name` as a new Uint8Array (empty when there is none), removing it.
val take_file(const std::string& name) {
    std::string bytes;
    if (plain_name(name)) {
        std::ifstream f(name, std::ios::binary);
        bytes.assign(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
        std::remove(name.c_str());
    }
    return val::global("Uint8Array").new_(emscripten::typed_memory_view(bytes.size(), bytes.data()));
}

// `orient bvh info --json --lock-degrees D FILE`.
Run bvh_info(const std::string& name, double lock_degrees) {
    orient::cli::BvhInfoOptions o;
    o.input.path = name, o.json = true, o.lock_degrees = lock_degrees;
    return run_on("", [&](std::FILE*, std::FILE* out, std::FILE* err) { return run_bvh_info(o, out, err); });
}

// `orient bvh positions --all FILE`: every frame's joint positions, as text.
Run bvh_positions(const std::string& name) {
    orient::cli::BvhPositionsOptions o;
    o.input.path = name, o.all = true;
    return run_on("", [&](std::FILE*, std::FILE* out, std::FILE* err) { return run_bvh_positions(o, out, err); });
}

// `orient bvh to-gltf --force FILE OUT` (OUT ends in .glb or .gltf); take_file(OUT) has it.
Run bvh_to_gltf(const std::string& name, const std::string& output) {
    if (!plain_name(output)) return failed("'" + output + "' is not a plain file name");
    orient::cli::BvhToGltfOptions o;
    o.input.path = name, o.output = {output, true};
    return run_on("", [&](std::FILE*, std::FILE* out, std::FILE* err) { return run_bvh_to_gltf(o, out, err); });
}

// One joint's rotation channels, frame by frame: as the file has them (`order` empty and no
// filter), or as `orient bvh convert --order JOINT=ORDER [--filter-euler]` writes them. An
// object { status, err, order (the channels' sequence, such as "ZXY"), names (the channels
// in file order), degrees (Float64Array, frames × 3), near_lock and jumps (frame numbers, from
// `orient bvh info`'s analysis of those channels with the threshold `lock_degrees`) }.
val joint_channels(const std::string& name, const std::string& joint, const std::string& order, bool filter,
                   double lock_degrees) {
    val result = val::object();
    const auto fail = [&](const Run& r) {
        result.set("status", r.status ? r.status : 1);
        result.set("err", r.err);
        return result;
    };
    std::string source = name;
    const std::string converted = ".channels.bvh";
    if (!order.empty() || filter) {
        orient::cli::BvhConvertOptions o;
        o.input.path = name, o.output = {converted, true};
        if (!order.empty()) o.order = joint + "=" + order;
        o.filter_euler = filter;
        const Run r =
            run_on("", [&](std::FILE*, std::FILE* out, std::FILE* err) { return run_bvh_convert(o, out, err); });
        if (r.status) return fail(r);
        source = converted;
    }
    auto read = orient::io::read_bvh_file(source);
    if (source == converted) std::remove(converted.c_str());
    if (!read) return fail(failed(name + ": " + read.error().message));
    const orient::io::Bvh& b = read->bvh;
    const auto found = b.find(joint);
    if (!found) return fail(failed("no joint called '" + joint + "' in " + name));
    const std::size_t j = *found;
    const auto seq = orient::io::rotation_order(b.joints[j]);
    if (!seq) return fail(failed("joint '" + joint + "' has no three rotation channels in a valid order"));
    std::vector<std::size_t> channels;
    val names = val::array();
    for (std::size_t i = 0; i < b.joints[j].channels.size(); ++i)
        if (b.joints[j].channels[i] >= orient::io::BvhChannel::x_rotation) {
            channels.push_back(b.joints[j].first_channel + i);
            names.call<void>("push", std::string(orient::io::to_string(b.joints[j].channels[i])));
        }
    std::vector<double> degrees;
    degrees.reserve(3 * b.frames);
    for (std::size_t f = 0; f < b.frames; ++f)
        for (std::size_t c : channels) degrees.push_back(b.value(f, c));
    const auto report = orient::io::analyze(b, lock_degrees)[j];
    const auto frames = [](const std::vector<std::size_t>& list) {
        val a = val::array();
        for (std::size_t f : list) a.call<void>("push", double(f));
        return a;
    };
    result.set("status", 0);
    result.set("err", std::string());
    result.set("order", orient::to_string(*seq));
    result.set("names", names);
    result.set("degrees",
               val::global("Float64Array").new_(emscripten::typed_memory_view(degrees.size(), degrees.data())));
    result.set("near_lock", frames(report.near_lock));
    result.set("jumps", frames(report.discontinuities));
    return result;
}

}  // namespace

EMSCRIPTEN_BINDINGS(orient_mocap) {
    namespace em = emscripten;
    em::function("put_file", &put_file);
    em::function("take_file", &take_file);
    em::function("bvh_info", &bvh_info);
    em::function("bvh_positions", &bvh_positions);
    em::function("bvh_to_gltf", &bvh_to_gltf);
    em::function("joint_channels", &joint_channels);
}
