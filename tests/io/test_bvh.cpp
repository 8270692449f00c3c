// BVH: the fixtures in data/bvh (layouts, quirks and malformed files), every real file in
// ../shared/data/bvh (parse, round trip, forward kinematics against an independent matrix
// chain, rewriting in another rotation order), and malformed text of many kinds.
#include <orient/anim/skeleton.hpp>
#include <orient/io/bvh.hpp>
#include <orient/io/bvh_animation.hpp>
#include <orient/io/bvh_report.hpp>

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <limits>
#include <fstream>
#include <numbers>
#include <sstream>

#include "support/support.hpp"

using namespace orient;
using namespace orient::io;
namespace fs = std::filesystem;

namespace {

std::string fixture(const std::string& name) { return std::string(ORIENT_SOURCE_DIR) + "/data/bvh/" + name; }

std::vector<std::string> shared_files() {
    std::vector<std::string> out;
    const fs::path dir(ORIENT_SHARED_BVH_DIR);
    if (!fs::is_directory(dir)) return out;
    for (const auto& e : fs::directory_iterator(dir))
        if (e.path().extension() == ".bvh") out.push_back(e.path().string());
    std::sort(out.begin(), out.end());
    return out;
}

std::string slurp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

// "line:column: message" of a failed read, or "ok".
std::string read_error(std::string_view text, const BvhReadOptions& o = {}) {
    auto r = read_bvh(text, "t.bvh", o);
    if (r) return "ok";
    return std::to_string(r.error().line) + ":" + std::to_string(r.error().column) + ": " + r.error().message;
}

// An independent forward-kinematics chain: 3×3 matrices in long double, straight from the
// channel values in degrees, local = translate(offset, positions replacing it) · R(ch1) · R(ch2) ….
using M3 = std::array<long double, 9>;
using V3 = std::array<long double, 3>;
M3 mul(const M3& a, const M3& b) {
    M3 r{};
    for (std::size_t i = 0; i < 3; ++i)
        for (std::size_t j = 0; j < 3; ++j)
            for (std::size_t k = 0; k < 3; ++k) r[3 * i + j] += a[3 * i + k] * b[3 * k + j];
    return r;
}
V3 mul(const M3& a, const V3& v) {
    return {a[0] * v[0] + a[1] * v[1] + a[2] * v[2], a[3] * v[0] + a[4] * v[1] + a[5] * v[2],
            a[6] * v[0] + a[7] * v[1] + a[8] * v[2]};
}
M3 axis_matrix(int axis, long double degrees) {
    const long double a = degrees * std::numbers::pi_v<long double> / 180, c = std::cos(a), s = std::sin(a);
    if (axis == 0) return {1, 0, 0, 0, c, -s, 0, s, c};
    if (axis == 1) return {c, 0, s, 0, 1, 0, -s, 0, c};
    return {c, -s, 0, s, c, 0, 0, 0, 1};
}
std::vector<V3> matrix_chain_positions(const Bvh& b, std::size_t frame) {
    std::vector<M3> rot(b.joints.size());
    std::vector<V3> pos(b.joints.size());
    for (std::size_t j = 0; j < b.joints.size(); ++j) {
        const BvhJoint& J = b.joints[j];
        V3 t{J.offset.x, J.offset.y, J.offset.z};
        M3 r{1, 0, 0, 0, 1, 0, 0, 0, 1};
        for (std::size_t k = 0; k < J.channels.size(); ++k) {
            const long double v = b.value(frame, J.first_channel + k);
            const int c = int(J.channels[k]);
            if (c < 3)
                t[std::size_t(c)] = v;
            else
                r = mul(r, axis_matrix(c - 3, v));
        }
        if (J.parent < 0) {
            rot[j] = r, pos[j] = t;
        } else {
            const auto p = std::size_t(J.parent);
            const V3 d = mul(rot[p], t);
            pos[j] = {pos[p][0] + d[0], pos[p][1] + d[1], pos[p][2] + d[2]};
            rot[j] = mul(rot[p], r);
        }
    }
    return pos;
}

// Largest distance between the FK positions of `a` and the matrix chain, over all frames.
double fk_error(const Bvh& b) {
    const auto anim = to_animation<double>(b);
    EXPECT_TRUE(anim.ok()) << (anim.ok() ? "" : anim.error().message);
    if (!anim) return 1e9;
    anim::ClipSampler<double> sampler(anim->clip);
    anim::Pose<double> pose = anim::Pose<double>::rest(anim->skeleton);
    std::vector<anim::Transform<double>> model(b.joints.size());
    double worst = 0;
    for (std::size_t f = 0; f < b.frames; ++f) {
        sampler.sample(double(f) * b.frame_time, pose);
        anim::local_to_model(anim->skeleton, pose, std::span<anim::Transform<double>>(model));
        const auto ref = matrix_chain_positions(b, f);
        for (std::size_t j = 0; j < model.size(); ++j) {
            const auto& p = model[j].translation;
            const double d = std::hypot(double(p.x - double(ref[j][0])), double(p.y - double(ref[j][1])),
                                        double(p.z - double(ref[j][2])));
            worst = std::max(worst, d);
        }
    }
    return worst;
}

double scale_of(const Bvh& b) {  // the skeleton's size, for relative tolerances
    double s = 1;
    for (const auto& j : b.joints) s = std::max(s, norm(j.offset));
    for (double v : b.motion) s = std::max(s, std::fabs(v) / 10);
    return s;
}

void expect_same(const Bvh& a, const Bvh& b) {
    ASSERT_EQ(a.joints.size(), b.joints.size());
    for (std::size_t j = 0; j < a.joints.size(); ++j) {
        EXPECT_EQ(a.joints[j].name, b.joints[j].name);
        EXPECT_EQ(a.joints[j].parent, b.joints[j].parent);
        EXPECT_EQ(a.joints[j].offset, b.joints[j].offset);
        EXPECT_EQ(a.joints[j].channels, b.joints[j].channels);
        EXPECT_EQ(a.joints[j].end_sites, b.joints[j].end_sites);
        EXPECT_EQ(a.joints[j].first_channel, b.joints[j].first_channel);
    }
    EXPECT_EQ(a.frames, b.frames);
    EXPECT_EQ(a.frame_time, b.frame_time);
    EXPECT_EQ(a.motion, b.motion);
}

}  // namespace

