// The orient command line, run as a user runs it: arguments, standard input, exit status,
// standard output and error. Outputs are checked against the library's own results.
#include <orient/anim/blend.hpp>
#include <orient/io/bvh.hpp>
#include <orient/io/bvh_animation.hpp>
#include <orient/io/bvh_report.hpp>
#include <orient/orient.hpp>

#include "cli_support.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

using orient::test::data;
using orient::test::lines;
using orient::test::numbers;
using orient::test::Outcome;
using orient::test::run;
using orient::test::scratch;
using orient::test::slurp;
using namespace orient;
constexpr double deg = std::numbers::pi / 180;

}  // namespace

TEST(Cli, ConvertsOneRotationToSeveralRepresentationsInOrder) {
    const Outcome r = run("convert --from euler:ZYX --to wxyz,matrix,euler:zyx --degrees 30 20 10");
    ASSERT_EQ(r.status, 0) << r.err;
    const auto v = numbers(r.out);
    ASSERT_EQ(v.size(), 4u + 9u + 3u);
    const auto q = to_quat(EulerAngles<double>{{30 * deg, 20 * deg, 10 * deg}, intrinsic::ZYX});
    // Shortest round-trip text: the numbers read back to exactly the library's values.
    EXPECT_EQ(v[0], q.w);
    EXPECT_EQ(v[1], q.x);
    EXPECT_EQ(v[3], q.z);
    const auto m = to_matrix(q);
    for (int i = 0; i < 9; ++i) EXPECT_EQ(v[4 + std::size_t(i)], m.data[std::size_t(i)]);
    // Intrinsic ZYX(30, 20, 10) is extrinsic zyx... in reverse order of angles: xyz(10, 20, 30);
    // zyx is another convention, so just check it denotes the same rotation.
    const EulerAngles<double> e{{v[13] * deg, v[14] * deg, v[15] * deg}, extrinsic::zyx};
    EXPECT_LT(angular_distance(to_quat(e), q), 1e-14);
}

TEST(Cli, EveryRepresentationRoundTrips) {
    const std::string reps[] = {"wxyz", "quat", "xyzw", "matrix", "axis-angle", "rotvec", "euler:XYZ", "euler:zxz"};
    const auto q = normalize(Quat<double>::from_wxyz(0.3, -0.5, 0.7, 0.2));
    std::ostringstream in;
    in.precision(17);
    in << q.w << ' ' << q.x << ' ' << q.y << ' ' << q.z;
    for (const auto& rep : reps) {
        for (const char* deg_flag : {"", " --degrees"}) {
            const Outcome a = run("convert --from wxyz --to " + rep + deg_flag + " " + in.str());
            ASSERT_EQ(a.status, 0) << rep << a.err;
            const std::string values = a.out.substr(0, a.out.find('\n'));
            const Outcome b = run("convert --from " + rep + " --to wxyz" + deg_flag + " " + values);
            ASSERT_EQ(b.status, 0) << rep << b.err;
            const auto v = numbers(b.out);
            ASSERT_EQ(v.size(), 4u);
            EXPECT_LT(angular_distance(Quat<double>::from_wxyz(v[0], v[1], v[2], v[3]), q), 1e-14) << rep;
        }
    }
}

TEST(Cli, DegreesApplyToAnglesAxisAngleAndRotationVectorLength) {
    const Outcome a = run("convert --from axis-angle --to rotvec,axis-angle --degrees 0 0 2 90");
    ASSERT_EQ(a.status, 0) << a.err;
    const auto v = numbers(a.out);
    ASSERT_EQ(v.size(), 7u);
    EXPECT_NEAR(v[2], 90, 1e-12);
    EXPECT_NEAR(v[6], 90, 1e-12);
    const Outcome b = run("convert --from axis-angle --to rotvec 0 0 2 1.5");
    EXPECT_NEAR(numbers(b.out)[2], 1.5, 1e-15);
}

TEST(Cli, PrecisionCanonicalAndNegativeZero) {
    const Outcome a = run("convert --from wxyz --to wxyz --precision 3 -0.123456 0.5 0.5 0.5");
    ASSERT_EQ(a.status, 0) << a.err;
    const auto v = numbers(a.out);
    EXPECT_EQ(a.out, "-0.141 0.572 0.572 0.572\n");  // normalised, then 3 significant digits
    EXPECT_EQ(v.size(), 4u);
    const Outcome c = run("convert --from wxyz --to wxyz --canonical -1 0 0 0");
    EXPECT_EQ(c.out, "1 0 0 0\n");
    const Outcome n = run("convert --from wxyz --to wxyz -1 0 0 0");
    EXPECT_EQ(n.out, "-1 0 0 0\n");  // without --canonical the sign is kept; 0 not -0
}

TEST(Cli, JsonWithGimbalLockFlag) {
    const Outcome a = run("convert --from euler:ZYX --to wxyz,euler:ZYX --degrees --json 40 90 10");
    ASSERT_EQ(a.status, 0) << a.err;
    const auto j = nlohmann::json::parse(a.out);
    ASSERT_TRUE(j.contains("wxyz"));
    ASSERT_TRUE(j.contains("euler:ZYX"));
    EXPECT_EQ(j["euler:ZYX"].size(), 3u);
    EXPECT_EQ(j["gimbal_lock"], true);
    EXPECT_NEAR(j["euler:ZYX"][0].get<double>(), 30, 1e-9);
    EXPECT_EQ(j["euler:ZYX"][2].get<double>(), 0);
    const Outcome b = run("convert --from euler:ZYX --to euler:ZYX --degrees --json 40 20 10");
    EXPECT_EQ(nlohmann::json::parse(b.out)["gimbal_lock"], false);
    const Outcome c = run("convert --from euler:ZYX --to wxyz --json 0.1 0.2 0.3");
    EXPECT_FALSE(nlohmann::json::parse(c.out).contains("gimbal_lock"));
}

TEST(Cli, StreamsStandardInputLineByLine) {
    std::string input = "# a comment line\n\n";
    const int n = 20000;
    for (int i = 0; i < n; ++i) input += std::to_string(i % 360 - 180) + ", 10, " + std::to_string(i % 7) + "\r\n";
    const Outcome r = run("convert --from euler:zyx --to euler:zyx --degrees --precision 12", input);
    ASSERT_EQ(r.status, 0) << r.err;
    const auto out = lines(r.out);
    ASSERT_EQ(out.size(), std::size_t(n));
    for (int i = 0; i < n; i += 997) {
        const auto v = numbers(out[std::size_t(i)]);
        ASSERT_EQ(v.size(), 3u);
        const double yaw = i % 360 - 180;
        EXPECT_NEAR(v[0], yaw == -180 ? 180 : yaw, 1e-9) << i;
        EXPECT_NEAR(v[2], i % 7, 1e-9);
    }
}

TEST(Cli, BadLinesAreReportedWithLineAndColumnAndSkipped) {
    const std::string input =
        "1 0 0 0\n"
        "0 0 0 0\n"
        "1 2 x 3\n"
        "1 0 0\n"
        "nan 0 0 1\n"
        "0 1 0 0\n";
    const Outcome r = run("convert --from wxyz --to wxyz", input);
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.out, "1 0 0 0\n0 1 0 0\n");  // no output line for the bad ones, order kept
    EXPECT_NE(r.err.find("<stdin>:2:1: error: quaternion (0 0 0 0) has zero norm"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("<stdin>:3:5: error: 'x' is not a number"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("<stdin>:4:1: error: wxyz takes 4 numbers, got 3"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("<stdin>:5:1: error: value nan is not finite"), std::string::npos) << r.err;
}

TEST(Cli, ConvertKeepsRowsAlignedForPipelines) {
    const std::string input = "1 0 0 0\n0 0 0 0\n# a comment line\n0 1 0 0 # a trailing comment\n1 2 x 3\n";
    // skip (the default): bad rows reported and left out, exit 2 at the end.
    Outcome r = run("convert --from wxyz --to wxyz", input);
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.out, "1 0 0 0\n0 1 0 0\n");
    // nan: a row of nan in place of each bad one, so `paste input output` lines up.
    r = run("convert --from wxyz --to wxyz,rotvec --on-error nan --line-numbers", input);
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.out,
              "1 1 0 0 0 0 0 0\n2 nan nan nan nan nan nan nan\n4 0 1 0 0 3.141592653589793 0 0\n"
              "5 nan nan nan nan nan nan nan\n");
    EXPECT_NE(r.err.find("<stdin>:2:1: error: quaternion (0 0 0 0) has zero norm"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("<stdin>:5:5: error: 'x' is not a number"), std::string::npos) << r.err;
    r = run("convert --from wxyz --to wxyz --on-error nan --json --line-numbers", "0 0 0 0\n");
    const auto j = nlohmann::json::parse(lines(r.out).at(0));
    EXPECT_EQ(j.at("line"), 1);
    EXPECT_EQ(j.at("wxyz"), nlohmann::json::array({nullptr, nullptr, nullptr, nullptr}));
    EXPECT_EQ(j.at("error"), "quaternion (0 0 0 0) has zero norm");
    // fail: nothing read after the first bad row.
    r = run("convert --from wxyz --to wxyz --on-error fail", input);
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.out, "1 0 0 0\n");
    EXPECT_EQ(lines(r.err).size(), 1u);
    r = run("convert --from wxyz --to wxyz --on-error maybe 1 0 0 0");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("--on-error"), std::string::npos) << r.err;
}

