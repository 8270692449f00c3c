// Other tools' conventions in the library (orient/conventions.hpp). Each tool's formula is
// checked through the CLI in tests/cli/test_conventions.cpp (which now runs this code); here:
// the named calls are the parsed conventions, every convention goes there and back, Unity's
// and Unreal's engine formulas written out, and the left-handed mirror applied to vectors.
#include "support/support.hpp"

#include <orient/conventions.hpp>

#include <gtest/gtest.h>

#include <numbers>

using namespace orient;
using namespace orient::conventions;
using orient::test::eps;

namespace {
// Rotation by t about axis 0, 1, 2 (right-handed, in whatever frame the numbers are).
Quat<double> about(int axis, double t) {
    double v[3] = {0, 0, 0};
    v[axis] = std::sin(t / 2);
    return Quat<double>::from_wxyz(std::cos(t / 2), v[0], v[1], v[2]);
}
double distance(const Quat<double>& a, const Quat<double>& b) { return angular_distance(a, b); }
}  // namespace

TEST(Conventions, EveryNameParsesAndGoesThereAndBack) {
    test::Random rng(28);
    std::vector<std::string> names = {"ros:rpy", "aerospace", "unity", "unreal", "glm", "eigen"};
    for (const char* o : {"XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"}) {
        const std::string lower = {char(o[0] | 0x20), char(o[1] | 0x20), char(o[2] | 0x20)};
        names.push_back(std::string("threejs:") + o), names.push_back(std::string("blender:") + o);
        names.push_back("maya:" + lower);
    }
    for (const std::string& name : names) {
        const auto t = tool_convention(name);
        ASSERT_TRUE(t) << name;
        EXPECT_EQ(t->name, name);
        if (t->kind == ToolKind::xyzw) {
            EXPECT_EQ(t->count(), 4u);
            continue;
        }
        EXPECT_EQ(t->count(), 3u);
        for (int n = 0; n < 100; ++n) {
            const auto q = rng.unit_quat<double>();
            const auto a = to_tool(*t, q);
            EXPECT_FALSE(a.gimbal_lock);
            EXPECT_LE(distance(from_tool(*t, a.angles), q), 8 * eps<double>) << name;
        }
    }
    for (const char* bad : {"threejs:xyz", "maya:XYZ", "blender:XYX", "unity:", "ros", ""}) {
        const auto t = tool_convention(bad);
        ASSERT_FALSE(t) << bad;
        EXPECT_NE(t.error().message.find(bad), std::string::npos) << t.error().message;
    }
    EXPECT_NE(tool_convention("maya:XYZ").error().message.find("in small letters, such as maya:xyz"),
              std::string::npos);
    for (const std::string_view e : tool_convention_examples()) EXPECT_TRUE(tool_convention(e)) << e;
}

