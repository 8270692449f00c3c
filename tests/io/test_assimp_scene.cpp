// The importer boundary (src/io/assimp_scene.hpp) on scenes built in memory
// (tests/support/ai_scene.hpp): what orient makes of each thing a scene can hold, and of the
// things no reader should hand it — pivot helpers animated or not, a bind pose, units and axes,
// several takes, zero keys, NaN keys, keys that go backwards, repeated names, a bone without a
// node, a cycle in the tree.
#include "io/assimp_scene.hpp"
#include "support/ai_scene.hpp"

#include <orient/quat.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace {

using namespace orient;
using test::Scene;

aiQuaternion about(char axis, double radians) {
    const float c = float(std::cos(radians / 2)), s = float(std::sin(radians / 2));
    return axis == 'x' ? aiQuaternion(c, s, 0, 0) : axis == 'y' ? aiQuaternion(c, 0, s, 0) : aiQuaternion(c, 0, 0, s);
}

Quat<double> quat(const aiQuaternion& q) { return Quat<double>::from_wxyz(q.w, q.x, q.y, q.z); }

// World transforms of every joint at time t.
std::vector<anim::Transform<double>> model(const io::SceneAnimation<double>& a, double t) {
    anim::Pose<double> pose = anim::Pose<double>::rest(a.skeleton);
    anim::ClipSampler<double> sampler(a.clip);
    sampler.sample(t, pose);
    std::vector<anim::Transform<double>> m(a.skeleton.size());
    anim::local_to_model(a.skeleton, pose, m);
    return m;
}

bool has(const std::vector<std::string>& warnings, const std::string& part) {
    for (const auto& w : warnings)
        if (w.find(part) != std::string::npos) return true;
    return false;
}

TEST(AssimpScene, PivotHelpersFoldIntoTheirJointAnimatedOrNot) {
    Scene s;
    aiNode* t = s.node("Arm_$AssimpFbx$_Translation", nullptr, {1, 2, 3});
    aiNode* pre = s.node("Arm_$AssimpFbx$_PreRotation", t, {}, about('z', 0.5));
    aiNode* rot = s.node("Arm_$AssimpFbx$_Rotation", pre);
    aiNode* arm = s.node("Arm", rot);
    s.node("Hand", arm, {0, 1, 0});
    s.node("Finger", arm, {0, 2, 0});  // neither a bone nor animated, nor above one: not a joint
    aiAnimation* a = s.take("wave");
    s.channel(a, "Arm_$AssimpFbx$_Rotation", {{0, about('x', 0)}, {1, about('x', 0.4)}, {3, about('x', 1.2)}});
    s.channel(a, "Hand", {{0, aiQuaternion()}});
    auto r = io::detail::animation_from_scene<double>(s.get(), {});
    ASSERT_TRUE(r) << r.error().message;
    ASSERT_EQ(r->skeleton.size(), 2u);  // Arm and Hand: no helper is a joint
    EXPECT_EQ(r->skeleton.name(0), "Arm");
    EXPECT_EQ(r->skeleton.name(1), "Hand");
    EXPECT_EQ(r->skeleton.parent(1), 0);
    // The keys keep their times (0, 1, 3: uneven), each the pre-rotation times the key.
    ASSERT_TRUE(r->clip.joint(0).rotation);
    EXPECT_EQ(r->clip.joint(0).rotation->size(), 3u);
    EXPECT_FALSE(r->take_info.key_rate);
    for (double time : {0.0, 1.0, 2.0, 3.0}) {
        const auto m = model(*r, time);
        const double angle = time <= 1 ? 0.4 * time : 0.4 + 0.4 * (time - 1);  // slerp between keys
        const Quat<double> want = quat(about('z', 0.5)) * quat(about('x', angle));
        EXPECT_LE(angular_distance(m[0].rotation, want), 2e-7) << time;
        EXPECT_LE(norm(m[0].translation - Vec3<double>{1, 2, 3}), 1e-12);
        EXPECT_LE(norm(m[1].translation - (Vec3<double>{1, 2, 3} + rotate(want, Vec3<double>{0, 1, 0}))), 1e-6);
    }
    auto info = io::detail::info_from_scene(s.get());
    ASSERT_TRUE(info);
    std::size_t folded = 0;
    for (const auto& n : info->nodes) folded += n.folded_into >= 0 ? 1u : 0u;
    EXPECT_EQ(folded, 3u);
}

