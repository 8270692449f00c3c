// `orient bvh retarget` and `orient bvh ik`: motion put on another skeleton, and joints
// posed by inverse kinematics over a range of frames (orient/anim/retarget.hpp, anim/ik.hpp).
#include "bvh.hpp"

#include "common.hpp"
#include "files.hpp"
#include "ik.hpp"
#include "numbers.hpp"

#include <orient/anim/ik.hpp>
#include <orient/anim/retarget.hpp>
#include <orient/io/gltf.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace orient::cli {
namespace {

// 'text', printable (built by appending: GCC 12's -Wrestrict misfires on "'" + s).
std::string quote(std::string_view text) {
    std::string q(1, '\'');
    q += printable(text);
    q += '\'';
    return q;
}

std::string axis_name(const Vec3<double>& v) {
    for (int i = 0; i < 3; ++i)
        if (v[i] != 0) return std::string(v[i] > 0 ? "+" : "-") + char('X' + i);
    return "?";
}

std::optional<anim::BakedClip<double>> frames_of(const io::Animation<double>& a, const std::string& path,
                                                 std::FILE* err) {
    auto f = anim::bake(a.clip, a.bake_options(a.frame_time));
    if (!f) {
        report(err, path, f.error());
        return std::nullopt;
    }
    return std::move(f).value();
}

// --rest / --target-rest: "tpose", "frame:N" (source only), or a BVH of the same skeleton
// whose first frame is the pose.
bool parse_rest(const std::string& text, const char* option, const io::Animation<double>& a, bool frames_allowed,
                anim::RestPose<double>& out, std::FILE* err) {
    using K = anim::RestPose<double>::Kind;
    if (text == "tpose") {
        out.kind = K::skeleton;
        return true;
    }
    if (text.rfind("frame:", 0) == 0) {
        if (!frames_allowed) {
            report(err, option, quote(text) + ": the target has no frames to choose from; use tpose or a BVH");
            return false;
        }
        std::size_t n = 0;
        if (!parse_count(text.substr(6), n)) {
            report(err, option, quote(text) + ": expected frame:N with N a frame number");
            return false;
        }
        out.kind = K::frame;
        out.frame = n;
        return true;
    }
    const auto b = load(BvhInput{text, false}, err);
    if (!b) return false;
    const auto pose = animate(*b, text, "slerp", err);
    if (!pose) return false;
    if (pose->skeleton.size() != a.skeleton.size()) {
        report(err, option,
               text + " has " + std::to_string(pose->skeleton.size()) + " joints, the skeleton it poses " +
                   std::to_string(a.skeleton.size()) + ": a rest pose is a BVH of the same skeleton");
        return false;
    }
    for (std::size_t j = 0; j < a.skeleton.size(); ++j)
        if (pose->skeleton.name(j) != a.skeleton.name(j)) {
            report(err, option,
                   text + ": joint " + std::to_string(j) + " is '" + printable(pose->skeleton.name(j)) + "', not '" +
                       printable(a.skeleton.name(j)) + "': a rest pose is a BVH of the same skeleton");
            return false;
        }
    out.kind = K::pose;
    out.pose = anim::Pose<double>::rest(pose->skeleton);
    anim::ClipSampler<double> sampler(pose->clip);
    sampler.sample(0, out.pose);
    return true;
}

std::string names_list(const anim::Skeleton<double>& s, const std::vector<std::size_t>& joints) {
    if (joints.empty()) return "none";
    std::string list;
    for (std::size_t j : joints) {
        if (!list.empty()) list += ", ";
        list += printable(s.name(j));
    }
    return list;
}

}  // namespace