TEST(Conventions, NamedCallsAreTheirParsedConventions) {
    test::Random rng(281);
    const RotateOrder orders[] = {RotateOrder::xyz, RotateOrder::xzy, RotateOrder::yxz,
                                  RotateOrder::yzx, RotateOrder::zxy, RotateOrder::zyx};
    const char* spelled[] = {"XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"};
    for (int n = 0; n < 50; ++n) {
        const double a = rng.angle<double>(), b = rng.uniform(-1.5, 1.5), c = rng.angle<double>();
        const auto q = rng.unit_quat<double>();
        const auto same = [&](const Quat<double>& got, const char* name, std::array<double, 3> v) {
            EXPECT_EQ(got, from_tool(tool_convention(name).value(), v)) << name;
        };
        const auto same_angles = [&](const ToolAngles<double>& got, const char* name) {
            EXPECT_EQ(got.angles, to_tool(tool_convention(name).value(), q).angles) << name;
        };
        same(from_ros_rpy(a, b, c), "ros:rpy", {a, b, c});
        same_angles(to_ros_rpy(q), "ros:rpy");
        same(from_aerospace(a, b, c), "aerospace", {a, b, c});
        same_angles(to_aerospace(q), "aerospace");
        same(from_unity(a, b, c), "unity", {a, b, c});
        same_angles(to_unity(q), "unity");
        same(from_unreal(a, b, c), "unreal", {a, b, c});
        same_angles(to_unreal(q), "unreal");
        for (std::size_t k = 0; k < 6; ++k) {
            const std::string lower = {char(spelled[k][0] | 0x20), char(spelled[k][1] | 0x20),
                                       char(spelled[k][2] | 0x20)};
            const std::string three = std::string("threejs:") + spelled[k], blend = std::string("blender:") + spelled[k],
                              maya = "maya:" + lower;
            same(from_threejs(orders[k], a, b, c), three.c_str(), {a, b, c});
            same_angles(to_threejs(orders[k], q), three.c_str());
            same(from_blender(orders[k], a, b, c), blend.c_str(), {a, b, c});
            same_angles(to_blender(orders[k], q), blend.c_str());
            same(from_maya(orders[k], a, b, c), maya.c_str(), {a, b, c});
            same_angles(to_maya(orders[k], q), maya.c_str());
        }
        // Maya's and Blender's "XYZ" is orient's extrinsic xyz; three.js's is intrinsic XYZ.
        EXPECT_LE(distance(from_maya(RotateOrder::xyz, a, b, c), to_quat(EulerAngles<double>{{a, b, c}, extrinsic::xyz})),
                  2 * eps<double>);
        EXPECT_LE(distance(from_threejs(RotateOrder::xyz, a, b, c),
                           to_quat(EulerAngles<double>{{a, b, c}, intrinsic::XYZ})),
                  2 * eps<double>);
    }
    // float too.
    EXPECT_LE(angular_distance(from_unity(0.1f, 0.2f, 0.3f),
                               Quat<float>::from_xyzw(float(from_unity(0.1, 0.2, 0.3).x), float(from_unity(0.1, 0.2, 0.3).y),
                                                      float(from_unity(0.1, 0.2, 0.3).z), float(from_unity(0.1, 0.2, 0.3).w))),
              4 * eps<float>);
}

TEST(Conventions, EnginesRotateTheMirroredVectorAsTheyRotateTheirOwn) {
    // Unity's Quaternion.Euler(x, y, z) is Qy·Qx·Qz in its own numbers; Unreal's
    // FRotator(pitch, yaw, roll).Quaternion() is, with half angles, x = cr·sp·sy − sr·cp·cy,
    // y = −cr·sp·cy − sr·cp·sy, z = cr·cp·sy − sr·sp·cy, w = cr·cp·cy + sr·sp·sy. What either does
    // to an engine vector, orient's rotation does to the mirrored vector.
    test::Random rng(282);
    for (int n = 0; n < 100; ++n) {
        const double x = rng.angle<double>(), y = rng.uniform(-1.5, 1.5), z = rng.angle<double>();
        const Quat<double> unity_q = about(1, y) * about(0, x) * about(2, z);
        EXPECT_LE(distance(from_unity(x, y, z), to_orient(Engine::unity, unity_q)), 4 * eps<double>);
        const double p = y, yw = x, r = z;
        const double cp = std::cos(p / 2), sp = std::sin(p / 2), cy = std::cos(yw / 2), sy = std::sin(yw / 2),
                     cr = std::cos(r / 2), sr = std::sin(r / 2);
        const auto unreal_q = Quat<double>::from_xyzw(cr * sp * sy - sr * cp * cy, -cr * sp * cy - sr * cp * sy,
                                                      cr * cp * sy - sr * sp * cy, cr * cp * cy + sr * sp * sy);
        EXPECT_LE(distance(from_unreal(p, yw, r), to_orient(Engine::unreal, unreal_q)), 4 * eps<double>);
        const auto v = rng.unit_vec<double>();
        for (const auto& [engine, q] : {std::pair{Engine::unity, unity_q}, std::pair{Engine::unreal, unreal_q}}) {
            const Vec3<double> theirs = to_orient(engine, q * v), ours = to_orient(engine, q) * to_orient(engine, v);
            EXPECT_LE(norm(theirs - ours), 4 * eps<double>);
            EXPECT_EQ(from_orient(engine, to_orient(engine, q)), q);
            EXPECT_EQ(from_orient(engine, to_orient(engine, v)), v);
        }
    }
    // Turning right is +90° of yaw in both engines, and a negative turn about orient's up axis.
    const double quarter = std::numbers::pi / 2;
    EXPECT_LE(distance(from_unity(0.0, quarter, 0.0), about(1, -quarter)), 4 * eps<double>);
    EXPECT_LE(distance(from_unreal(0.0, quarter, 0.0), about(2, -quarter)), 4 * eps<double>);
    EXPECT_TRUE(to_unity(about(0, quarter)).gimbal_lock);  // x is Unity's middle axis
}