TEST(AssimpScene, ABrokenHelperChainStaysANode) {
    Scene s;
    aiNode* h = s.node("Leg_$AssimpFbx$_PreRotation", nullptr, {}, about('y', 0.3));
    s.node("Foot", h);  // not "Leg": the chain leads nowhere
    aiAnimation* a = s.take("t");
    s.channel(a, "Foot", {{0, about('x', 0.1)}});
    auto r = io::detail::animation_from_scene<double>(s.get(), {});
    ASSERT_TRUE(r) << r.error().message;
    EXPECT_EQ(r->skeleton.size(), 2u);
    EXPECT_TRUE(has(r->warnings, "does not lead to a node 'Leg'"));
    // Its transform is kept: the Foot turns by both.
    const auto m = model(*r, 0);
    EXPECT_LE(angular_distance(m[1].rotation, quat(about('y', 0.3)) * quat(about('x', 0.1))), 2e-7);
}

TEST(AssimpScene, TheRestIsTheBindPoseAndUnkeyedJointsKeepTheirNodes) {
    Scene s;
    aiNode* hips = s.node("Hips", nullptr, {0, 1, 0});
    s.node("Spine", hips, {0, 0.5, 0}, about('x', 0.7));  // the node: posed; the bind pose: straight
    // Offsets: the inverse of each bone's world transform at binding (mesh at the origin).
    aiMatrix4x4 hips_bind, spine_bind;
    aiMatrix4x4::Translation(aiVector3D(0, -1, 0), hips_bind);
    aiMatrix4x4::Translation(aiVector3D(0, -1.5, 0), spine_bind);
    s.mesh({{"Hips", hips_bind}, {"Spine", spine_bind}});
    auto r = io::detail::animation_from_scene<double>(s.get(), {});
    ASSERT_TRUE(r) << r.error().message;
    EXPECT_EQ(r->rest, "bind pose");
    EXPECT_FALSE(r->take);  // no animation: the clip is the scene as it stands
    EXPECT_LE(angular_distance(r->skeleton.rest(1).rotation, Quat<double>::identity()), 1e-12);
    // Sampled, the unkeyed Spine keeps its node's rotation.
    const auto m = model(*r, 0);
    EXPECT_LE(angular_distance(m[1].rotation, quat(about('x', 0.7))), 2e-7);
}

TEST(AssimpScene, UnitsAndAxesFromFbxMetadata) {
    Scene s;
    s.meta("SourceAsset_Format", std::string("Autodesk FBX Importer"));
    s.meta("UnitScaleFactor", 2.54f);  // inches
    s.meta("UpAxis", 2), s.meta("UpAxisSign", 1), s.meta("FrontAxis", 1), s.meta("FrontAxisSign", -1);
    s.meta("CoordAxis", 0), s.meta("CoordAxisSign", 1);
    aiNode* root = s.node("Root", nullptr, {0, 0, 10});  // 10 inches up (Z)
    s.node("Tip", root, {0, 0, 5});
    s.take("t");
    s.channel(s.get().mAnimations[0], "Root", {{0, about('z', 0.0)}, {1, about('z', 1.0)}});
    s.channel(s.get().mAnimations[0], "Tip", {{0, aiQuaternion()}});
    io::SceneReadOptions o;
    o.metres_per_unit = 1;
    auto r = io::detail::animation_from_scene<double>(s.get(), o);
    ASSERT_TRUE(r) << r.error().message;
    EXPECT_EQ(r->metres_per_unit, 1.0);
    const auto m = model(*r, 1);
    EXPECT_LE(norm(m[0].translation - Vec3<double>{0, 0.254, 0}), 1e-7);  // Y up, metres
    EXPECT_LE(norm(m[1].translation - Vec3<double>{0, 0.381, 0}), 1e-7);
    // The turn about the file's up (Z) is a turn about Y, after the turn of the file's axes.
    const Quat<double> axes = Quat<double>::from_wxyz(std::sqrt(0.5), -std::sqrt(0.5), 0, 0);  // Z up → Y up
    EXPECT_LE(angular_distance(m[0].rotation, quat(about('y', 1.0)) * axes), 2e-7);
    o.up = io::SceneUp::z;
    auto z = io::detail::animation_from_scene<double>(s.get(), o);
    ASSERT_TRUE(z);
    EXPECT_LE(norm(model(*z, 1)[1].translation - Vec3<double>{0, 0, 0.381}), 1e-7);
    o.up = io::SceneUp::file;
    o.metres_per_unit.reset();
    auto f = io::detail::animation_from_scene<double>(s.get(), o);
    ASSERT_TRUE(f);
    ASSERT_TRUE(f->metres_per_unit);
    EXPECT_NEAR(*f->metres_per_unit, 0.0254, 1e-9);  // the file's float 2.54 cm
    EXPECT_LE(norm(model(*f, 1)[1].translation - Vec3<double>{0, 0, 15}), 1e-9);
}

