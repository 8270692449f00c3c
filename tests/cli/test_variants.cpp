// Invariants of `orient bvh` over generated variants of every BVH file (tests/support/
// bvh_variants.hpp: the Frame Time with 1 to 9 significant digits at every common rate, CRLF and
// LF, tabs, trailing blanks, 1, 2 and 10⁴ frames), through the command line:
//   - `bvh convert IN OUT` is the identity on the frame count, the Frame Time and every value;
//   - `--order` changes rotations by at most 4 ε and never the count; `--fps` at the file's own
//     rate, in any spelling, keeps every frame and value;
//   - resampling to another rate and back keeps the duration, the first and last frames
//     exactly, and the count to within one frame of duration × fps;
//   - BVH → glb → `gltf to-bvh` keeps the frame count and the world positions (1e-6 of the
//     skeleton's size).
// The fixed files of data/bvh are the seeds; ../shared/data/bvh's are added when present (and
// said to be absent otherwise). One test per source file, so that ctest runs them side by side.
#include "cli_support.hpp"
#include "support/bvh_variants.hpp"

#include <orient/anim/clip.hpp>
#include <orient/anim/skeleton.hpp>
#include <orient/io/bvh.hpp>
#include <orient/io/bvh_animation.hpp>

#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <map>
#include <numbers>
#include <string>
#include <vector>

using namespace orient;
using namespace orient::test;

