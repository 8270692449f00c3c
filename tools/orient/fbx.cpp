#include "fbx.hpp"
#include "gltf.hpp"
#include "json.hpp"

#include "common.hpp"
#include "files.hpp"
#include "numbers.hpp"

#include <orient/io/assimp.hpp>
#include <orient/io/gltf.hpp>

#include <nlohmann/json.hpp>

#include <cmath>

namespace orient::cli {

namespace {

// --units, --up and --rest into the reader's options; false after reporting.
bool scene_options(const FbxRead& r, const std::string& default_units, bool default_zero, io::SceneReadOptions& o,
                   std::FILE* err) {
    o.take = r.take;
    const std::string units = r.units.empty() ? default_units : r.units;
    static const std::pair<const char*, double> named[] = {{"m", 1},         {"cm", 0.01},     {"mm", 0.001},
                                                           {"in", 0.0254},   {"ft", 0.3048}};
    if (units != "file") {
        bool found = false;
        for (const auto& [name, metres] : named)
            if (units == name) o.metres_per_unit = metres, found = true;
        double x = 0;
        std::string problem;
        if (!found && parse_number(units, x, problem) && x > 0 && std::isfinite(x)) o.metres_per_unit = x, found = true;
        if (!found) {
            report(err, "--units",
                   "'" + printable(units) + "' is not a unit: file, m, cm, mm, in, ft, or metres per unit (0.01)");
            return false;
        }
    }
    if (r.up == "y")
        o.up = io::SceneUp::y;
    else if (r.up == "z")
        o.up = io::SceneUp::z;
    else if (r.up == "file")
        o.up = io::SceneUp::file;
    else {
        report(err, "--up", "'" + printable(r.up) + "' is not an up axis: y, z or file");
        return false;
    }
    const std::string rest = r.rest.empty() ? (default_zero ? "zero" : "keep") : r.rest;
    if (rest != "zero" && rest != "keep") {
        report(err, "--rest", "'" + printable(rest) + "' is not a rest: zero or keep");
        return false;
    }
    o.zero_rest = rest == "zero";
    return true;
}

// "centimetres" for 0.01 metres per unit, and so on.
std::string unit_name(std::optional<double> metres) {
    if (!metres) return "the file's unit (it does not say which)";
    static const std::pair<double, const char*> names[] = {
        {1, "metres"}, {0.01, "centimetres"}, {0.001, "millimetres"}, {0.0254, "inches"}, {0.3048, "feet"}};
    for (const auto& [m, name] : names)
        if (std::abs(*metres - m) <= 1e-9 * m) return name;
    return "units of " + format_number(*metres, 6) + " m";
}

std::string axis_name(const std::optional<Vec3<double>>& v) {
    if (!v) return "not given";
    const char* names[] = {"X", "Y", "Z"};
    const double c[] = {v->x, v->y, v->z};
    for (int i = 0; i < 3; ++i)
        if (std::abs(std::abs(c[i]) - 1) < 1e-9) return std::string(c[i] > 0 ? "+" : "-") + names[i];
    return format_number(v->x, 4) + "," + format_number(v->y, 4) + "," + format_number(v->z, 4);
}

// The file read as a skeleton with a take, warnings printed; none after reporting (the status
// in `rc`).
std::optional<io::SceneAnimation<double>> read(const std::string& path, const io::SceneReadOptions& o, int& rc,
                                               std::FILE* err) {
    auto g = io::read_scene<double>(path, o);
    if (!g) {
        report(err, path, g.error());
        rc = g.error().code == ErrorCode::invalid_argument ? 2 : 1;
        return std::nullopt;
    }
    for (const std::string& w : g->warnings) std::fprintf(err, "%s: warning: %s\n", path.c_str(), w.c_str());
    if (!g->take) {
        report(err, path, "has no animation (no take): there is nothing to convert; orient fbx info lists what it holds");
        rc = 1;
        return std::nullopt;
    }
    return std::move(g).value();
}

// What was read: the take, the units and axes.
std::string read_note(const io::SceneAnimation<double>& g, const io::SceneReadOptions& o) {
    std::string s = "from take " + std::to_string(*g.take) + " '" + printable(g.take_info.name) + "'";
    s += "; lengths in " + unit_name(g.metres_per_unit);
    s += o.up == io::SceneUp::file ? ", the file's axes" : o.up == io::SceneUp::y ? ", Y up" : ", Z up";
    s += o.zero_rest ? ", rest rotations zeroed" : "";
    if (g.take_info.start != 0)
        s += "; the take's keys start at " + format_number(g.take_info.start, 6) + " s, which is frame 0";
    return s;
}

void print_tree(const io::SceneInfo& info, int parent, int depth, std::FILE* out) {
    for (std::size_t n = 0; n < info.nodes.size(); ++n) {
        const auto& node = info.nodes[n];
        if (node.parent != parent) continue;
        std::string notes;
        if (node.joint >= 0) notes += " joint " + std::to_string(node.joint);
        if (node.folded_into >= 0)
            notes += " pivot helper, folded into '" + printable(info.nodes[std::size_t(node.folded_into)].name) + "'";
        if (node.bone) notes += " bone";
        if (node.mesh) notes += " mesh";
        std::fprintf(out, "  %*s%s%s\n", 2 * depth, "", printable(node.name).c_str(),
                     notes.empty() ? "" : ("  [" + notes.substr(1) + "]").c_str());
        print_tree(info, int(n), depth + 1, out);
    }
}

}  // namespace

int run_fbx_info(const FbxInfoOptions& o, std::FILE* out, std::FILE* err) {
    const auto info = io::describe_scene(o.path);
    if (!info) {
        report(err, o.path, info.error());
        return 1;
    }
    for (const std::string& w : info->warnings) std::fprintf(err, "%s: warning: %s\n", o.path.c_str(), w.c_str());
    const auto vec = [](const std::optional<Vec3<double>>& v) {
        return v ? nlohmann::ordered_json::array({v->x, v->y, v->z}) : nlohmann::ordered_json(nullptr);
    };
    if (o.json) {
        nlohmann::ordered_json doc;
        doc["file"] = o.path;
        doc["format"] = info->format;
        doc["format_version"] = info->format_version;
        doc["generator"] = info->generator;
        doc["metres_per_unit"] = info->metres_per_unit ? nlohmann::ordered_json(*info->metres_per_unit) : nullptr;
        doc["unit_source"] = info->unit_source;
        doc["up"] = vec(info->up);
        doc["front"] = vec(info->front);
        doc["meshes"] = info->meshes;
        doc["bones"] = info->bones;
        doc["joints"] = info->joints;
        auto& nodes = doc["nodes"] = nlohmann::ordered_json::array();
        for (const auto& n : info->nodes)
            nodes.push_back({{"name", n.name},
                             {"parent", n.parent >= 0 ? nlohmann::ordered_json(n.parent) : nullptr},
                             {"joint", n.joint >= 0 ? nlohmann::ordered_json(n.joint) : nullptr},
                             {"folded_into", n.folded_into >= 0 ? nlohmann::ordered_json(n.folded_into) : nullptr},
                             {"bone", n.bone},
                             {"mesh", n.mesh}});
        auto& takes = doc["takes"] = nlohmann::ordered_json::array();
        for (const auto& t : info->takes)
            takes.push_back({{"name", t.name},
                             {"start", t.start},
                             {"duration", t.duration},
                             {"ticks_per_second", t.ticks_per_second},
                             {"channels", t.channels},
                             {"rotation_keys", t.rotation_keys},
                             {"position_keys", t.position_keys},
                             {"scaling_keys", t.scaling_keys},
                             {"key_rate", t.key_rate ? nlohmann::ordered_json(*t.key_rate) : nullptr}});
        std::fprintf(out, "%s\n", json_text(doc, 2).c_str());
        return 0;
    }
    std::fprintf(out, "%s: %s%s%s\n", o.path.c_str(), info->format.empty() ? "(format not named)" : info->format.c_str(),
                 info->format_version.empty() ? "" : (" " + info->format_version).c_str(),
                 info->generator.empty() ? "" : (", written by " + info->generator).c_str());
    std::fprintf(out, "units: %s%s\n", unit_name(info->metres_per_unit).c_str(),
                 info->unit_source.empty() ? "" : (" (" + info->unit_source + ")").c_str());
    std::fprintf(out, "axes: up %s, front %s\n", axis_name(info->up).c_str(), axis_name(info->front).c_str());
    std::fprintf(out, "%s, %s (bones or animated nodes and their ancestors), %s, %s in meshes\n",
                 plural(info->nodes.size(), "node", "nodes").c_str(), plural(info->joints, "joint", "joints").c_str(),
                 plural(info->meshes, "mesh", "meshes").c_str(), plural(info->bones, "bone", "bones").c_str());
    std::fprintf(out, "\nnodes:\n");
    print_tree(*info, -1, 0, out);
    std::fprintf(out, "\n%s:\n", plural(info->takes.size(), "take", "takes").c_str());
    for (std::size_t i = 0; i < info->takes.size(); ++i) {
        const auto& t = info->takes[i];
        std::fprintf(out, "  %zu '%s': %s s from %s s, %s; keys: %zu rotation, %zu position, %zu scaling; %s\n", i,
                     printable(t.name).c_str(), format_number(t.duration, 6).c_str(), format_number(t.start, 6).c_str(),
                     plural(t.channels, "channel", "channels").c_str(), t.rotation_keys, t.position_keys,
                     t.scaling_keys,
                     t.key_rate ? ("evenly spaced at " + format_number(*t.key_rate, 6) + " fps").c_str()
                                : "not evenly spaced at one rate");
    }
    return 0;
}

int run_fbx_to_bvh(const FbxToBvhOptions& o, std::FILE* out, std::FILE* err) {
    const auto fps = parse_fps(o.fps, false, err);
    if (!fps) return 2;
    io::SceneReadOptions ro;
    if (!scene_options(o.read, "file", true, ro, err)) return 2;
    if (!check_output(o.output, {o.input}, err)) return 2;
    int rc = 0;
    const auto g = read(o.input, ro, rc, err);
    if (!g) return rc;
    std::string summary;
    const ClipToBvh c{*fps, o.order, 1, o.filter_euler, o.precision};
    if (const int status = write_clip_as_bvh(o.input, o.output, g->skeleton, g->clip, g->take_info.key_rate,
                                             g->duration_slack, c, summary, err))
        return status;
    std::fprintf(out, "%s, %s\n", summary.c_str(), read_note(*g, ro).c_str());
    return 0;
}

int run_fbx_to_gltf(const FbxToGltfOptions& o, std::FILE* out, std::FILE* err) {
    const auto fps = parse_fps(o.fps, false, err);
    if (!fps) return 2;
    io::SceneReadOptions ro;
    if (!scene_options(o.read, "m", false, ro, err)) return 2;
    const std::string& path = o.output.path;
    const std::string ext = path.substr(std::min(path.size(), path.find_last_of('.')));
    if (ext != ".gltf" && ext != ".glb") {
        report(err, path, "the output must end in .gltf (with a .bin beside it) or .glb");
        return 2;
    }
    if (!check_output(o.output, {o.input}, err)) return 2;
    int rc = 0;
    const auto g = read(o.input, ro, rc, err);
    if (!g) return rc;
    std::string note;
    const double rate = output_rate(*fps, g->take_info.key_rate, note);
    io::GltfExportOptions go;
    go.bake.frame_time = 1 / rate;
    go.bake.duration_slack = g->duration_slack;
    const auto frames = anim::frame_count(g->clip, go.bake);
    if (!frames) {
        report(err, "--fps",
               "at " + format_number(rate, 6) + " fps the take's " + format_number(g->clip.duration(), 6) +
                   " s make too many frames");
        return 2;
    }
    std::string list;
    if (const int status = write_gltf_outputs(io::to_gltf(g->skeleton, g->clip, path, go), o.output, {o.input}, list,
                                              err))
        return status;
    std::fprintf(out, "wrote %s: %s, %s at %s fps%s, %s\n", list.c_str(),
                 plural(g->skeleton.size(), "joint", "joints").c_str(), plural(*frames, "frame", "frames").c_str(),
                 format_number(rate, 6).c_str(), note.c_str(), read_note(*g, ro).c_str());
    return 0;
}

}  // namespace orient::cli
