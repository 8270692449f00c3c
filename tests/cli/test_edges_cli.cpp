// The edges users found in the command line (issue 27), each as the invariant it broke: a real
// 125 fps capture keeps its last frames and says so truthfully; a held B-spline does not turn;
// the Frame Time keeps its digits; jumps are events and the frames the filter changes are
// counted apart; a joint that is nearly named gets its closest names; every finite vector is a
// rotation.
#include "cli_support.hpp"

#include <orient/io/bvh.hpp>

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>

using namespace orient;
using namespace orient::test;

namespace {

std::string quoted(const std::filesystem::path& p) {
    std::string s(1, '\'');  // (built piece by piece: GCC 12 warns falsely of overlap on "'" + s + "'")
    s += p.string();
    s += '\'';
    return s;
}

// A two-joint BVH, 6 channels on every joint, `frames` frames of varied motion.
std::string capture(std::size_t frames, const std::string& frame_time, const std::string& root = "Hips") {
    std::string t = "HIERARCHY\nROOT " + root +
        "\n{\n\tOFFSET 0 0 0\n\tCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
        "\tJOINT mixamorig:Spine\n\t{\n\t\tOFFSET 0 10 0\n"
        "\t\tCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
        "\t\tEnd Site\n\t\t{\n\t\t\tOFFSET 0 10 0\n\t\t}\n\t}\n}\nMOTION\nFrames: " +
        std::to_string(frames) + "\nFrame Time: " + frame_time + "\n";
    for (std::size_t k = 0; k < frames; ++k) {
        for (std::size_t c = 0; c < 12; ++c) {
            const long v = long((k * 7 + c * 13) % 170) - 85;
            char buf[32];
            std::snprintf(buf, sizeof buf, "%s%ld.%zu", c ? " " : "", v, (k + c) % 10);
            t += buf;
        }
        t += '\n';
    }
    return t;
}

}  // namespace

TEST(CliEdges, A125FpsCaptureKeepsEveryFrameAndSaysOneToOneTruthfully) {
    // Frame Time 0.008 (half a unit in its last digit: 5e-4 s), 422 frames: 26 were lost.
    const auto in = scratch("capture125.bvh"), out = scratch("capture125.out.bvh"), glb = scratch("capture125.glb"),
               back = scratch("capture125.back.bvh");
    { std::ofstream(in, std::ios::binary) << capture(422, "0.008"); }
    Outcome r = run("bvh convert " + quoted(in) + " " + quoted(out));
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("422 frames at 125 fps (the input's frames, one to one)"), std::string::npos) << r.out;
    auto b = io::read_bvh_file(out.string());
    ASSERT_TRUE(b.ok());
    EXPECT_EQ(b->bvh.frames, 422u);
    EXPECT_EQ(slurp(out).find("Frame Time: 0.008\n") != std::string::npos, true);
    // The same frames through glTF, and `bvh positions --all` prints every one of them.
    ASSERT_EQ(run("bvh to-gltf " + quoted(in) + " " + quoted(glb)).status, 0);
    r = run("gltf to-bvh " + quoted(glb) + " " + quoted(back));
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(io::read_bvh_file(back.string())->bvh.frames, 422u) << r.out;
    r = run("bvh positions --all " + quoted(in));
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("\n421 "), std::string::npos);
}

TEST(CliEdges, TheFrameTimeIsWrittenWithTheDigitsItWasReadWith) {
    // "0.010000" written as "0.01" read back with a resolution of 0.005 s, and 3070 frames
    // came back as 1536. Written with its six decimals, every frame stays, however often.
    auto in = scratch("hundred.bvh");
    { std::ofstream(in, std::ios::binary) << capture(3070, "0.010000"); }
    for (int round = 0; round < 3; ++round) {
        const auto out = scratch("hundred." + std::to_string(round) + ".bvh");
        const Outcome r = run("bvh convert " + quoted(in) + " " + quoted(out));
        ASSERT_EQ(r.status, 0) << r.err;
        EXPECT_NE(slurp(out).find("Frame Time: 0.010000\n"), std::string::npos);
        EXPECT_EQ(io::read_bvh_file(out.string())->bvh.frames, 3070u);
        in = out;
    }
    // A frame time of no known precision (a resampled file's) is written exactly.
    const auto at30 = scratch("hundred.30.bvh");
    ASSERT_EQ(run("bvh convert " + quoted(in) + " " + quoted(at30) + " --fps 30").status, 0);
    EXPECT_NE(slurp(at30).find("Frame Time: 0.03333333333333333\n"), std::string::npos);
}