TEST(Bvh, MixedOrdersFixture) {
    const auto r = read_bvh_file(fixture("mixed_orders.bvh"));
    ASSERT_TRUE(r.ok()) << r.error().line << ":" << r.error().column << ": " << r.error().message;
    const Bvh& b = r->bvh;
    ASSERT_EQ(b.joints.size(), 5u);
    EXPECT_EQ(b.joints[0].name, "mixamorig:Hips");
    EXPECT_EQ(b.joints[1].name, "Left Up Leg");
    EXPECT_EQ(b.joints[2].name, "left_knee");
    EXPECT_EQ(b.joints[3].parent, 0);
    EXPECT_EQ(b.joints[4].parent, 3);
    EXPECT_EQ(b.joints[2].end_sites.size(), 1u);
    EXPECT_EQ(b.joints[2].end_sites[0], (Vec3<double>{0, -40, 2}));
    EXPECT_EQ(b.channel_count(), 20u);
    EXPECT_EQ(b.frames, 3u);
    EXPECT_EQ(b.frame_time, 0.0333333);
    EXPECT_EQ(b.value(2, 3), 20.0);  // "+20"
    EXPECT_EQ(to_string(*rotation_order(b.joints[0])), "YXZ");
    EXPECT_EQ(to_string(*rotation_order(b.joints[1])), "XZY");
    EXPECT_EQ(to_string(*rotation_order(b.joints[2])), "ZYX");  // interleaved with positions
    EXPECT_EQ(to_string(*rotation_order(b.joints[3])), "ZYX");
    EXPECT_FALSE(rotation_order(b.joints[4]).has_value());  // two channels
    EXPECT_LT(fk_error(b), 1e-12);

    // The local rotation of a joint is the product of its channels in order: intrinsic.
    const auto anim = *to_animation<double>(b);
    const auto q = anim.clip.joint(1).rotation->sample(0.0);
    const double d = std::numbers::pi / 180;
    const Quat<double> expect = to_quat(EulerAngles<double>{{-5 * d, 45 * d, 170 * d}, *parse_euler_order("XZY")});
    EXPECT_LT(angular_distance(q, expect), 1e-15);
    // Position channels on a non-root joint replace its offset on their axes.
    const auto t = anim.clip.joint(2).translation->evaluate(0.0);
    EXPECT_EQ(t, (Vec3<double>{4, 6, 8}));
}

