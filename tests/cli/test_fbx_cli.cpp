// `orient fbx` as users run it on the Blender-made fixtures of data/fbx: the report (text and
// JSON) says the units, axes, joints and takes; to-bvh writes the frames the library reads;
// to-gltf writes a file the glTF reader reads back to the same poses; every bad input is a clear
// error naming the file (and assimp's reason), with a non-zero exit and nothing written.
#include "cli_support.hpp"

#include <orient/io/assimp.hpp>
#include <orient/io/bvh_animation.hpp>

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

using namespace orient;
using orient::test::run;
using orient::test::scratch;

namespace {

std::string fbx(const std::string& name) { return std::string(ORIENT_SOURCE_DIR) + "/data/fbx/" + name; }

std::string q(const std::string& s) { return "'" + s + "'"; }

}  // namespace

TEST(FbxCli, InfoReportsUnitsAxesJointsAndTakes) {
    const auto r = run("fbx info " + q(fbx("walk01.fbx")));
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("Blender (stable FBX IO) - 3.4.1"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("units: centimetres (FBX UnitScaleFactor 1, in centimetres)"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("axes: up +Y, front +Z"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("21 nodes, 20 joints"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("      Hips  [joint 1 bone]"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("0 'Scene': 4.16667 s from 0 s, 20 channels; keys: 2020 rotation"), std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find("evenly spaced at 24 fps"), std::string::npos) << r.out;

    const auto d = run("fbx info --json " + q(fbx("walk01.dae")));
    ASSERT_EQ(d.status, 0) << d.err;
    const auto doc = nlohmann::json::parse(d.out);
    EXPECT_EQ(doc["format"], "Collada Importer");
    EXPECT_EQ(doc["metres_per_unit"], 1.0);
    EXPECT_EQ(doc["up"], nlohmann::json::array({0.0, 0.0, 1.0}));  // Blender writes Z_UP
    EXPECT_EQ(doc["joints"], 20);
    ASSERT_EQ(doc["takes"].size(), 1u);
    EXPECT_NEAR(doc["takes"][0]["start"].get<double>(), 1.0 / 24, 1e-6);  // Blender's frame 1
    EXPECT_NEAR(doc["takes"][0]["key_rate"].get<double>(), 24, 1e-4);
    std::size_t joints = 0;
    for (const auto& n : doc["nodes"]) joints += n["joint"].is_null() ? 0u : 1u;
    EXPECT_EQ(joints, 20u);
}

TEST(FbxCli, ToBvhWritesTheLibrarysFramesInTheUnitsAsked) {
    for (const char* file : {"walk01.fbx", "walk01.dae", "cmu_walk.fbx"}) {
        SCOPED_TRACE(file);
        const auto out = scratch(std::string(file) + ".bvh");
        std::filesystem::remove(out);
        const auto r = run("fbx to-bvh " + q(fbx(file)) + " " + q(out.string()) + " --units m --order ZYX");
        ASSERT_EQ(r.status, 0) << r.err;
        EXPECT_NE(r.out.find("lengths in metres, Y up, rest rotations zeroed"), std::string::npos) << r.out;
        const auto written = io::read_bvh_file(out.string());
        ASSERT_TRUE(written) << written.error().message;
        const auto a = io::to_animation<double>(written->bvh);
        ASSERT_TRUE(a);
        io::SceneReadOptions o;
        o.metres_per_unit = 1;
        o.zero_rest = true;
        const auto lib = io::read_scene<double>(fbx(file), o);
        ASSERT_TRUE(lib);
        ASSERT_EQ(a->skeleton.size(), lib->skeleton.size());
        const std::size_t frames = written->bvh.frames;
        EXPECT_EQ(frames, std::size_t(std::lround(lib->clip.duration() * *lib->take_info.key_rate)) + 1);
        // Every joint's world position at every frame, the file's against the library's.
        anim::Pose<double> pa = anim::Pose<double>::rest(a->skeleton), pb = anim::Pose<double>::rest(lib->skeleton);
        anim::ClipSampler<double> sa(a->clip), sb(lib->clip);
        std::vector<anim::Transform<double>> ma(a->skeleton.size()), mb(lib->skeleton.size());
        double worst = 0;
        for (std::size_t k = 0; k < frames; ++k) {
            sa.sample(double(k) * written->bvh.frame_time, pa);
            sb.sample(std::min(double(k) / *lib->take_info.key_rate, lib->clip.duration()), pb);
            anim::local_to_model(a->skeleton, pa, ma);
            anim::local_to_model(lib->skeleton, pb, mb);
            for (std::size_t j = 0; j < ma.size(); ++j)
                worst = std::max(worst, norm(ma[j].translation - mb[j].translation));
        }
        EXPECT_LE(worst, 1e-9);
    }
}

TEST(FbxCli, ToGltfWritesMetresYUpThatReadBack) {
    const auto out = scratch("cmu_walk_from_fbx.glb");
    std::filesystem::remove(out);
    const auto r = run("fbx to-gltf " + q(fbx("cmu_walk.fbx")) + " " + q(out.string()));
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("32 joints, 344 frames at 120 fps (the keys' own rate)"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("lengths in metres, Y up"), std::string::npos) << r.out;
    const auto back = run("gltf info --json " + q(out.string()));
    ASSERT_EQ(back.status, 0) << back.err;
    const auto doc = nlohmann::json::parse(back.out);
    EXPECT_EQ(doc["nodes"].size(), 32u);
    ASSERT_EQ(doc["animations"].size(), 1u);
    EXPECT_NEAR(doc["animations"][0]["key_rate"].get<double>(), 120, 1e-3);
}

TEST(FbxCli, BadInputsAreClearErrorsAndWriteNothing) {
    const auto out = scratch("never.bvh");
    std::filesystem::remove(out);
    const std::string o = " " + q(out.string());
    struct Case {
        std::string args;
        int status;
        std::string message;
    };
    const auto garbage = scratch("garbage.fbx");
    { std::ofstream(garbage, std::ios::binary) << "Kaydara FBX Binary  \x00\x1a\x00 not really"; }
    const auto old = scratch("old_version.fbx");  // FBX 6.1, which assimp does not read
    {
        std::string text = orient::test::slurp(fbx("walk01_pivots_ascii.fbx"));
        text.replace(text.find("FBXVersion: 7400"), 16, "FBXVersion: 6100");
        std::ofstream(old, std::ios::binary) << text;
    }
    const auto obj = scratch("triangle.obj");  // a mesh, no skeleton, no unit
    { std::ofstream(obj) << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"; }
    const std::vector<Case> cases = {
        {"fbx to-bvh /nonexistent/x.fbx" + o, 1, "/nonexistent/x.fbx: error: cannot read the file"},
        {"fbx info " + q(garbage.string()), 1, garbage.string() + ": error: assimp cannot read it: "},
        {"fbx to-bvh " + q(fbx("mixamo_tpose_static.fbx")) + o, 1, "has no animation (no take)"},
        {"fbx to-bvh " + q(old.string()) + o, 1, "assimp cannot read it: FBX-DOM unsupported, old format version"},
        {"fbx to-bvh " + q(obj.string()) + o, 1, "the scene has no skeleton"},
        {"fbx to-bvh " + q(fbx("walk01.fbx")) + o + " --take 3", 2,
         "there is no take '3': the file has 1 take (0 'Scene')"},
        {"fbx to-bvh " + q(fbx("walk01.fbx")) + o + " --take Walk", 2, "there is no take 'Walk'"},
        {"fbx to-bvh " + q(fbx("walk01.fbx")) + o + " --units furlongs", 2, "--units: error: 'furlongs' is not a unit"},
        {"fbx to-bvh " + q(fbx("walk01.fbx")) + o + " --units -1", 2, "is not a unit"},
        {"fbx to-bvh " + q(fbx("walk01.fbx")) + o + " --up x", 2, "--up: error: 'x' is not an up axis"},
        {"fbx to-bvh " + q(fbx("walk01.fbx")) + o + " --rest bind", 2, "--rest: error: 'bind' is not a rest"},
        {"fbx to-bvh " + q(fbx("walk01.fbx")) + o + " --fps 0", 2, "--fps"},
        {"fbx to-bvh " + q(fbx("walk01.fbx")) + o + " --order XYX", 2, "XYX"},
        {"fbx to-gltf " + q(fbx("walk01.fbx")) + o, 2, "the output must end in .gltf"},
        {"fbx to-bvh " + q(fbx("walk01.fbx")) + " " + q(fbx("walk01.fbx")), 2, "refusing to write over it"},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.args);
        const auto r = run(c.args);
        EXPECT_EQ(r.status, c.status) << r.err;
        EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
        EXPECT_FALSE(std::filesystem::exists(out));
    }
    // A file that does not say its unit converts only to its own.
    const auto r = run("fbx to-bvh " + q(obj.string()) + o + " --units m");
    EXPECT_NE(r.status, 0);
    EXPECT_FALSE(std::filesystem::exists(out));
}