TEST(CliEdges, AHeldBSplineDoesNotTurn) {
    // Outside its domain (before key 1's time, after the last but one's) the B-spline holds its
    // end: the rotation there, with ω = 0 and α = 0, wherever the tool prints them.
    const std::string keys =
        "0 1 0 0 0\n0.5 0.866 0.5 0 0\n2 0.7071 0.5 0.5 0\n2.25 0.5 0 0.5 0.7071\n4 0.2588 0.9659 0 0\n";
    const Outcome r = run("interpolate --method bspline --keys - --at 0,0.25,0.5,1,2.25,3,4 --json", keys);
    ASSERT_EQ(r.status, 0) << r.err;
    const auto l = lines(r.out);
    ASSERT_EQ(l.size(), 7u);
    for (std::size_t i = 0; i < l.size(); ++i) {
        const auto j = nlohmann::json::parse(l[i]);
        const double t = j["t"];
        const bool outside = t < 0.5 || t > 2.25;
        const auto norm = [](const nlohmann::json& v) {
            return std::sqrt(double(v[0]) * double(v[0]) + double(v[1]) * double(v[1]) + double(v[2]) * double(v[2]));
        };
        if (outside) {
            EXPECT_EQ(norm(j["angular_velocity"]), 0) << "t " << t;
            EXPECT_EQ(norm(j["angular_acceleration"]), 0) << "t " << t;
            const auto end = nlohmann::json::parse(l[t < 0.5 ? 2 : 4]);
            EXPECT_EQ(j["wxyz"], end["wxyz"]) << "t " << t;
        } else if (t > 0.5 && t < 2.25) {
            EXPECT_GT(norm(j["angular_velocity"]), 0) << "t " << t;
        }
    }
    EXPECT_NE(r.err.find("outside it the end rotation is held"), std::string::npos) << r.err;
}

TEST(CliEdges, InfoCountsJumpsAsEventsAndTheFramesTheFilterChangesApart) {
    // ZXY frames 3–7 written in the alternate solution (z + 180, 180 − x, y + 180), the same
    // rotations: two jumps (into the stretch and out of it), five frames the filter changes.
    std::string t =
        "HIERARCHY\nROOT a\n{\n OFFSET 0 0 0\n CHANNELS 3 Zrotation Xrotation Yrotation\n End Site\n {\n  OFFSET 0 1 0\n"
        " }\n}\nMOTION\nFrames: 12\nFrame Time: 0.1\n";
    for (int f = 0; f < 12; ++f) {
        double z = 10 + 2 * f, x = 20 + 1.5 * f, y = -30 + f;
        if (f >= 3 && f <= 7) z += 180, x = 180 - x, y += 180;
        t += std::to_string(z) + " " + std::to_string(x) + " " + std::to_string(y) + "\n";
    }
    const auto in = scratch("flipped.bvh");
    { std::ofstream(in, std::ios::binary) << t; }
    Outcome r = run("bvh info " + quoted(in));
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("2 Euler discontinuities (5 joint-frames that orient bvh convert --filter-euler changes"),
              std::string::npos)
        << r.out;
    r = run("bvh info --json " + quoted(in));
    const auto j = nlohmann::json::parse(r.out)["hierarchy"][0];
    EXPECT_EQ(j["euler_discontinuities_at"], nlohmann::json::parse("[3, 8]"));
    EXPECT_EQ(j["euler_filter_changes_at"], nlohmann::json::parse("[3, 4, 5, 6, 7]"));
    // And the filter does change exactly those frames.
    const auto out = scratch("flipped.filtered.bvh");
    ASSERT_EQ(run("bvh convert --filter-euler " + quoted(in) + " " + quoted(out)).status, 0);
    const auto a = io::read_bvh_file(in.string())->bvh, b = io::read_bvh_file(out.string())->bvh;
    std::vector<std::size_t> changed;
    for (std::size_t f = 0; f < a.frames; ++f) {
        bool c = false;
        for (std::size_t k = 0; k < 3; ++k) c = c || std::fabs(a.value(f, k) - b.value(f, k)) > 1e-6;
        if (c) changed.push_back(f);
    }
    EXPECT_EQ(changed, (std::vector<std::size_t>{3, 4, 5, 6, 7}));
}