TEST(Cli, ConvertPassesColumnsThroughAndNamesTheOutput) {
    // A log with a timestamp and an id: kept as text, the quaternion converted to ROS-style
    // roll, pitch, yaw (extrinsic xyz), with a header naming every column.
    const std::string log = "t w x y z\n0.000 1 0 0 0\n0.010 0.7071067811865476 0 0 0.7071067811865476\n";
    Outcome r = run("convert --from wxyz --to euler:xyz --degrees --keep 1 --header", log);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out, "t x y z\n0.000 0 0 0\n0.010 0 0 90\n");
    // The rotation picked out of a wider row; the fields after it are not part of it.
    r = run("convert --from wxyz --to wxyz --keep 2 --columns 4-7 --header",
            "t id flag w x y z extra\n1.5 a7 ok 0 0 1 0 junk\n");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out, "t id w x y z\n1.5 a7 0 0 1 0\n");
    // Each mistake named, with where it is.
    const struct {
        const char *args, *input, *error;
    } bad[] = {
        {"--columns 2,3,4,9", "1 0 0 0 1\n", "<stdin>:1:1: error: no field 9 (--columns): the row has 5\n"},
        {"--columns 3-1", "1 0 0 0\n", "--columns: error: '3-1' is not a field number or range (such as 5 or 5-8)\n"},
        {"--keep 1 1 0 0 0", "", "are for rows read from standard input, not for VALUES"},
        {"--keep 3", "1 2\n", "<stdin>:1:1: error: expected at least 3 fields to keep (--keep), got 2\n"},
        {"--csv", "\"1,0,0,0\n", "<stdin>:1:1: error: the quoted field is not closed\n"},
        {"--csv", "\"1\" 2,0,0,0\n", "<stdin>:1:5: error: text after a quoted field\n"},
    };
    for (const auto& b : bad) {
        r = run(std::string("convert --from wxyz --to wxyz ") + b.args, b.input);
        EXPECT_EQ(r.status, 2) << b.args;
        EXPECT_NE(r.err.find(b.error), std::string::npos) << b.args << ": " << r.err;
    }
    // Shared names are qualified by their representation.
    r = run("convert --from wxyz --to wxyz,xyzw --header", "w x y z\n1 0 0 0\n");
    EXPECT_EQ(lines(r.out).at(0), "wxyz.w wxyz.x wxyz.y wxyz.z xyzw.x xyzw.y xyzw.z xyzw.w");
    r = run("convert --from wxyz --to matrix,axis-angle,euler:ZXZ --header", "h\n");
    EXPECT_EQ(r.out, "r11 r12 r13 r21 r22 r23 r31 r32 r33 axis_x axis_y axis_z angle Z1 X Z3\n");
    // CSV in and out, with a byte order mark, quoted fields (a comma inside one), a comment.
    r = run("convert --csv --from wxyz --to wxyz --keep 2 --header",
            "\xEF\xBB\xBFtime,\"label\",w,x,y,z\n0.5,\"left, arm\",0,1,0,0 # ok\n0.6,\"say \"\"hi\"\"\",1,0,0,0\n");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out, "time,label,w,x,y,z\n0.5,\"left, arm\",0,1,0,0\n0.6,\"say \"\"hi\"\"\",1,0,0,0\n");
    // JSON carries the kept fields.
    r = run("convert --from wxyz --to wxyz --json --keep 1", "stamp 1 0 0 0\n");
    EXPECT_EQ(nlohmann::json::parse(r.out).at("keep"), nlohmann::json::array({"stamp"}));
}

