// Retargeting (orient/anim/retarget.hpp) on the bundled BVH clips and, when present, the shared
// real files: joint roles of every naming scheme, maps from names and from files, the identity
// onto a clip's own skeleton, bone directions kept in every pairing and on skeletons that differ
// by joint rotations, units and up axis, doubled bone lengths, and foot contacts held.
#include <orient/anim/retarget.hpp>
#include <orient/axis_angle.hpp>
#include <orient/io/bvh_animation.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "support/support.hpp"

using namespace orient;
using namespace orient::anim;
namespace fs = std::filesystem;

namespace {

struct Loaded {
    std::string name;
    io::Animation<double> animation;
    BakedClip<double> frames;
};

Loaded load(const std::string& path) {
    const auto r = io::read_bvh_file(path);
    EXPECT_TRUE(r) << path << ": " << r.error().message;
    auto a = io::to_animation<double>(r->bvh);
    EXPECT_TRUE(a) << path;
    auto f = bake(a->clip, a->bake_options(a->frame_time));
    EXPECT_TRUE(f);
    return {fs::path(path).stem().string(), std::move(a).value(), std::move(f).value()};
}

// The bundled clips with motion, and the shared real files when ../shared is there.
std::vector<std::string> clip_paths() {
    std::vector<std::string> out;
    for (const char* f : {"walk01.bvh", "cmu_walk.bvh"})
        out.push_back(std::string(ORIENT_SOURCE_DIR) + "/data/bvh/" + f);
    const fs::path shared(ORIENT_SHARED_BVH_DIR);
    if (!fs::is_directory(shared)) {
        std::printf("[orient] %s is absent: retargeting pairs only the clips in data/bvh\n", ORIENT_SHARED_BVH_DIR);
        return out;
    }
    std::vector<std::string> s;
    for (const auto& e : fs::directory_iterator(shared))
        if (e.path().extension() == ".bvh") s.push_back(e.path().string());
    std::sort(s.begin(), s.end());
    out.insert(out.end(), s.begin(), s.end());
    return out;
}

std::vector<Vec3<double>> positions(const Skeleton<double>& s, const BakedClip<double>& b, std::size_t f) {
    Pose<double> p = Pose<double>::rest(s);
    for (std::size_t j = 0; j < s.size(); ++j) {
        p.rotations[j] = b.rotation(f, j);
        p.translations[j] = b.translation(f, j);
    }
    std::vector<Transform<double>> m(s.size());
    local_to_model(s, p, m);
    std::vector<Vec3<double>> x;
    for (const auto& t : m) x.push_back(t.translation);
    return x;
}

double angle(const Vec3<double>& a, const Vec3<double>& b) { return std::atan2(norm(cross(a, b)), dot(a, b)); }

// The mapped bones (j → j2 on the source, k → k2 on the target: a mapped joint and a mapped
// child), and whether each is a bone whose direction the alignment fixes exactly whatever the
// proportions: both are parent and child, and k has no other mapped child.
struct Bone {
    std::size_t j, j2, k, k2;
    bool exact;
};

std::vector<Bone> mapped_bones(const Skeleton<double>& s, const Skeleton<double>& t, const JointMap& m) {
    std::map<std::size_t, std::size_t> partner;  // target → source
    for (const auto& [j, k] : m.pairs) partner[k] = j;
    std::vector<Bone> bones;
    for (const auto& [k2, j2] : partner) {
        const int kp = t.parent(k2), jp = s.parent(j2);
        if (kp < 0 || jp < 0 || !partner.count(std::size_t(kp)) || partner[std::size_t(kp)] != std::size_t(jp))
            continue;
        bones.push_back({std::size_t(jp), j2, std::size_t(kp), k2, false});
    }
    for (auto& b : bones) {
        std::size_t siblings = 0;
        for (const auto& [k2, j2] : partner) siblings += t.parent(k2) == int(b.k);
        b.exact = siblings == 1;
    }
    return bones;
}

struct DirectionErrors {
    double exact_max = 0, all_max = 0, all_sum = 0;
    std::size_t count = 0;
};

DirectionErrors direction_errors(const Loaded& source, const Skeleton<double>& target, const Retargeted<double>& r) {
    DirectionErrors e;
    const auto bones = mapped_bones(source.animation.skeleton, target, r.report.map);
    for (std::size_t f = 0; f < r.frames.frames; ++f) {
        const auto ps = positions(source.animation.skeleton, source.frames, f);
        const auto pt = positions(target, r.frames, f);
        for (const Bone& b : bones) {
            const Vec3<double> ds = rotate(r.report.axes, ps[b.j2] - ps[b.j]), dt = pt[b.k2] - pt[b.k];
            if (norm(ds) == 0 || norm(dt) == 0) continue;
            const double a = angle(ds, dt);
            if (b.exact) e.exact_max = std::max(e.exact_max, a);
            e.all_max = std::max(e.all_max, a);
            e.all_sum += a;
            ++e.count;
        }
    }
    return e;
}

// The skeleton of `s` in another rest pose: each joint turned by a random rotation (up to
// `angle` rad), the offsets read off in world axes (identity rest rotations, as BVH has them),
// then turned as a whole by `axes`, scaled by `scale`, and renamed by `rename`.
Skeleton<double> reposed(const Skeleton<double>& s, test::Random& rng, double max_angle, const Quat<double>& axes,
                         double scale, const std::map<std::string, std::string>& rename = {}) {
    Pose<double> p = Pose<double>::rest(s);
    for (auto& q : p.rotations) {
        Vec3<double> axis{};
        while (norm(axis) < 0.1) axis = {rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)};
        q = to_quat(AxisAngle<double>{axis / norm(axis), rng.uniform(-max_angle, max_angle)});
    }
    std::vector<Transform<double>> m(s.size());
    local_to_model(s, p, m);
    std::vector<RawJoint<double>> raw;
    for (std::size_t j = 0; j < s.size(); ++j) {
        const int parent = s.parent(j);
        const Vec3<double> o = parent < 0 ? m[j].translation : m[j].translation - m[std::size_t(parent)].translation;
        const auto it = rename.find(s.name(j));
        raw.push_back({it == rename.end() ? s.name(j) : it->second, parent, scale * rotate(axes, o)});
    }
    return *Skeleton<double>::create(raw);
}

}  // namespace

