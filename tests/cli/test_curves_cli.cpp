// `orient interpolate` for several methods at once, the B-spline at uneven key times, and the
// SVG picture: key times marked, the Euler plot's wraps and near-lock stretches, and no label
// drawn over another.
#include <orient/orient.hpp>

#include "cli_support.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

namespace {

using orient::test::lines;
using orient::test::numbers;
using orient::test::Outcome;
using orient::test::run;
using orient::test::scratch;
using namespace orient;

const std::string keys = "0 1 0 0 0\n1 0.866 0.5 0 0\n2 0.7071 0.5 0.5 0\n3 0.5 0 0.5 0.7071\n4 0.2588 0.9659 0 0\n";

std::size_t count(const std::string& doc, const std::string& what) {
    std::size_t n = 0;
    for (std::size_t p = doc.find(what); p != std::string::npos; p = doc.find(what, p + 1)) ++n;
    return n;
}

struct Label {
    double x0, y0, x1, y1;
    std::string text;
};

std::size_t code_points(const std::string& s) {
    std::size_t n = 0;
    for (char c : s) n += (static_cast<unsigned char>(c) & 0xc0) != 0x80;
    return n;
}

// The value of attribute `name` in the tag text `tag` (empty when absent).
std::string attribute(const std::string& tag, const std::string& name) {
    const std::string key = " " + name + "=\"";
    const std::size_t at = tag.find(key);
    if (at == std::string::npos) return "";
    const std::size_t start = at + key.size();
    return tag.substr(start, tag.find('"', start) - start);
}

// Every <text> of the document with its box: 0.62 em per character, from 0.8 em above the
// baseline to 0.2 below (the rule the picture is laid out by, tools/orient/svg.hpp).
std::vector<Label> labels(const std::string& doc) {
    std::vector<Label> out;
    for (std::size_t at = doc.find("<text "); at != std::string::npos; at = doc.find("<text ", at + 1)) {
        const std::size_t close = doc.find('>', at), end = doc.find("</text>", close);
        const std::string tag = doc.substr(at, close - at);
        std::string t = doc.substr(close + 1, end - close - 1);
        const double x = std::stod(attribute(tag, "x")), y = std::stod(attribute(tag, "y"));
        const std::string fs = attribute(tag, "font-size"), anchor = attribute(tag, "text-anchor");
        const double size = fs.empty() ? 13 : std::stod(fs);
        for (const auto& [entity, c] : {std::pair{"&amp;", "&"}, {"&lt;", "<"}, {"&gt;", ">"}, {"&quot;", "\""}})
            for (std::size_t p; (p = t.find(entity)) != std::string::npos;) t.replace(p, std::strlen(entity), c);
        const double w = 0.62 * size * double(code_points(t));
        const double left = anchor == "middle" ? x - w / 2 : anchor == "end" ? x - w : x;
        out.push_back({left, y - 0.8 * size, left + w, y + 0.2 * size, t});
    }
    return out;
}

void expect_no_overlap(const std::string& doc, const std::string& what) {
    const auto l = labels(doc);
    ASSERT_GT(l.size(), 10u) << what;
    for (std::size_t i = 0; i < l.size(); ++i) {
        EXPECT_GE(l[i].x0, 0) << what << ": '" << l[i].text << "'";
        EXPECT_LE(l[i].x1, 600) << what << ": '" << l[i].text << "'";
        for (std::size_t j = i + 1; j < l.size(); ++j)
            EXPECT_FALSE(l[i].x0 < l[j].x1 && l[j].x0 < l[i].x1 && l[i].y0 < l[j].y1 && l[j].y0 < l[i].y1)
                << what << ": '" << l[i].text << "' and '" << l[j].text << "' overlap";
    }
    // Nor a key's number over a key's dot (radius 5).
    for (std::size_t at = doc.find("<circle class=\"key\""); at != std::string::npos;
         at = doc.find("<circle class=\"key\"", at + 1)) {
        const std::string tag = doc.substr(at, doc.find('>', at) - at);
        const double x = std::stod(attribute(tag, "cx")), y = std::stod(attribute(tag, "cy"));
        for (const auto& b : l)
            EXPECT_FALSE(b.x0 < x + 5 && x - 5 < b.x1 && b.y0 < y + 5 && y - 5 < b.y1)
                << what << ": '" << b.text << "' is over the key at " << x << "," << y;
    }
}

}  // namespace

