// `orient bvh retarget` and `orient bvh ik` as users run them: the written files agree with the
// library (retarget: the same frames; ik: the goal reached, read back from the file), the
// report names the map, the scale and the feet, and every bad input is a clear error with a
// non-zero exit and nothing written.
#include "cli_support.hpp"

#include <orient/anim/retarget.hpp>
#include <orient/anim/ik.hpp>
#include <orient/io/bvh_animation.hpp>

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

using namespace orient;
using orient::test::data;
using orient::test::run;
using orient::test::scratch;

namespace {

io::Animation<double> read(const std::string& path) {
    const auto r = io::read_bvh_file(path);
    EXPECT_TRUE(r) << path;
    return *io::to_animation<double>(r->bvh);
}

anim::BakedClip<double> frames(const io::Animation<double>& a) {
    return *anim::bake(a.clip, a.bake_options(a.frame_time));
}

std::vector<anim::Transform<double>> model(const io::Animation<double>& a, const anim::BakedClip<double>& b,
                                           std::size_t f) {
    anim::Pose<double> p = anim::Pose<double>::rest(a.skeleton);
    for (std::size_t j = 0; j < a.skeleton.size(); ++j) {
        p.rotations[j] = b.rotation(f, j);
        p.translations[j] = b.translation(f, j);
    }
    std::vector<anim::Transform<double>> m(a.skeleton.size());
    anim::local_to_model(a.skeleton, p, m);
    return m;
}

}  // namespace