TEST(Bvh, ZeroFramesAndEmptyMotion) {
    const auto r = read_bvh_file(fixture("zero_frames.bvh"));
    ASSERT_TRUE(r.ok()) << r.error().message;
    EXPECT_EQ(r->bvh.frames, 0u);
    EXPECT_TRUE(r->bvh.motion.empty());
    const auto anim = to_animation<float>(r->bvh);
    ASSERT_TRUE(anim.ok()) << anim.error().message;
    EXPECT_EQ(anim->clip.duration(), 0.0f);
    const auto rewritten = to_bvh(r->bvh, anim->clip);  // nothing animated, no duration: no frames
    ASSERT_TRUE(rewritten.ok());
    EXPECT_EQ(rewritten->frames, 0u);
    const auto again = read_bvh(write_bvh(r->bvh));
    ASSERT_TRUE(again.ok());
    expect_same(r->bvh, again->bvh);
}

TEST(Bvh, MalformedFixturesAreReportedWithLineAndColumn) {
    {
        const auto r = read_bvh_file(fixture("truncated_hierarchy.bvh"));
        ASSERT_FALSE(r.ok());
        EXPECT_EQ(r.error().code, ErrorCode::parse_error);
        EXPECT_NE(r.error().message.find("found the end of the file"), std::string::npos) << r.error().message;
        EXPECT_GT(r.error().line, 80u);
    }
    {
        const auto r = read_bvh_file(fixture("short_motion.bvh"));
        ASSERT_FALSE(r.ok());
        EXPECT_EQ(r.error().line, 121u);
        EXPECT_NE(r.error().message.find("'Frames: 3' but the file has 2 motion lines"), std::string::npos)
            << r.error().message;
        BvhReadOptions lenient;
        lenient.lenient_frame_count = true;
        const auto w = read_bvh_file(fixture("short_motion.bvh"), lenient);
        ASSERT_TRUE(w.ok());
        EXPECT_EQ(w->bvh.frames, 2u);
        ASSERT_EQ(w->warnings.size(), 1u);
        EXPECT_NE(w->warnings[0].find(":121: warning: 'Frames: 3' but the file has 2 motion lines; using 2"),
                  std::string::npos)
            << w->warnings[0];
    }
    {
        const auto r = read_bvh_file(fixture("bad_number.bvh"));
        ASSERT_FALSE(r.ok());
        EXPECT_EQ(r.error().line, 123u);
        EXPECT_NE(r.error().message.find("expected a motion value, found '1.2.3'"), std::string::npos)
            << r.error().message;
        const std::string text = slurp(fixture("bad_number.bvh"));
        std::size_t pos = 0;
        for (std::size_t l = 1; l < r.error().line; ++l) pos = text.find('\n', pos) + 1;
        EXPECT_EQ(text.substr(pos + r.error().column - 1, 5), "1.2.3");
    }
    const auto missing = read_bvh_file(fixture("no_such_file.bvh"));
    EXPECT_EQ(missing.error().code, ErrorCode::io_error);
    EXPECT_EQ(missing.error().message, "cannot open the file for reading (No such file or directory)");
    EXPECT_EQ(read_bvh_file(ORIENT_SOURCE_DIR).error().message, "cannot read the file: it is a directory");
}