TEST(CliCurves, SeveralMethodsArePrintedOneAfterAnotherAsEachAlone) {
    const Outcome all = run("interpolate --method slerp,squad,spline --keys - --samples 4", keys);
    ASSERT_EQ(all.status, 0) << all.err;
    std::string expected;
    for (const char* m : {"slerp", "squad", "spline"}) {
        const Outcome one = run(std::string("interpolate --method ") + m + " --keys - --samples 4", keys);
        ASSERT_EQ(one.status, 0) << one.err;
        expected += std::string("# method ") + m + "\n" + one.out;
    }
    EXPECT_EQ(all.out, expected);
    const Outcome json = run("interpolate --method slerp,bspline --keys - --samples 2 --json", keys);
    ASSERT_EQ(json.status, 0) << json.err;
    const auto l = lines(json.out);
    ASSERT_EQ(l.size(), 4u);
    EXPECT_EQ(nlohmann::json::parse(l[0])["method"], "slerp");
    EXPECT_EQ(nlohmann::json::parse(l[3])["method"], "bspline");
    EXPECT_EQ(nlohmann::json::parse(l[2])["t"], 1.0);  // the B-spline's own range starts at key 1's time
    for (const auto& [bad, message] : {std::pair{"slerp,slerp", "--method: error: 'slerp' is listed twice"},
                                       std::pair{"slerp,lerp", "--method: error: unknown method 'lerp'"}}) {
        const Outcome r = run(std::string("interpolate --method ") + bad + " --keys -", keys);
        EXPECT_EQ(r.status, 2) << bad;
        EXPECT_EQ(r.err.rfind(message, 0), 0u) << r.err;
    }
}

TEST(CliCurves, BSplineTakesUnevenKeyTimesAndSaysWhatItCovers) {
    const std::string uneven =
        "0 1 0 0 0\n0.5 0.866 0.5 0 0\n2 0.7071 0.5 0.5 0\n2.25 0.5 0 0.5 0.7071\n"
        "4 0.2588 0.9659 0 0\n";
    const Outcome r = run("interpolate --method bspline --keys - --samples 9", uneven);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err,
              "note: bspline covers 0.5 to 2.25 (key 1's time to key 3's): an approximating cubic B-spline, shaped by "
              "the first and last keys without reaching them; outside it the end rotation is held (angular velocity "
              "and acceleration 0)\n");
    // The library's curve on the keys' own times, sample for sample.
    const std::vector<double> times{0, 0.5, 2, 2.25, 4};
    const std::vector<Quat<double>> q{Quat<double>::from_wxyz(1, 0, 0, 0), Quat<double>::from_wxyz(0.866, 0.5, 0, 0),
                                      Quat<double>::from_wxyz(0.7071, 0.5, 0.5, 0),
                                      Quat<double>::from_wxyz(0.5, 0, 0.5, 0.7071),
                                      Quat<double>::from_wxyz(0.2588, 0.9659, 0, 0)};
    const auto s = *CumulativeBSpline<double>::create(q, std::span<const double>(times));
    const auto l = lines(r.out);
    ASSERT_EQ(l.size(), 9u);
    for (std::size_t i = 0; i < l.size(); ++i) {
        const auto v = numbers(l[i]);
        EXPECT_DOUBLE_EQ(v[0], 0.5 + 1.75 * double(i) / 8);
        const auto p = s.evaluate(v[0]);
        EXPECT_LT(angular_distance(p.rotation, Quat<double>::from_wxyz(v[1], v[2], v[3], v[4])), 1e-15);
        EXPECT_LT(norm(p.angular_velocity - Vec3<double>{v[5], v[6], v[7]}), 1e-13);
    }
    // --help says what it covers.
    const Outcome help = run("interpolate --help");
    EXPECT_NE(help.out.find("bspline (approximating: it covers the second key's time to the last but one's)"),
              std::string::npos)
        << help.out;
    // The picture says it too.
    const auto svg = scratch("bspline.svg");
    ASSERT_EQ(run("interpolate --method bspline,slerp --keys - --svg '" + svg.string() + "'", uneven).status, 0);
    EXPECT_NE(orient::test::slurp(svg).find("bspline covers 0.5 to 2.25"), std::string::npos);
}

TEST(CliCurves, SvgMarksKeyTimesAndDrawsEveryMethod) {
    const auto svg = scratch("methods.svg");
    const Outcome r =
        run("interpolate --method slerp,squad,spline,bspline --keys - --svg '" + svg.string() + "'", keys);
    ASSERT_EQ(r.status, 0) << r.err;
    const std::string doc = orient::test::slurp(svg);
    EXPECT_EQ(count(doc, "<polyline class=\"speed\""), 4u);
    EXPECT_EQ(count(doc, "class=\"key-time\""), 5u);  // keys 0 … 4 in [0, 4]
    EXPECT_EQ(count(doc, "class=\"key-time-label\""), 5u);
    EXPECT_EQ(count(doc, "class=\"key-label\""), 5u);
    EXPECT_EQ(count(doc, "class=\"euler\""), 0u);  // only with --svg-euler
    for (const char* m : {">slerp<", ">squad<", ">spline<", ">bspline<"}) EXPECT_NE(doc.find(m), std::string::npos);
    expect_no_overlap(doc, "four methods");
}

