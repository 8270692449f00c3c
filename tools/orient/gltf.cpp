#include "gltf.hpp"
#include "json.hpp"

#include "common.hpp"
#include "numbers.hpp"

#include <orient/io/bvh.hpp>
#include <orient/io/bvh_animation.hpp>
#include <orient/io/gltf.hpp>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <cerrno>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace orient::cli {

namespace {

// The animation `which` names (its index, or its name) among `info`'s; none after reporting.
std::optional<std::size_t> find_animation(const io::GltfInfo& info, const std::string& which, const std::string& path,
                                          std::FILE* err) {
    std::size_t index = 0;
    if (parse_count(which, index) && index < info.animations.size()) return index;
    for (std::size_t a = 0; a < info.animations.size(); ++a)
        if (info.animations[a].name == which) return a;
    std::string names;
    for (std::size_t a = 0; a < info.animations.size(); ++a)
        names += (a ? ", " : "") + std::to_string(a) +
            (info.animations[a].name.empty() ? "" : " '" + printable(info.animations[a].name) + "'");
    report(err, path,
           info.animations.empty() ? std::string("has no animation")
                                   : "has no animation '" + printable(which) + "': it has " + names);
    return std::nullopt;
}

// The nodes below `parent` (−1: the roots), indented by depth, into `out`.
void print_tree(const io::GltfInfo& info, int parent, int depth, std::FILE* out) {
    for (std::size_t n = 0; n < info.nodes.size(); ++n) {
        const auto& node = info.nodes[n];
        if (node.parent != parent) continue;
        std::string carries;
        if (node.mesh) carries += " mesh";
        if (node.camera) carries += " camera";
        if (node.skin) carries += " skin";
        if (node.joint < 0) carries += " (not in the default scene)";
        std::fprintf(out, "  %*s%s  [node %zu]%s\n", 2 * depth, "", node.name.c_str(), n, carries.c_str());
        print_tree(info, int(n), depth + 1, out);
    }
}

}  // namespace

double output_rate(const std::optional<double>& fps, const std::optional<double>& key_rate, std::string& note) {
    if (fps) {
        note = key_rate && std::abs(*key_rate - *fps) <= 1e-9 * *fps
            ? " (the keys' own rate)"
            : " (resampled" + (key_rate ? " from keys at " + format_number(*key_rate, 6) + " fps)" : ")");
        return *fps;
    }
    if (key_rate) {
        note = " (the keys' own rate)";
        return *key_rate;
    }
    note = " (the keys are not evenly spaced: sampled at 30 fps; --fps sets another rate)";
    return 30;
}

int write_clip_as_bvh(const std::string& input, const OutputFile& output, const anim::Skeleton<double>& skeleton,
                      const anim::Clip<double>& clip, std::optional<double> key_rate, double slack, const ClipToBvh& c,
                      std::string& summary, std::FILE* err) {
    // BVH holds no scale: say which joints lose theirs.
    for (std::size_t j = 0; j < skeleton.size(); ++j) {
        const Vec3<double>& s = skeleton.rest(j).scale;
        const bool rest_scaled = s.x != 1 || s.y != 1 || s.z != 1;
        if (clip.joint(j).scale || rest_scaled)
            std::fprintf(err, "%s: warning: joint '%s' has %s, which BVH cannot hold: it is not written\n",
                         input.c_str(), printable(skeleton.name(j)).c_str(),
                         clip.joint(j).scale ? "a scale channel" : "a rest scale");
    }
    std::string rate_note;
    const double rate = output_rate(c.fps, key_rate, rate_note);
    io::Bvh like = io::bvh_hierarchy(skeleton, clip);
    io::BvhFromClipOptions co;
    if (!parse_orders(c.order, like, co, err)) return 2;
    co.filter_euler = c.filter_euler;
    co.bake.frame_time = 1 / rate;
    co.bake.duration_slack = slack;  // the key times' rounding
    if (!anim::frame_count(clip, co.bake)) {
        report(err, "--fps",
               "at " + format_number(rate, 6) + " fps the animation's " + format_number(clip.duration(), 6) +
                   " s make too many frames");
        return 2;
    }
    auto converted = io::to_bvh(like, clip, co);
    if (!converted) {
        report(err, input, converted.error());
        return 1;
    }
    io::Bvh& bvh = converted.value();
    bvh.frame_time = 1 / rate;
    if (c.scale != 1) {  // lengths: the offsets and the position channels
        for (auto& j : bvh.joints) {
            j.offset = j.offset * c.scale;
            for (std::size_t k = 0; k < j.channels.size(); ++k)
                if (j.channels[k] <= io::BvhChannel::z_position)
                    for (std::size_t f = 0; f < bvh.frames; ++f) bvh.value(f, j.first_channel + k) *= c.scale;
        }
    }
    if (auto e = write_bvh_file(output, c.precision, bvh)) {
        report(err, output.path, *e);
        return 1;
    }
    summary = "wrote " + output.path + ": " + plural(bvh.joints.size(), "joint", "joints") + ", " +
              plural(bvh.frames, "frame", "frames") + " at " + format_number(rate, 6) + " fps" + rate_note;
    return 0;
}