TEST(Bvh, MalformedTextOfEveryKind) {
    const std::string head = "HIERARCHY\nROOT a\n{\n OFFSET 0 0 0\n CHANNELS 3 Zrotation Xrotation Yrotation\n}\n";
    EXPECT_EQ(read_error(head + "MOTION\nFrames: 1\nFrame Time: 0.1\n1 2 3\n"), "ok");
    EXPECT_EQ(read_error(""), "1:1: expected HIERARCHY, found the end of the file");
    EXPECT_EQ(read_error("HIERARCHY\nJOINT a"), "2:1: expected ROOT, found 'JOINT'");
    EXPECT_EQ(read_error("HIERARCHY\nROOT\n{"), "2:5: the joint has no name");
    EXPECT_EQ(read_error("HIERARCHY\nROOT a\nOFFSET"), "3:1: expected '{' after joint 'a', found 'OFFSET'");
    EXPECT_EQ(read_error("HIERARCHY\nROOT a\n{\n OFFSET 0 x 0"), "4:11: expected an OFFSET coordinate, found 'x'");
    EXPECT_EQ(read_error("HIERARCHY\nROOT a\n{\n CHANNELS 7"), "4:11: expected a channel count from 0 to 6, found '7'");
    EXPECT_EQ(read_error("HIERARCHY\nROOT a\n{\n CHANNELS 2 Xrotation Wrotation"),
              "4:23: expected a channel name (Xposition … Zrotation), found 'Wrotation' (2 channels declared)");
    EXPECT_EQ(read_error("HIERARCHY\nROOT a\n{\n CHANNELS 2 Xrotation Xrotation"),
              "4:23: channel 'Xrotation' appears twice in joint 'a'");
    EXPECT_EQ(read_error("HIERARCHY\nROOT a\n{\n Bogus"),
              "4:2: expected OFFSET, CHANNELS, JOINT, End Site or '}' in joint 'a', found 'Bogus'");
    EXPECT_EQ(read_error("HIERARCHY\nROOT a\n{\n OFFSET 0 0 0\n OFFSET 1 1 1"), "5:2: second OFFSET in joint 'a'");
    EXPECT_EQ(read_error("HIERARCHY\nROOT a\n{\n End Place"), "4:6: expected Site after End, found 'Place'");
    EXPECT_EQ(read_error(head + "MOTION\nFrames: x"), "8:9: expected the number of frames, found 'x'");
    EXPECT_EQ(read_error(head + "MOTION\nFrames: 1\nFrame Rate: 3"), "9:7: expected 'Frame Time:', found 'Rate:'");
    EXPECT_EQ(read_error(head + "MOTION\nFrames: 1\nFrame Time: -1\n"), "9:13: the frame time '-1' is negative");
    EXPECT_EQ(read_error(head + "MOTION\nFrames: 1\nFrame Time: 0.1\n1 2\n"),
              "10:3: frame 1 has 2 values, but the hierarchy declares 3 channels");
    EXPECT_EQ(read_error(head + "MOTION\nFrames: 1\nFrame Time: 0.1\n1 2 3 4\n"),
              "10:7: frame 1 has 4 values, but the hierarchy declares 3 channels");
    EXPECT_EQ(read_error(head + "MOTION\nFrames: 1\nFrame Time: 0.1\n1 nan 3\n"),
              "10:3: a motion value 'nan' is out of range or not finite");
    EXPECT_EQ(read_error(head + "MOTION\nFrames: 1\nFrame Time: 0.1\n1 1e999 3\n"),
              "10:3: a motion value '1e999' is out of range or not finite");
    EXPECT_EQ(read_error(head + "MOTION\nFrames: 1\nFrame Time: 0.1\n1 2 3\n4 5 6\n"),
              "11:1: more motion lines than 'Frames: 1' declares (this would be frame 2; --lenient, or "
              "BvhReadOptions::lenient_frame_count, accepts them)");
    EXPECT_EQ(read_error(head + "MOTION\nFrames: 1\nFrame Time: 0.1\n1 - 3\n"),
              "10:3: expected a motion value, found '-'");
    // A missing '}' is reported where the unclosed joint's '{' opened, not where MOTION is met.
    EXPECT_EQ(read_error("HIERARCHY\nROOT a\n{\n OFFSET 0 0 0\n JOINT b\n {\n  OFFSET 0 1 0\n }\nMOTION\nFrames: 0\n"),
              "3:1: the '{' of joint 'a' is not closed: 'MOTION' at line 9 comes first (a '}' is missing in this joint "
              "or in one inside it)");
    EXPECT_EQ(read_error("HIERARCHY\nROOT a\n{\n JOINT b\n {\n  OFFSET 0 1 0\n"),
              "5:2: the '{' of joint 'b' is not closed: the end of the file at line 7 comes first (a '}' is missing in "
              "this joint or in one inside it)");
    // The frame time's resolution is what its text says: half a unit in its last digit.
    for (const auto& [text, resolution] : std::vector<std::pair<std::string, double>>{
             {"0.033333", 5e-7}, {".0083333", 5e-8}, {"1", 0.5}, {"4.16667e-2", 5e-8}, {"0.1", 0.05}}) {
        const auto r = read_bvh(head + "MOTION\nFrames: 1\nFrame Time: " + text + "\n1 2 3\n");
        ASSERT_TRUE(r.ok()) << text;
        EXPECT_NEAR(r->bvh.frame_time_resolution, resolution, resolution * 1e-12) << text;
    }
    EXPECT_EQ(read_error(std::string("HIERARCHY\nROOT a\n{\n OFFSET 0 0 0\n\x01\x7f")),
              "5:1: expected OFFSET, CHANNELS, JOINT, End Site or '}' in joint 'a', found '\\x01\\x7f'");
    // Deep nesting is an error, not a stack overflow; enormous declared frame counts reserve nothing.
    std::string deep = "HIERARCHY\nROOT r\n{\n";
    for (int k = 0; k < 100000; ++k) deep += "JOINT j\n{\n";
    EXPECT_NE(read_error(deep).find("joints nested more than 256 deep"), std::string::npos);
    EXPECT_NE(read_error(head + "MOTION\nFrames: 99999999999999\nFrame Time: 0.1\n1 2 3\n").find("motion lines"),
              std::string::npos);
    // Whitespace of every kind, CR-only line ends and lower-case keywords are fine.
    EXPECT_EQ(read_error("hierarchy\rROOT a\r{\r\tOFFSET\t0\f0 0\r CHANNELS 1 zROTATION\r}\rMOTION\rFrames: 1\r"
                         "Frame Time: 0.1\r5\r"),
              "ok");
}