TEST(AssimpScene, TakesByNameOrIndex) {
    Scene s;
    s.node("J");
    s.channel(s.take("idle", 30), "J", {{0, about('x', 0.1)}, {30, about('x', 0.2)}});
    s.channel(s.take("run", 30), "J", {{15, about('y', 0.1)}, {45, about('y', 0.3)}, {75, about('y', 0.5)}});
    io::SceneReadOptions o;
    o.take = "run";
    auto run = io::detail::animation_from_scene<double>(s.get(), o);
    ASSERT_TRUE(run) << run.error().message;
    EXPECT_EQ(run->take, 1u);
    EXPECT_DOUBLE_EQ(run->take_info.start, 0.5);  // 15 ticks at 30 per second: the clip's 0
    EXPECT_DOUBLE_EQ(run->clip.duration(), 2);
    ASSERT_TRUE(run->take_info.key_rate);
    EXPECT_DOUBLE_EQ(*run->take_info.key_rate, 1);
    EXPECT_LE(angular_distance(model(*run, 0)[0].rotation, quat(about('y', 0.1))), 2e-7);
    o.take = "0";
    EXPECT_EQ(io::detail::animation_from_scene<double>(s.get(), o)->take, 0u);
    o.take = "walk";
    auto missing = io::detail::animation_from_scene<double>(s.get(), o);
    ASSERT_FALSE(missing);
    EXPECT_NE(missing.error().message.find("no take 'walk': the file has 2 takes (0 'idle', 1 'run')"),
              std::string::npos)
        << missing.error().message;
}

TEST(AssimpScene, BadKeysAreErrorsNamingTheChannelAndKey) {
    const double nan = std::nan("");
    struct Case {
        std::vector<std::pair<double, aiQuaternion>> rotations;
        std::vector<std::pair<double, aiVector3D>> positions;
        std::string message;
    };
    const std::vector<Case> cases = {
        {{{0, about('x', 0)}, {1, aiQuaternion(float(nan), 0, 0, 0)}}, {}, "rotation: key 1 is not a rotation"},
        {{{0, aiQuaternion(0, 0, 0, 0)}}, {}, "rotation: key 0 is not a rotation (a quaternion of norm 0)"},
        {{{0, about('x', 0)}, {nan, about('x', 1)}}, {}, "rotation: key 1 has a time that is not finite"},
        {{{2, about('x', 0)}, {1, about('x', 1)}}, {}, "rotation: key 1 at 1 ticks comes before the key before it"},
        {{}, {{0, {0, 0, 0}}, {1, {float(nan), 0, 0}}}, "position: key 1 is not finite"},
        {{}, {{0, {0, 0, 0}}, {1, {float(INFINITY), 0, 0}}}, "position: key 1 is not finite"},
    };
    for (const Case& c : cases) {
        Scene s;
        s.node("J");
        s.channel(s.take("t"), "J", c.rotations, c.positions);
        auto r = io::detail::animation_from_scene<float>(s.get(), {});
        ASSERT_FALSE(r) << c.message;
        EXPECT_NE(r.error().message.find("take 0, channel 'J' " + c.message), std::string::npos) << r.error().message;
    }
}