TEST(Cli, MalformedTextIsReportedPrecisely) {
    std::string garbage = "1 0 \x01\xff";
    garbage += std::string(500, 'A');
    garbage += "\n";
    const std::string input = "1,,0,0,0\n,1,0,0,0\n1,0,0,0,\n1e400 0 0 1\n1e-400 0 0 1\n" + garbage + "0 , 1 , 0 , 0\n";
    const Outcome r = run("convert --from wxyz --to wxyz", input);
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.out, "0 0 0 1\n0 1 0 0\n");  // underflow to 0 is fine; spaces around commas too
    EXPECT_NE(r.err.find("<stdin>:1:3: error: empty value before ','"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("<stdin>:2:1: error: empty value before ','"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("<stdin>:3:8: error: empty value after the last ','"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("<stdin>:4:1: error: '1e400' is out of range for a double"), std::string::npos) << r.err;
    // Non-printable bytes are escaped and long pieces cut short.
    EXPECT_NE(r.err.find("<stdin>:6:5: error: '\\x01\\xffAAAA"), std::string::npos) << r.err;
    EXPECT_LT(r.err.size(), 1000u);
    const std::string many(2000, '1');
    std::string ones;
    for (int i = 0; i < 1000; ++i) ones += "1 ";
    const Outcome m = run("convert --from wxyz --to wxyz", ones + "\n");
    EXPECT_NE(m.err.find("wxyz takes 4 numbers, got 1000 (1 1 1 1 1 1 1 1 1 1 1 1 …)"), std::string::npos) << m.err;
}

TEST(Cli, BadMatricesSequencesAndRepresentations) {
    const Outcome refl = run("convert --from matrix --to wxyz -1 0 0 0 1 0 0 0 1");
    EXPECT_EQ(refl.status, 2);
    EXPECT_TRUE(refl.out.empty());
    EXPECT_NE(refl.err.find("is a reflection (det = -1)"), std::string::npos) << refl.err;
    const Outcome refl2 = run("convert --from matrix --to wxyz --orthonormalize -1 0 0 0 1 0 0 0 1");
    EXPECT_EQ(refl2.status, 2);
    EXPECT_NE(refl2.err.find("reflection"), std::string::npos) << refl2.err;
    const Outcome noisy = run("convert --from matrix --to wxyz 1 0 0 0 1 0 0 0 1.01");
    EXPECT_EQ(noisy.status, 2);
    EXPECT_NE(noisy.err.find("--orthonormalize"), std::string::npos) << noisy.err;
    EXPECT_NE(noisy.err.find("0.0201"), std::string::npos) << noisy.err;
    const Outcome fixed = run("convert --from matrix --to wxyz --orthonormalize 1 0 0 0 1 0 0 0 1.01");
    EXPECT_EQ(fixed.status, 0);
    EXPECT_EQ(fixed.out, "1 0 0 0\n");
    const Outcome tol = run("convert --from matrix --to wxyz --tolerance 0.1 1 0 0 0 1 0 0 0 1.01");
    EXPECT_EQ(tol.status, 0) << tol.err;
    const Outcome sing = run("convert --from matrix --to wxyz --orthonormalize 1 0 0 0 1 0 0 0 0");
    EXPECT_EQ(sing.status, 2);
    EXPECT_NE(sing.err.find("singular"), std::string::npos);
    const Outcome seq = run("convert --from euler:XXY --to wxyz 1 2 3");
    EXPECT_EQ(seq.status, 2);
    EXPECT_NE(seq.err.find("unknown Euler sequence 'XXY': consecutive axes must differ"), std::string::npos);
    const Outcome rep = run("convert --from wxyz --to quaternion 1 0 0 0");
    EXPECT_EQ(rep.status, 2);
    EXPECT_NE(rep.err.find("unknown representation 'quaternion'"), std::string::npos);
    const Outcome axis = run("convert --from axis-angle --to wxyz 0 0 0 1");
    EXPECT_EQ(axis.status, 2);
    EXPECT_NE(axis.err.find("axis (0 0 0) has zero length"), std::string::npos);
    const Outcome word = run("convert --from wxyz --to wxyz 1 0 zero 0");
    EXPECT_EQ(word.status, 2);
    EXPECT_NE(word.err.find("'zero' is not a number"), std::string::npos);
    const Outcome usage = run("convert --to wxyz 1 0 0 0");
    EXPECT_EQ(usage.status, 2);
    EXPECT_NE(usage.err.find("--from"), std::string::npos);
}

TEST(Cli, DemoShowsEveryConventionAndGimbalLock) {
    const auto dir = std::filesystem::temp_directory_path() / ("orient_demo_" + std::to_string(::getpid()));
    const Outcome r = run("demo --out '" + dir.string() + "'");
    ASSERT_EQ(r.status, 0) << r.err;
    // The motion-capture tour: the skeleton with its orders, lock and jumps, resampling, glTF.
    EXPECT_NE(r.out.find("31 joints, 96 channels, 344 frames at 120 fps"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("      LeftUpLeg ZYX\n"), std::string::npos);
    EXPECT_NE(r.out.find("YZX with the Euler filter: 7 joint-frames near lock, 0 jumps"), std::string::npos);
    EXPECT_NE(r.out.find("C² spline: max"), std::string::npos);
    EXPECT_NE(r.out.find("Wrote to " + dir.string()), std::string::npos);
    for (const char* f : {"yzx.bvh", "yzx_filtered.bvh", "30fps.bvh", "clip.gltf", "clip.bin", "clip.glb"})
        EXPECT_GT(std::filesystem::file_size(dir / f), 1000u) << f;
    // What it wrote reads back, and the filtered rewrite has no jumps.
    const auto filtered = orient::io::read_bvh_file((dir / "yzx_filtered.bvh").string());
    ASSERT_TRUE(filtered.ok());
    for (const auto& j : orient::io::analyze(filtered->bvh)) EXPECT_TRUE(j.discontinuities.empty());
    std::filesystem::remove_all(dir);
    EXPECT_EQ(run("demo --clip /no/such.bvh --out '" + dir.string() + "'").status, 1);
    EXPECT_EQ(run("demo --clip '" + std::string(ORIENT_SOURCE_DIR) + "/data/bvh/zero_frames.bvh' --out '" +
                  dir.string() + "'")
                  .status,
              1);
    for (const auto& o : euler_order::all)
        EXPECT_NE(r.out.find("  " + to_string(o) + "  "), std::string::npos) << to_string(o);
    EXPECT_NE(r.out.find("gimbal_lock = true"), std::string::npos);
    EXPECT_NE(r.out.find("rotation matrix"), std::string::npos);
    EXPECT_NE(r.out.find("Interpolating through keys"), std::string::npos);
    EXPECT_NE(r.out.find("spline  "), std::string::npos);
}

TEST(Cli, VersionAndHelp) {
    const Outcome v = run("--version");
    EXPECT_EQ(v.status, 0);
    // The version is CHANGELOG.md's newest released entry ("## 0.1.0 — date", after any
    // "## Unreleased").
    const std::string changelog = slurp(std::string(ORIENT_SOURCE_DIR) + "/CHANGELOG.md");
    std::size_t at = changelog.find("\n## ");
    while (at != std::string::npos &&
           !(at + 4 < changelog.size() && std::isdigit(static_cast<unsigned char>(changelog[at + 4]))))
        at = changelog.find("\n## ", at + 1);
    ASSERT_NE(at, std::string::npos);
    const std::string top = changelog.substr(at + 4, changelog.find(' ', at + 4) - (at + 4));
    EXPECT_EQ(v.out, "orient " + top + "\n");
    const Outcome h = run("convert --help");
    EXPECT_EQ(h.status, 0);
    EXPECT_NE(h.out.find("--orthonormalize"), std::string::npos);
    const Outcome none = run("");
    EXPECT_EQ(none.status, 2);
}

// The examples in README.md and docs/*.md are true: every `$ orient convert …` line in a code
// block is run (with `< FILE`, FILE from the source tree is its standard input), and its output
// must be the lines that follow it in the document.
TEST(Cli, DocumentedExamplesAreTrue) {
    int checked = 0;
    for (const char* doc : {"README.md", "docs/conventions.md"}) {
        const auto text = lines(slurp(std::filesystem::path(ORIENT_SOURCE_DIR) / doc));
        ASSERT_FALSE(text.empty()) << doc;
        for (std::size_t i = 0; i < text.size(); ++i) {
            std::string cmd = text[i];
            const auto start = cmd.find_first_not_of(' ');
            if (start == std::string::npos) continue;
            cmd = cmd.substr(start);
            std::string args;
            for (const char* prefix : {"$ orient ", "$ build/release/bin/orient "})
                if (cmd.rfind(prefix, 0) == 0) args = cmd.substr(std::string(prefix).size());
            if (args.empty() || args.find('|') != std::string::npos) continue;
            std::string expected;
            for (std::size_t k = i + 1; k < text.size(); ++k) {
                std::string l = text[k];
                const auto s = l.find_first_not_of(' ');
                l = s == std::string::npos ? "" : l.substr(s);
                if (l.rfind("```", 0) == 0 || l.rfind("$ ", 0) == 0 || l.empty()) break;
                expected += l + "\n";
            }
            std::string input;
            if (const auto lt = args.find(" < "); lt != std::string::npos) {
                input = slurp(std::filesystem::path(ORIENT_SOURCE_DIR) / args.substr(lt + 3));
                ASSERT_FALSE(input.empty()) << doc << ": " << args;
                args.resize(lt);
            }
            const Outcome r = run(args, input, ORIENT_SOURCE_DIR);  // paths in the examples are the tree's
            EXPECT_EQ(r.status, 0) << doc << ": " << args << "\n" << r.err;
            EXPECT_EQ(r.out, expected) << doc << ": " << args;
            ++checked;
        }
    }
    EXPECT_GE(checked, 8);
}

TEST(Cli, InterpolateSamplesEveryMethodAndDrawsThePicture) {
    const std::string keys = "# time w x y z\n0 1 0 0 0\n1 0.7071 0 0.7071 0\n2 0.5 0.5 0.5 0.5\n3 0 0 0.7071 0.7071\n";
    for (const char* m : {"slerp", "nlerp", "squad", "bezier", "spline"}) {
        const Outcome r = run(std::string("interpolate --method ") + m + " --keys - --at 0,1,1.5,3", keys);
        ASSERT_EQ(r.status, 0) << m << r.err;
        const auto out = lines(r.out);
        ASSERT_EQ(out.size(), 4u) << m;
        const auto v0 = numbers(out[0]), v1 = numbers(out[1]);
        ASSERT_EQ(v0.size(), 11u);  // t, wxyz, angular velocity, angular acceleration
        EXPECT_EQ(v0[0], 0);
        EXPECT_NEAR(v0[1], 1, 1e-12) << m;  // passes through the first key
        EXPECT_NEAR(std::fabs(v1[1]), 0.7071 / std::hypot(0.7071, 0.7071), 1e-9) << m;
    }
    // bspline (evenly spaced controls), hermite (velocities per key), --times, --json.
    const Outcome b = run("interpolate --method bspline --keys - --samples 5", keys);
    ASSERT_EQ(b.status, 0) << b.err;
    EXPECT_EQ(lines(b.out).size(), 5u);
    const Outcome h = run("interpolate --method hermite --keys - --times 0,2 --at 0,1,2 --json",
                          "1 0 0 0 0 0 1\n0.7071 0 0.7071 0 0 1 0\n");
    ASSERT_EQ(h.status, 0) << h.err;
    const auto first = nlohmann::json::parse(lines(h.out)[0]);
    EXPECT_NEAR(first["angular_velocity"][2].get<double>(), 1, 1e-12);  // the given velocity at key 0
    // The picture: written whole, replacing an old file only when complete.
    const auto svg = std::filesystem::temp_directory_path() / ("orient_test_" + std::to_string(::getpid()) + ".svg");
    const Outcome s = run("interpolate --method squad --keys - --svg '" + svg.string() + "'", keys);
    ASSERT_EQ(s.status, 0) << s.err;
    const std::string doc = slurp(svg);
    EXPECT_EQ(doc.rfind("<svg", 0), 0u);
    EXPECT_NE(doc.find("</svg>"), std::string::npos);
    EXPECT_NE(doc.find("angular speed"), std::string::npos);
    const Outcome bad =
        run("interpolate --method squad --keys - --svg '" + svg.string() + "'", "0 1 0 0 0\n0 0 1 0 0\n");
    EXPECT_EQ(bad.status, 2);
    EXPECT_NE(bad.err.find("key 1: time 0 is not after key 0's 0"), std::string::npos) << bad.err;
    EXPECT_EQ(slurp(svg), doc);  // untouched on failure
    std::filesystem::remove(svg);
}

TEST(Cli, InterpolateSplineTakesEndVelocities) {
    const std::string keys = "0 1 0 0 0\n1 0.7071 0 0.7071 0\n2 0.5 0.5 0.5 0.5\n3 0 0 0.7071 0.7071\n";
    // The given angular velocity at each end (rad/s; deg/s with --degrees), natural otherwise.
    const Outcome r = run(
        "interpolate --method spline --keys - --at 0,3 --json --start-velocity 0.5,-1,2 --end-velocity 0,0,1", keys);
    ASSERT_EQ(r.status, 0) << r.err;
    const auto start = nlohmann::json::parse(lines(r.out)[0]), end = nlohmann::json::parse(lines(r.out)[1]);
    const double want_start[] = {0.5, -1, 2}, want_end[] = {0, 0, 1};
    for (std::size_t i = 0; i < 3; ++i) {
        EXPECT_NEAR(start["angular_velocity"][i].get<double>(), want_start[i], 1e-9);
        EXPECT_NEAR(end["angular_velocity"][i].get<double>(), want_end[i], 1e-9);
    }
    const Outcome d = run("interpolate --method spline --keys - --at 0 --json --degrees --start-velocity 90,0,0",
                          "0 1 0 0 0\n1 0.7071 0 0.7071 0\n2 0.5 0.5 0.5 0.5\n");
    ASSERT_EQ(d.status, 0) << d.err;
    EXPECT_NEAR(nlohmann::json::parse(lines(d.out)[0])["angular_velocity"][0].get<double>(), 90, 1e-9);
    // natural (the default): zero angular acceleration at the ends; an end velocity changes it.
    const Outcome n = run("interpolate --method spline --keys - --at 0 --json --end-velocity natural", keys);
    ASSERT_EQ(n.status, 0) << n.err;
    const auto nat = nlohmann::json::parse(lines(n.out)[0]);
    for (std::size_t i = 0; i < 3; ++i) EXPECT_NEAR(nat["angular_acceleration"][i].get<double>(), 0, 1e-9);
    EXPECT_EQ(n.out, run("interpolate --method spline --keys - --at 0 --json", keys).out);
    EXPECT_NE(n.out, run("interpolate --method spline --keys - --at 0 --json --end-velocity 0,0,3", keys).out);
    // Errors: the option on another method, a bad vector.
    const Outcome m = run("interpolate --method squad --keys - --start-velocity 1,0,0", keys);
    EXPECT_EQ(m.status, 2);
    EXPECT_NE(m.err.find("--start-velocity: error: applies to --method spline"), std::string::npos) << m.err;
    const Outcome v = run("interpolate --method spline --keys - --end-velocity 1,0", keys);
    EXPECT_EQ(v.status, 2);
    EXPECT_NE(v.err.find("--end-velocity: error: expected WX,WY,WZ (3 numbers) or natural, got '1,0'"),
              std::string::npos)
        << v.err;
}

TEST(Cli, InterpolateShowsTheDeCasteljauConstruction) {
    const std::string keys = "0 1 0 0 0\n1 0.7071 0 0.7071 0\n3 0.5 0.5 0.5 0.5\n4 0 0 0.7071 0.7071\n";
    const Outcome r = run("interpolate --method bezier --keys - --at 2 --json --show-construction 2", keys);
    ASSERT_EQ(r.status, 0) << r.err;
    const auto out = lines(r.out);
    ASSERT_EQ(out.size(), 2u);
    const auto sample = nlohmann::json::parse(out[0]), c = nlohmann::json::parse(out[1])["construction"];
    EXPECT_EQ(c["t"], 2);
    EXPECT_EQ(c["segment"], 1);  // t = 2 lies between the keys at 1 and 3
    EXPECT_NEAR(c["u"].get<double>(), 0.5, 1e-15);
    ASSERT_EQ(c["levels"].size(), 4u);
    for (std::size_t l = 0; l < 4; ++l) EXPECT_EQ(c["levels"][l].size(), 4 - l);
    // The segment runs from key 1 to key 2, and the construction ends at the curve's point.
    const auto& first = c["levels"][0][0];
    const double norm1 = std::hypot(0.7071, 0.7071);
    EXPECT_NEAR(first[0].get<double>(), 0.7071 / norm1, 1e-12);
    EXPECT_NEAR(c["levels"][0][3][0].get<double>(), 0.5, 1e-12);
    for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(c["levels"][3][0][i], sample["wxyz"][i]);
    // Arcs: one per neighbouring pair of the first three levels (3 + 2 + 1), from point to point.
    ASSERT_EQ(c["arcs"].size(), 6u);
    EXPECT_EQ(c["arcs"][0].front(), c["levels"][0][0]);
    for (std::size_t i = 0; i < 4; ++i)
        EXPECT_NEAR(c["arcs"][5].back()[i].get<double>(), c["levels"][2][1][i].get<double>(), 1e-15);
    // Text: comment lines after the samples; the SVG draws it.
    const auto svg =
        std::filesystem::temp_directory_path() / ("orient_casteljau_" + std::to_string(::getpid()) + ".svg");
    const Outcome t =
        run("interpolate --method bezier --keys - --at 2 --show-construction 2 --svg '" + svg.string() + "'", keys);
    ASSERT_EQ(t.status, 0) << t.err;
    EXPECT_NE(t.out.find("\n# de Casteljau at t = 2: segment 1, u = 0.5;"), std::string::npos) << t.out;
    EXPECT_NE(t.out.find("\n# level 3: "), std::string::npos);
    const std::string doc = slurp(svg);
    std::size_t arcs = 0;
    for (std::size_t p = doc.find("<polyline class=\"construction\""); p != std::string::npos;
         p = doc.find("<polyline class=\"construction\"", p + 1))
        ++arcs;
    EXPECT_EQ(arcs, 6u);
    EXPECT_NE(doc.find("de Casteljau at t = 2 (segment 1, u = 0.5)"), std::string::npos);
    std::filesystem::remove(svg);
    const Outcome m = run("interpolate --method slerp --keys - --show-construction 1", keys);
    EXPECT_EQ(m.status, 2);
    EXPECT_NE(m.err.find("--show-construction: error: applies to --method bezier or bezier-curve"), std::string::npos)
        << m.err;
}

TEST(Cli, InterpolateBezierCurveTakesTheKeysAsControls) {
    // Three keys: a quadratic Bézier curve from the first (at t = 1) to the last (at t = 5);
    // the middle key is a control the curve does not pass through.
    const std::string keys = "1 1 0 0 0\n2 0 0 0 1\n5 0 1 0 0\n";
    const Outcome r =
        run("interpolate --method bezier-curve --keys - --at 0,1,3,5,6 --json --show-construction 3", keys);
    ASSERT_EQ(r.status, 0) << r.err;
    const auto out = lines(r.out);
    ASSERT_EQ(out.size(), 6u);
    const auto q = [&](std::size_t i) { return nlohmann::json::parse(out[i])["wxyz"]; };
    EXPECT_EQ(q(0), q(1));  // clamped before the first key's time
    EXPECT_NEAR(q(1)[0].get<double>(), 1, 1e-15);
    EXPECT_NEAR(q(3)[1].get<double>(), 1, 1e-15);  // the last key at its time
    EXPECT_EQ(q(3), q(4));
    // Halfway: the slerps at ½ from (1,0,0,0) to (0,0,0,1) and from there to (0,1,0,0) are
    // (1,0,0,1)/√2 and (0,1,0,1)/√2, 60° apart; halfway between them is (1,1,0,2)/√6.
    const double half[] = {1 / std::sqrt(6.0), 1 / std::sqrt(6.0), 0, 2 / std::sqrt(6.0)};
    for (std::size_t i = 0; i < 4; ++i) EXPECT_NEAR(q(2)[i].get<double>(), half[i], 2e-15) << i;
    const auto c = nlohmann::json::parse(out[5])["construction"];
    EXPECT_EQ(c["segment"], 0);
    EXPECT_EQ(c["u"], 0.5);
    ASSERT_EQ(c["levels"].size(), 3u);
    EXPECT_EQ(c["levels"][2][0], q(2));
    // Two keys: slerp.
    const Outcome two = run("interpolate --method bezier-curve --keys - --at 0.25", "0 1 0 0 0\n1 0 0 0 1\n");
    const Outcome slerp = run("interpolate --method slerp --keys - --at 0.25", "0 1 0 0 0\n1 0 0 0 1\n");
    ASSERT_EQ(two.status, 0) << two.err;
    const auto a = numbers(two.out), b = numbers(slerp.out);
    for (std::size_t i = 0; i < 5; ++i) EXPECT_NEAR(a[i], b[i], 1e-15);
    const Outcome one = run("interpolate --method bezier-curve --keys -", "0 1 0 0 0\n");
    EXPECT_EQ(one.status, 2);
    EXPECT_NE(one.err.find("bezier-curve needs at least 2 keys"), std::string::npos) << one.err;
}

TEST(Cli, InterpolateKeysWithoutTimesOrVelocities) {
    // No time column: the keys at 0, 1, 2, …; --header names the columns.
    const Outcome a = run("interpolate --method slerp --keys - --at 0.5,2 --header", "1 0 0 0\n0 0 0 1\n0 1 0 0\n");
    ASSERT_EQ(a.status, 0) << a.err;
    const auto l = lines(a.out);
    ASSERT_EQ(l.size(), 3u);
    EXPECT_EQ(l[0], "t w x y z omega_x omega_y omega_z alpha_x alpha_y alpha_z");
    EXPECT_EQ(l[1], lines(run("interpolate --method slerp --keys - --at 0.5", "0 1 0 0 0\n1 0 0 0 1\n").out).at(0));
    EXPECT_EQ(numbers(l[2])[2], 1);  // the third key, at t = 2
    // Hermite without velocities: central differences. Keys turning at a constant 0.5 rad/s
    // about z get exactly that velocity, so the curve is that turn.
    std::string keys;
    for (int i = 0; i < 5; ++i)
        keys += std::to_string(0.5 * i) + " " + std::to_string(std::cos(0.25 * 0.5 * i)) + " 0 0 " +
            std::to_string(std::sin(0.25 * 0.5 * i)) + "\n";
    const Outcome h = run("interpolate --method hermite --keys - --at 0.2,0.75,1.9 --json", keys);
    ASSERT_EQ(h.status, 0) << h.err;
    for (const auto& line : lines(h.out)) {
        const auto j = nlohmann::json::parse(line);
        EXPECT_NEAR(j["angular_velocity"][2].get<double>(), 0.5, 1e-5) << line;
        EXPECT_NEAR(j["angular_velocity"][0].get<double>(), 0, 1e-5) << line;
    }
    // The same keys with their times from --times: the estimate uses those times.
    std::string untimed;
    for (const auto& line : lines(keys)) untimed += line.substr(line.find(' ') + 1) + "\n";
    const Outcome g = run("interpolate --method hermite --keys - --times 0,0.5,1,1.5,2 --at 0.2,1.9 --json", untimed);
    ASSERT_EQ(g.status, 0) << g.err;
    for (const auto& line : lines(g.out))
        EXPECT_NEAR(nlohmann::json::parse(line)["angular_velocity"][2].get<double>(), 0.5, 1e-5) << line;
}

TEST(Cli, InterpolateRejectsBadKeyFiles) {
    const Outcome m = run("interpolate --method cubic --keys -", "0 1 0 0 0\n");
    EXPECT_EQ(m.status, 2);
    EXPECT_NE(m.err.find("unknown method 'cubic'"), std::string::npos);
    const Outcome z = run("interpolate --method slerp --keys -", "0 1 0 0 0\n1 0 0 0 0\n");
    EXPECT_EQ(z.status, 2);
    EXPECT_NE(z.err.find("<stdin>:2:3: error: quaternion (0 0 0 0) has zero norm"), std::string::npos) << z.err;
    EXPECT_TRUE(z.out.empty());  // nothing is printed when reading failed
    const Outcome c = run("interpolate --method slerp --keys -", "0 1 0\n");
    EXPECT_EQ(c.status, 2);
    EXPECT_NE(c.err.find("expected 5 numbers (time, wxyz) or 4 without the time, got 3"), std::string::npos) << c.err;
    const Outcome mixed = run("interpolate --method slerp --keys -", "0 1 0 0 0\n1 0 1 0\n");
    EXPECT_EQ(mixed.status, 2);
    EXPECT_NE(mixed.err.find("<stdin>:2:1: error: expected 5 numbers (time, wxyz) as the first key has, got 4"),
              std::string::npos)
        << mixed.err;
    const Outcome f = run("interpolate --method slerp --keys /nonexistent/keys.txt");
    EXPECT_EQ(f.status, 2);
    EXPECT_NE(f.err.find("cannot open"), std::string::npos);
    const Outcome u = run("interpolate --method bspline --keys -", "0 1 0 0 0\n1 1 0 0 0\n3 1 0 0 0\n");
    EXPECT_EQ(u.status, 2);
    EXPECT_NE(u.err.find("<stdin>: error: bspline: a cubic B-spline needs at least 4 control rotations, got 3"),
              std::string::npos)
        << u.err;
}

// ---- orient bvh ---------------------------------------------------------------------------

TEST(CliBvh, InfoReportsHierarchyOrdersAndJumps) {
    const auto r = run("bvh info '" + data("walk01.bvh") + "'");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("19 joints, 60 channels, 101 frames at 24 fps"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("\n      RightFoot "), std::string::npos);  // indented by depth
    EXPECT_NE(r.out.find("0 joint-frames near gimbal lock, 0 Euler discontinuities"), std::string::npos);
    // The CMU walk rewritten in YZX order without the filter jumps; with it, it does not.
    const auto raw = scratch("yzx.bvh"), filtered = scratch("yzx_filtered.bvh");
    ASSERT_EQ(run("bvh convert '" + data("cmu_walk.bvh") + "' '" + raw.string() + "' --order YZX").status, 0);
    ASSERT_EQ(
        run("bvh convert '" + data("cmu_walk.bvh") + "' '" + filtered.string() + "' --order YZX --filter-euler").status,
        0);
    const auto j1 = nlohmann::json::parse(run("bvh info --json '" + raw.string() + "'").out);
    const auto j2 = nlohmann::json::parse(run("bvh info --json '" + filtered.string() + "'").out);
    std::size_t jumps1 = 0, jumps2 = 0;
    for (const auto& j : j1["hierarchy"]) {
        EXPECT_EQ(j["rotation_order"], "YZX");
        jumps1 += j["euler_discontinuities"].get<std::size_t>();
        // The frames themselves, ascending, first as first_euler_discontinuity.
        const auto& at = j["euler_discontinuities_at"];
        ASSERT_EQ(at.size(), j["euler_discontinuities"].get<std::size_t>());
        EXPECT_EQ(at.empty() ? nlohmann::json(nullptr) : at.front(), j["first_euler_discontinuity"]);
        for (std::size_t k = 1; k < at.size(); ++k) EXPECT_LT(at[k - 1], at[k]);
        EXPECT_EQ(j["near_gimbal_lock_at"].size(), j["near_gimbal_lock_frames"].get<std::size_t>());
    }
    for (const auto& j : j2["hierarchy"]) jumps2 += j["euler_discontinuities"].get<std::size_t>();
    EXPECT_GT(jumps1, 0u);
    EXPECT_EQ(jumps2, 0u);
    EXPECT_EQ(j1["frames"], 344);
}

TEST(CliBvh, PositionsPicksFramesJointsAndRotations) {
    const std::string walk = "'" + data("walk01.bvh") + "'";
    // Frames 3 to 5 of two joints, with their world rotations as ROS angles, as CSV.
    auto r = run("bvh positions " + walk + " --frames 3:6 --joint Head,Hips --rotations ros:rpy --csv");
    ASSERT_EQ(r.status, 0) << r.err;
    const auto l = lines(r.out);
    ASSERT_EQ(l.size(), 7u);
    EXPECT_EQ(l[0], "frame,joint,x,y,z,roll,pitch,yaw");
    EXPECT_EQ(l[1].rfind("3,Head,", 0), 0u) << l[1];
    EXPECT_EQ(l[2].rfind("3,Hips,", 0), 0u) << l[2];  // in the order asked
    EXPECT_EQ(l[6].rfind("5,Hips,", 0), 0u) << l[6];
    // The same numbers as the whole frame's text output, and the rotation is the model-space one.
    const auto all = lines(run("bvh positions " + walk + " --frame 4").out);
    std::string head4;
    for (const auto& line : all)
        if (line.rfind("4 Head ", 0) == 0) head4 = line.substr(7);
    std::string csv4 = l[3].substr(std::string("4,Head,").size());
    std::string xyz = csv4.substr(0, csv4.find(',', csv4.find(',', csv4.find(',') + 1) + 1));
    for (char& c : xyz) c = c == ',' ? ' ' : c;
    EXPECT_EQ(xyz, head4);
    const auto json =
        nlohmann::json::parse(run("bvh positions " + walk + " --frames 4:5 --joint Head --rotations --json").out);
    const auto q = json.at(0).at("rotations").at("Head");
    ASSERT_EQ(q.size(), 4u);  // wxyz by default
    const auto rpy =
        nlohmann::json::parse(run("convert --from wxyz --to ros:rpy --json -- " + std::to_string(q[0].get<double>()) +
                                  " " + std::to_string(q[1].get<double>()) + " " + std::to_string(q[2].get<double>()) +
                                  " " + std::to_string(q[3].get<double>()))
                                  .out)
            .at("ros:rpy");
    const auto csv_rpy = numbers([&] {
        std::string t = csv4.substr(xyz.size() + 1);
        for (char& c : t) c = c == ',' ? ' ' : c;
        return t;
    }());
    ASSERT_EQ(csv_rpy.size(), 3u);
    for (std::size_t i = 0; i < 3; ++i) EXPECT_NEAR(csv_rpy[i], rpy[i].get<double>(), 1e-5);
    // Mistakes, named.
    r = run("bvh positions " + walk + " --frames 5:3");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("--frames: error: '5:3' is not a range of the file's frames"), std::string::npos) << r.err;
    r = run("bvh positions " + walk + " --joint Nose");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("--joint: error: no joint called 'Nose'"), std::string::npos) << r.err;
    r = run("bvh positions " + walk + " --rotations quaternion");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("--rotations: error: unknown representation"), std::string::npos) << r.err;
}

