#include "bvh.hpp"
#include "json.hpp"

#include "common.hpp"
#include "files.hpp"
#include "numbers.hpp"
#include "representation.hpp"

#include <orient/anim/blend.hpp>
#include <orient/io/bvh_animation.hpp>
#include <orient/io/bvh_report.hpp>
#include <orient/io/gltf.hpp>

#include <nlohmann/json.hpp>

#include <cmath>
#include <optional>

namespace orient::cli {

std::optional<io::Bvh> load(const BvhInput& in, std::FILE* err) {
    io::BvhReadOptions ro;
    ro.lenient_frame_count = in.lenient;
    auto r = io::read_bvh_file(in.path, ro);
    if (!r) {
        report(err, in.path, r.error());
        return std::nullopt;
    }
    for (const std::string& w : r->warnings) std::fprintf(err, "%s\n", w.c_str());
    return std::move(r).value().bvh;
}

std::vector<std::string> joint_names(const io::Bvh& b) {
    std::vector<std::string> n;
    for (const io::BvhJoint& j : b.joints) n.push_back(j.name);
    return n;
}

std::optional<Interpolation> method(const std::string& m, std::FILE* err) {
    static const std::pair<const char*, Interpolation> table[] = {
        {"step", Interpolation::step},   {"slerp", Interpolation::slerp},  {"nlerp", Interpolation::nlerp},
        {"squad", Interpolation::squad}, {"bezier", Interpolation::bezier}, {"spline", Interpolation::spline}};
    for (const auto& [name, mode] : table)
        if (m == name) return mode;
    report(err, "--method", "unknown method '" + printable(m) + "': use step, slerp, nlerp, squad, bezier or spline");
    return std::nullopt;
}

// The clip of `in`: keys at its frames, interpolated between them by the method.
std::optional<io::Animation<double>> animate(const io::Bvh& in, const std::string& path, const std::string& how,
                                             std::FILE* err) {
    const auto mode = method(how, err);
    if (!mode) return std::nullopt;
    auto a = io::to_animation<double>(in, *mode);
    if (!a) {
        report(err, path, a.error());
        return std::nullopt;
    }
    return std::move(a).value();
}

namespace {

std::string channel_list(const io::BvhJoint& j) {
    std::string s;
    for (io::BvhChannel c : j.channels) {
        if (!s.empty()) s += ' ';
        s += io::to_string(c);
    }
    return s;
}


bool check_fps(const Resampling& r, std::FILE* err) { return parse_fps(r.fps, true, err).has_value(); }

// Where the output frames fall: at the input's own frames, one to one, unless --fps asks for
// another rate (a rate within the precision of the file's Frame Time is its own: the frames
// stay, and the Frame Time written is the one of the rate asked for). Errors when the output
// would be larger than baking allows.
struct OutputRate {
    anim::BakeOptions bake;
    double frame_time = 0;  // written to the output
    bool one_to_one = true;
    std::string note;  // what was done to the rate, when it was not simply kept or resampled
};

std::optional<OutputRate> output_rate(const Resampling& r, const io::Bvh& in, const io::Animation<double>& a,
                                      std::FILE* err) {
    const double file_time = in.frame_time > 0 ? in.frame_time : 1.0 / 30;
    const std::string written = "Frame Time " + format_number(file_time) + " s (± " +
        format_number(in.frame_time_resolution, 2) + " as written)";
    OutputRate o;
    o.frame_time = file_time;
    if (r.fps && *r.fps == "nominal") {
        const auto nominal = io::nominal_frame_rate(file_time, in.frame_time_resolution);
        if (nominal) {
            o.frame_time = 1 / *nominal;
            o.note = "--fps nominal: the input's " + written + " is " + format_number(*nominal, 6) +
                " fps; Frame Time written as " + format_number(o.frame_time);
        } else {
            o.note = "--fps nominal: the input's " + written +
                " stands for no single whole or NTSC frame rate, so it is kept";
        }
    } else if (r.fps) {
        o.frame_time = 1 / *parse_fps(r.fps, true, err).value();
        o.one_to_one = std::abs(o.frame_time - file_time) <= in.frame_time_resolution;
        if (o.one_to_one && o.frame_time != file_time)
            o.note = "the input's " + written + " is " + *r.fps + " fps to its precision; Frame Time written as " +
                format_number(o.frame_time);
    }
    o.bake = a.bake_options(o.one_to_one ? file_time : o.frame_time);
    if (!anim::frame_count(a.clip, o.bake)) {
        const std::size_t per_frame = 7 * a.clip.joint_count();
        const double frames = std::floor(a.clip.duration() / o.bake.frame_time) + 1;
        report(err, "--fps",
               "at " + format_number(1 / o.frame_time, 6) + " fps the clip's " + format_number(a.clip.duration(), 6) +
                   " s make " + format_number(frames, 6) + " frames × " + std::to_string(per_frame) + " values (" +
                   std::to_string(a.clip.joint_count()) + " joints) = " + format_number(frames * double(per_frame), 3) +
                   " values, more than the limit of " + format_number(double(o.bake.max_values)));
        return std::nullopt;
    }
    return o;
}

std::string rate_note(const OutputRate& r, std::size_t frames) {
    return plural(frames, "frame", "frames") + " at " + format_number(1 / r.frame_time, 6) + " fps" +
        (r.one_to_one ? " (the input's frames, one to one)" : "") + (r.note.empty() ? "" : "\n" + r.note);
}

// A joint name in the text output of `positions`: as is, or in double quotes (with \" and \\)
// when it has white space, quotes or backslashes, so that a line always splits into 5 fields.
std::string quoted_name(const std::string& name) {
    if (!name.empty() && name.find_first_of(" \t\"\\") == std::string::npos) return name;
    std::string s = "\"";
    for (char c : name) {
        if (c == '"' || c == '\\') s += '\\';
        s += c;
    }
    return s + '"';
}

}  // namespace

// "A:B" (either side may be empty) into frames [first, last) of `count`; false after reporting.
bool parse_frames(const std::string& text, std::size_t count, std::size_t& first, std::size_t& last, std::FILE* err) {
    const std::size_t colon = text.find(':');
    first = 0, last = count;
    const std::string a = colon == std::string::npos ? text : text.substr(0, colon);
    const std::string b = colon == std::string::npos ? "" : text.substr(colon + 1);
    const bool ok =
        colon != std::string::npos && (a.empty() || parse_count(a, first)) && (b.empty() || parse_count(b, last));
    if (!ok || first >= last || last > count) {
        // Built by appending (GCC 12's -Wrestrict misfires on "'" + s + "'").
        std::string why(1, '\'');
        why += printable(text);
        why += "' is not a range of the file's frames: use A:B for frames A to B − 1, with 0 ≤ A < B ≤ ";
        why += std::to_string(count);
        why += " (either may be left out)";
        report(err, "--frames", why);
        return false;
    }
    return true;
}

namespace {

}  // namespace

std::string plural(std::size_t n, const char* one, const char* many) {
    return std::to_string(n) + ' ' + (n == 1 ? one : many);
}

std::optional<std::optional<double>> parse_fps(const std::optional<std::string>& fps, bool nominal, std::FILE* err) {
    if (!fps || (nominal && *fps == "nominal")) return std::optional<double>{};
    double v = 0;
    std::string problem;
    if (!parse_number(*fps, v, problem))
        report(err, "--fps",
               std::string("the frame rate must be a number") + (nominal ? " or 'nominal'" : "") + ": " + problem);
    else if (!(v > 0 && std::isfinite(v)))
        report(err, "--fps", "the frame rate must be positive and finite, got " + format_number(v));
    else
        return std::optional<double>{v};
    return std::nullopt;
}

std::optional<std::string> write_bvh_file(const OutputFile& o, int precision, const io::Bvh& b) {
    io::BvhWriteOptions w;
    w.precision = precision;
    return write_file_atomically(o.path, io::write_bvh(b, w));
}

bool check_output(const OutputFile& out, const std::vector<std::string>& inputs, std::FILE* err) {
    const std::string why = refuse_overwrite(out.path, inputs, out.force);
    if (!why.empty()) report(err, out.path, why);
    return why.empty();
}

// "--order SEQ" for every joint and/or "JOINT=SEQ" for single joints, comma-separated, into
// the conversion's orders; false after reporting a bad item.
bool parse_orders(const std::string& list, const io::Bvh& b, io::BvhFromClipOptions& co, std::FILE* err) {
    if (list.empty()) return true;
    for (const std::string& item : split_list(list)) {
        const std::size_t eq = item.rfind('=');
        const std::string seq = eq == std::string::npos ? item : item.substr(eq + 1);
        auto p = parse_euler_order(seq);
        if (!p) {
            report(err, "--order", "'" + printable(item) + "': " + p.error().message);
            return false;
        }
        if (p->is_proper()) {
            report(err, "--order",
                   "'" + printable(item) + "': BVH channels take a Tait–Bryan order (such as ZXY): " +
                       "a file names each axis's channel once, so " + to_string(*p) + " cannot be written");
            return false;
        }
        // Channels are intrinsic; an extrinsic order names the same rotations reversed.
        const EulerOrder intrinsic = p->frame == Frame::intrinsic ? *p : reversed(*p);
        if (eq == std::string::npos) {
            co.order = intrinsic;
            continue;
        }
        const std::string joint = item.substr(0, eq);
        const auto j = b.find(joint);
        if (!j) {
            report(err, "--order", unknown_joint(joint, "the input", joint_names(b)));
            return false;
        }
        co.joint_orders.resize(b.joints.size());
        co.joint_orders[*j] = intrinsic;
    }
    return true;
}

int run_bvh_info(const BvhInfoOptions& o, std::FILE* out, std::FILE* err) {
    const auto b = load(o.input, err);
    if (!b) return 1;
    const auto reports = io::analyze(*b, o.lock_degrees);
    const double fps = b->frame_time > 0 ? 1 / b->frame_time : 0;
    const auto nominal = io::nominal_frame_rate(b->frame_time, b->frame_time_resolution);
    const double duration = b->frames > 0 ? double(b->frames - 1) * b->frame_time : 0;
    std::vector<std::size_t> depth(b->joints.size(), 0);
    for (std::size_t j = 0; j < b->joints.size(); ++j)
        if (b->joints[j].parent >= 0) depth[j] = depth[std::size_t(b->joints[j].parent)] + 1;
    if (o.json) {
        nlohmann::ordered_json doc;
        doc["file"] = o.input.path;
        doc["joints"] = b->joints.size();
        doc["channels"] = b->channel_count();
        doc["frames"] = b->frames;
        doc["frame_time"] = b->frame_time;
        doc["fps"] = fps;
        doc["nominal_fps"] = nominal ? nlohmann::ordered_json(*nominal) : nullptr;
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
                const auto first = [](const std::vector<std::size_t>& frames) {
                    return frames.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(frames.front());
                };
                e["near_gimbal_lock_frames"] = r.near_lock.size();
                e["first_near_gimbal_lock"] = first(r.near_lock);
                e["near_gimbal_lock_at"] = r.near_lock;
                e["closest_to_gimbal_lock_degrees"] = r.closest_to_lock_degrees;
                e["euler_discontinuities"] = r.discontinuities.size();
                e["first_euler_discontinuity"] = first(r.discontinuities);
                e["euler_discontinuities_at"] = r.discontinuities;
                e["euler_filter_changes"] = r.filter_changes.size();
                e["euler_filter_changes_at"] = r.filter_changes;
            }
            list.push_back(e);
        }
        std::fprintf(out, "%s\n", json_text(doc, 2).c_str());
        return 0;
    }
    // "30 fps to its precision" where the rounded frame time stands for a rate it does not give exactly.
    const std::string stands_for = nominal && *nominal != fps ? ", " + format_number(fps, 8) +
            " fps as written: --fps nominal makes it " + format_number(*nominal, 6) + " exactly"
                                                              : std::string();
    std::fprintf(out, "%s: %s, %s, %s at %s fps (frame time %s s%s), %s s\n", o.input.path.c_str(),
                 plural(b->joints.size(), "joint", "joints").c_str(),
                 plural(b->channel_count(), "channel", "channels").c_str(),
                 plural(b->frames, "frame", "frames").c_str(), format_number(fps, 6).c_str(),
                 format_number(b->frame_time).c_str(), stands_for.c_str(), format_number(duration, 6).c_str());
    std::fprintf(out,
                 "near-lock: frames with the middle angle within %s° of its singularity; closest: the nearest it comes "
                 "(degrees); jumps: frames where the Euler angles jump to another representation (a ±360° wrap, or "
                 "into or out of the alternate solution); changed: the frames the Euler filter changes\n\n",
                 format_number(o.lock_degrees).c_str());
    std::size_t width = 5;
    for (std::size_t j = 0; j < b->joints.size(); ++j) width = std::max(width, 2 * depth[j] + b->joints[j].name.size());
    std::fprintf(out, "%-*s  %-5s  %-9s  %-9s  %-9s  %-9s  %s\n", int(width), "joint", "order", "near-lock", "closest",
                 "jumps", "changed", "channels");
    std::size_t locked = 0, jumps = 0, changed = 0;
    for (std::size_t j = 0; j < b->joints.size(); ++j) {
        const auto& r = reports[j];
        const std::string name = std::string(2 * depth[j], ' ') + b->joints[j].name;
        const std::string order = r.order ? to_string(*r.order) : "-";
        const std::string near = r.order ? std::to_string(r.near_lock.size()) : "-";
        const std::string closest = r.order ? format_number(r.closest_to_lock_degrees, 4) : "-";
        const std::string jump = r.order ? std::to_string(r.discontinuities.size()) : "-";
        const std::string change = r.order ? std::to_string(r.filter_changes.size()) : "-";
        std::fprintf(out, "%-*s  %-5s  %-9s  %-9s  %-9s  %-9s  %s\n", int(width), name.c_str(), order.c_str(),
                     near.c_str(), closest.c_str(), jump.c_str(), change.c_str(), channel_list(b->joints[j]).c_str());
        locked += r.near_lock.size();
        jumps += r.discontinuities.size();
        changed += r.filter_changes.size();
    }
    std::fprintf(out, "\n%s near gimbal lock, %s%s\n", plural(locked, "joint-frame", "joint-frames").c_str(),
                 plural(jumps, "Euler discontinuity", "Euler discontinuities").c_str(),
                 jumps ? (" (" + plural(changed, "joint-frame", "joint-frames") +
                          " that orient bvh convert --filter-euler changes to remove them)")
                             .c_str()
                       : "");
    return 0;
}

