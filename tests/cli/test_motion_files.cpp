// `orient gltf` (info, to-bvh, validate) and the frame rates of `orient bvh`: run as a user runs
// them, with the expected values computed here from the fixtures' construction
// (data/README.md), not by orient.
#include <orient/io/bvh.hpp>

#include "cli_support.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

namespace {

using orient::test::data;
using orient::test::Outcome;
using orient::test::run;
using orient::test::scratch;

const std::string fixture = std::string(ORIENT_SOURCE_DIR) + "/data/gltf/two_animations.gltf";

// The path in single quotes, for the shell (built by appending: GCC 12's -Wrestrict misfires on "'" + s).
std::string quoted(const std::filesystem::path& p) {
    std::string s(1, '\'');
    s += p.string();
    s += '\'';
    return s;
}

orient::io::Bvh read(const std::filesystem::path& p) {
    auto r = orient::io::read_bvh_file(p.string());
    EXPECT_TRUE(r.ok()) << p << ": " << (r.ok() ? "" : r.error().message);
    return r.ok() ? r->bvh : orient::io::Bvh{};
}

}  // namespace

TEST(CliGltf, InfoListsNodesAnimationsAndChannels) {
    const Outcome r = run("gltf info '" + fixture + "'");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("glTF 2.0 by orient data/gltf fixture, 1 scene, 3 nodes, 0 meshes, 0 skins, 2 animations"),
              std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find("\n  root  [node 0]\n    child  [node 1]\n  unused  [node 2] (not in the default scene)\n"),
              std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find("animation 0 'wave': 4 channels, 0.25 to 2 s (1.75 s), keys not evenly spaced at one rate"),
              std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find("  root   rotation     CUBICSPLINE         4  0.25       2\n"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("  child  rotation     STEP                4  0.25       2\n"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("animation 1 'idle': 1 channel, 0 to 0.5 s (0.5 s), keys evenly spaced at 24 fps"),
              std::string::npos)
        << r.out;

    const Outcome j = run("gltf info --json '" + fixture + "'");
    ASSERT_EQ(j.status, 0) << j.err;
    const auto doc = nlohmann::json::parse(j.out);
    ASSERT_EQ(doc["nodes"].size(), 3u);
    EXPECT_EQ(doc["nodes"][1]["parent"], 0);
    EXPECT_EQ(doc["nodes"][2]["in_scene"], false);
    ASSERT_EQ(doc["animations"].size(), 2u);
    EXPECT_TRUE(doc["animations"][0]["key_rate"].is_null());
    EXPECT_EQ(doc["animations"][1]["key_rate"], 24.0);  // float times k/24, snapped
    const auto& c = doc["animations"][0]["channels"];
    ASSERT_EQ(c.size(), 4u);
    EXPECT_EQ(c[1]["path"], "translation");
    EXPECT_EQ(c[1]["interpolation"], "LINEAR");
    EXPECT_EQ(c[3]["path"], "scale");
    EXPECT_EQ(c[3]["node_name"], "child");
    EXPECT_EQ(c[0]["keys"], 4);
    EXPECT_EQ(c[0]["start"], 0.25);
    EXPECT_EQ(doc["animations"][0]["duration"], 1.75);
}

TEST(CliGltf, ToBvhAtTheKeysOwnRateKeepsRestRotationsAndScales) {
    const auto out = scratch("idle.bvh");
    const Outcome r = run("gltf to-bvh '" + fixture + "' " + quoted(out) + " --animation idle --scale 100");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(
        r.out,
        "wrote " + out.string() + ": 2 joints, 13 frames at 24 fps (the keys' own rate), from animation 1 'idle'\n");
    const auto b = read(out);
    ASSERT_EQ(b.frames, 13u);
    EXPECT_EQ(b.frame_time, 1.0 / 24);
    ASSERT_EQ(b.joints.size(), 2u);
    EXPECT_EQ(b.joints[1].offset.y, 100.0);  // 1 m, scaled
    ASSERT_EQ(b.channel_count(), 9u);  // root: 3 positions, Z X Y; child: Z X Y
    for (std::size_t f = 0; f < b.frames; ++f) {
        // The root is not animated: its rest rotation, 90° about x, is in its channels.
        EXPECT_NEAR(b.value(f, 3), 0, 1e-12) << f;
        EXPECT_NEAR(b.value(f, 4), 90, 1e-12) << f;
        EXPECT_NEAR(b.value(f, 5), 0, 1e-12) << f;
        // The child turns 5° about y per key (float quaternions).
        EXPECT_NEAR(b.value(f, 8), 5.0 * double(f), 1e-5) << f;
        EXPECT_NEAR(b.value(f, 6), 0, 1e-5) << f;
    }
}

TEST(CliGltf, ToBvhSamplesStepLinearAndCubicSplineAsTheSpecificationDefinesThem) {
    const auto out = scratch("wave.bvh");
    const Outcome r = run("gltf to-bvh '" + fixture + "' " + quoted(out));
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("61 frames at 30 fps (the keys are not evenly spaced: sampled at 30 fps"), std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find("the animation's keys start at 0.25 s: the frames start at 0, holding its first keys"),
              std::string::npos)
        << r.out;
    EXPECT_NE(r.err.find("warning: joint 'child' has a scale channel, which BVH cannot hold: it is not written"),
              std::string::npos)
        << r.err;
    const auto b = read(out);
    ASSERT_EQ(b.frames, 61u);  // 0 to 2 s at 30 fps
    const double T[] = {0.25, 0.5, 1.25, 2.0};
    const double x_angle[] = {0, 30, 90, 45}, z_angle[] = {10, 20, 30, 40};
    const double P[4][3] = {{0, 0, 0}, {1, 0, 0}, {1, 2, 0}, {0, 2, 3}};
    for (std::size_t f = 0; f < b.frames; ++f) {
        const double t = std::clamp(double(f) / 30, T[0], T[3]);
        std::size_t k = 0;
        while (k < 2 && t >= T[k + 1]) ++k;
        const double s = (t - T[k]) / (T[k + 1] - T[k]);
        // LINEAR translation.
        for (int c = 0; c < 3; ++c)
            EXPECT_NEAR(b.value(f, std::size_t(c)), P[k][c] + s * (P[k + 1][c] - P[k][c]), 1e-6);
        // CUBICSPLINE with zero tangents between rotations about x: the Hermite blend of the two
        // quaternions (glTF 2.0, Appendix C), normalised, is a rotation about x.
        const double h0 = 2 * s * s * s - 3 * s * s + 1, h1 = -2 * s * s * s + 3 * s * s;
        const double a0 = x_angle[k] * std::numbers::pi / 360, a1 = x_angle[k + 1] * std::numbers::pi / 360;
        const double qx = h0 * std::sin(a0) + h1 * std::sin(a1), qw = h0 * std::cos(a0) + h1 * std::cos(a1);
        EXPECT_NEAR(b.value(f, 4), 2 * std::atan2(qx, qw) * 180 / std::numbers::pi, 1e-4) << f;
        EXPECT_NEAR(b.value(f, 3), 0, 1e-4) << f;
        // STEP holds each key until the next one's time.
        const std::size_t held = t >= T[3] ? 3 : k;
        EXPECT_NEAR(b.value(f, 6), z_angle[held], 1e-4) << f;
    }
}