TEST(CliBvh, ConvertTrimsToAFrameRange) {
    const auto out = scratch("trimmed.bvh");
    auto r = run("bvh convert '" + data("walk01.bvh") + "' '" + out.string() + "' --force --frames 10:30");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("20 frames"), std::string::npos) << r.out;
    // Its frame 0 is the input's frame 10.
    const auto a = lines(run("bvh positions '" + out.string() + "' --frame 0").out);
    const auto b = lines(run("bvh positions '" + data("walk01.bvh") + "' --frame 10").out);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 1; i < a.size(); ++i) {
        const auto x = numbers(a[i].substr(a[i].find(' ', 2))), y = numbers(b[i].substr(b[i].find(' ', 3)));
        ASSERT_EQ(x.size(), 3u);
        for (std::size_t k = 0; k < 3; ++k) EXPECT_NEAR(x[k], y[k], 1e-9) << a[i];
    }
    r = run("bvh convert '" + data("walk01.bvh") + "' '" + out.string() + "' --force --frames 90:200");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("0 ≤ A < B ≤ 101"), std::string::npos) << r.err;
}

TEST(CliBvh, ConvertKeepsTheMotionAndNeverLeavesAPartialFile) {
    const auto out = scratch("converted.bvh");
    auto r = run("bvh convert '" + data("mixed_orders.bvh") + "' '" + out.string() +
                 "' --order zyx --fps 60 --method spline");
    ASSERT_EQ(r.status, 0) << r.err;
    const auto in = orient::io::read_bvh_file(data("mixed_orders.bvh"));
    const auto back = orient::io::read_bvh_file(out.string());
    ASSERT_TRUE(in.ok() && back.ok());
    // 2 frame times of 0.0333333 s are 3.99999 frames at 60 fps: 0 … 4, the last at the end.
    EXPECT_EQ(back->bvh.frames, 5u);
    EXPECT_EQ(orient::to_string(*orient::io::rotation_order(back->bvh.joints[1])), "XYZ");  // extrinsic zyx
    const auto mixed = scratch("mixed.bvh");
    ASSERT_EQ(
        run("bvh convert '" + data("walk01.bvh") + "' '" + mixed.string() + "' --order 'YZX,Head=xzy,Hips=ZYX'").status,
        0);
    const auto m = orient::io::read_bvh_file(mixed.string());
    ASSERT_TRUE(m.ok());
    EXPECT_EQ(orient::to_string(*orient::io::rotation_order(m->bvh.joints[0])), "ZYX");
    EXPECT_EQ(orient::to_string(*orient::io::rotation_order(m->bvh.joints[10])), "YZX");  // Head: extrinsic xzy
    EXPECT_EQ(m->bvh.joints[10].name, "Head");
    EXPECT_EQ(orient::to_string(*orient::io::rotation_order(m->bvh.joints[1])), "YZX");
    // At the input's frame times the rotations are the input's.
    const auto a = *orient::io::to_animation<double>(in->bvh), b = *orient::io::to_animation<double>(back->bvh);
    for (std::size_t j = 0; j < 4; ++j)
        EXPECT_LT(
            orient::angular_distance(a.clip.joint(j).rotation->sample(0.0), b.clip.joint(j).rotation->sample(0.0)),
            1e-12);
    // A bad input leaves an existing output untouched.
    const std::string before = slurp(out);
    r = run("bvh convert '" + data("bad_number.bvh") + "' '" + out.string() + "'");
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("bad_number.bvh:123:64: error: expected a motion value, found '1.2.3'"), std::string::npos)
        << r.err;
    EXPECT_EQ(slurp(out), before);
    r = run("bvh convert '" + data("walk01.bvh") + "' '" + out.string() + "' --order Nobody=ZXY");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("--order: error: no joint called 'Nobody'"), std::string::npos) << r.err;
    r = run("bvh convert '" + data("walk01.bvh") + "' '" + out.string() + "' --order XXY");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("--order: error:"), std::string::npos) << r.err;
    EXPECT_EQ(slurp(out), before);
    EXPECT_FALSE(std::filesystem::exists(out.string() + ".tmp-orient"));
    r = run("bvh info '" + data("short_motion.bvh") + "' --lenient");
    EXPECT_EQ(r.status, 0);
    EXPECT_NE(r.err.find(":121: warning: 'Frames: 3' but the file has 2 motion lines; using 2"), std::string::npos)
        << r.err;
    EXPECT_EQ(run("bvh info '" + data("short_motion.bvh") + "'").status, 1);
    EXPECT_EQ(run("bvh info /no/such/file.bvh").status, 1);
}

