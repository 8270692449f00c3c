// Other tools' conventions on the command line (docs/conventions.md, "Other tools'
// conventions"): each checked against that tool's own formula, written out here from its
// documentation, or against the tool itself where it is a test dependency (GLM, Eigen;
// three.js is checked in the browser test, web/tests/browser.test.mjs).
#include "cli_support.hpp"

#include <Eigen/Geometry>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <random>
#include <string>

namespace {

using orient::test::numbers;
using orient::test::run;

constexpr double deg = std::numbers::pi / 180;
struct Mat {
    double a[3][3] = {};
};

Mat mul(const Mat& a, const Mat& b) {
    Mat c;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            for (int k = 0; k < 3; ++k) c.a[i][j] += a.a[i][k] * b.a[k][j];
    return c;
}

// The right-handed rotation by `t` radians about axis 0, 1 or 2 (column vectors).
Mat elementary(int axis, double t) {
    const double c = std::cos(t), s = std::sin(t);
    const int i = (axis + 1) % 3, j = (axis + 2) % 3;
    Mat m;
    m.a[axis][axis] = 1;
    m.a[i][i] = c, m.a[i][j] = -s, m.a[j][i] = s, m.a[j][j] = c;
    return m;
}

std::string args3(double a, double b, double c) {
    return std::to_string(a) + " " + std::to_string(b) + " " + std::to_string(c);
}

// Random numbers in [lo, hi) with six decimals, so that the command line reads exactly them.
struct Angles {
    std::mt19937 rng{20261218};
    double operator()(double lo, double hi) {
        return std::stod(std::to_string(std::uniform_real_distribution<double>(lo, hi)(rng)));
    }
};

}  // namespace

// ROS (tf2's Quaternion::setRPY): roll about the fixed x, then pitch about the fixed y, then yaw
// about the fixed z; x = sr·cp·cy − cr·sp·sy, y = cr·sp·cy + sr·cp·sy, z = cr·cp·sy − sr·sp·cy,
// w = cr·cp·cy + sr·sp·sy with the half angles' sines and cosines.
TEST(CliConventions, RosRollPitchYawIsSetRpy) {
    Angles angle;
    for (int n = 0; n < 50; ++n) {
        const double roll = angle(-3, 3), pitch = angle(-1.5, 1.5), yaw = angle(-3, 3);
        const auto v = numbers(run("convert --from ros:rpy --to xyzw,ros:rpy -- " + args3(roll, pitch, yaw)).out);
        ASSERT_EQ(v.size(), 7u);
        const double cr = std::cos(roll / 2), sr = std::sin(roll / 2), cp = std::cos(pitch / 2),
                     sp = std::sin(pitch / 2), cy = std::cos(yaw / 2), sy = std::sin(yaw / 2);
        const double q[] = {sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy, cr * cp * sy - sr * sp * cy,
                            cr * cp * cy + sr * sp * sy};
        const double sign = q[3] * v[3] < 0 ? -1 : 1;
        for (std::size_t i = 0; i < 4; ++i) EXPECT_NEAR(v[i], sign * q[i], 1e-15) << n;
        EXPECT_NEAR(v[4], roll, 1e-13);
        EXPECT_NEAR(v[5], pitch, 1e-13);
        EXPECT_NEAR(v[6], yaw, 1e-13);
    }
    // The worked number of docs/conventions.md.
    EXPECT_EQ(run("convert --from ros:rpy --to ros:rpy,euler:xyz --degrees 10 20 30").out,
              run("convert --from euler:xyz --to ros:rpy,euler:xyz --degrees 10 20 30").out);
}

// Aerospace 3-2-1 (yaw ψ about z, pitch θ about the new y, roll φ about the newest x): the
// body-to-NED matrix Rz(ψ)·Ry(θ)·Rx(φ), whose bottom row is (−sin θ, cos θ sin φ, cos θ cos φ).
TEST(CliConventions, AerospaceIsYawPitchRoll321) {
    Angles angle;
    for (int n = 0; n < 50; ++n) {
        const double y = angle(-3, 3), p = angle(-1.5, 1.5), f = angle(-3, 3);  // yaw, pitch, roll
        const auto m = numbers(run("convert --from aerospace --to matrix -- " + args3(y, p, f)).out);
        ASSERT_EQ(m.size(), 9u);
        const Mat want = mul(mul(elementary(2, y), elementary(1, p)), elementary(0, f));
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) EXPECT_NEAR(m[std::size_t(3 * i + j)], want.a[i][j], 1e-15);
        EXPECT_NEAR(m[6], -std::sin(p), 1e-15);
        EXPECT_NEAR(m[7], std::cos(p) * std::sin(f), 1e-15);
    }
}

