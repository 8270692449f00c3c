// The motion-capture part of `orient demo`: a real clip read, reported on, rewritten,
// resampled two ways, posed by forward kinematics and exported to glTF, with every output
// written to one folder.
#include "demo.hpp"

#include "common.hpp"
#include "files.hpp"
#include "numbers.hpp"

#include <orient/io/bvh_animation.hpp>
#include <orient/io/bvh_report.hpp>
#include <orient/io/gltf.hpp>
#include <orient/orient.hpp>

#include <cmath>
#include <filesystem>
#include <numbers>

namespace orient::cli {

namespace {

constexpr double deg = std::numbers::pi / 180.0;

std::size_t total_jumps(const std::vector<io::BvhJointReport>& r) {
    std::size_t n = 0;
    for (const auto& j : r) n += j.discontinuities.size();
    return n;
}
std::size_t total_near_lock(const std::vector<io::BvhJointReport>& r) {
    std::size_t n = 0;
    for (const auto& j : r) n += j.near_lock.size();
    return n;
}

}  // namespace

std::string bundled_clip() { return beside_executable("share/orient/cmu_walk.bvh").string(); }

int run_mocap_tour(const DemoOptions& options, std::string& s, std::FILE* err) {
    namespace fs = std::filesystem;
    const bool bundled = options.clip.empty();
    DemoOptions o = options;
    if (bundled) o.clip = bundled_clip();
    const auto read = io::read_bvh_file(o.clip);
    if (!read) {
        report(err, o.clip, read.error());
        return 1;
    }
    const io::Bvh& bvh = read->bvh;
    if (bvh.frames < 2 || !(bvh.frame_time > 0)) {
        report(err, o.clip, "the demo needs a clip of at least 2 frames with a positive frame time");
        return 1;
    }
    std::error_code ec;
    fs::create_directories(o.out, ec);
    if (ec) {
        report(err, o.out, "cannot create the output folder: " + ec.message());
        return 1;
    }
    std::vector<std::pair<std::string, std::string>> outputs;
    const auto out_path = [&](const std::string& name) { return (fs::path(o.out) / name).string(); };

    s += "orient demo — a motion-capture clip, end to end\n";
    s += "===============================================\n\n";
    const double fps = 1 / bvh.frame_time;
    s += "Clip: " + o.clip + "\n  " + std::to_string(bvh.joints.size()) + " joints, " +
        std::to_string(bvh.channel_count()) + " channels, " + std::to_string(bvh.frames) + " frames at " +
        format_number(fps, 4) + " fps (" + format_number(double(bvh.frames - 1) * bvh.frame_time, 4) + " s)\n\n";

    // The skeleton, with each joint's channel order.
    s += "Skeleton (rotation order of each joint's channels; * = position channels too):\n";
    std::vector<std::size_t> depth(bvh.joints.size(), 0);
    for (std::size_t j = 0; j < bvh.joints.size(); ++j) {
        const auto& J = bvh.joints[j];
        if (J.parent >= 0) depth[j] = depth[std::size_t(J.parent)] + 1;
        bool moves = false;
        for (auto c : J.channels) moves = moves || c < io::BvhChannel::x_rotation;
        const auto order = io::rotation_order(J);
        s += "  " + std::string(2 * depth[j], ' ') + J.name + " " + (order ? to_string(*order) : "-") +
            (moves ? "*" : "") + "\n";
    }

    // Gimbal lock and Euler discontinuities, in the file's order and rewritten in another.
    const auto analysis = io::analyze(bvh);
    auto animation = io::to_animation<double>(bvh, Interpolation::slerp);
    if (!animation) {
        report(err, o.clip, animation.error());
        return 1;
    }
    const auto& clip = animation->clip;
    s += "\nEuler channels (a frame is near gimbal lock within 1° of the singularity; a jump is a\n"
         "frame where the angles switch to another representation of nearby rotations):\n";
    s += "  as recorded (" +
        (analysis.empty() || !analysis[0].order ? std::string("-") : to_string(*analysis[0].order)) +
        "):            " + std::to_string(total_near_lock(analysis)) + " joint-frames near lock, " +
        std::to_string(total_jumps(analysis)) + " jumps\n";
    io::BvhFromClipOptions yzx;
    yzx.bake = animation->bake_options(bvh.frame_time);
    yzx.order = *parse_euler_order("YZX");
    yzx.filter_euler = false;
    const auto raw = io::to_bvh(bvh, clip, yzx);
    yzx.filter_euler = true;
    const auto filtered = io::to_bvh(bvh, clip, yzx);
    for (const auto* r : {&raw, &filtered})
        if (!*r) {
            report(err, o.clip, r->error());
            return 1;
        }
    const auto raw_report = io::analyze(*raw), filtered_report = io::analyze(*filtered);
    s += "  rewritten as YZX:          " + std::to_string(total_near_lock(raw_report)) + " joint-frames near lock, " +
        std::to_string(total_jumps(raw_report)) + " jumps\n";
    s += "  YZX with the Euler filter: " + std::to_string(total_near_lock(filtered_report)) +
        " joint-frames near lock, " + std::to_string(total_jumps(filtered_report)) + " jumps\n";
    {
        // Same rotations in every version: the largest angle between them over all frames.
        const auto a2 = io::to_animation<double>(*filtered);
        if (!a2) {
            report(err, o.clip, a2.error());
            return 1;
        }
        double worst = 0;
        for (std::size_t j = 0; j < bvh.joints.size(); ++j)
            if (clip.joint(j).rotation)
                for (std::size_t f = 0; f < bvh.frames; ++f) {
                    const double t = double(f) * bvh.frame_time;
                    worst = std::max(
                        worst,
                        angular_distance(clip.joint(j).rotation->sample(t), a2->clip.joint(j).rotation->sample(t)));
                }
        s += "  (all three hold the same rotations: at most " + format_number(worst, 2) + " rad apart)\n";
    }
    for (const auto& [name, b] : {std::pair{"yzx.bvh", &*raw}, std::pair{"yzx_filtered.bvh", &*filtered}})
        outputs.emplace_back(out_path(name), io::write_bvh(*b));

    // Resampling to 30 fps, then playing back with slerp and with the C² spline, measured
    // against the recording at its own frames.
    {
        io::BvhFromClipOptions thirty;
        thirty.bake = animation->bake_options(1.0 / 30);
        const auto b30 = io::to_bvh(bvh, clip, thirty);
        if (!b30) {
            report(err, o.clip, b30.error());
            return 1;
        }
        outputs.emplace_back(out_path("30fps.bvh"), io::write_bvh(*b30));
        // The bundled recording's frame 0 is the zero pose, up to 89° from frame 1: there the
        // comparison starts after the first 30-fps interval, which spans that jump.
        const std::size_t first = bundled ? static_cast<std::size_t>(std::ceil(fps / 30)) : 0;
        s += "\nResampled to 30 fps (" + std::to_string(b30->frames) + " frames), then played back at the recorded " +
            format_number(fps, 4) + " fps frames\n(angle from the recording";
        s += bundled ? ", frames " + std::to_string(first) +
                " on: the first 30-fps\ninterval is skipped, as frame 0 of the bundled walk is its zero pose, 89° from "
                "frame 1):\n"
                     : "):\n";
        for (const auto& [label, mode] :
             {std::pair{"slerp    ", Interpolation::slerp}, std::pair{"C² spline", Interpolation::spline}}) {
            const auto a30 = io::to_animation<double>(*b30, mode);
            if (!a30) {
                report(err, o.clip, a30.error());
                return 1;
            }
            double worst = 0, sum = 0;
            std::size_t n = 0;
            for (std::size_t j = 0; j < bvh.joints.size(); ++j)
                if (clip.joint(j).rotation)
                    for (std::size_t f = first; f < bvh.frames; ++f) {
                        const double t = double(f) * bvh.frame_time;
                        if (t > double(a30->clip.duration())) break;
                        const double d =
                            angular_distance(clip.joint(j).rotation->sample(t), a30->clip.joint(j).rotation->sample(t));
                        worst = std::max(worst, d), sum += d * d, ++n;
                    }
            if (n == 0) {
                s += "  " + std::string(label) + ": the clip is too short to compare\n";
                continue;
            }
            s += "  " + std::string(label) + ": max " + format_number(worst / deg, 3) + "°, RMS " +
                format_number(std::sqrt(sum / double(n)) / deg, 3) + "° over " + std::to_string(n) + " joint-frames\n";
        }
    }

    // Forward kinematics at frame 0: by quaternions and by matrices.
    {
        anim::ClipSampler<double> sampler(clip);
        anim::Pose<double> pose = anim::Pose<double>::rest(animation->skeleton);
        sampler.sample(0, pose);
        std::vector<anim::Transform<double>> q(bvh.joints.size());
        std::vector<anim::Affine<double>> m(bvh.joints.size());
        anim::local_to_model(animation->skeleton, pose, std::span<anim::Transform<double>>(q));
        anim::local_to_model(animation->skeleton, pose, std::span<anim::Affine<double>>(m));
        double diff = 0;
        for (std::size_t j = 0; j < q.size(); ++j) diff = std::max(diff, norm(q[j].translation - m[j].translation));
        const auto head = animation->skeleton.find("Head");
        s += "\nForward kinematics, frame 0: ";
        if (head) {
            const auto& p = q[*head].translation;
            s += "Head at (" + format_number(p.x, 4) + ", " + format_number(p.y, 4) + ", " + format_number(p.z, 4) +
                "); ";
        }
        s += "quaternion and matrix chains agree to " + format_number(diff, 2) + " (file units)\n";
    }

    // glTF.
    io::GltfExportOptions g;
    g.bake = animation->bake_options(bvh.frame_time);
    for (const char* name : {"clip.gltf", "clip.glb"}) {
        const auto files = io::to_gltf(animation->skeleton, clip, out_path(name), g);
        if (!files) {
            report(err, out_path(name), files.error());
            return 1;
        }
        for (const auto& f : *files) outputs.emplace_back(f.path, f.bytes);
    }
    if (auto e = write_files_atomically(outputs)) {
        report(err, o.out, *e);
        return 1;
    }
    s += "\nWrote to " + o.out + "/:\n";
    for (const auto& [path, bytes] : outputs)
        s += "  " + fs::path(path).filename().string() + " (" + std::to_string(bytes.size()) + " bytes)\n";
    s += "Try: orient bvh info " + out_path("yzx.bvh") + "\n\n";
    return 0;
}

}  // namespace orient::cli