int run_bvh_retarget(const BvhRetargetOptions& o, std::FILE* out, std::FILE* err) {
    if (o.feet != "auto" && o.feet != "off") {
        report(err, "--feet", quote(o.feet) + ": use auto or off");
        return 2;
    }
    if (!(o.contact_height > 0) || !(o.contact_speed > 0) || !std::isfinite(o.contact_height) ||
        !std::isfinite(o.contact_speed)) {
        report(err, "--contact-height/--contact-speed", "the contact thresholds must be positive numbers");
        return 2;
    }
    const std::string& path = o.output.path;
    const std::string ext = path.substr(std::min(path.size(), path.find_last_of('.')));
    if (ext != ".bvh" && ext != ".glb" && ext != ".gltf") {
        report(err, path, "the output must end in .bvh, .glb or .gltf");
        return 2;
    }
    if (!check_output(o.output, {o.input.path, o.onto}, err)) return 2;
    const auto src = load(o.input, err);
    if (!src) return 1;
    const auto dst = load(BvhInput{o.onto, o.input.lenient}, err);
    if (!dst) return 1;
    const auto a = animate(*src, o.input.path, "slerp", err);
    if (!a) return 1;
    const auto t = animate(*dst, o.onto, "slerp", err);
    if (!t) return 1;
    const auto frames = frames_of(*a, o.input.path, err);
    if (!frames) return 1;

    anim::RetargetOptions<double> ro;
    ro.feet = o.feet == "auto";
    ro.contacts.height = o.contact_height;
    ro.contacts.speed = o.contact_speed;
    if (!parse_rest(o.rest, "--rest", *a, true, ro.source_rest, err)) return 2;
    if (!parse_rest(o.target_rest, "--target-rest", *t, false, ro.target_rest, err)) return 2;
    if (!o.map.empty()) {
        std::string text;
        if (auto e = read_file(o.map, text)) {
            report(err, o.map, *e);
            return 1;
        }
        auto m = anim::read_joint_map(text, a->skeleton, t->skeleton);
        if (!m) {
            report(err, o.map, m.error());
            return 1;
        }
        ro.map = std::move(m).value();
    }
    auto r = anim::retarget(a->skeleton, *frames, t->skeleton, ro);
    if (!r) {
        report(err, o.input.path, r.error());
        return 1;
    }
    const anim::RetargetReport<double>& rep = r->report;

    std::vector<std::pair<std::string, std::string>> files;
    if (ext == ".bvh") {
        io::BvhFromClipOptions co;
        if (!parse_orders(o.order, *dst, co, err)) return 2;
        co.filter_euler = true;
        auto b = io::to_bvh(*dst, r->frames, co);
        if (!b) {
            report(err, path, b.error());
            return 1;
        }
        if (auto e = write_bvh_file(o.output, o.precision, *b)) {
            report(err, path, *e);
            return 1;
        }
    } else {
        if (!(o.scale > 0) || !std::isfinite(o.scale)) {
            report(err, "--scale", "the scale must be positive, got " + format_number(o.scale));
            return 2;
        }
        io::GltfExportOptions go;
        go.scale = o.scale;
        go.bake.frame_time = r->frames.frame_time;
        auto made = io::to_gltf(t->skeleton, r->frames, path, go);
        if (!made) {
            report(err, path, made.error());
            return 1;
        }
        for (auto& f : *made) {
            if (!check_output(OutputFile{f.path, o.output.force}, {o.input.path, o.onto}, err)) return 2;
            files.emplace_back(f.path, f.bytes);
        }
        if (auto e = write_files_atomically(files)) {
            report(err, path, *e);
            return 1;
        }
    }

    if (o.json) {
        using nlohmann::json;
        const auto names = [](const anim::Skeleton<double>& s, const std::vector<std::size_t>& js) {
            json list = json::array();
            for (std::size_t j : js) list.push_back(s.name(j));
            return list;
        };
        json pairs = json::array();
        for (const auto& [j, k] : rep.map.pairs) pairs.push_back({a->skeleton.name(j), t->skeleton.name(k)});
        json feet = json::array();
        for (const auto& f : rep.feet) {
            json ranges = json::array();
            for (std::size_t k = 0; k < f.contact.size(); ++k)
                if (f.contact[k] && (k == 0 || !f.contact[k - 1])) {
                    std::size_t e = k;
                    while (e + 1 < f.contact.size() && f.contact[e + 1]) ++e;
                    ranges.push_back({k, e});
                }
            feet.push_back({{"source_joint", f.source_joint},
                            {"target_joint", f.target_joint},
                            {"contacts", ranges},
                            {"contact_frames", f.contact_frames},
                            {"skate_before_mean", f.skate_before_mean},
                            {"skate_before_max", f.skate_before_max},
                            {"skate_after_mean", f.skate_after_mean},
                            {"skate_after_max", f.skate_after_max}});
        }
        const auto v = [](const Vec3<double>& x) { return json{x.x, x.y, x.z}; };
        const json j = {{"map", pairs},
                        {"map_from", o.map.empty() ? "names" : "file"},
                        {"unmapped_source", names(a->skeleton, rep.map.unmapped_source)},
                        {"unmapped_target", names(t->skeleton, rep.map.unmapped_target)},
                        {"scale", rep.scale},
                        {"source_hip_height", rep.source_hip_height},
                        {"target_hip_height", rep.target_hip_height},
                        {"source_up", v(rep.source_up)},
                        {"target_up", v(rep.target_up)},
                        {"feet", feet},
                        {"lowest_hips", rep.lowest_hips},
                        {"frames", r->frames.frames},
                        {"output", path}};
        std::fprintf(out, "%s\n", j.dump(2).c_str());
        return 0;
    }
    std::fprintf(out, "map (%zu pairs%s):\n", rep.map.pairs.size(),
                 o.map.empty() ? ", by joint names" : ", from the file");
    for (const auto& [j, k] : rep.map.pairs)
        std::fprintf(out, "  %s -> %s\n", printable(a->skeleton.name(j)).c_str(),
                     printable(t->skeleton.name(k)).c_str());
    std::fprintf(out, "unmapped in %s: %s\n", o.input.path.c_str(),
                 names_list(a->skeleton, rep.map.unmapped_source).c_str());
    std::fprintf(out, "unmapped in %s (their rest rotation, or shared between mapped neighbours): %s\n", o.onto.c_str(),
                 names_list(t->skeleton, rep.map.unmapped_target).c_str());
    std::fprintf(out, "up: %s in the source, %s in the target; hip height %s and %s: root path scaled by %s\n",
                 axis_name(rep.source_up).c_str(), axis_name(rep.target_up).c_str(),
                 format_number(rep.source_hip_height, 6).c_str(), format_number(rep.target_hip_height, 6).c_str(),
                 format_number(rep.scale, 6).c_str());
    if (!ro.feet) {
        std::fprintf(out, "feet: off\n");
    } else if (rep.feet.empty()) {
        std::fprintf(out, "feet: no leg of the target has an upper leg, lower leg and foot by name: none held\n");
    } else {
        std::fprintf(out,
                     "feet (contact: lower than %s and slower than %s hip heights per second; skate: horizontal "
                     "movement per frame during contacts, target units):\n",
                     format_number(o.contact_height).c_str(), format_number(o.contact_speed).c_str());
        for (const auto& f : rep.feet)
            std::fprintf(
                out, "  %s -> %s: %zu contacts, %zu frames; skate %s mean, %s max before, %s mean, %s max after\n",
                printable(f.source_joint).c_str(), printable(f.target_joint).c_str(), f.contacts, f.contact_frames,
                format_number(f.skate_before_mean, 3).c_str(), format_number(f.skate_before_max, 3).c_str(),
                format_number(f.skate_after_mean, 3).c_str(), format_number(f.skate_after_max, 3).c_str());
        if (rep.lowest_hips > 0)
            std::fprintf(out, "  hips lowered by up to %s where a held foot was out of reach\n",
                         format_number(rep.lowest_hips, 4).c_str());
    }
    std::string written = path;
    if (files.size() > 1) written = files[0].first + " and " + files[1].first;
    std::fprintf(out, "wrote %s: %s, %s\n", written.c_str(), plural(r->frames.frames, "frame", "frames").c_str(),
                 plural(t->skeleton.size(), "joint", "joints").c_str());
    return 0;
}