TEST(CliBvh, BlendWeightsAndMasks) {
    const auto other = scratch("other.bvh"), out = scratch("blend.bvh");
    // B: walk01 shifted by half its length, so that it differs from A at every frame.
    ASSERT_EQ(run("bvh convert '" + data("walk01.bvh") + "' '" + other.string() + "' --order XYZ").status, 0);
    const auto a = *orient::io::to_animation<double>(orient::io::read_bvh_file(data("walk01.bvh"))->bvh);
    for (double w : {0.0, 1.0}) {
        const auto r = run("bvh blend '" + data("walk01.bvh") + "' '" + other.string() + "' '" + out.string() +
                           "' --weight " + std::to_string(w));
        ASSERT_EQ(r.status, 0) << r.err;
        // XYZ-rewritten walk01 is the same motion: either weight gives walk01 back.
        const auto written = orient::io::read_bvh_file(out.string());
        ASSERT_TRUE(written.ok());
        // A's channels, no more: position channels only where A has them.
        EXPECT_EQ(written->bvh.channel_count(), orient::io::read_bvh_file(data("walk01.bvh"))->bvh.channel_count());
        const auto m = *orient::io::to_animation<double>(written->bvh);
        for (std::size_t j = 0; j < 19; ++j)
            for (double t : {0.0, 1.0, 2.5})
                EXPECT_LT(
                    orient::angular_distance(m.clip.joint(j).rotation->sample(t), a.clip.joint(j).rotation->sample(t)),
                    1e-9);
    }
    EXPECT_EQ(run("bvh blend '" + data("walk01.bvh") + "' '" + other.string() + "' '" + out.string() +
                  "' --weight 0.5 --mask Nope")
                  .status,
              2);
    EXPECT_EQ(run("bvh blend '" + data("walk01.bvh") + "' '" + data("mixed_orders.bvh") + "' '" + out.string() +
                  "' --weight 0.5")
                  .status,
              1);
    EXPECT_EQ(
        run("bvh blend '" + data("walk01.bvh") + "' '" + other.string() + "' '" + out.string() + "' --weight 2").status,
        2);
}