TEST(Retarget, RolesOfEveryNamingScheme) {
    const std::vector<std::pair<std::vector<std::string>, std::vector<std::string>>> cases = {
        // CMU / cgspeed
        {{"Hips", "LHipJoint", "LeftUpLeg", "LeftLeg", "LeftFoot", "LeftToeBase", "LowerBack", "Spine", "Neck1", "Head",
          "LeftShoulder", "LeftArm", "LeftForeArm", "LeftHand", "LeftFingerBase", "LeftHandIndex1", "LThumb"},
         {"hips", "", "left_upper_leg", "left_lower_leg", "left_foot", "left_toes", "spine", "spine", "neck", "head",
          "left_shoulder", "left_upper_arm", "left_lower_arm", "left_hand", "", "left_index_1", "left_thumb_1"}},
        // Mixamo, with its prefix
        {{"mixamorig:Hips", "mixamorig:Spine2", "mixamorig:RightShoulder", "mixamorig:RightArm",
          "mixamorig:RightHandThumb2", "mixamorig:RightUpLeg", "mixamorig:RightToe_End", "mixamorig:HeadTop_End"},
         {"hips", "spine", "right_shoulder", "right_upper_arm", "right_thumb_2", "right_upper_leg", "", ""}},
        // Biovision
        {{"Hips", "Chest", "LeftCollar", "LeftUpArm", "LeftLowArm", "LeftHand", "RightUpLeg", "RightLowLeg",
          "RightFoot"},
         {"hips", "spine", "left_shoulder", "left_upper_arm", "left_lower_arm", "left_hand", "right_upper_leg",
          "right_lower_leg", "right_foot"}},
        // The shared pybvh file: Collar, Shoulder, Elbow, Wrist; Hip, Knee, Ankle, Toe
        {{"Chest4", "RightCollar", "RightShoulder", "RightElbow", "RightWrist", "RightHip", "RightKnee", "RightAnkle",
          "RightToe"},
         {"spine", "right_shoulder", "right_upper_arm", "right_lower_arm", "right_hand", "right_upper_leg",
          "right_lower_leg", "right_foot", "right_toes"}},
        // 3ds Max Biped
        {{"Bip01", "Bip01 Pelvis", "Bip01 Spine1", "Bip01 L Clavicle", "Bip01 L UpperArm", "Bip01 L Forearm",
          "Bip01 L Hand", "Bip01 R Thigh", "Bip01 R Calf", "Bip01 R Foot", "Bip01 R Toe0", "Bip01 Head"},
         {"", "hips", "spine", "left_shoulder", "left_upper_arm", "left_lower_arm", "left_hand", "right_upper_leg",
          "right_lower_leg", "right_foot", "right_toes", "head"}},
        // MotionBuilder / Daz
        {{"hip", "abdomen", "lCollar", "lShldr", "lForeArm", "rThigh", "rShin", "rFoot"},
         {"hips", "spine", "left_shoulder", "left_upper_arm", "left_lower_arm", "right_upper_leg", "right_lower_leg",
          "right_foot"}},
        // H36M (17 joints)
        {{"Hip", "RHip", "RKnee", "RFoot", "Spine", "Thorax", "Neck/Nose", "Head", "LShoulder", "LElbow", "LWrist"},
         {"hips", "right_upper_leg", "right_lower_leg", "right_foot", "spine", "spine", "", "head", "left_upper_arm",
          "left_lower_arm", "left_hand"}},
        // SMPL (24 joints)
        {{"pelvis", "left_hip", "left_knee", "left_ankle", "left_foot", "spine3", "neck", "left_collar",
          "left_shoulder", "left_elbow", "left_wrist", "left_hand"},
         {"hips", "left_upper_leg", "left_lower_leg", "left_foot", "left_toes", "spine", "neck", "left_shoulder",
          "left_upper_arm", "left_lower_arm", "left_hand", ""}},
    };
    for (const auto& [names, roles] : cases) {
        const auto got = joint_roles(names);
        ASSERT_EQ(got.size(), roles.size());
        for (std::size_t i = 0; i < names.size(); ++i) EXPECT_EQ(got[i], roles[i]) << names[i];
    }
}