int run_bvh_convert(const BvhConvertOptions& o, std::FILE* out, std::FILE* err) {
    if (!check_fps(o.resampling, err) || !method(o.resampling.method, err)) return 2;
    if (!check_output(o.output, {o.input.path}, err)) return 2;
    auto b = load(o.input, err);
    if (!b) return 1;
    if (!o.frames.empty()) {  // trim to frames [first, last)
        std::size_t first = 0, last = 0;
        if (!parse_frames(o.frames, b->frames, first, last, err)) return 2;
        const std::size_t n = b->channel_count();
        b->motion = std::vector<double>(b->motion.begin() + std::ptrdiff_t(first * n),
                                        b->motion.begin() + std::ptrdiff_t(last * n));
        b->frames = last - first;
    }
    io::BvhFromClipOptions co;
    if (!parse_orders(o.order, *b, co, err)) return 2;
    const auto a = animate(*b, o.input.path, o.resampling.method, err);
    if (!a) return 1;
    const auto rate = output_rate(o.resampling, *b, *a, err);
    if (!rate) return 2;
    co.bake = rate->bake;
    co.filter_euler = o.filter_euler;
    Progress progress("converting");
    co.bake.progress = [&](double f) { progress.update(f); };
    auto result = io::to_bvh(*b, a->clip, co);
    progress.done();
    if (!result) {
        report(err, o.input.path, result.error());
        return 1;
    }
    result.value().frame_time = rate->frame_time;
    if (auto e = write_bvh_file(o.output, o.precision, *result)) {
        report(err, o.output.path, *e);
        return 1;
    }
    std::fprintf(out, "wrote %s: %s\n", o.output.path.c_str(), rate_note(*rate, result->frames).c_str());
    return 0;
}