TEST(Bvh, WriteThenReadIsIdentityAndPrecisionIsKept) {
    const auto r = read_bvh_file(fixture("mixed_orders.bvh"));
    ASSERT_TRUE(r.ok());
    const auto back = read_bvh(write_bvh(r->bvh));
    ASSERT_TRUE(back.ok()) << back.error().message;
    expect_same(r->bvh, back->bvh);
    // With 6 significant digits every value is within half a unit of the 6th digit.
    BvhWriteOptions six;
    six.precision = 6;
    const auto walk = read_bvh_file(fixture("walk01.bvh"));
    ASSERT_TRUE(walk.ok());
    const auto rounded = read_bvh(write_bvh(walk->bvh, six));
    ASSERT_TRUE(rounded.ok());
    for (std::size_t i = 0; i < walk->bvh.motion.size(); ++i)
        EXPECT_LE(std::fabs(rounded->bvh.motion[i] - walk->bvh.motion[i]),
                  5e-6 * std::fabs(walk->bvh.motion[i]) + 1e-300);
}

// Every real file: parses with the declared frame count, round-trips exactly, forward
// kinematics by quaternions matches the independent matrix chain, and rewriting with another
// rotation order (Euler-filtered) keeps the motion.
TEST(Bvh, RealFiles) {
    std::vector<std::string> files = shared_files();
    if (files.empty())
        std::printf("[orient] %s is absent: the real-file checks run on the clips in data/bvh only\n",
                    ORIENT_SHARED_BVH_DIR);
    files.push_back(fixture("walk01.bvh"));
    files.push_back(fixture("cmu_walk.bvh"));
    for (const std::string& path : files) {
        SCOPED_TRACE(path);
        const auto r = read_bvh_file(path);
        ASSERT_TRUE(r.ok()) << r.error().line << ":" << r.error().column << ": " << r.error().message;
        const Bvh& b = r->bvh;
        EXPECT_GT(b.frames, 1u);
        EXPECT_EQ(b.motion.size(), b.frames * b.channel_count());
        const auto back = read_bvh(write_bvh(b));
        ASSERT_TRUE(back.ok()) << back.error().message;
        expect_same(b, back->bvh);
        const double scale = scale_of(b);
        const double fk = fk_error(b);
        EXPECT_LT(fk, 1e-12 * scale * double(b.joints.size()));
        std::printf(
            "[orient] %s: %zu joints, %zu frames; forward kinematics vs the matrix chain: %.2g (units of %.3g)\n",
            fs::path(path).filename().c_str(), b.joints.size(), b.frames, fk, scale);

        // Another order for every joint, then back to a clip: the same rotations at the frames.
        const auto anim = *to_animation<double>(b);
        for (const char* order : {"XYZ", "YZX"}) {
            BvhFromClipOptions o;
            o.bake = anim.bake_options(b.frame_time);
            o.order = *parse_euler_order(order);
            o.filter_euler = true;
            const auto rewritten = to_bvh(b, anim.clip, o);
            ASSERT_TRUE(rewritten.ok()) << rewritten.error().message;
            const auto reread = read_bvh(write_bvh(*rewritten));
            ASSERT_TRUE(reread.ok());
            EXPECT_EQ(reread->bvh.frames, b.frames);
            const auto anim2 = *to_animation<double>(reread->bvh);
            double worst = 0, jump = 0;
            for (std::size_t j = 0; j < b.joints.size(); ++j) {
                if (!anim.clip.joint(j).rotation) continue;
                for (std::size_t f = 0; f < b.frames; ++f) {
                    const double t = double(f) * b.frame_time;
                    worst = std::max(
                        worst,
                        angular_distance(anim.clip.joint(j).rotation->sample(t),
                                         anim2.clip.joint(j).rotation->sample(double(f) * reread->bvh.frame_time)));
                }
                // Filtered: no channel jumps by more than 180° between frames.
                const BvhJoint& J = reread->bvh.joints[j];
                for (std::size_t k = J.first_channel; k < J.first_channel + J.channels.size(); ++k)
                    for (std::size_t f = 1; f < b.frames; ++f)
                        jump = std::max(jump, std::fabs(reread->bvh.value(f, k) - reread->bvh.value(f - 1, k)));
            }
            EXPECT_LT(worst, 1e-12) << order;
            EXPECT_LT(jump, 180.0) << order;
            std::printf("[orient]   rewritten in %s (filtered): rotations within %.2g rad, largest step %.3g°\n", order,
                        worst, jump);
        }
    }
}

