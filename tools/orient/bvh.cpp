#include "bvh.hpp"

#include "files.hpp"
#include "numbers.hpp"

#include <orient/anim/blend.hpp>
#include <orient/io/bvh.hpp>
#include <orient/io/gltf.hpp>

#include <nlohmann/json.hpp>

#include <cmath>
#include <optional>
#include <set>

namespace orient::cli {

namespace {

void report(std::FILE* err, const std::string& where, const Error& e) {
    if (e.line > 0)
        std::fprintf(err, "%s:%zu:%zu: error: %s\n", where.c_str(), e.line, e.column, e.message.c_str());
    else
        std::fprintf(err, "%s: error: %s\n", where.c_str(), e.message.c_str());
}
void report(std::FILE* err, const std::string& where, const std::string& message) {
    std::fprintf(err, "%s: error: %s\n", where.c_str(), message.c_str());
}

std::optional<io::Bvh> load(const BvhOptions& o, const std::string& path, std::FILE* err) {
    io::BvhReadOptions ro;
    ro.lenient_frame_count = o.lenient;
    auto r = io::read_bvh_file(path, ro);
    if (!r) {
        report(err, path, r.error());
        return std::nullopt;
    }
    for (const std::string& w : r->warnings) std::fprintf(err, "%s\n", w.c_str());
    return std::move(r).value().bvh;
}

std::optional<Interpolation> method(const std::string& m, std::FILE* err) {
    static const std::pair<const char*, Interpolation> table[] = {
        {"step", Interpolation::step},     {"slerp", Interpolation::linear}, {"nlerp", Interpolation::nlerp},
        {"squad", Interpolation::squad},   {"bezier", Interpolation::bezier}, {"spline", Interpolation::spline}};
    for (const auto& [name, mode] : table)
        if (m == name) return mode;
    report(err, "--method", "unknown method '" + printable(m) + "': use step, slerp, nlerp, squad, bezier or spline");
    return std::nullopt;
}

std::string channel_list(const io::BvhJoint& j) {
    std::string s;
    for (io::BvhChannel c : j.channels) {
        if (!s.empty()) s += ' ';
        s += io::to_string(c);
    }
    return s;
}

// The clip of `in` (interpolated by the method) resampled at --fps when given.
std::optional<io::Animation<double>> animate(const BvhOptions& o, const io::Bvh& in, const std::string& path,
                                            std::FILE* err) {
    const auto mode = method(o.method, err);
    if (!mode) return std::nullopt;
    auto a = io::to_animation<double>(in, *mode);
    if (!a) {
        report(err, path, a.error());
        return std::nullopt;
    }
    return std::move(a).value();
}

double rate(const BvhOptions& o, const io::Bvh& in) {
    return o.fps > 0 ? o.fps : (in.frame_time > 0 ? 1.0 / in.frame_time : 30.0);
}

std::optional<std::string> write_bvh_file(const BvhOptions& o, const io::Bvh& b) {
    io::BvhWriteOptions w;
    w.precision = o.precision;
    return write_file_atomically(o.output, io::write_bvh(b, w));
}

bool check_fps(const BvhOptions& o, std::FILE* err) {
    if (o.fps < 0 || !std::isfinite(o.fps)) {
        report(err, "--fps", "the frame rate must be positive, got " + format_number(o.fps));
        return false;
    }
    return true;
}

}  // namespace

int run_bvh_info(const BvhOptions& o, std::FILE* out, std::FILE* err) {
    const auto b = load(o, o.input, err);
    if (!b) return 1;
    const auto reports = io::analyze(*b, o.lock_degrees);
    const double fps = b->frame_time > 0 ? 1 / b->frame_time : 0;
    const double duration = b->frames > 0 ? double(b->frames - 1) * b->frame_time : 0;
    std::vector<std::size_t> depth(b->joints.size(), 0);
    for (std::size_t j = 0; j < b->joints.size(); ++j)
        if (b->joints[j].parent >= 0) depth[j] = depth[std::size_t(b->joints[j].parent)] + 1;
    if (o.json) {
        nlohmann::ordered_json doc;
        doc["file"] = o.input;
        doc["joints"] = b->joints.size();
        doc["channels"] = b->channel_count();
        doc["frames"] = b->frames;
        doc["frame_time"] = b->frame_time;
        doc["fps"] = fps;
        doc["duration"] = duration;
        auto& list = doc["hierarchy"] = nlohmann::ordered_json::array();
        for (std::size_t j = 0; j < b->joints.size(); ++j) {
            const auto& J = b->joints[j];
            const auto& r = reports[j];
            nlohmann::ordered_json e;
            e["name"] = J.name;
            e["parent"] = J.parent >= 0 ? nlohmann::ordered_json(b->joints[std::size_t(J.parent)].name) : nullptr;
            e["offset"] = {J.offset.x, J.offset.y, J.offset.z};
            e["channels"] = nlohmann::ordered_json::array();
            for (auto c : J.channels) e["channels"].push_back(std::string(io::to_string(c)));
            e["rotation_order"] = r.order ? nlohmann::ordered_json(to_string(*r.order)) : nullptr;
            e["end_sites"] = J.end_sites.size();
            if (r.order) {
                e["near_gimbal_lock_frames"] = r.near_lock_frames;
                e["first_near_gimbal_lock"] = r.first_near_lock ? nlohmann::ordered_json(*r.first_near_lock) : nullptr;
                e["closest_to_gimbal_lock_degrees"] = r.closest_to_lock_degrees;
                e["euler_discontinuities"] = r.discontinuities;
                e["first_euler_discontinuity"] =
                    r.first_discontinuity ? nlohmann::ordered_json(*r.first_discontinuity) : nullptr;
            }
            list.push_back(e);
        }
        std::fprintf(out, "%s\n", doc.dump(2).c_str());
        return 0;
    }
    std::fprintf(out, "%s: %zu joints, %zu channels, %zu frames at %s fps (frame time %s s), %s s\n", o.input.c_str(),
                 b->joints.size(), b->channel_count(), b->frames, format_number(fps, 6).c_str(),
                 format_number(b->frame_time).c_str(), format_number(duration, 6).c_str());
    std::fprintf(out, "near-lock: frames with the middle angle within %s° of its singularity; closest: the nearest it comes (degrees); jumps: a frame where the "
                      "Euler filter would change the angles\n\n",
                 format_number(o.lock_degrees).c_str());
    std::size_t width = 5;
    for (std::size_t j = 0; j < b->joints.size(); ++j) width = std::max(width, 2 * depth[j] + b->joints[j].name.size());
    std::fprintf(out, "%-*s  %-5s  %-9s  %-9s  %-9s  %s\n", int(width), "joint", "order", "near-lock", "closest",
                 "jumps", "channels");
    std::size_t locked = 0, jumps = 0;
    for (std::size_t j = 0; j < b->joints.size(); ++j) {
        const auto& r = reports[j];
        const std::string name = std::string(2 * depth[j], ' ') + b->joints[j].name;
        const std::string order = r.order ? to_string(*r.order) : "-";
        const std::string near = r.order ? std::to_string(r.near_lock_frames) : "-";
        const std::string closest = r.order ? format_number(r.closest_to_lock_degrees, 4) : "-";
        const std::string jump = r.order ? std::to_string(r.discontinuities) : "-";
        std::fprintf(out, "%-*s  %-5s  %-9s  %-9s  %-9s  %s\n", int(width), name.c_str(), order.c_str(), near.c_str(),
                     closest.c_str(), jump.c_str(), channel_list(b->joints[j]).c_str());
        locked += r.near_lock_frames;
        jumps += r.discontinuities;
    }
    std::fprintf(out, "\n%zu joint-frames near gimbal lock, %zu Euler discontinuities%s\n", locked, jumps,
                 jumps ? " (orient bvh convert --filter-euler removes them)" : "");
    return 0;
}

int run_bvh_convert(const BvhOptions& o, std::FILE* out, std::FILE* err) {
    if (!check_fps(o, err)) return 2;
    const auto b = load(o, o.input, err);
    if (!b) return 1;
    // --order SEQ for every joint, and/or JOINT=SEQ for single joints, comma-separated.
    io::BvhFromClipOptions co;
    std::size_t start = 0;
    while (!o.order.empty() && start <= o.order.size()) {
        const std::size_t end = std::min(o.order.find(',', start), o.order.size());
        const std::string item = o.order.substr(start, end - start);
        start = end + 1;
        const std::size_t eq = item.rfind('=');
        const std::string seq = eq == std::string::npos ? item : item.substr(eq + 1);
        auto p = parse_euler_order(seq);
        if (!p) {
            report(err, "--order", "'" + printable(item) + "': " + p.error().message);
            return 2;
        }
        // Channels are intrinsic; an extrinsic order names the same rotations reversed.
        const EulerOrder intrinsic = p->frame == Frame::intrinsic ? *p : reversed(*p);
        if (eq == std::string::npos) {
            co.order = intrinsic;
            continue;
        }
        const std::string joint = item.substr(0, eq);
        std::size_t j = 0;
        while (j < b->joints.size() && b->joints[j].name != joint) ++j;
        if (j == b->joints.size()) {
            report(err, "--order", "no joint called '" + printable(joint) + "' in " + o.input);
            return 2;
        }
        co.joint_orders.resize(b->joints.size());
        co.joint_orders[j] = intrinsic;
    }
    const auto a = animate(o, *b, o.input, err);
    if (!a) return 1;
    co.fps = rate(o, *b);
    co.filter_euler = o.filter_euler;
    Progress progress("converting");
    co.progress = [&](double f) { progress.update(f); };
    auto result = io::to_bvh(*b, a->clip, co);
    if (!result) {
        report(err, o.input, result.error());
        return 1;
    }
    if (auto e = write_bvh_file(o, *result)) {
        report(err, o.output, *e);
        return 1;
    }
    std::fprintf(out, "wrote %s: %zu frames at %s fps\n", o.output.c_str(), result->frames,
                 format_number(co.fps, 6).c_str());
    return 0;
}

int run_bvh_blend(const BvhOptions& o, std::FILE* out, std::FILE* err) {
    if (!(o.weight >= 0 && o.weight <= 1)) {
        report(err, "--weight", "the weight must be between 0 and 1, got " + format_number(o.weight));
        return 2;
    }
    const auto a = load(o, o.input, err);
    if (!a) return 1;
    const auto b = load(o, o.input2, err);
    if (!b) return 1;
    if (a->joints.size() != b->joints.size()) {
        report(err, o.input2, "has " + std::to_string(b->joints.size()) + " joints, " + o.input + " has " +
                                  std::to_string(a->joints.size()) + ": the skeletons must match");
        return 1;
    }
    for (std::size_t j = 0; j < a->joints.size(); ++j)
        if (a->joints[j].name != b->joints[j].name || a->joints[j].parent != b->joints[j].parent) {
            report(err, o.input2, "joint " + std::to_string(j) + " is '" + printable(b->joints[j].name) + "', in " +
                                      o.input + " it is '" + printable(a->joints[j].name) +
                                      "' (or its parent differs): the skeletons must match");
            return 1;
        }
    const auto aa = animate(o, *a, o.input, err);
    if (!aa) return 1;
    const auto ab = animate(o, *b, o.input2, err);
    if (!ab) return 1;
    // The mask: the named joints and everything below them.
    std::vector<double> mask(a->joints.size(), o.mask.empty() ? 1.0 : 0.0);
    if (!o.mask.empty()) {
        std::size_t start = 0;
        while (start <= o.mask.size()) {
            const std::size_t end = std::min(o.mask.find(',', start), o.mask.size());
            const std::string name = o.mask.substr(start, end - start);
            const auto j = aa->skeleton.find(name);
            if (!j) {
                report(err, "--mask", "no joint called '" + printable(name) + "' in " + o.input);
                return 2;
            }
            mask[*j] = 1;
            start = end + 1;
        }
        for (std::size_t j = 0; j < mask.size(); ++j)
            if (a->joints[j].parent >= 0 && mask[std::size_t(a->joints[j].parent)] == 1) mask[j] = 1;
    }
    // Sample both at A's rate over A's duration, blend, and write with A's hierarchy.
    const double fps = rate(o, *a);
    const auto count = anim::frame_count(aa->clip.duration(), fps);
    if (!count) {
        report(err, "--fps", "too many frames at " + format_number(fps) + " fps");
        return 2;
    }
    const std::size_t frames = *count;
    anim::ClipSampler<double> sa(aa->clip), sb(ab->clip);
    anim::Pose<double> pa = anim::Pose<double>::rest(aa->skeleton), pb = pa, mixed = pa;
    std::vector<double> times(frames);
    std::vector<std::vector<Quat<double>>> rot(a->joints.size(), std::vector<Quat<double>>(frames));
    std::vector<std::vector<Vec3<double>>> pos(a->joints.size(), std::vector<Vec3<double>>(frames));
    Progress progress("blending");
    for (std::size_t f = 0; f < frames; ++f) {
        times[f] = double(f) / fps;
        sa.sample(times[f], pa);
        sb.sample(times[f], pb);
        mixed = pa;
        const anim::BlendLayer<double> layers[2] = {{&pa, 1 - o.weight, {}}, {&pb, o.weight, mask}};
        anim::blend<double>(layers, mixed);
        for (std::size_t j = 0; j < a->joints.size(); ++j) rot[j][f] = mixed.rotations[j], pos[j][f] = mixed.translations[j];
        progress.update(double(f + 1) / double(frames));
    }
    std::vector<anim::JointTracks<double>> tracks(a->joints.size());
    for (std::size_t j = 0; j < a->joints.size(); ++j) {
        tracks[j].rotation = *RotationTrack<double>::create(times, rot[j], Interpolation::linear);
        tracks[j].translation = *anim::TranslationTrack<double>::create(times, pos[j], anim::ValueInterpolation::linear);
    }
    const auto clip = *anim::Clip<double>::create(aa->skeleton, times.back(), std::move(tracks));
    io::BvhFromClipOptions co;
    co.fps = fps;
    co.filter_euler = true;
    auto result = io::to_bvh(*a, clip, co);
    if (!result) {
        report(err, o.output, result.error());
        return 1;
    }
    if (auto e = write_bvh_file(o, *result)) {
        report(err, o.output, *e);
        return 1;
    }
    std::fprintf(out, "wrote %s: %zu frames, %s of %s blended over %s\n", o.output.c_str(), result->frames,
                 format_number(o.weight).c_str(), o.input2.c_str(), o.input.c_str());
    return 0;
}

int run_bvh_positions(const BvhOptions& o, std::FILE* out, std::FILE* err) {
    const auto b = load(o, o.input, err);
    if (!b) return 1;
    if (!o.all && (o.frame < 0 || std::size_t(o.frame) >= std::max<std::size_t>(b->frames, 1))) {
        report(err, "--frame", "frame " + std::to_string(o.frame) + " is not in the file (frames 0 to " +
                                   std::to_string(b->frames == 0 ? 0 : b->frames - 1) + ")");
        return 2;
    }
    auto a = io::to_animation<double>(*b, Interpolation::linear);
    if (!a) {
        report(err, o.input, a.error());
        return 1;
    }
    anim::ClipSampler<double> sampler(a->clip);
    anim::Pose<double> pose = anim::Pose<double>::rest(a->skeleton);
    std::vector<anim::Transform<double>> model(b->joints.size());
    const std::size_t first = o.all ? 0 : std::size_t(o.frame);
    const std::size_t last = o.all ? std::max<std::size_t>(b->frames, 1) : first + 1;
    nlohmann::ordered_json doc = nlohmann::ordered_json::array();
    if (!o.json) std::fprintf(out, "# frame joint x y z (model space, the file's units)\n");
    std::string line;
    for (std::size_t f = first; f < last; ++f) {
        sampler.sample(double(f) * b->frame_time, pose);
        anim::local_to_model(a->skeleton, pose, std::span<anim::Transform<double>>(model));
        nlohmann::ordered_json frame;
        if (o.json) frame["frame"] = f;
        for (std::size_t j = 0; j < model.size(); ++j) {
            const Vec3<double>& p = model[j].translation;
            if (o.json) {
                frame["positions"][b->joints[j].name] = {p.x, p.y, p.z};
                continue;
            }
            line = std::to_string(f) + ' ' + b->joints[j].name;
            for (double v : {p.x, p.y, p.z}) line += ' ', append_number(line, v, o.precision);
            std::fprintf(out, "%s\n", line.c_str());
        }
        if (o.json) doc.push_back(frame);
    }
    if (o.json) std::fprintf(out, "%s\n", doc.dump(2).c_str());
    return 0;
}

int run_bvh_to_gltf(const BvhOptions& o, std::FILE* out, std::FILE* err) {
    if (!check_fps(o, err)) return 2;
    if (!(o.scale > 0) || !std::isfinite(o.scale)) {
        report(err, "--scale", "the scale must be positive, got " + format_number(o.scale));
        return 2;
    }
    const auto b = load(o, o.input, err);
    if (!b) return 1;
    const auto a = animate(o, *b, o.input, err);
    if (!a) return 1;
    io::GltfExportOptions go;
    go.fps = rate(o, *b);
    go.scale = o.scale;
    Progress progress("exporting");
    go.progress = [&](double f) { progress.update(f); };
    auto files = io::to_gltf(a->skeleton, a->clip, o.output, go);
    if (!files) {
        report(err, o.output, files.error());
        return 1;
    }
    std::vector<std::pair<std::string, std::string>> named;
    for (auto& f : *files) named.emplace_back(f.path, f.bytes);
    if (auto e = write_files_atomically(named)) {
        report(err, o.output, *e);
        return 1;
    }
    std::string list;
    for (const auto& f : named) list += (list.empty() ? "" : " and ") + f.first;
    std::fprintf(out, "wrote %s: %zu joints, %s s at %s fps\n", list.c_str(), a->skeleton.size(),
                 format_number(double(a->clip.duration()), 6).c_str(), format_number(go.fps, 6).c_str());
    return 0;
}

}  // namespace orient::cli