int run_bvh_blend(const BvhBlendOptions& o, std::FILE* out, std::FILE* err) {
    if (!(o.weight >= 0 && o.weight <= 1)) {
        report(err, "--weight", "the weight must be between 0 and 1, got " + format_number(o.weight));
        return 2;
    }
    if (!method(o.method, err)) return 2;
    if (!check_output(o.output, {o.a.path, o.b.path}, err)) return 2;
    const auto a = load(o.a, err);
    if (!a) return 1;
    const auto b = load(o.b, err);
    if (!b) return 1;
    if (a->joints.size() != b->joints.size()) {
        report(err, o.b.path,
               "has " + std::to_string(b->joints.size()) + " joints, " + o.a.path + " has " +
                   std::to_string(a->joints.size()) + ": the skeletons must match");
        return 1;
    }
    for (std::size_t j = 0; j < a->joints.size(); ++j)
        if (a->joints[j].name != b->joints[j].name || a->joints[j].parent != b->joints[j].parent) {
            report(err, o.b.path,
                   "joint " + std::to_string(j) + " is '" + printable(b->joints[j].name) + "', in " + o.a.path +
                       " it is '" + printable(a->joints[j].name) +
                       "' (or its parent differs): the skeletons must match");
            return 1;
        }
    const auto aa = animate(*a, o.a.path, o.method, err);
    if (!aa) return 1;
    const auto ab = animate(*b, o.b.path, o.method, err);
    if (!ab) return 1;
    // The mask: the named joints and everything below them.
    std::vector<double> mask(a->joints.size(), o.mask.empty() ? 1.0 : 0.0);
    if (!o.mask.empty()) {
        for (const std::string& name : split_list(o.mask)) {
            const auto j = aa->skeleton.find(name);
            if (!j) {
                report(err, "--mask", unknown_joint(name, o.a.path, joint_names(*a)));
                return 2;
            }
            mask[*j] = 1;
        }
        for (std::size_t j = 0; j < mask.size(); ++j)
            if (a->joints[j].parent >= 0 && mask[std::size_t(a->joints[j].parent)] == 1) mask[j] = 1;
    }
    // A's frames (over A's duration), each blended with B at its time (B clamped where it is
    // shorter), written in A's channels.
    const auto rate = output_rate(Resampling{}, *a, *aa, err);
    if (!rate) return 2;
    auto frames = anim::bake(aa->clip, rate->bake);
    if (!frames) {
        report(err, o.a.path, frames.error());
        return 1;
    }
    anim::BakedClip<double>& baked = frames.value();
    anim::blend_into(baked, aa->skeleton, ab->clip, o.weight, std::span<const double>(mask));
    io::BvhFromClipOptions co;
    co.filter_euler = o.filter_euler;
    auto result = io::to_bvh(*a, baked, co);
    if (!result) {
        report(err, o.output.path, result.error());
        return 1;
    }
    if (auto e = write_bvh_file(o.output, o.precision, *result)) {
        report(err, o.output.path, *e);
        return 1;
    }
    std::fprintf(out, "wrote %s: %s, %s of %s blended over %s\n", o.output.path.c_str(),
                 plural(result->frames, "frame", "frames").c_str(), format_number(o.weight).c_str(), o.b.path.c_str(),
                 o.a.path.c_str());
    return 0;
}