int run_bvh_ik(const BvhIkOptions& o, std::FILE* out, std::FILE* err) {
    if (o.solver != "two-bone" && o.solver != "ccd" && o.solver != "fabrik" && o.solver != "aim") {
        report(err, "--solver", quote(o.solver) + ": use two-bone, ccd, fabrik or aim");
        return 2;
    }
    if (!(o.weight >= 0 && o.weight <= 1)) {
        report(err, "--weight", "the weight must be between 0 and 1, got " + format_number(o.weight));
        return 2;
    }
    if (!(o.soften > 0 && o.soften <= 1)) {
        report(err, "--soften", "the soften ratio must be in (0, 1], got " + format_number(o.soften));
        return 2;
    }
    if (o.target.empty() == o.path.empty()) {
        report(err, "--target/--path", "give one goal: --target X,Y,Z or --path FILE.csv");
        return 2;
    }
    if (o.iterations < 1 || !(o.tolerance > 0)) {
        report(err, "--iterations/--tolerance", "the iteration count and the tolerance must be positive");
        return 2;
    }
    std::optional<Vec3<double>> fixed, pole;
    if (!o.target.empty() && !(fixed = parse_point(o.target, "--target", err))) return 2;
    if (!o.pole.empty() && !(pole = parse_point(o.pole, "--pole", err))) return 2;
    const auto axis = parse_point(o.axis, "--axis", err), up = parse_point(o.up, "--up", err),
               up_world = parse_point(o.up_world, "--up-world", err);
    if (!axis || !up || !up_world) return 2;
    if (!check_output(o.output, {o.input.path, o.path}, err)) return 2;
    const auto b = load(o.input, err);
    if (!b) return 1;
    const auto a = animate(*b, o.input.path, "slerp", err);
    if (!a) return 1;
    auto frames = frames_of(*a, o.input.path, err);
    if (!frames) return 1;
    const anim::Skeleton<double>& s = a->skeleton;
    std::size_t first = 0, last = frames->frames;
    if (!o.frames.empty() && !parse_frames(o.frames, frames->frames, first, last, err)) return 2;

    const auto joint = [&](const std::string& name, const char* option) -> std::optional<std::size_t> {
        const auto j = s.find(name);
        if (!j) report(err, option, unknown_joint(name, o.input.path, joint_names(*b)));
        return j;
    };
    if (o.end.empty()) {
        report(err, "--end", "name the joint that reaches (two-bone: a wrist or ankle) or turns (aim)");
        return 2;
    }
    const auto end = joint(o.end, "--end");
    if (!end) return 2;
    std::vector<std::size_t> chain;  // root … end
    if (o.solver == "two-bone") {
        std::size_t root = 0;
        if (!o.root.empty()) {
            const auto r = joint(o.root, "--root");
            if (!r) return 2;
            root = *r;
        } else {
            const int p = s.parent(*end);
            if (p < 0 || s.parent(std::size_t(p)) < 0) {
                report(err, "--end", quote(o.end) + " has no grandparent to make a two-bone chain");
                return 2;
            }
            root = std::size_t(s.parent(std::size_t(p)));
        }
        const auto path = anim::joint_path(s, root, *end);
        if (!path || path->size() < 3) {
            report(err, "--root", quote(s.name(root)) + " is not two or more joints above '" + printable(o.end) + "'");
            return 2;
        }
        chain = {root, (*path)[path->size() - 2], *end};
    } else if (o.solver != "aim") {
        if (o.root.empty()) {
            report(err, "--root", "name the chain's first joint (the chain runs from it down to --end)");
            return 2;
        }
        const auto r = joint(o.root, "--root");
        if (!r) return 2;
        const auto path = anim::joint_path(s, *r, *end);
        if (!path || path->size() < 2) {
            report(err, "--root", quote(o.root) + " is not above '" + printable(o.end) + "'");
            return 2;
        }
        chain = *path;
    }

    // The goals: one point, or one per frame of the range from the CSV.
    std::vector<Vec3<double>> goals;
    if (!o.path.empty()) {
        std::string text;
        if (auto e = read_file(o.path, text)) {
            report(err, o.path, *e);
            return 1;
        }
        std::istringstream in(text);
        std::string line;
        std::size_t n = 0;
        while (std::getline(in, line)) {
            ++n;
            if (!line.empty() && line.back() == '\r') line.pop_back();
            const std::string_view body = strip_comment(line, true);
            if (body.find_first_not_of(" \t") == std::string_view::npos) continue;
            std::vector<Field> f;
            std::string problem;
            std::size_t column = 0;
            if (!split_numbers(body, f, problem, column)) {
                if (goals.empty() && n == 1) continue;  // a header
                report(err, o.path + ":" + std::to_string(n) + ":" + std::to_string(column), problem);
                return 1;
            }
            if (f.size() != 3 && f.size() != 4) {
                report(err, o.path + ":" + std::to_string(n),
                       "expected x,y,z or frame,x,y,z, found " + std::to_string(f.size()) + " numbers");
                return 1;
            }
            const std::size_t k = f.size() - 3;
            goals.push_back({f[k].value, f[k + 1].value, f[k + 2].value});
        }
        if (goals.size() != last - first) {
            report(err, o.path,
                   "has " + std::to_string(goals.size()) + " targets for the " + std::to_string(last - first) +
                       " frames of the range: one per frame");
            return 1;
        }
    }

    using Solver = anim::FramesIk<double>::Solver;
    anim::FramesIk<double> goal;
    goal.solver = o.solver == "two-bone"
        ? Solver::two_bone
        : (o.solver == "ccd" ? Solver::ccd : (o.solver == "fabrik" ? Solver::fabrik : Solver::aim));
    goal.joints = o.solver == "aim" ? std::vector<std::size_t>{*end} : chain;
    goal.first = first;
    goal.last = last;
    goal.targets = fixed ? std::vector<Vec3<double>>{*fixed} : goals;
    goal.pole = pole;
    goal.soften = o.soften;
    goal.weight = o.weight;
    goal.forward = *axis;
    goal.up = *up;
    goal.world_up = *up_world;
    goal.chain.max_iterations = std::size_t(o.iterations);
    goal.chain.tolerance = o.tolerance;
    const auto solved = anim::ik_frames(s, *frames, goal);
    if (!solved) {
        report(err, "--end", solved.error());
        return 2;
    }
    const std::size_t unreachable = solved->missed, ill = solved->ill_conditioned;
    const double worst = solved->worst;
    io::BvhFromClipOptions co;
    co.filter_euler = true;
    auto written = io::to_bvh(*b, *frames, co);
    if (!written) {
        report(err, o.output.path, written.error());
        return 1;
    }
    if (auto e = write_bvh_file(o.output, o.precision, *written)) {
        report(err, o.output.path, *e);
        return 1;
    }
    std::string joints;
    for (std::size_t j : chain) {
        if (!joints.empty()) joints += " > ";
        joints += printable(s.name(j));
    }
    if (joints.empty()) joints = printable(o.end);
    const char* what = o.solver == "aim" ? "angle from the target" : "distance to the target";
    std::fprintf(out, "%s on %s, frames %zu to %zu: largest %s %s; %zu %s, %zu ill-conditioned\n", o.solver.c_str(),
                 joints.c_str(), first, last - 1, what, format_number(worst, 3).c_str(), unreachable,
                 o.solver == "two-bone" ? "out of reach" : (o.solver == "aim" ? "not reached" : "not converged"), ill);
    std::fprintf(out, "wrote %s: %s\n", o.output.path.c_str(), plural(frames->frames, "frame", "frames").c_str());
    return 0;
}

}  // namespace orient::cli