TEST(Retarget, MapFilesAndTheirErrors) {
    const Loaded walk = load(std::string(ORIENT_SOURCE_DIR) + "/data/bvh/walk01.bvh");
    const Loaded cmu = load(std::string(ORIENT_SOURCE_DIR) + "/data/bvh/cmu_walk.bvh");
    const auto& s = cmu.animation.skeleton;
    const auto& t = walk.animation.skeleton;
    const auto m = read_joint_map<double>(
        "# CMU onto walk01\nHips\tHips\n\nLeftUpLeg  LeftUpLeg # the thigh\n\"Spine1\" Spine1\r\n", s, t);
    ASSERT_TRUE(m) << m.error().message;
    ASSERT_EQ(m->pairs.size(), 3u);
    EXPECT_EQ(m->unmapped_target.size(), t.size() - 3);
    EXPECT_EQ(m->unmapped_source.size(), s.size() - 3);
    const auto expect_error = [&](const std::string& text, std::size_t line, std::size_t column,
                                  const std::string& what) {
        const auto r = read_joint_map<double>(text, s, t);
        ASSERT_FALSE(r) << text;
        EXPECT_EQ(r.error().line, line) << r.error().message;
        EXPECT_EQ(r.error().column, column) << r.error().message;
        EXPECT_NE(r.error().message.find(what), std::string::npos) << r.error().message;
    };
    expect_error("Hips Hips\nLeftUpLg LeftUpLeg\n", 2, 1,
                 "the source skeleton has no joint 'LeftUpLg' (did you mean 'LeftUpLeg'");
    expect_error("Hips Hipz\n", 1, 6, "the target skeleton has no joint 'Hipz'");
    expect_error("Hips Hips Spine\n", 1, 11, "found a third: 'Spine'");
    expect_error("Hips\n", 1, 2, "found one: 'Hips'");
    expect_error("Hips Hips\nSpine Hips\n", 2, 7, "the target joint 'Hips' is mapped twice");
    expect_error("\"Hips Hips\n", 1, 1, "no closing");
}

TEST(Retarget, ItsOwnSkeletonIsTheIdentity) {
    for (const std::string& path : clip_paths()) {
        const Loaded c = load(path);
        SCOPED_TRACE(c.name);
        RetargetOptions<double> o;
        o.feet = false;
        const auto r = retarget(c.animation.skeleton, c.frames, c.animation.skeleton, o);
        ASSERT_TRUE(r) << r.error().message;
        EXPECT_TRUE(r->report.map.unmapped_target.empty());
        EXPECT_EQ(r->report.scale, 1.0);
        double rot = 0, tr = 0;
        for (std::size_t f = 0; f < c.frames.frames; ++f)
            for (std::size_t j = 0; j < c.frames.joints; ++j) {
                rot = std::max(rot, angular_distance(r->frames.rotation(f, j), c.frames.rotation(f, j)));
                tr = std::max(tr,
                              norm(r->frames.translation(f, j) - c.frames.translation(f, j)) /
                                  std::max(1.0, norm(c.frames.translation(f, j))));
            }
        EXPECT_LE(rot, 1e-12);
        EXPECT_LE(tr, 1e-12);
    }
}