namespace {

constexpr double eps = std::numeric_limits<double>::epsilon();

std::string quoted(const std::filesystem::path& p) { return "'" + p.string() + "'"; }

std::vector<std::string> split(const std::string& list) {
    std::vector<std::string> out;
    std::string item;
    for (char c : list + ",") {
        if (c == ',') {
            if (!item.empty()) out.push_back(item);
            item.clear();
        } else {
            item += c;
        }
    }
    return out;
}

// The sources: data/bvh's valid files, and ../shared/data/bvh's that are not byte for byte one
// of them.
const std::vector<std::pair<std::string, std::string>>& sources() {
    static const auto s = [] {
        auto all = variant_sources({std::string(ORIENT_SOURCE_DIR) + "/data/bvh"});
        const std::string shared = ORIENT_SHARED_BVH_DIR;
        if (!std::filesystem::is_directory(shared))
            std::printf("[orient] %s is absent: variants of data/bvh's files only\n", shared.c_str());
        for (auto& [name, text] : variant_sources({shared})) {
            bool copy = false;
            for (const auto& a : all) copy = copy || a.second == text;
            if (!copy) all.emplace_back(name, text);
        }
        return all;
    }();
    return s;
}

io::Bvh read(const std::filesystem::path& p) {
    io::BvhReadOptions o;
    auto r = io::read_bvh_file(p.string(), o);
    EXPECT_TRUE(r.ok()) << p << ": " << (r ? "" : r.error().message);
    return r ? r->bvh : io::Bvh{};
}

bool is_rotation(io::BvhChannel c) { return c >= io::BvhChannel::x_rotation; }

// The local rotation of joint j at frame f from its channels (the reader's convention).
Quat<double> rotation(const io::Bvh& b, std::size_t f, std::size_t j) {
    const io::BvhJoint& J = b.joints[j];
    Quat<double> q = Quat<double>::identity();
    for (std::size_t k = 0; k < J.channels.size(); ++k) {
        if (!is_rotation(J.channels[k])) continue;
        const double h = b.value(f, J.first_channel + k) * (std::numbers::pi / 360), s = std::sin(h), c = std::cos(h);
        q = q * (J.channels[k] == io::BvhChannel::x_rotation   ? Quat<double>::from_xyzw(s, 0, 0, c)
                 : J.channels[k] == io::BvhChannel::y_rotation ? Quat<double>::from_xyzw(0, s, 0, c)
                                                               : Quat<double>::from_xyzw(0, 0, s, c));
    }
    return q;
}

double quat_distance(const Quat<double>& a, const Quat<double>& b) {
    const double d = dot(a, b) < 0 ? -1 : 1;
    return std::max({std::fabs(a.x - d * b.x), std::fabs(a.y - d * b.y), std::fabs(a.z - d * b.z),
                     std::fabs(a.w - d * b.w)});
}

// Frames [0, n) of `b` against frames [first_b, …) of `a`: positions exactly, rotations as
// rotations within `tol` (per quaternion component), joint by joint; the first failure, or "".
std::string compare_frames(const io::Bvh& a, std::size_t first_a, const io::Bvh& b, std::size_t first_b,
                           std::size_t n, double tol) {
    for (std::size_t f = 0; f < n; ++f)
        for (std::size_t j = 0; j < a.joints.size(); ++j) {
            const auto &ja = a.joints[j], &jb = b.joints[j];
            for (std::size_t k = 0; k < ja.channels.size(); ++k) {
                if (is_rotation(ja.channels[k])) continue;
                // The same position channel, wherever it is in the other file's order.
                for (std::size_t m = 0; m < jb.channels.size(); ++m)
                    if (jb.channels[m] == ja.channels[k]) {
                        const double x = a.value(first_a + f, ja.first_channel + k);
                        const double y = b.value(first_b + f, jb.first_channel + m);
                        if (x != y)
                            return "frame " + std::to_string(f) + " joint " + ja.name + " position " +
                                std::to_string(x) + " against " + std::to_string(y);
                    }
            }
            const double d = quat_distance(rotation(a, first_a + f, j), rotation(b, first_b + f, j));
            if (!(d <= tol))
                return "frame " + std::to_string(f) + " joint " + ja.name + ": rotations differ by " +
                    std::to_string(d / eps) + " ε";
        }
    return "";
}

// Every angle of `out` is the same as `in`'s, to the text's precision, or differs by whole turns.
std::string same_angles(const io::Bvh& in, const io::Bvh& out) {
    for (std::size_t f = 0; f < in.frames; ++f)
        for (const auto& J : in.joints)
            for (std::size_t k = 0; k < J.channels.size(); ++k) {
                if (!is_rotation(J.channels[k])) continue;
                const double x = in.value(f, J.first_channel + k), y = out.value(f, J.first_channel + k);
                const double turns = std::round((x - y) / 360);
                const double d = std::fabs(x - y - 360 * turns);
                if (!(d <= 1e-9 * std::max(1.0, std::fabs(x))))
                    return "frame " + std::to_string(f) + " joint " + J.name + " channel " + std::to_string(k) +
                        ": " + std::to_string(x) + " written back as " + std::to_string(y);
            }
    return "";
}

// World positions of every joint at every frame (forward kinematics at the file's frames).
std::vector<Vec3<double>> world_positions(const io::Bvh& b) {
    auto a = io::to_animation<double>(b);
    EXPECT_TRUE(a.ok());
    if (!a) return {};
    std::vector<Vec3<double>> out;
    auto pose = anim::Pose<double>::rest(a->skeleton);
    std::vector<anim::Transform<double>> model(b.joints.size());
    for (std::size_t f = 0; f < b.frames; ++f) {
        for (std::size_t j = 0; j < b.joints.size(); ++j) {
            pose.rotations[j] = rotation(b, f, j);
            Vec3<double> t = b.joints[j].offset;
            const auto& J = b.joints[j];
            for (std::size_t k = 0; k < J.channels.size(); ++k) {
                const double v = b.value(f, J.first_channel + k);
                if (J.channels[k] == io::BvhChannel::x_position) t.x = v;
                if (J.channels[k] == io::BvhChannel::y_position) t.y = v;
                if (J.channels[k] == io::BvhChannel::z_position) t.z = v;
            }
            pose.translations[j] = t;
        }
        anim::local_to_model(a->skeleton, pose, std::span<anim::Transform<double>>(model));
        for (const auto& m : model) out.push_back(m.translation);
    }
    return out;
}

// The skeleton's size: the largest distance of a joint from the root over the first frame.
double skeleton_size(const std::vector<Vec3<double>>& positions, std::size_t joints) {
    double s = 0;
    for (std::size_t j = 0; j < joints && j < positions.size(); ++j) s = std::max(s, norm(positions[j] - positions[0]));
    return std::max(s, 1e-9);
}

std::string other_order(const io::Bvh& b) {
    for (const auto& j : b.joints)
        if (const auto o = io::rotation_order(j); o && to_string(*o) == "YZX") return "XZY";
    return "YZX";
}

// What one source's variants showed: counts of variants and of invariants checked.
struct Tally {
    std::size_t variants = 0, checks = 0;
};

// ORIENT_VARIANT_DIGITS ("2,5,9"): only the frame-time variants written with those significant
// digits (and every variant of the other kinds). The ASan preset sets it: the same code paths
// at a third of the cost under the sanitizers, where every variant runs in the release preset.
bool digits_wanted(const BvhVariant& v) {
    const char* env = std::getenv("ORIENT_VARIANT_DIGITS");
    if (!env || v.kind != "frame-time") return true;
    const std::string digits = v.name.substr(v.name.rfind('-') + 1);
    for (const std::string& d : split(env))
        if (d == digits) return true;
    return false;
}

void check_source(const std::string& name, const std::string& text, Tally& tally) {
    const auto dir = scratch("variants_" + name);
    std::filesystem::create_directories(dir);
    // The long (10⁴-frame) variant only of the smaller files: enough to show that nothing grows
    // with the clip, at a bounded cost.
    const std::size_t long_frames = text.size() < 100'000 ? 10000 : 0;
    const auto variants = bvh_variants(name, text, long_frames);
    ASSERT_FALSE(variants.empty()) << name << ": no MOTION section";
    std::map<double, int> per_rate;  // frame-time variants of each rate
    for (const BvhVariant& v : variants)
        if (v.kind == "frame-time") ++per_rate[v.rate];
    for (const BvhVariant& v : variants) {
        if (!digits_wanted(v)) continue;
        SCOPED_TRACE(v.name + " (Frame Time " + v.frame_time_text + ", " + std::to_string(v.frames) + " frames)");
        ++tally.variants;
        const auto in_path = dir / (v.name + ".bvh"), out_path = dir / (v.name + ".out.bvh");
        { std::ofstream(in_path, std::ios::binary) << v.text; }
        const io::Bvh in = read(in_path);
        ASSERT_EQ(in.frames, v.frames);
        const bool large = v.frames > 1000;

        // convert with no option: the identity.
        Outcome r = run("bvh convert " + quoted(in_path) + " " + quoted(out_path));
        ASSERT_EQ(r.status, 0) << r.err;
        io::Bvh out = read(out_path);
        EXPECT_EQ(out.frames, in.frames) << r.out;
        EXPECT_EQ(out.frame_time, in.frame_time);
        EXPECT_EQ(out.frame_time_resolution, in.frame_time_resolution);
        EXPECT_EQ(compare_frames(in, 0, out, 0, std::min(in.frames, out.frames), 4 * eps), "");
        EXPECT_EQ(same_angles(in, out), "");
        tally.checks += 5;
        if (large || in.frames == 0) continue;

        // --order: rotations within 4 ε, the count unchanged.
        const std::string order = other_order(in);
        r = run("bvh convert " + quoted(in_path) + " " + quoted(out_path) + " --order " + order);
        ASSERT_EQ(r.status, 0) << r.err;
        out = read(out_path);
        EXPECT_EQ(out.frames, in.frames);
        EXPECT_EQ(compare_frames(in, 0, out, 0, std::min(in.frames, out.frames), 4 * eps), "") << "--order " << order;
        tally.checks += 2;
        if (v.kind != "frame-time") continue;

        // --fps at the file's own rate, in two spellings: its exact inverse, and the rate it was
        // written for when that lies within its precision ("120" for 0.0083333).
        const double own = 1 / in.frame_time;
        std::vector<std::string> spellings;
        char buf[64];
        std::snprintf(buf, sizeof buf, "%.17g", own);
        spellings.push_back(buf);
        std::snprintf(buf, sizeof buf, "%.6g", v.rate);
        if (std::fabs(1 / std::strtod(buf, nullptr) - in.frame_time) <= in.frame_time_resolution)
            spellings.push_back(buf);
        for (const std::string& fps : spellings) {
            r = run("bvh convert " + quoted(in_path) + " " + quoted(out_path) + " --fps " + fps);
            ASSERT_EQ(r.status, 0) << r.err;
            out = read(out_path);
            EXPECT_EQ(out.frames, in.frames) << "--fps " << fps << ": " << r.out;
            EXPECT_LE(std::fabs(out.frame_time - in.frame_time), in.frame_time_resolution) << "--fps " << fps;
            EXPECT_EQ(compare_frames(in, 0, out, 0, std::min(in.frames, out.frames), 4 * eps), "") << "--fps " << fps;
            tally.checks += 3;
        }

        // Some digits only from here (the costlier round trips): 2, 5 and 9 significant digits,
        // and a rate whose Frame Time is the same text at every count of digits (125 fps: 0.008).
        const std::string digits = v.name.substr(v.name.rfind('-') + 1);
        if (digits != "2" && digits != "5" && digits != "9" && per_rate[v.rate] > 1) continue;

        // Resampling to another rate and back.
        const auto& rates = variant_rates();
        const auto at = std::size_t(std::find(rates.begin(), rates.end(), v.rate) - rates.begin());
        const double there = rates[(at + 5) % rates.size()];
        const auto mid_path = dir / (v.name + ".mid.bvh");
        std::snprintf(buf, sizeof buf, "%.17g", there);
        r = run("bvh convert " + quoted(in_path) + " " + quoted(mid_path) + " --fps " + buf);
        ASSERT_EQ(r.status, 0) << r.err;
        const io::Bvh mid = read(mid_path);
        const double duration = double(in.frames - 1) * in.frame_time;
        const double expected = duration / mid.frame_time + 1;
        EXPECT_LE(std::fabs(double(mid.frames) - expected), 1.0) << "at " << buf << " fps: " << r.out;
        // The duration kept: the last frame is the input's end, written at a whole frame no more
        // than half a frame before it and less than one after (anim::frame_count).
        const double written = double(mid.frames - 1) * mid.frame_time;
        EXPECT_GE(written, duration - 0.5 * mid.frame_time - 1e-12) << "at " << buf << " fps";
        EXPECT_LT(written, duration + mid.frame_time) << "at " << buf << " fps";
        std::snprintf(buf, sizeof buf, "%.17g", own);
        r = run("bvh convert " + quoted(mid_path) + " " + quoted(out_path) + " --fps " + buf);
        ASSERT_EQ(r.status, 0) << r.err;
        out = read(out_path);
        // Back at the input's rate: within one frame of the resampled file's duration × fps.
        EXPECT_LE(std::fabs(double(out.frames) - (double(mid.frames - 1) * mid.frame_time / in.frame_time + 1)), 1.0);
        if (out.frames > 0) {
            EXPECT_EQ(compare_frames(in, 0, out, 0, 1, 4 * eps), "") << "the first frame, there and back";
            EXPECT_EQ(compare_frames(in, in.frames - 1, out, out.frames - 1, 1, 4 * eps), "")
                << "the last frame, there and back";
        }
        tally.checks += 5;

        // BVH → glb → gltf to-bvh: the frame count and the world positions.
        const auto glb = dir / (v.name + ".glb");
        r = run("bvh to-gltf " + quoted(in_path) + " " + quoted(glb));
        ASSERT_EQ(r.status, 0) << r.err;
        r = run("gltf to-bvh " + quoted(glb) + " " + quoted(out_path));
        ASSERT_EQ(r.status, 0) << r.err;
        out = read(out_path);
        EXPECT_EQ(out.frames, in.frames) << r.out;
        if (out.frames == in.frames) {
            const auto a = world_positions(in), b = world_positions(out);
            // 1e-6 of the skeleton's size (the float32 rotations along a chain), plus what glTF's
            // float32 storage of the translations costs where the root travels far from the
            // origin (an ulp of the largest coordinate).
            const double size = skeleton_size(a, in.joints.size());
            double worst = 0, far = 0;
            for (std::size_t k = 0; k < a.size() && k < b.size(); ++k) {
                worst = std::max(worst, norm(a[k] - b[k]));
                far = std::max({far, std::fabs(a[k].x), std::fabs(a[k].y), std::fabs(a[k].z)});
            }
            EXPECT_LE(worst, 1e-6 * size + 2 * std::ldexp(far, -24)) << "world positions through glb";
        }
        tally.checks += 2;
    }
    std::filesystem::remove_all(dir);
}

}  // namespace