TEST(CliCurves, SvgEulerPlotMarksWrapsAndNearLock) {
    // Yaw from 0 past 180° (a wrap) and pitch up to 85° (near lock for 8°), in ZYX.
    const std::string turn = "0 0 0 0\n1 120 80 0\n2 240 85 0\n3 300 0 30\n";
    const auto svg = scratch("euler.svg");
    const Outcome r = run("interpolate --method slerp --keys - --from euler:ZYX --degrees --svg '" + svg.string() +
                              "' --svg-euler euler:ZYX --lock-degrees 8",
                          turn);
    ASSERT_EQ(r.status, 0) << r.err;
    const std::string doc = orient::test::slurp(svg);
    // The same curve at the picture's 401 samples, and its ZYX angles, computed here.
    std::vector<double> t{0, 1, 2, 3};
    std::vector<Quat<double>> q;
    for (const auto& a : {std::array{0.0, 0.0, 0.0}, {120.0, 80.0, 0.0}, {240.0, 85.0, 0.0}, {300.0, 0.0, 30.0}})
        q.push_back(to_quat(EulerAngles<double>{
            {a[0] * std::numbers::pi / 180, a[1] * std::numbers::pi / 180, a[2] * std::numbers::pi / 180},
            intrinsic::ZYX}));
    const auto track = *RotationTrack<double>::create(t, q, Interpolation::slerp);
    std::size_t wraps = 0, near = 0;
    std::array<double, 3> last{};
    bool last_near = false;
    for (int i = 0; i <= 400; ++i) {
        const auto e = to_euler(track.sample(3.0 * i / 400), intrinsic::ZYX);
        std::array<double, 3> a{};
        for (int k = 0; k < 3; ++k) a[std::size_t(k)] = e.euler.angles[std::size_t(k)] * 180 / std::numbers::pi;
        const bool is_near = e.gimbal_lock || 90 - std::abs(a[1]) <= 8;
        if (i > 0) {
            for (int k = 0; k < 3; ++k) wraps += std::abs(a[std::size_t(k)] - last[std::size_t(k)]) > 180;
            near += is_near || last_near;
        }
        last = a, last_near = is_near;
    }
    ASSERT_GT(wraps, 0u);
    ASSERT_GT(near, 0u);
    EXPECT_EQ(count(doc, "class=\"wrap\""), wraps);
    EXPECT_EQ(count(doc, "class=\"lock\""), near);
    EXPECT_EQ(count(doc, "class=\"key-time\""), 8u);  // 4 keys, on both plots
    EXPECT_NE(doc.find("euler:ZYX angles in degrees: Z solid, Y dashed, X dotted; shaded: within 8°"),
              std::string::npos);
    expect_no_overlap(doc, "Euler plot");
    // A tool's angles are named in its words; a representation that is not Euler angles is refused.
    ASSERT_EQ(run("interpolate --method slerp --keys - --svg '" + svg.string() + "' --svg-euler ros:rpy", keys).status,
              0);
    EXPECT_NE(orient::test::slurp(svg).find("ros:rpy angles in degrees: roll solid, pitch dashed, yaw dotted"),
              std::string::npos);
    Outcome bad = run("interpolate --method slerp --keys - --svg '" + svg.string() + "' --svg-euler wxyz", keys);
    EXPECT_EQ(bad.status, 2);
    EXPECT_NE(bad.err.find("--svg-euler: error: 'wxyz' is not Euler angles"), std::string::npos) << bad.err;
    bad = run("interpolate --method slerp --keys - --svg-euler euler:ZYX", keys);
    EXPECT_EQ(bad.status, 2);
    EXPECT_NE(bad.err.find("give --svg FILE too"), std::string::npos) << bad.err;
}

TEST(CliCurves, SvgLabelsNeverOverlapEvenWhenKeysCrowd) {
    // Twelve keys, several nearly at one place and some a hair apart in time.
    std::string crowd;
    const double times[] = {0, 0.02, 0.04, 1, 1.01, 2, 3, 3.005, 4, 5, 5.01, 6};
    for (int i = 0; i < 12; ++i) {
        const double a = i < 6 ? 0.01 * i : 0.4 * (i - 5);
        crowd +=
            std::to_string(times[i]) + " " + std::to_string(std::cos(a)) + " 0 0 " + std::to_string(std::sin(a)) + "\n";
    }
    const auto svg = scratch("crowd.svg");
    const Outcome r = run("interpolate --method slerp,spline,bezier --keys - --svg '" + svg.string() +
                              "' --svg-euler euler:XYZ --show-construction 3.2",
                          crowd);
    ASSERT_EQ(r.status, 0) << r.err;
    const std::string doc = orient::test::slurp(svg);
    expect_no_overlap(doc, "crowded keys");
    EXPECT_GE(count(doc, "class=\"key-label\""), 10u);  // placed wherever there is room
}