// Skeletons that differ from the source only by joint rotations (another rest pose), also
// renamed to Mixamo's scheme, in Z-up millimetres, or with doubled bones: every mapped bone
// keeps the source's direction; the root path scales with the bones.
TEST(Retarget, BoneDirectionsWhenRestPosesDifferByJointRotations) {
    test::Random rng(501);
    const Quat<double> z_up = to_quat(AxisAngle<double>{{1, 0, 0}, std::acos(0.0)});
    for (const std::string& path : clip_paths()) {
        const Loaded c = load(path);
        const auto& s = c.animation.skeleton;
        std::map<std::string, std::string> mixamo;
        for (std::size_t j = 0; j < s.size(); ++j) mixamo[s.name(j)] = "mixamorig:" + s.name(j);
        struct Variant {
            std::string what;
            Skeleton<double> skeleton;
            double scale;
        };
        std::vector<Variant> variants;
        variants.push_back(Variant{"reposed", reposed(s, rng, 0.6, Quat<double>::identity(), 1), 1});
        variants.push_back(
            Variant{"reposed, Mixamo names", reposed(s, rng, 0.6, Quat<double>::identity(), 1, mixamo), 1});
        variants.push_back(Variant{"reposed, Z-up, ×10 (cm → mm)", reposed(s, rng, 0.4, z_up, 10), 10});
        variants.push_back(Variant{"doubled bones", reposed(s, rng, 0, Quat<double>::identity(), 2), 2});
        for (const Variant& v : variants) {
            SCOPED_TRACE(c.name + ": " + v.what);
            RetargetOptions<double> o;
            o.feet = false;
            const auto r = retarget(s, c.frames, v.skeleton, o);
            ASSERT_TRUE(r) << r.error().message;
            EXPECT_TRUE(r->report.map.unmapped_target.empty());
            const DirectionErrors e = direction_errors(c, v.skeleton, *r);
            EXPECT_GT(e.count, 0u);
            EXPECT_LE(e.all_max, 1e-6);
            std::printf("[orient] %s, %s: %zu bone directions, largest error %.2e rad\n", c.name.c_str(),
                        v.what.c_str(), e.count, e.all_max);
            // The root path of the doubled skeleton: the source's, doubled (its ground doubles too).
            if (v.what == "doubled bones") {
                EXPECT_NEAR(r->report.scale, 2.0, 1e-12);
                double worst = 0, size = 0;
                for (std::size_t f = 0; f < c.frames.frames; ++f) {
                    const auto ps = positions(s, c.frames, f), pt = positions(v.skeleton, r->frames, f);
                    worst = std::max(worst, norm(pt[0] - 2.0 * ps[0]));
                    size = std::max(size, norm(ps[0]));
                }
                EXPECT_LE(worst, 1e-12 * size);
            }
            EXPECT_NEAR(r->report.scale, v.scale, 0.3 * v.scale);
        }
    }
}

// Every pairing of the clips: the map, the scale, and the bone directions, exact where the
// alignment fixes them (a joint with one mapped child) and reported for the rest.
TEST(Retarget, EveryPairingOfTheClips) {
    std::vector<Loaded> clips;
    for (const std::string& path : clip_paths()) clips.push_back(load(path));
    for (const Loaded& a : clips)
        for (const Loaded& b : clips) {
            if (&a == &b) continue;
            SCOPED_TRACE(a.name + " onto " + b.name);
            RetargetOptions<double> o;
            o.feet = false;
            const auto r = retarget(a.animation.skeleton, a.frames, b.animation.skeleton, o);
            ASSERT_TRUE(r) << r.error().message;
            // The hips, both legs and both arms are mapped in every pairing.
            EXPECT_GE(r->report.map.pairs.size(), 13u);
            const DirectionErrors e = direction_errors(a, b.animation.skeleton, *r);
            EXPECT_LE(e.exact_max, 1e-6);
            for (std::size_t f = 0; f < r->frames.frames; ++f)
                for (std::size_t k = 0; k < r->frames.joints; ++k) {
                    const Quat<double>& q = r->frames.rotation(f, k);
                    ASSERT_TRUE(std::isfinite(q.w) && std::abs(squared_norm(q) - 1) < 1e-12);
                }
            std::printf(
                "[orient] %s onto %s: %zu pairs, scale %.4g, bone directions: exact ones ≤ %.2e rad, all: mean %.3g, "
                "largest %.3g rad\n",
                a.name.c_str(), b.name.c_str(), r->report.map.pairs.size(), r->report.scale, e.exact_max,
                e.count ? e.all_sum / double(e.count) : 0.0, e.all_max);
        }
}