std::vector<std::size_t> source_indices() {
    std::vector<std::size_t> v(sources().size());
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = i;
    return v;
}

TEST(BvhVariantSources, TheProjectsFilesAndTheSharedOnes) {
    // data/bvh's four valid files always; ../shared/data/bvh's others when it is present (and
    // said to be absent otherwise, by sources()).
    EXPECT_GE(sources().size(), 4u);
    if (std::filesystem::is_directory(ORIENT_SHARED_BVH_DIR)) {
        EXPECT_GT(sources().size(), 4u);
    }
}

class BvhVariants : public ::testing::TestWithParam<std::size_t> {};

TEST_P(BvhVariants, CommandLineInvariantsHoldOnEveryVariant) {
    const auto& [name, text] = sources()[GetParam()];
    Tally t;
    check_source(name, text, t);
    std::printf("[orient] %s: %zu variants, %zu invariants checked\n", name.c_str(), t.variants, t.checks);
}

// One test per source file, named after it, so that ctest runs them side by side.
INSTANTIATE_TEST_SUITE_P(EverySource, BvhVariants, ::testing::ValuesIn(source_indices()),
                         [](const ::testing::TestParamInfo<std::size_t>& p) {
                             std::string n = sources()[p.param].first;
                             for (char& c : n)
                                 if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                             return n;
                         });