TEST(CliGltf, ExportedClipComesBackThroughToBvh) {
    const auto glb = scratch("walk_back.glb"), back = scratch("walk_back.bvh");
    ASSERT_EQ(run("bvh to-gltf '" + data("cmu_walk.bvh") + "' " + quoted(glb)).status, 0);
    const Outcome r = run("gltf to-bvh " + quoted(glb) + " " + quoted(back) + " --order ZYX");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("344 frames at 120 fps (the keys' own rate)"), std::string::npos) << r.out;
    const auto a = run("bvh positions --all '" + data("cmu_walk.bvh") + "'");
    const auto c = run("bvh positions --all " + quoted(back));
    const auto la = orient::test::lines(a.out), lc = orient::test::lines(c.out);
    ASSERT_EQ(la.size(), lc.size());
    double worst = 0;
    for (std::size_t i = 1; i < la.size(); ++i) {
        const auto x = orient::test::numbers(la[i].substr(la[i].find(' ', la[i].find(' ') + 1)));
        const auto y = orient::test::numbers(lc[i].substr(lc[i].find(' ', lc[i].find(' ') + 1)));
        ASSERT_EQ(x.size(), 3u);
        ASSERT_EQ(y.size(), 3u);
        for (int k = 0; k < 3; ++k) worst = std::max(worst, std::abs(x[std::size_t(k)] - y[std::size_t(k)]));
    }
    EXPECT_LT(worst, 1e-4);  // float storage in glTF, positions of up to 30 units
    EXPECT_EQ(read(back).joints[1].channels.size(), 3u);
    EXPECT_EQ(orient::io::to_string(read(back).joints[1].channels[0]), "Zrotation");
}