TEST(CliBvh, PositionsAreForwardKinematics) {
    const auto r = run("bvh positions '" + data("walk01.bvh") + "' --frame 7 --json");
    ASSERT_EQ(r.status, 0) << r.err;
    const auto doc = nlohmann::json::parse(r.out);
    const auto bvh = orient::io::read_bvh_file(data("walk01.bvh"))->bvh;
    const auto a = *orient::io::to_animation<double>(bvh);
    orient::anim::ClipSampler<double> s(a.clip);
    auto pose = orient::anim::Pose<double>::rest(a.skeleton);
    s.sample(7 * bvh.frame_time, pose);
    std::vector<orient::anim::Transform<double>> model(a.skeleton.size());
    orient::anim::local_to_model(a.skeleton, pose, std::span<orient::anim::Transform<double>>(model));
    ASSERT_EQ(doc.size(), 1u);
    const auto& head = doc[0]["positions"]["Head"];
    const auto h = model[*a.skeleton.find("Head")].translation;
    EXPECT_EQ(head[0].get<double>(), h.x);
    EXPECT_EQ(head[1].get<double>(), h.y);
    EXPECT_EQ(head[2].get<double>(), h.z);
    // The root's position is its channels' values.
    EXPECT_EQ(doc[0]["positions"]["Hips"][1].get<double>(), bvh.value(7, 1));
    const auto all = run("bvh positions '" + data("walk01.bvh") + "' --all");
    EXPECT_EQ(lines(all.out).size(), 1u + 101u * 19u);
    EXPECT_EQ(run("bvh positions '" + data("walk01.bvh") + "' --frame 101").status, 2);
}