// A different rotation order per joint: each joint gets its own, the motion stays.

TEST(Bvh, NominalFrameRateIsTheOneRateTheRoundedFrameTimeAllows) {
    // Whole rates, as files write them.
    EXPECT_EQ(nominal_frame_rate(0.033333, 5e-7), 30.0);
    EXPECT_EQ(nominal_frame_rate(0.0333333, 5e-8), 30.0);
    EXPECT_EQ(nominal_frame_rate(0.0083333, 5e-8), 120.0);
    EXPECT_EQ(nominal_frame_rate(0.0416667, 5e-8), 24.0);
    EXPECT_EQ(nominal_frame_rate(1.0 / 30, 0), 30.0);  // exact: a double's rounding only
    // NTSC: 1001/30000 = 0.03336666… written to 7 digits; no whole rate is that close.
    const auto ntsc = nominal_frame_rate(0.0333667, 5e-8);
    ASSERT_TRUE(ntsc.has_value());
    EXPECT_DOUBLE_EQ(*ntsc, 30000.0 / 1001);
    // Not precise enough to tell: 0.03 ± 0.005 s is 28.6 to 40 fps.
    EXPECT_FALSE(nominal_frame_rate(0.03, 5e-3).has_value());
    // Precise and not a nominal rate: 0.0123 ± 5e-5 is 80.97 to 81.63 fps, which holds 81 only.
    EXPECT_EQ(nominal_frame_rate(0.0123, 5e-5), 81.0);
    EXPECT_FALSE(nominal_frame_rate(0.01234567, 5e-9).has_value());  // 81.0000 fps is not whole
    // Nothing for a frame time that is not one.
    for (double bad : {0.0, -0.1, std::numeric_limits<double>::infinity(), std::numeric_limits<double>::quiet_NaN()})
        EXPECT_FALSE(nominal_frame_rate(bad, 0).has_value()) << bad;
    EXPECT_FALSE(nominal_frame_rate(0.001, 0.002).has_value());
}