TEST(CliGltf, BadInputIsNamed) {
    const auto out = scratch("bad.bvh");
    Outcome r = run("gltf to-bvh '" + fixture + "' " + quoted(out) + " --animation walk");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("error: has no animation 'walk': it has 0 'wave', 1 'idle'"), std::string::npos) << r.err;
    r = run("gltf to-bvh '" + fixture + "' " + quoted(out) + " --fps nominal");
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.err, "--fps: error: the frame rate must be a number: 'nominal' is not a number\n");
    r = run("gltf to-bvh '" + data("walk01.bvh") + "' " + quoted(out));
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("walk01.bvh: error: not a readable glTF file: "), std::string::npos) << r.err;
    r = run("gltf info '" + data("walk01.bvh") + "'");
    EXPECT_EQ(r.status, 1);
    r = run("gltf to-bvh '" + fixture + "' '" + fixture + "'");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("refusing to write over it"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(CliGltf, ValidateRunsTheKhronosValidator) {
    // scripts/setup.sh installs the validator beside the build's bin/, where the tool looks.
    const auto glb = scratch("valid.glb");
    ASSERT_EQ(run("bvh to-gltf '" + data("walk01.bvh") + "' " + quoted(glb)).status, 0);
    Outcome r = run("gltf validate " + quoted(glb) + " '" + fixture + "'");
    ASSERT_EQ(r.status, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("valid.glb: 0 errors, 0 warnings"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("two_animations.gltf: 0 errors, 0 warnings"), std::string::npos) << r.out;
    // A node whose child does not exist.
    const auto bad = scratch("broken.gltf");
    std::ofstream(bad) << R"({"asset": {"version": "2.0"}, "nodes": [{"children": [5]}]})";
    r = run("gltf validate " + quoted(bad));
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.out.find("broken.gltf: 1 errors"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("error UNRESOLVED_REFERENCE"), std::string::npos) << r.out;
    // Not installed where it was asked for, and no node at all: a message that says how.
    r = run("gltf validate " + quoted(glb) + " --validator /nonexistent");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("the glTF-Validator is not installed: no node_modules/gltf-validator in\n  /nonexistent "
                         "(--validator)"),
              std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find("npm install gltf-validator"), std::string::npos) << r.err;
    const std::string cmd = "PATH=/nonexistent '" + std::string(ORIENT_BIN) + "' gltf validate " + quoted(glb) +
        " > /dev/null 2> " + quoted(scratch("no_node.err"));
    const int rc = std::system(cmd.c_str());
    EXPECT_EQ(WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, 2);
    EXPECT_NE(orient::test::slurp(scratch("no_node.err")).find("the glTF-Validator cannot run: node is not on PATH"),
              std::string::npos);
}

TEST(CliBvh, FpsNominalSnapsTheRateTheFrameTimeStandsFor) {
    const auto out = scratch("nominal.bvh");
    Outcome r = run("bvh convert '" + data("mixed_orders.bvh") + "' " + quoted(out) + " --fps nominal");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out,
              "wrote " + out.string() +
                  ": 3 frames at 30 fps (the input's frames, one to one)\n--fps nominal: the input's Frame Time "
                  "0.0333333 s (± 5e-08 as written) is 30 fps; Frame Time written as 0.03333333333333333\n");
    EXPECT_EQ(read(out).frame_time, 1.0 / 30);
    EXPECT_EQ(read(out).frames, 3u);
    // 0.03 ± 0.005 s is 28.6 to 40 fps: no one rate, so it is kept, and said.
    const auto coarse = scratch("coarse.bvh");
    std::ofstream(coarse) << "HIERARCHY\nROOT a\n{\nOFFSET 0 0 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n}\n"
                             "MOTION\nFrames: 2\nFrame Time: 0.03\n0 0 0\n10 0 0\n";
    r = run("bvh convert " + quoted(coarse) + " " + quoted(out) + " --fps nominal");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("--fps nominal: the input's Frame Time 0.03 s (± 0.005 as written) stands for no single "
                         "whole or NTSC frame rate, so it is kept"),
              std::string::npos)
        << r.out;
    EXPECT_EQ(read(out).frame_time, 0.03);
    // bvh info says what the rounded frame time stands for.
    r = run("bvh info '" + data("cmu_walk.bvh") + "'");
    EXPECT_NE(r.out.find("at 120 fps (frame time 0.0083333 s, 120.00048 fps as written: --fps nominal makes it 120 "
                         "exactly)"),
              std::string::npos)
        << r.out;
    r = run("bvh info --json " + quoted(coarse));
    EXPECT_TRUE(nlohmann::json::parse(r.out)["nominal_fps"].is_null());
    r = run("bvh info --json '" + data("walk01.bvh") + "'");
    EXPECT_EQ(nlohmann::json::parse(r.out)["nominal_fps"], 24.0);
    r = run("bvh convert '" + data("mixed_orders.bvh") + "' " + quoted(out) + " --fps thirty");
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.err, "--fps: error: the frame rate must be a number or 'nominal': 'thirty' is not a number\n");
}