TEST(CliBvh, ToGltfWritesBothFilesOrNothing) {
    const auto gltf = scratch("walk.gltf"), bin = scratch("walk.bin"), glb = scratch("walk.glb");
    auto r = run("bvh to-gltf '" + data("walk01.bvh") + "' '" + gltf.string() + "' --scale 0.01");
    ASSERT_EQ(r.status, 0) << r.err;
    ASSERT_TRUE(std::filesystem::exists(bin));
    const auto doc = nlohmann::json::parse(slurp(gltf));
    EXPECT_EQ(doc["nodes"].size(), 19u);
    EXPECT_EQ(doc["nodes"][0]["name"], "Hips");
    EXPECT_EQ(doc["buffers"][0]["uri"], "walk.bin");
    EXPECT_EQ(doc["buffers"][0]["byteLength"].get<std::size_t>(), std::filesystem::file_size(bin));
    EXPECT_EQ(doc["animations"][0]["channels"].size(), 20u);  // 19 rotations and the root's translation
    EXPECT_EQ(doc["animations"][0]["samplers"][0]["interpolation"], "LINEAR");
    r = run("bvh to-gltf '" + data("walk01.bvh") + "' '" + glb.string() + "' --fps 12");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(slurp(glb).substr(0, 4), "glTF");
    // Failure writes nothing and keeps what was there.
    const std::string before = slurp(gltf);
    std::filesystem::remove(glb);
    EXPECT_EQ(run("bvh to-gltf '" + data("truncated_hierarchy.bvh") + "' '" + glb.string() + "'").status, 1);
    EXPECT_FALSE(std::filesystem::exists(glb));
    EXPECT_EQ(run("bvh to-gltf '" + data("walk01.bvh") + "' '" + gltf.string() + "' --scale -1").status, 2);
    EXPECT_EQ(slurp(gltf), before);
}

// Issue 13's defects, each as a user met it.
TEST(CliBvh, ResamplingKeepsTheWholeDurationAndTheOwnRateIsOneToOne) {
    const auto out = scratch("resampled.bvh"), glb = scratch("resampled.glb");
    const auto in = orient::io::read_bvh_file(data("mixed_orders.bvh"));
    ASSERT_TRUE(in.ok());
    // Frame Time .0333333 is 30 fps to the file's precision: the 3 frames stay, one to one.
    for (const std::string fps : {"", " --fps 30"}) {
        const auto r = run("bvh convert '" + data("mixed_orders.bvh") + "' '" + out.string() + "'" + fps);
        ASSERT_EQ(r.status, 0) << r.err;
        EXPECT_EQ(r.out,
                  "wrote " + out.string() + ": 3 frames at 30 fps (the input's frames, one to one)\n" +
                      (fps.empty() ? ""
                                   : "the input's Frame Time 0.0333333 s (± 5e-08 as written) is 30 fps to its "
                                     "precision; Frame Time written as 0.03333333333333333\n"));
        const auto back = orient::io::read_bvh_file(out.string());
        ASSERT_TRUE(back.ok());
        ASSERT_EQ(back->bvh.frames, 3u) << fps;
        EXPECT_EQ(back->bvh.frame_time, fps.empty() ? in->bvh.frame_time : 1.0 / 30);
        for (std::size_t f = 0; f < 3; ++f)  // the same numbers, to the round trip through a quaternion
            for (std::size_t c = 0; c < 3; ++c) EXPECT_NEAR(back->bvh.value(f, c), in->bvh.value(f, c), 1e-12);
    }
    // Another rate: frames over the whole 0.0666666 s, the last one the input's last frame.
    auto r = run("bvh convert '" + data("mixed_orders.bvh") + "' '" + out.string() + "' --fps 24");
    ASSERT_EQ(r.status, 0) << r.err;
    const auto back = orient::io::read_bvh_file(out.string());
    ASSERT_EQ(back->bvh.frames, 3u);  // 0, 1/24 and the end (1.6 frames at 24 fps)
    for (std::size_t c = 0; c < 3; ++c) EXPECT_NEAR(back->bvh.value(2, c), in->bvh.value(2, c), 1e-9);
    r = run("bvh to-gltf '" + data("mixed_orders.bvh") + "' '" + glb.string() + "' --fps 30");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("3 frames at 30 fps"), std::string::npos) << r.out;
}

TEST(CliBvh, FpsIsCheckedAndTheOutputBounded) {
    const auto out = scratch("fps.bvh");
    for (const char* fps : {"0", "-5", "nan", "inf"}) {
        const auto r = run("bvh convert '" + data("mixed_orders.bvh") + "' '" + out.string() + "' --fps " + fps);
        EXPECT_EQ(r.status, 2) << fps;
        EXPECT_EQ(r.err.rfind("--fps: error: the frame rate must be positive and finite, got ", 0), 0u) << r.err;
        EXPECT_FALSE(std::filesystem::exists(out));
    }
    for (const char* cmd : {"convert", "to-gltf"}) {
        const auto r = run(std::string("bvh ") + cmd + " '" + data("mixed_orders.bvh") + "' '" + out.string() +
                           (std::string(cmd) == "convert" ? "" : ".glb") + "' --fps 1e9");
        EXPECT_EQ(r.status, 2) << cmd;
        EXPECT_NE(r.err.find(" values, more than the limit of 1e+08"), std::string::npos) << r.err;
    }
}