TEST(AssimpScene, EdgesAreWarningsOrErrorsNeverGarbage) {
    {  // a channel with no keys, a channel for no node, a bone with no node
        Scene s;
        s.node("J");
        aiAnimation* a = s.take("t");
        s.channel(a, "J", {});
        s.channel(a, "Ghost", {{0, about('x', 1)}});
        aiMatrix4x4 id;
        s.mesh({{"Nobody", id}, {"J", id}});
        auto r = io::detail::animation_from_scene<double>(s.get(), {});
        ASSERT_TRUE(r) << r.error().message;
        EXPECT_TRUE(has(r->warnings, "channel 'J' has no keys"));
        EXPECT_TRUE(has(r->warnings, "channel 'Ghost' animates no node"));
        EXPECT_TRUE(has(r->warnings, "bone 'Nobody' has no node"));
        EXPECT_EQ(r->skeleton.size(), 1u);
        EXPECT_EQ(r->clip.duration(), 0.0);
    }
    {  // repeated names: the second made unique, channels go to the first
        Scene s;
        aiNode* a = s.node("A");
        aiNode* again = s.node("A", a, {0, 1, 0});
        s.node("C", again);
        aiAnimation* t = s.take("t");
        s.channel(t, "A", {{0, about('z', 0.2)}});
        s.channel(t, "C", {{0, about('z', 0.2)}});
        auto r = io::detail::animation_from_scene<double>(s.get(), {});
        ASSERT_TRUE(r) << r.error().message;
        EXPECT_TRUE(has(r->warnings, "several nodes are named 'A'"));
        ASSERT_EQ(r->skeleton.size(), 3u);
        EXPECT_EQ(r->skeleton.name(0), "A");
        EXPECT_EQ(r->skeleton.name(1), "A#2");
        EXPECT_TRUE(r->clip.joint(0).rotation || r->skeleton.rest(0).rotation != Quat<double>::identity());
    }
    {  // a cycle in the tree
        Scene s;
        aiNode* a = s.node("A");
        aiNode* b = s.node("B", a);
        s.loop(b, a);
        s.channel(s.take("t"), "B", {{0, about('z', 0.2)}});
        auto r = io::detail::animation_from_scene<double>(s.get(), {});
        ASSERT_FALSE(r);
        EXPECT_NE(r.error().message.find("reached twice"), std::string::npos) << r.error().message;
        EXPECT_FALSE(io::detail::info_from_scene(s.get()));
    }
    {  // no skeleton at all
        Scene s;
        s.node("Mesh");
        auto r = io::detail::animation_from_scene<double>(s.get(), {});
        ASSERT_FALSE(r);
        EXPECT_NE(r.error().message.find("no skeleton"), std::string::npos);
    }
    {  // a unit asked of a file that does not say its own
        Scene s;
        s.node("J");
        s.channel(s.take("t"), "J", {{0, about('z', 0.2)}});
        io::SceneReadOptions o;
        o.metres_per_unit = 0.01;
        auto r = io::detail::animation_from_scene<double>(s.get(), o);
        ASSERT_FALSE(r);
        EXPECT_NE(r.error().message.find("does not say its unit"), std::string::npos);
    }
    {  // lengths that overflow a float
        Scene s;
        s.node("J", nullptr, {3e38f, 0, 0});
        s.channel(s.take("t"), "J", {{0, about('z', 0.2)}}, {{0, {3e38f, 0, 0}}});
        s.meta("SourceAsset_Format", std::string("Autodesk FBX Importer"));
        s.meta("UnitScaleFactor", 1e6f);
        io::SceneReadOptions o;
        o.metres_per_unit = 1e-3;
        auto r = io::detail::animation_from_scene<float>(s.get(), o);
        EXPECT_FALSE(r);
    }
}

}  // namespace