// Blender's rotation modes and Maya's rotate orders: the angles stored per axis (x, y, z), the
// rotations applied in the order named about the parent's axes: 'XYZ' (Blender) and xyz (Maya)
// are Rz(z)·Ry(y)·Rx(x).
TEST(CliConventions, BlenderAndMayaOrdersApplyTheNamedAxesFirstToLast) {
    Angles angle;
    for (const char* order : {"XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"}) {
        const std::string lower = {char(order[0] | 0x20), char(order[1] | 0x20), char(order[2] | 0x20)};
        double a[3] = {angle(-3, 3), angle(-3, 3), angle(-3, 3)};  // about x, y, z
        a[order[1] - 'X'] = angle(-1.5, 1.5);  // the middle rotation's, within ±90°
        const double x = a[0], y = a[1], z = a[2];
        const double by_axis[3] = {x, y, z};
        // First applied = rightmost.
        Mat want = elementary(order[0] - 'X', by_axis[order[0] - 'X']);
        want = mul(elementary(order[1] - 'X', by_axis[order[1] - 'X']), want);
        want = mul(elementary(order[2] - 'X', by_axis[order[2] - 'X']), want);
        for (const std::string& rep : {std::string("blender:") + order, "maya:" + lower}) {
            const auto r = run("convert --from " + rep + " --to matrix," + rep + " -- " + args3(a[0], a[1], a[2]));
            ASSERT_EQ(r.status, 0) << rep << r.err;
            const auto m = numbers(r.out);
            ASSERT_EQ(m.size(), 12u);
            for (int i = 0; i < 3; ++i)
                for (int j = 0; j < 3; ++j) EXPECT_NEAR(m[std::size_t(3 * i + j)], want.a[i][j], 1e-15) << rep;
            // Back to the same per-axis angles (the middle rotation's is within ±90°).
            EXPECT_NEAR(m[9], x, 1e-12) << rep;
            EXPECT_NEAR(m[10], y, 1e-12) << rep;
            EXPECT_NEAR(m[11], z, 1e-12) << rep;
        }
    }
}

// GLM's and Eigen's quaternions as they lie in memory: x, y, z, w (glm::value_ptr of a dquat,
// GLM ≥ 0.9.9 without GLM_FORCE_QUAT_DATA_WXYZ; Eigen's coeffs()), although both constructors
// take w first.
TEST(CliConventions, GlmAndEigenAreTheirMemoryOrder) {
    Angles angle;
    for (int n = 0; n < 20; ++n) {
        const double axis[3] = {angle(-1, 1), angle(-1, 1), angle(-1, 1)}, t = angle(0.1, 3);
        const std::string aa = args3(axis[0], axis[1], axis[2]) + " " + std::to_string(t);
        const double x = axis[0], y = axis[1], z = axis[2], tt = t;
        const glm::dquat g = glm::angleAxis(tt, glm::normalize(glm::dvec3(x, y, z)));
        const Eigen::Quaterniond e(Eigen::AngleAxisd(tt, Eigen::Vector3d(x, y, z).normalized()));
        const auto r = run("convert --from axis-angle --to glm,eigen -- " + aa);
        ASSERT_EQ(r.status, 0) << r.err;
        const auto v = numbers(r.out);
        ASSERT_EQ(v.size(), 8u);
        for (std::size_t i = 0; i < 4; ++i) {
            EXPECT_NEAR(v[i], glm::value_ptr(g)[i], 1e-15);
            EXPECT_NEAR(v[4 + i], e.coeffs()[Eigen::Index(i)], 1e-15);
        }
        // And read back in that order.
        const auto back = run("convert --from glm --to eigen -- " + std::to_string(v[0]) + " " + std::to_string(v[1]) +
                              " " + std::to_string(v[2]) + " " + std::to_string(v[3]));
        EXPECT_EQ(numbers(back.out).size(), 4u);
    }
}

namespace {
// Quaternions (w, x, y, z) as the left-handed engines compute them: the Hamilton product and
// q v q*, the same arithmetic whatever the handedness of the numbers' frame.
using Q = std::array<double, 4>;
Q qmul(const Q& a, const Q& b) {
    return {
        a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3], a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
        a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1], a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0]};
}
std::array<double, 3> qrot(const Q& q, const std::array<double, 3>& v) {
    const Q r = qmul(qmul(q, {0, v[0], v[1], v[2]}), {q[0], -q[1], -q[2], -q[3]});
    return {r[1], r[2], r[3]};
}
Q angle_axis(double degrees, int axis) {
    Q q{std::cos(degrees * deg / 2), 0, 0, 0};
    q[std::size_t(axis + 1)] = std::sin(degrees * deg / 2);
    return q;
}

// `orient convert --from REP --to matrix` applied to v.
std::array<double, 3> orient_rotates(const std::string& rep, const double (&a)[3], const std::array<double, 3>& v) {
    const auto m = numbers(run("convert --from " + rep + " --to matrix --degrees -- " + args3(a[0], a[1], a[2])).out);
    std::array<double, 3> out{};
    for (std::size_t i = 0; i < 3 && m.size() == 9; ++i)
        out[i] = m[3 * i] * v[0] + m[3 * i + 1] * v[1] + m[3 * i + 2] * v[2];
    return out;
}
}  // namespace