TEST(RetargetCli, WritesTheLibrarysFramesAndReportsThem) {
    const auto out = scratch("cmu_on_walk01.bvh");
    std::filesystem::remove(out);
    const auto r =
        run("bvh retarget '" + data("cmu_walk.bvh") + "' --onto '" + data("walk01.bvh") + "' '" + out.string() + "'");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("map (19 pairs, by joint names):"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("  LowerBack -> Spine\n"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("unmapped in " + data("cmu_walk.bvh") + ": LHipJoint, LeftToeBase"), std::string::npos);
    EXPECT_NE(r.out.find("root path scaled by 5.848"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("LeftFoot -> LeftFoot: 3 contacts"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("wrote " + out.string() + ": 344 frames, 19 joints"), std::string::npos) << r.out;
    // The file holds the library's answer (Euler angles written exactly, read back within their
    // rounding to degrees and back).
    const auto src = read(data("cmu_walk.bvh")), dst = read(data("walk01.bvh")), got = read(out.string());
    const auto expected = anim::retarget(src.skeleton, frames(src), dst.skeleton);
    ASSERT_TRUE(expected);
    const auto written = frames(got);
    ASSERT_EQ(written.frames, expected->frames.frames);
    double worst = 0;
    for (std::size_t f = 0; f < written.frames; ++f)
        for (std::size_t j = 0; j < written.joints; ++j)
            worst = std::max(worst, angular_distance(written.rotation(f, j), expected->frames.rotation(f, j)));
    EXPECT_LE(worst, 1e-12);
    // And glTF.
    const auto glb = scratch("walk01_on_cmu.glb");
    std::filesystem::remove(glb);
    const auto g = run("bvh retarget '" + data("walk01.bvh") + "' --onto '" + data("cmu_walk.bvh") + "' '" +
                       glb.string() + "' --feet off");
    ASSERT_EQ(g.status, 0) << g.err;
    EXPECT_NE(g.out.find("feet: off"), std::string::npos);
    EXPECT_GT(std::filesystem::file_size(glb), 1000u);
}

TEST(RetargetCli, MapFilesAndRestPoses) {
    const auto map = scratch("map.txt");
    std::ofstream(map) << "# the legs only\nHips Hips\nLeftUpLeg LeftUpLeg\nLeftLeg LeftLeg\nLeftFoot LeftFoot\n";
    const auto out = scratch("mapped.bvh");
    std::filesystem::remove(out);
    const auto r = run("bvh retarget '" + data("walk01.bvh") + "' --onto '" + data("walk01.bvh") + "' '" +
                       out.string() + "' --map '" + map.string() + "' --rest frame:0 --feet off");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("map (4 pairs, from the file)"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("RightUpLeg"), std::string::npos);  // among the unmapped
    const auto bad = scratch("bad_map.txt");
    std::ofstream(bad) << "Hips Hips\nLeftUpLeg LeftUpLg\n";
    const auto e = run("bvh retarget '" + data("walk01.bvh") + "' --onto '" + data("walk01.bvh") + "' '" +
                       scratch("never.bvh").string() + "' --map '" + bad.string() + "'");
    EXPECT_EQ(e.status, 1);
    EXPECT_NE(e.err.find(bad.string() +
                         ":2:11: error: the target skeleton has no joint 'LeftUpLg' (did you mean "
                         "'LeftUpLeg'"),
              std::string::npos)
        << e.err;
    EXPECT_FALSE(std::filesystem::exists(scratch("never.bvh")));
}

TEST(RetargetCli, BadInputIsAClearError) {
    const std::string src = "'" + data("walk01.bvh") + "'", onto = " --onto '" + data("cmu_walk.bvh") + "' ";
    const auto never = "'" + scratch("never.bvh").string() + "'";
    struct Case {
        std::string args, message;
        int status;
    };
    const Case cases[] = {
        {"bvh retarget " + src + onto + never + " --feet sometimes", "--feet: error: 'sometimes': use auto or off", 2},
        {"bvh retarget " + src + onto + "'" + scratch("x.txt").string() + "'",
         "the output must end in .bvh, .glb or .gltf", 2},
        {"bvh retarget " + src + " --onto /nonexistent.bvh " + never, "/nonexistent.bvh", 1},
        {"bvh retarget " + src + onto + never + " --rest frame:500",
         "rest frame 500 is out of range (the clip has 101 frames)", 1},
        {"bvh retarget " + src + onto + never + " --rest frame:x", "expected frame:N", 2},
        {"bvh retarget " + src + onto + never + " --target-rest frame:0", "the target has no frames", 2},
        {"bvh retarget " + src + onto + never + " --rest '" + data("cmu_walk.bvh") + "'",
         "a rest pose is a BVH of the same skeleton", 2},
        {"bvh retarget " + src + onto + never + " --contact-speed -1", "the contact thresholds must be positive", 2},
        {"bvh retarget " + src + onto + "'" + data("walk01.bvh") + "'", "", 2},  // would overwrite an input
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.args);
        const auto r = run(c.args);
        EXPECT_EQ(r.status, c.status) << r.err;
        EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
        EXPECT_TRUE(r.out.empty()) << r.out;
        EXPECT_FALSE(std::filesystem::exists(scratch("never.bvh")));
    }
}

TEST(IkCli, TwoBoneReachesAPathAndTheOtherSolversRun) {
    const auto a = read(data("walk01.bvh"));
    const auto b = frames(a);
    const std::size_t shoulder = *a.skeleton.find("RightArm"), hand = *a.skeleton.find("RightHand");
    // A goal per frame that the arm can reach: the hand drawn a fifth of the way to the shoulder.
    const auto csv = scratch("path.csv");
    {
        std::ofstream f(csv);
        f << "frame,x,y,z\n";
        for (std::size_t k = 10; k < 60; ++k) {
            const auto m = model(a, b, k);
            const Vec3<double> g = m[hand].translation + 0.2 * (m[shoulder].translation - m[hand].translation);
            char line[200];
            std::snprintf(line, sizeof line, "%zu,%.17g,%.17g,%.17g\n", k, g.x, g.y, g.z);
            f << line;
        }
    }
    const auto out = scratch("ik.bvh");
    std::filesystem::remove(out);
    const auto r = run("bvh ik '" + data("walk01.bvh") + "' '" + out.string() + "' --end RightHand --path '" +
                       csv.string() + "' --frames 10:60");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("two-bone on RightArm > RightForeArm > RightHand, frames 10 to 59"), std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find("0 out of reach"), std::string::npos) << r.out;
    const auto got = read(out.string());
    const auto gb = frames(got);
    for (std::size_t k = 10; k < 60; ++k) {
        const auto m0 = model(a, b, k), m1 = model(got, gb, k);
        const Vec3<double> g = m0[hand].translation + 0.2 * (m0[shoulder].translation - m0[hand].translation);
        EXPECT_LE(norm(m1[hand].translation - g), 1e-8) << k;
    }
    // Outside the range the clip is untouched.
    EXPECT_LE(norm(model(got, gb, 70)[hand].translation - model(a, b, 70)[hand].translation), 1e-9);
    for (const std::string solver : {"ccd", "fabrik"}) {
        const auto c =
            run("bvh ik '" + data("walk01.bvh") + "' '" + scratch("ik_" + solver + ".bvh").string() + "' --solver " +
                solver + " --root RightShoulder --end RightHand --path '" + csv.string() + "' --frames 10:60");
        ASSERT_EQ(c.status, 0) << c.err;
        EXPECT_NE(c.out.find("0 not converged"), std::string::npos) << c.out;
    }
    const auto aim = run("bvh ik '" + data("walk01.bvh") + "' '" + scratch("aim.bvh").string() +
                         "' --solver aim --end Head --target 0,160,300");
    ASSERT_EQ(aim.status, 0) << aim.err;
    EXPECT_NE(aim.out.find("0 not reached"), std::string::npos) << aim.out;
}

TEST(IkCli, BadInputIsAClearError) {
    const std::string in = "'" + data("walk01.bvh") + "' '" + scratch("never.bvh").string() + "'";
    const auto csv = scratch("short.csv");
    std::ofstream(csv) << "1,2,3\n4,5\n";
    const std::pair<std::string, std::string> cases[] = {
        {" --end RightHand", "give one goal: --target X,Y,Z or --path FILE.csv"},
        {" --end RightHand --target 1,2", "expected three numbers X,Y,Z, found 2"},
        {" --end RightHand --target 1,2,x", "'x' is not a number"},
        {" --end RightHnd --target 1,2,3", "no joint called 'RightHnd'"},
        {" --end RightHand --target 1,2,3 --solver jacobian", "use two-bone, ccd, fabrik or aim"},
        {" --end RightHand --target 1,2,3 --solver ccd", "name the chain's first joint"},
        {" --end RightHand --target 1,2,3 --solver ccd --root LeftArm", "'LeftArm' is not above 'RightHand'"},
        {" --end Hips --target 1,2,3", "has no grandparent"},
        {" --end RightHand --target 1,2,3 --weight 2", "the weight must be between 0 and 1"},
        {" --end RightHand --path '" + csv.string() + "'", ":2: error: expected x,y,z or frame,x,y,z, found 2 numbers"},
        {" --end RightHand --target 1,2,3 --frames 50:10", "is not a range of the file's frames"},
    };
    for (const auto& [args, message] : cases) {
        SCOPED_TRACE(args);
        const auto r = run("bvh ik " + in + args);
        EXPECT_NE(r.status, 0);
        EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
        EXPECT_FALSE(std::filesystem::exists(scratch("never.bvh")));
    }
}

TEST(IkCli, OneProblemAsTextAndJson) {
    const auto r =
        run("ik two-bone --root 0,0,0 --mid 0,-1,0.1 --end 0,-2,0 --target 0.3,-1.2,0.5 --pole 0,0,5 --json");
    ASSERT_EQ(r.status, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    anim::TwoBoneGoal<double> g;
    g.target = {0.3, -1.2, 0.5};
    g.pole = Vec3<double>{0, 0, 5};
    const auto s = anim::solve_two_bone<double>({0, 0, 0}, {0, -1, 0.1}, {0, -2, 0}, g);
    for (int k = 0; k < 3; ++k) {
        EXPECT_EQ(j["mid"][std::size_t(k)].get<double>(), s.mid[k]);
        EXPECT_EQ(j["end"][std::size_t(k)].get<double>(), s.end[k]);
    }
    EXPECT_TRUE(j["reachable"].get<bool>());
    EXPECT_DOUBLE_EQ(j["reach"].get<double>(), std::sqrt(1.01) * 2);
    const auto far = run("ik two-bone --root 0,0,0 --mid 1,0,0 --end 2,0,0 --target 10,0,0");
    ASSERT_EQ(far.status, 0) << far.err;
    EXPECT_NE(far.out.find("out of reach"), std::string::npos) << far.out;
    const auto c =
        run("ik chain --offsets '0,0,0;1,0,0;1,0,0;0.5,0,0' --target 1,1.5,0 --limit 0:30,30,-10,10 "
            "--limit 1:60,20,-5,5 --degrees --json --cones 8 --solver ccd");
    ASSERT_EQ(c.status, 0) << c.err;
    const auto cj = nlohmann::json::parse(c.out);
    ASSERT_EQ(cj["cones"].size(), 2u);
    for (const auto& cone : cj["cones"]) {
        EXPECT_EQ(cone["rays"].size(), 8u);
        EXPECT_EQ(cone["violation"].get<double>(), 0.0);
    }
    EXPECT_EQ(cj["positions"].size(), 4u);
    const std::pair<std::string, std::string> bad[] = {
        {"ik two-bone --root 0,0,0 --mid 0,0,0 --end 1,0,0 --target 1,1,0", "the joints coincide"},
        {"ik two-bone --root 0,0 --mid 1,0,0 --end 2,0,0 --target 1,1,0", "expected three numbers"},
        {"ik two-bone --root 0,0,0 --mid 1,0,0 --end 2,0,0 --target 1,1,0 --soften 0", "soften ratio"},
        {"ik chain --offsets '0,0,0;1,0,0' --target 1,1,0 --limit 3:1,1,0,0", "joint 3 is out of range"},
        {"ik chain --offsets '0,0,0;1,0,0' --target 1,1,0 --limit x", "expected JOINT:SWING1"},
        {"ik chain --offsets '0,0,0;1,0,0' --target 1,1,0 --solver newton", "use ccd or fabrik"},
    };
    for (const auto& [args, message] : bad) {
        const auto e = run(args);
        EXPECT_EQ(e.status, 2) << args;
        EXPECT_NE(e.err.find(message), std::string::npos) << args << ": " << e.err;
    }
}

TEST(RetargetCli, JsonReport) {
    const auto out = scratch("json.bvh");
    std::filesystem::remove(out);
    const auto r = run("bvh retarget '" + data("cmu_walk.bvh") + "' --onto '" + data("mixamo_tpose.bvh") + "' '" +
                       out.string() + "' --json");
    ASSERT_EQ(r.status, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["map"].size(), 22u);
    EXPECT_EQ(j["unmapped_target"].size(), 0u);
    EXPECT_EQ(j["feet"].size(), 2u);
    for (const auto& f : j["feet"]) {
        EXPECT_GE(f["contacts"].size(), 2u);
        EXPECT_LE(f["skate_after_max"].get<double>(), 1e-9 * j["target_hip_height"].get<double>());
    }
    EXPECT_EQ(j["frames"].get<int>(), 344);
}