int run_gltf_info(const GltfInfoOptions& o, std::FILE* out, std::FILE* err) {
    const auto info = io::describe_gltf(o.path);
    if (!info) {
        report(err, o.path, info.error());
        return 1;
    }
    for (const std::string& w : info->warnings) std::fprintf(err, "%s: warning: %s\n", o.path.c_str(), w.c_str());
    if (o.json) {
        nlohmann::ordered_json doc;
        doc["file"] = o.path;
        doc["version"] = info->version;
        doc["generator"] = info->generator;
        doc["scenes"] = info->scenes;
        doc["meshes"] = info->meshes;
        doc["skins"] = info->skins;
        auto& nodes = doc["nodes"] = nlohmann::ordered_json::array();
        for (const auto& n : info->nodes)
            nodes.push_back({{"name", n.name},
                             {"parent", n.parent >= 0 ? nlohmann::ordered_json(n.parent) : nullptr},
                             {"in_scene", n.joint >= 0},
                             {"mesh", n.mesh},
                             {"camera", n.camera},
                             {"skin", n.skin}});
        auto& anims = doc["animations"] = nlohmann::ordered_json::array();
        for (const auto& a : info->animations) {
            nlohmann::ordered_json e;
            e["name"] = a.name;
            e["start"] = a.start;
            e["end"] = a.end;
            e["duration"] = a.end - a.start;
            e["key_rate"] = a.key_rate ? nlohmann::ordered_json(*a.key_rate) : nullptr;
            auto& chans = e["channels"] = nlohmann::ordered_json::array();
            for (const auto& c : a.channels)
                chans.push_back({{"node", c.node},
                                 {"node_name", info->nodes[c.node].name},
                                 {"path", c.path},
                                 {"interpolation", c.interpolation},
                                 {"keys", c.keys},
                                 {"start", c.start},
                                 {"end", c.end}});
            anims.push_back(std::move(e));
        }
        std::fprintf(out, "%s\n", json_text(doc, 2).c_str());
        return 0;
    }
    std::fprintf(out, "%s: glTF %s%s, %s, %s, %s, %s, %s\n", o.path.c_str(), info->version.c_str(),
                 info->generator.empty() ? "" : (" by " + info->generator).c_str(),
                 plural(info->scenes, "scene", "scenes").c_str(), plural(info->nodes.size(), "node", "nodes").c_str(),
                 plural(info->meshes, "mesh", "meshes").c_str(), plural(info->skins, "skin", "skins").c_str(),
                 plural(info->animations.size(), "animation", "animations").c_str());
    std::fprintf(out, "\nnodes (the default scene's hierarchy; orient gltf to-bvh makes each a joint):\n");
    print_tree(*info, -1, 0, out);
    for (std::size_t ai = 0; ai < info->animations.size(); ++ai) {
        const auto& a = info->animations[ai];
        std::fprintf(out, "\nanimation %zu%s: %s, %s to %s s (%s s)%s\n", ai,
                     a.name.empty() ? "" : (" '" + a.name + "'").c_str(),
                     plural(a.channels.size(), "channel", "channels").c_str(), format_number(a.start, 6).c_str(),
                     format_number(a.end, 6).c_str(), format_number(a.end - a.start, 6).c_str(),
                     a.key_rate ? (", keys evenly spaced at " + format_number(*a.key_rate, 6) + " fps").c_str()
                                : ", keys not evenly spaced at one rate");
        std::size_t width = 4;
        for (const auto& c : a.channels) width = std::max(width, info->nodes[c.node].name.size());
        std::fprintf(out, "  %-*s  %-11s  %-13s  %6s  %-9s  %s\n", int(width), "node", "path", "interpolation", "keys",
                     "from (s)", "to (s)");
        for (const auto& c : a.channels)
            std::fprintf(out, "  %-*s  %-11s  %-13s  %6zu  %-9s  %s\n", int(width), info->nodes[c.node].name.c_str(),
                         c.path.c_str(), c.interpolation.c_str(), c.keys, format_number(c.start, 6).c_str(),
                         format_number(c.end, 6).c_str());
    }
    return 0;
}