// Feet: contacts found on the walks are held on a reposed, longer-legged target; the foot
// does not skate while held, and it reaches and leaves its place without a pop.
TEST(Retarget, FootContactsAreHeld) {
    test::Random rng(502);
    for (const char* file : {"walk01.bvh", "cmu_walk.bvh"}) {
        const Loaded c = load(std::string(ORIENT_SOURCE_DIR) + "/data/bvh/" + file);
        SCOPED_TRACE(c.name);
        const Skeleton<double> t = reposed(c.animation.skeleton, rng, 0.15, Quat<double>::identity(), 1.3);
        const auto r = retarget(c.animation.skeleton, c.frames, t);
        ASSERT_TRUE(r) << r.error().message;
        ASSERT_EQ(r->report.feet.size(), 2u);
        const double h = r->report.target_hip_height;
        for (const auto& foot : r->report.feet) {
            SCOPED_TRACE(foot.target_joint);
            EXPECT_GE(foot.contacts, 2u);
            EXPECT_GT(foot.contact_frames, c.frames.frames / 5);
            EXPECT_GT(foot.skate_before_max, 0.0);
            // Held in place: the skate is rounding only (≤ 1e-9 of the hip height; 1 mm per frame
            // at a centimetre scale is 1e-3 of a 100 cm hip height).
            EXPECT_LE(foot.skate_after_max, 1e-9 * h);
            std::printf(
                "[orient] %s %s: %zu contacts, %zu frames, skate per frame before %.3g mean / %.3g max, after "
                "%.2g / %.2g (hip height %.4g)\n",
                c.name.c_str(), foot.target_joint.c_str(), foot.contacts, foot.contact_frames, foot.skate_before_mean,
                foot.skate_before_max, foot.skate_after_mean, foot.skate_after_max, h);
        }
        // No pop: from frame to frame the feet move no more than the unheld clip's feet do, but
        // for the blends' share.
        RetargetOptions<double> off;
        off.feet = false;
        const auto plain = retarget(c.animation.skeleton, c.frames, t, off);
        ASSERT_TRUE(plain);
        for (const auto& foot : r->report.feet) {
            const std::size_t k = *t.find(foot.target_joint);
            double held = 0, unheld = 0;
            for (std::size_t f = 1; f < c.frames.frames; ++f) {
                held = std::max(held, norm(positions(t, r->frames, f)[k] - positions(t, r->frames, f - 1)[k]));
                unheld =
                    std::max(unheld, norm(positions(t, plain->frames, f)[k] - positions(t, plain->frames, f - 1)[k]));
            }
            EXPECT_LE(held, 1.5 * unheld) << foot.target_joint;
            // Bone lengths stay: the IK turns joints only.
            const auto p = positions(t, r->frames, c.frames.frames / 2);
            const std::size_t knee = std::size_t(t.parent(k));
            EXPECT_NEAR(norm(p[k] - p[knee]), norm(t.rest(k).translation), 1e-9 * h);
        }
    }
}

TEST(Retarget, Errors) {
    const Loaded c = load(std::string(ORIENT_SOURCE_DIR) + "/data/bvh/walk01.bvh");
    const auto& s = c.animation.skeleton;
    RetargetOptions<double> o;
    o.source_rest.kind = RestPose<double>::Kind::frame;
    o.source_rest.frame = 1000;
    const auto r = retarget(s, c.frames, s, o);
    ASSERT_FALSE(r);
    EXPECT_NE(r.error().message.find("rest frame 1000 is out of range (the clip has 101 frames)"), std::string::npos)
        << r.error().message;
    RetargetOptions<double> none;
    none.map = JointMap{};
    EXPECT_FALSE(retarget(s, c.frames, s, none));
    RetargetOptions<double> bad;
    bad.map = JointMap{{{0, 99}}, {}, {}};
    EXPECT_FALSE(retarget(s, c.frames, s, bad));
    // The first frame as the rest pose: retargeting onto itself is still the identity.
    RetargetOptions<double> first;
    first.source_rest.kind = RestPose<double>::Kind::pose;
    first.source_rest.pose = Pose<double>::rest(s);
    first.feet = false;
    EXPECT_TRUE(retarget(s, c.frames, s, first));
}