// Unity: Quaternion.Euler(x, y, z) "rotates z degrees around the z axis, x degrees around the x
// axis, and y degrees around the y axis", Qy·Qx·Qz, in Unity's left-handed frame (x right, y up,
// z forward). orient's frame is that one with z mirrored: what Unity does to a vector, orient's
// rotation does to the mirrored vector.
TEST(CliConventions, UnityIsQuaternionEulerInAMirroredFrame) {
    Angles angle;
    for (int n = 0; n < 30; ++n) {
        const double a[3] = {angle(-80, 80), angle(-180, 180), angle(-180, 180)};  // x, y, z in degrees
        const Q q = qmul(qmul(angle_axis(a[1], 1), angle_axis(a[0], 0)), angle_axis(a[2], 2));
        const std::array<double, 3> v{angle(-1, 1), angle(-1, 1), angle(-1, 1)};
        const auto unity = qrot(q, v);
        const auto mine = orient_rotates("unity", a, {v[0], v[1], -v[2]});
        EXPECT_NEAR(mine[0], unity[0], 1e-12);
        EXPECT_NEAR(mine[1], unity[1], 1e-12);
        EXPECT_NEAR(mine[2], -unity[2], 1e-12);
        const auto back = numbers(run("convert --from unity --to unity --degrees -- " + args3(a[0], a[1], a[2])).out);
        for (std::size_t i = 0; i < 3; ++i) EXPECT_NEAR(back.at(i), a[i], 1e-9);
    }
    // Turning right (y +90°) takes forward to right: in orient's frame, −z to +x.
    const auto m = numbers(run("convert --from unity --to matrix --degrees 0 90 0").out);
    EXPECT_NEAR(-m.at(2), 1, 1e-15);  // column z of R, negated: R·(0, 0, −1) = (1, 0, 0)
}

// Unreal: FRotator(pitch, yaw, roll)'s quaternion (FRotator::Quaternion: with the half angles'
// sines and cosines, X = cr·sp·sy − sr·cp·cy, Y = −cr·sp·cy − sr·cp·sy, Z = cr·cp·sy − sr·sp·cy,
// W = cr·cp·cy + sr·sp·sy) in Unreal's left-handed frame (x forward, y right, z up). orient's
// frame is that one with y mirrored (x forward, y left, z up, as ROS).
TEST(CliConventions, UnrealIsFRotatorInAMirroredFrame) {
    Angles angle;
    for (int n = 0; n < 30; ++n) {
        const double a[3] = {angle(-80, 80), angle(-180, 180), angle(-180, 180)};  // pitch, yaw, roll in degrees
        const double sp = std::sin(a[0] * deg / 2), cp = std::cos(a[0] * deg / 2), sy = std::sin(a[1] * deg / 2),
                     cy = std::cos(a[1] * deg / 2), sr = std::sin(a[2] * deg / 2), cr = std::cos(a[2] * deg / 2);
        const Q q{cr * cp * cy + sr * sp * sy, cr * sp * sy - sr * cp * cy, -cr * sp * cy - sr * cp * sy,
                  cr * cp * sy - sr * sp * cy};
        const std::array<double, 3> v{angle(-1, 1), angle(-1, 1), angle(-1, 1)};
        const auto unreal = qrot(q, v);
        const auto mine = orient_rotates("unreal", a, {v[0], -v[1], v[2]});
        EXPECT_NEAR(mine[0], unreal[0], 1e-12);
        EXPECT_NEAR(mine[1], -unreal[1], 1e-12);
        EXPECT_NEAR(mine[2], unreal[2], 1e-12);
        const auto back = numbers(run("convert --from unreal --to unreal --degrees -- " + args3(a[0], a[1], a[2])).out);
        for (std::size_t i = 0; i < 3; ++i) EXPECT_NEAR(back.at(i), a[i], 1e-9);
    }
    // Yaw +90° turns right: forward (x) to right, which is −y in orient's frame; ROS calls it yaw −90°.
    EXPECT_EQ(run("convert --from unreal --to ros:rpy --degrees --precision 12 0 90 0").out, "0 0 -90\n");
}

TEST(CliConventions, NamesAreCheckedAndHeadersUseTheToolsWords) {
    EXPECT_EQ(run("convert --from wxyz --to ros:rpy,threejs:ZYX --header", "h\n").out, "roll pitch yaw x y z\n");
    EXPECT_EQ(run("convert --from wxyz --to aerospace,eigen --header", "h\n").out, "yaw pitch roll x y z w\n");
    EXPECT_EQ(run("convert --from wxyz --to unreal --header", "h\n").out, "pitch yaw roll\n");
    // Names two outputs share are qualified by the outputs' names.
    EXPECT_EQ(run("convert --from wxyz --to ros:rpy,aerospace --header", "h\n").out,
              "ros:rpy.roll ros:rpy.pitch ros:rpy.yaw aerospace.yaw aerospace.pitch aerospace.roll\n");
    for (const char* bad : {"threejs:xyz", "threejs:XYX", "blender:XY", "maya:XYZ", "ros:ypr", "unity3d"}) {
        const auto r = run(std::string("convert --from ") + bad + " --to wxyz 0 0 0");
        EXPECT_EQ(r.status, 2) << bad;
        EXPECT_NE(r.err.find("--from: error: "), std::string::npos) << bad << ": " << r.err;
    }
}