int run_gltf_to_bvh(const GltfToBvhOptions& o, std::FILE* out, std::FILE* err) {
    const auto fps = parse_fps(o.fps, false, err);
    if (!fps) return 2;
    if (!(o.scale > 0) || !std::isfinite(o.scale)) {
        report(err, "--scale", "the scale must be positive and finite, got " + format_number(o.scale));
        return 2;
    }
    if (!check_output(o.output, {o.input}, err)) return 2;
    const auto info = io::describe_gltf(o.input);
    if (!info) {
        report(err, o.input, info.error());
        return 1;
    }
    const auto index = find_animation(*info, o.animation, o.input, err);
    if (!index) return info->animations.empty() ? 1 : 2;
    auto g = io::read_gltf<double>(o.input, *index);
    if (!g) {
        report(err, o.input, g.error());
        return 1;
    }
    for (const std::string& w : g->warnings) std::fprintf(err, "%s: warning: %s\n", o.input.c_str(), w.c_str());
    const io::GltfAnimationInfo& a = info->animations[*index];
    ClipToBvh c{*fps, o.order, o.scale, o.filter_euler, o.precision};
    std::string summary;
    if (const int rc = write_clip_as_bvh(o.input, o.output, g->skeleton, g->clip, a.key_rate, g->duration_slack, c,
                                         summary, err))
        return rc;
    std::fprintf(out, "%s, from animation %zu%s\n", summary.c_str(), *index,
                 a.name.empty() ? "" : (" '" + a.name + "'").c_str());
    if (a.start > 0)
        std::fprintf(out, "the animation's keys start at %s s: the frames start at 0, holding its first keys\n",
                     format_number(a.start, 6).c_str());
    return 0;
}

namespace {

namespace fs = std::filesystem;

bool has_validator(const fs::path& dir) {
    std::error_code ec;
    return !dir.empty() && fs::exists(dir / "node_modules" / "gltf-validator" / "package.json", ec);
}

// The program `name` on PATH, if there is one.
std::optional<std::string> on_path(const std::string& name) {
    const char* path = std::getenv("PATH");
    for (const std::string& dir : split_list(path ? path : "", ':')) {
        std::error_code ec;
        const fs::path p = fs::path(dir.empty() ? "." : dir) / name;
        if (fs::is_regular_file(p, ec) && ::access(p.c_str(), X_OK) == 0) return p.string();
    }
    return std::nullopt;
}

}  // namespace

int run_gltf_validate(const GltfValidateOptions& o, std::FILE* out, std::FILE* err) {
    // Where the validator may be: --validator, $ORIENT_GLTF_VALIDATOR, then beside the tool
    // (the build tree's gltf-validator/, where scripts/setup.sh installs it, or an install's
    // share/orient/gltf-validator/).
    std::vector<std::pair<fs::path, std::string>> places;
    if (!o.validator.empty()) places.push_back({o.validator, "--validator"});
    if (const char* env = std::getenv("ORIENT_GLTF_VALIDATOR"); env && *env)
        places.push_back({env, "ORIENT_GLTF_VALIDATOR"});
    places.push_back({beside_executable("gltf-validator"), "the build tree"});
    places.push_back({beside_executable("share/orient/gltf-validator"), "the install"});
    std::optional<fs::path> modules;
    std::string looked;
    for (const auto& [dir, why] : places) {
        if (has_validator(dir)) {
            modules = dir;
            break;
        }
        looked += "\n  " + dir.string() + " (" + why + ")";
        if (!o.validator.empty()) break;  // asked for this one: no other
    }
    const fs::path script = beside_executable("share/orient/validate_gltf.cjs");
    const auto node = on_path("node");
    const char* install =
        "\nThe Khronos glTF-Validator runs in node: install node (apt-get install nodejs npm), then "
        "'npm install gltf-validator' in a directory and pass it as --validator DIR or ORIENT_GLTF_VALIDATOR";
    if (!node) {
        report(err, "gltf validate", std::string("the glTF-Validator cannot run: node is not on PATH") + install);
        return 2;
    }
    if (!modules) {
        report(err, "gltf validate",
               "the glTF-Validator is not installed: no node_modules/gltf-validator in" + looked + install);
        return 2;
    }
    std::error_code ec;
    if (!fs::exists(script, ec)) {
        report(err, "gltf validate", "orient's validation script is missing: " + script.string());
        return 2;
    }
    for (const std::string& f : o.files)
        if (!fs::is_regular_file(f, ec)) {
            report(err, f, "cannot read the file: it does not exist or is not a file");
            return 1;
        }
    std::fflush(out);
    std::vector<std::string> args{*node, script.string(), modules->string()};
    args.insert(args.end(), o.files.begin(), o.files.end());
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    pid_t pid = 0;
    if (posix_spawn(&pid, node->c_str(), nullptr, nullptr, argv.data(), environ) != 0) {
        report(err, "gltf validate", "could not start " + *node);
        return 2;
    }
    int status = 0;
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    if (!WIFEXITED(status)) return 2;
    const int code = WEXITSTATUS(status);
    return code == 0 || code == 1 ? code : 2;
}

}  // namespace orient::cli