TEST(CliEdges, ANearlyNamedJointGetsItsClosestNames) {
    const auto in = scratch("mixamo.bvh");
    { std::ofstream(in, std::ios::binary) << capture(3, "0.033333", "mixamorig:Hips"); }
    Outcome r = run("bvh positions --joint Hips " + quoted(in));
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("no joint called 'Hips' in " + in.string() + "; the closest: 'mixamorig:Hips'"),
              std::string::npos)
        << r.err;
    r = run("bvh convert " + quoted(in) + " " + quoted(scratch("m.bvh")) + " --order spine=YZX");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("the closest: 'mixamorig:Spine'"), std::string::npos) << r.err;
    r = run("bvh positions --joint Nothing " + quoted(in));
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.err.find("closest"), std::string::npos) << r.err;  // nothing near: no list
}

TEST(CliEdges, JsonOutputCarriesTextThatIsNotUtf8) {
    // A Latin-1 joint name, and a row of bytes that are not UTF-8: the JSON written is valid
    // (the bytes as U+FFFD) instead of the tool stopping on an exception (the row fuzzer's find).
    const auto in = scratch("latin1.bvh");
    {
        std::string t = capture(2, "0.033333");
        t.replace(t.find("ROOT Hips"), 9, "ROOT H\xedps");
        std::ofstream(in, std::ios::binary) << t;
    }
    Outcome r = run("bvh info --json " + quoted(in));
    ASSERT_EQ(r.status, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["hierarchy"][0]["name"], "H\xef\xbf\xbdps");
    r = run("convert --from wxyz --to wxyz --json --on-error nan", "1 0 0 0\n1 \xf9 0 0\n");
    EXPECT_EQ(r.status, 2);  // a bad row was reported (<stdin>:2:3), and written as a row of nulls
    EXPECT_NE(r.err.find("<stdin>:2:3: error: '\\xf9' is not a number"), std::string::npos) << r.err;
    const auto l = lines(r.out);
    ASSERT_EQ(l.size(), 2u);
    for (const auto& line : l) EXPECT_TRUE(nlohmann::json::accept(line)) << line;
}

TEST(CliEdges, EveryFiniteVectorIsARotationNotNaN) {
    // Rotation vectors and MRPs of any finite size convert to rotations (the row fuzzer's find:
    // rotation vectors beyond 1e154 gave NaN matrices with status 0, MRPs of 1e308 NaN
    // quaternions; a rotation vector of 1e18 a quaternion of norm 25).
    const std::string rows = "1e301 1e301 1e301\n1e201 1e201 1e201\n1e10 1e18 0\n1e308 1e308 1e308\n-1e308 0 5e-324\n";
    for (const char* from : {"rotvec", "mrp", "euler:ZYX", "euler:xzx"}) {
        const Outcome r = run(std::string("convert --from ") + from + " --to wxyz,matrix,rotvec", rows);
        ASSERT_EQ(r.status, 0) << from << ": " << r.err;
        const auto l = lines(r.out);
        ASSERT_EQ(l.size(), 5u) << from;
        for (const auto& line : l) {
            std::istringstream s(line);
            double q[4], x = 0;
            int count = 0;
            for (; s >> x; ++count) {
                ASSERT_TRUE(std::isfinite(x)) << from << ": " << line;
                if (count < 4) q[count] = x;
            }
            EXPECT_EQ(count, 16) << from << ": " << line;
            EXPECT_NEAR(std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]), 1, 1e-15) << from << ": " << line;
        }
    }
}