TEST(CliBvh, BadOptionsExitTwoAndNameTheOption) {
    const auto out = scratch("options.bvh");
    auto r = run("bvh convert '" + data("mixed_orders.bvh") + "' '" + out.string() + "' --order ZXZ");
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.err.rfind("--order: error: 'ZXZ': BVH channels take a Tait–Bryan order", 0), 0u) << r.err;
    r = run("bvh convert '" + data("mixed_orders.bvh") + "' '" + out.string() + "' --method cubic");
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.err.rfind("--method: error: unknown method 'cubic'", 0), 0u) << r.err;
    // The same file in and out, by another path: refused unless --force.
    const auto copy = scratch("copy.bvh");
    std::filesystem::copy_file(data("mixed_orders.bvh"), copy, std::filesystem::copy_options::overwrite_existing);
    const std::string before = slurp(copy);
    const std::string other_path = copy.parent_path().string() + "/./" + copy.filename().string();
    r = run("bvh convert '" + copy.string() + "' '" + other_path + "' --order XYZ");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("refusing to write over it (--force to allow)"), std::string::npos) << r.err;
    EXPECT_EQ(slurp(copy), before);
    EXPECT_EQ(run("bvh convert '" + copy.string() + "' '" + copy.string() + "' --order XYZ --force").status, 0);
    EXPECT_NE(slurp(copy), before);
    r = run("bvh to-gltf '" + data("mixed_orders.bvh") + "' '" + scratch("x.gltx").string() + "'");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("the output must end in .gltf (with a .bin beside it) or .glb"), std::string::npos) << r.err;
    // Files that cannot be read say why; the frame-count error names the option that accepts it.
    r = run("demo --clip /no/such/clip.bvh --out '" + scratch("demo").string() + "'");
    EXPECT_EQ(r.status, 1);
    EXPECT_EQ(r.err, "/no/such/clip.bvh: error: cannot open the file for reading (No such file or directory)\n");
    r = run("bvh info '" + data("short_motion.bvh") + "'");
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("--lenient"), std::string::npos) << r.err;
}

TEST(Cli, ConvertFlagsNearGimbalLock) {
    // ZYX with the middle angle at 88.5°: 1.5° from the singularity; zyz (proper) at 179°: 1°.
    auto r =
        run("convert --from euler:ZYX --degrees --to euler:ZYX,euler:zyz,euler:XYZ --json --lock-degrees 2 30 88.5 20");
    ASSERT_EQ(r.status, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j.at("gimbal_lock"), false);
    EXPECT_EQ(j.at("near_gimbal_lock"), true);
    EXPECT_NEAR(j.at("lock_distance_degrees").at("euler:ZYX").get<double>(), 1.5, 1e-9);
    // The same rotation's middle angle in zyz and XYZ, and the distances they give.
    const double zyz = j.at("euler:zyz")[1].get<double>(), xyz = j.at("euler:XYZ")[1].get<double>();
    EXPECT_NEAR(j.at("lock_distance_degrees").at("euler:zyz").get<double>(), std::min(zyz, 180 - zyz), 1e-12);
    EXPECT_NEAR(j.at("lock_distance_degrees").at("euler:XYZ").get<double>(), 90 - std::fabs(xyz), 1e-12);
    nlohmann::json near = nlohmann::json::array({"euler:ZYX"});
    for (const char* name : {"euler:zyz", "euler:XYZ"})
        if (j.at("lock_distance_degrees").at(name).get<double>() <= 2) near.push_back(name);
    EXPECT_EQ(j.at("near_gimbal_lock_in"), near);
    // Without the option, no such keys; a threshold below the distance flags nothing.
    EXPECT_FALSE(nlohmann::json::parse(run("convert --from euler:ZYX --degrees --to euler:ZYX --json 30 88.5 20").out)
                     .contains("near_gimbal_lock"));
    r = run("convert --from euler:ZYX --degrees --to euler:ZYX --json --lock-degrees 1 30 88.5 20");
    EXPECT_EQ(nlohmann::json::parse(r.out).at("near_gimbal_lock"), false);
    // Text: a note on standard error naming the output and its distance; --quiet-lock silences it.
    r = run("convert --from euler:ZYX --degrees --to euler:ZYX --lock-degrees 2", "30 40 20\n30 88.5 20\n");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err,
              "<stdin>:2: note: near gimbal lock in euler:ZYX (1.5°): the middle angle is within 2° of its "
              "singularity, where small changes of the rotation move the other two angles a lot\n");
    EXPECT_EQ(run("convert --from euler:ZYX --degrees --to euler:ZYX --lock-degrees 2 --quiet-lock 30 88.5 20").err,
              "");
    r = run("convert --from euler:ZYX --to wxyz --lock-degrees 95 0 0 0");
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.err, "--lock-degrees: error: must be between 0 and 90 degrees, got 95\n");
}

TEST(CliBvh, TextOutputsSayWhatTheyAre) {
    // Gimbal lock in text output: a note on stderr per line, unless --quiet-lock; JSON always
    // carries the keys with an Euler output.
    auto r = run("convert --from wxyz --to euler:ZYX", "1 0 0 0\n0.7071067811865476 0 0.7071067811865476 0\n");
    ASSERT_EQ(r.status, 0);
    EXPECT_EQ(lines(r.out).size(), 2u);
    EXPECT_EQ(r.err.find("<stdin>:1:"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.rfind("<stdin>:2: note: gimbal lock in euler:ZYX", 0), 0u) << r.err;
    EXPECT_EQ(lines(r.err).size(), 1u);
    r = run("convert --from wxyz --to euler:ZYX --quiet-lock", "0.7071067811865476 0 0.7071067811865476 0\n");
    EXPECT_EQ(r.err, "");
    r = run("convert --from wxyz --to euler:ZYX,wxyz --json 1 0 0 0");
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j.at("gimbal_lock"), false);  // at(): a missing key is a failure, not an assertion
    EXPECT_EQ(j.at("gimbal_lock_in"), nlohmann::json::array());
    // Joint names with spaces are quoted, so every line splits into frame, joint, x, y, z.
    const auto spaced = scratch("spaced.bvh");
    {
        std::ofstream(spaced)
            << "HIERARCHY\nROOT Left Arm\n{\n OFFSET 0 0 0\n CHANNELS 3 Zrotation Xrotation Yrotation\n"
               " JOINT Fore \"Arm\"\n {\n  OFFSET 0 1 0\n  CHANNELS 3 Zrotation Xrotation Yrotation\n }\n}\n"
               "MOTION\nFrames: 1\nFrame Time: 0.1\n0 0 0 90 0 0\n";
    }
    r = run("bvh positions '" + spaced.string() + "'");
    ASSERT_EQ(r.status, 0) << r.err;
    const auto l = lines(r.out);
    ASSERT_EQ(l.size(), 3u);
    EXPECT_EQ(l[1].rfind("0 \"Left Arm\" 0 0 0", 0), 0u) << l[1];
    EXPECT_EQ(l[2].rfind("0 \"Fore \\\"Arm\\\"\" ", 0), 0u) << l[2];
    // "1 frame", not "1 frames".
    r = run("bvh info '" + spaced.string() + "'");
    EXPECT_NE(r.out.find("2 joints, 6 channels, 1 frame at 10 fps"), std::string::npos) << r.out;
}

TEST(CliBvh, DemoOfAnotherClipSaysNothingOfTheBundledOne) {
    const auto r = run("demo --clip '" + data("mixed_orders.bvh") + "' --out '" + scratch("demo_other").string() + "'");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("Clip: " + data("mixed_orders.bvh")), std::string::npos);
    EXPECT_EQ(r.out.find("zero pose"), std::string::npos);
    const auto bundled = run("demo --out '" + scratch("demo_bundled").string() + "'");
    ASSERT_EQ(bundled.status, 0) << bundled.err;
    EXPECT_NE(bundled.out.find("zero pose"), std::string::npos);
    EXPECT_NE(bundled.out.find("share/orient/cmu_walk.bvh"), std::string::npos);  // beside bin/, not the source tree
}