int run_bvh_positions(const BvhPositionsOptions& o, std::FILE* out, std::FILE* err) {
    if (o.csv && o.json) {
        report(err, "--csv", "choose one of --csv and --json");
        return 2;
    }
    std::optional<Representation> rep;
    if (o.rotations) {
        auto r = parse_representation(o.rotations->empty() ? "wxyz" : *o.rotations);
        if (!r || r->is_transform()) {
            report(err, "--rotations",
                   r ? r->name() + " is a rigid transform's representation: --rotations takes a rotation's"
                     : r.error().message);
            return 2;
        }
        rep = *r;
    }
    const auto b = load(o.input, err);
    if (!b) return 1;
    const std::size_t count = std::max<std::size_t>(b->frames, 1);
    std::size_t first = o.all ? 0 : std::size_t(o.frame), last = o.all ? count : first + 1;
    if (!o.frames.empty() && !parse_frames(o.frames, count, first, last, err)) return 2;
    if (o.frames.empty() && !o.all && (o.frame < 0 || std::size_t(o.frame) >= count)) {
        report(
            err, "--frame",
            "frame " + std::to_string(o.frame) + " is not in the file (frames 0 to " + std::to_string(count - 1) + ")");
        return 2;
    }
    // The joints to print: those --joint names, in its order, or every joint in file order.
    std::vector<std::size_t> joints;
    if (o.joints.empty())
        for (std::size_t j = 0; j < b->joints.size(); ++j) joints.push_back(j);
    for (const std::string& name : o.joints.empty() ? std::vector<std::string>{} : split_list(o.joints)) {
        const auto j = b->find(name);
        if (!j) {
            report(err, "--joint", unknown_joint(name, o.input.path, joint_names(*b)));
            return 2;
        }
        joints.push_back(*j);
    }
    auto a = io::to_animation<double>(*b, Interpolation::slerp);
    if (!a) {
        report(err, o.input.path, a.error());
        return 1;
    }
    anim::ClipSampler<double> sampler(a->clip);
    anim::Pose<double> pose = anim::Pose<double>::rest(a->skeleton);
    std::vector<anim::Transform<double>> model(b->joints.size());
    nlohmann::ordered_json doc = nlohmann::ordered_json::array();
    const char sep = o.csv ? ',' : ' ';
    if (o.csv) {
        std::string head = "frame,joint,x,y,z";
        if (rep)
            for (const std::string& n : column_names(*rep)) head += ',' + n;
        std::fprintf(out, "%s\n", head.c_str());
    } else if (!o.json) {
        std::fprintf(out,
                     "# frame joint x y z%s (model space, the file's units; a joint name with spaces in \"quotes\")\n",
                     rep ? (" " + rep->name() + " (the joint's world rotation)").c_str() : "");
    }
    std::string line;
    for (std::size_t f = first; f < last; ++f) {
        sampler.sample(double(f) * b->frame_time, pose);
        anim::local_to_model(a->skeleton, pose, std::span<anim::Transform<double>>(model));
        nlohmann::ordered_json frame;
        if (o.json) frame["frame"] = f;
        for (std::size_t j : joints) {
            const Vec3<double>& p = model[j].translation;
            const std::vector<double> r =
                rep ? from_rotation(*rep, model[j].rotation, o.degrees, false) : std::vector<double>{};
            if (o.json) {
                frame["positions"][b->joints[j].name] = {p.x, p.y, p.z};
                if (rep) frame["rotations"][b->joints[j].name] = r;
                continue;
            }
            line = std::to_string(f) + sep + (o.csv ? csv_field(b->joints[j].name) : quoted_name(b->joints[j].name));
            for (double v : {p.x, p.y, p.z}) line += sep, append_number(line, v, o.precision);
            for (double v : r) line += sep, append_number(line, v, o.precision);
            std::fprintf(out, "%s\n", line.c_str());
        }
        if (o.json) doc.push_back(frame);
    }
    if (o.json) std::fprintf(out, "%s\n", json_text(doc, 2).c_str());
    return 0;
}

int write_gltf_outputs(Result<std::vector<io::GltfFile>> files, const OutputFile& output,
                       const std::vector<std::string>& inputs, std::string& written, std::FILE* err) {
    if (!files) {
        report(err, output.path, files.error());
        return 1;
    }
    std::vector<std::pair<std::string, std::string>> named;
    for (auto& f : *files) {
        if (!check_output(OutputFile{f.path, output.force}, inputs, err)) return 2;
        named.emplace_back(std::move(f.path), std::move(f.bytes));
    }
    if (auto e = write_files_atomically(named)) {
        report(err, output.path, *e);
        return 1;
    }
    written.clear();
    for (const auto& f : named) written += (written.empty() ? "" : " and ") + f.first;
    return 0;
}

int run_bvh_to_gltf(const BvhToGltfOptions& o, std::FILE* out, std::FILE* err) {
    if (!check_fps(o.resampling, err) || !method(o.resampling.method, err)) return 2;
    if (!(o.scale > 0) || !std::isfinite(o.scale)) {
        report(err, "--scale", "the scale must be positive, got " + format_number(o.scale));
        return 2;
    }
    const std::string& path = o.output.path;
    const std::string ext = path.substr(std::min(path.size(), path.find_last_of('.')));
    if (ext != ".gltf" && ext != ".glb") {
        report(err, path, "the output must end in .gltf (with a .bin beside it) or .glb");
        return 2;
    }
    if (!check_output(o.output, {o.input.path}, err)) return 2;
    const auto b = load(o.input, err);
    if (!b) return 1;
    const auto a = animate(*b, o.input.path, o.resampling.method, err);
    if (!a) return 1;
    const auto rate = output_rate(o.resampling, *b, *a, err);
    if (!rate) return 2;
    io::GltfExportOptions go;
    go.bake = rate->bake;
    go.scale = o.scale;
    Progress progress("exporting");
    go.bake.progress = [&](double f) { progress.update(f); };
    auto files = io::to_gltf(a->skeleton, a->clip, path, go);
    progress.done();
    std::string list;
    if (const int rc = write_gltf_outputs(std::move(files), o.output, {o.input.path}, list, err)) return rc;
    std::fprintf(out, "wrote %s: %s, %s s, %s\n", list.c_str(), plural(a->skeleton.size(), "joint", "joints").c_str(),
                 format_number(double(a->clip.duration()), 6).c_str(),
                 rate_note(*rate, anim::frame_count(a->clip, rate->bake).value_or(0)).c_str());
    return 0;
}

}  // namespace orient::cli
