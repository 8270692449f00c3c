// FBX and Collada through assimp (orient/io/assimp.hpp): the fixtures in data/fbx, made by
// Blender 3.4 from BVH clips (data/fbx/make_fixtures.py), against the BVH they were made from.
#include <orient/io/assimp.hpp>
#include <orient/io/bvh_animation.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using namespace orient;

std::string data(const std::string& f) { return std::string(ORIENT_SOURCE_DIR) + "/data/" + f; }

// World positions of every joint at time t.
std::vector<Vec3<double>> world(const anim::Skeleton<double>& s, const anim::Clip<double>& c, double t) {
    anim::Pose<double> pose = anim::Pose<double>::rest(s);
    anim::ClipSampler<double> sampler(c);
    sampler.sample(t, pose);
    std::vector<anim::Transform<double>> m(s.size());
    anim::local_to_model(s, pose, m);
    std::vector<Vec3<double>> p;
    for (const auto& x : m) p.push_back(x.translation);
    return p;
}

struct Fixture {
    std::string file;  // in data/fbx
    std::string bvh;  // the clip it was made from
};

std::vector<Fixture> fixtures() {
    const std::string shared = std::string(ORIENT_SHARED_BVH_DIR) + "/";
    return {{"walk01.fbx", data("bvh/walk01.bvh")},
            {"walk01.dae", data("bvh/walk01.bvh")},
            {"cmu_walk.fbx", data("bvh/cmu_walk.bvh")},
            {"pybvh_test2.fbx", shared + "pybvh__bvh_test2.bvh"},
            {"pybvh_test2.dae", shared + "pybvh__bvh_test2.bvh"}};
}

TEST(Assimp, FixturesMatchTheirBvhAtEveryFrame) {
    for (const Fixture& f : fixtures()) {
        SCOPED_TRACE(f.file);
        if (!fs::exists(f.bvh)) {
            std::printf("[orient] %s is absent: %s is not compared with it\n", f.bvh.c_str(), f.file.c_str());
            continue;
        }
        auto bvh = io::read_bvh_file(f.bvh);
        ASSERT_TRUE(bvh) << bvh.error().message;
        const io::Bvh& file = bvh->bvh;
        auto ref = io::to_animation<double>(file);
        ASSERT_TRUE(ref);
        io::SceneReadOptions o;
        o.metres_per_unit = 1;  // Blender read one BVH unit as a metre
        auto got = io::read_scene<double>(data("fbx/" + f.file), o);
        ASSERT_TRUE(got) << got.error().message;
        for (const auto& w : got->warnings) std::printf("[orient] %s: %s\n", f.file.c_str(), w.c_str());
        const std::size_t frames = file.frames;
        // Joints by name.
        std::vector<std::pair<std::size_t, std::size_t>> pairs;
        for (std::size_t j = 0; j < ref->skeleton.size(); ++j) {
            const auto k = got->skeleton.find(ref->skeleton.name(j));
            ASSERT_TRUE(k) << ref->skeleton.name(j);
            pairs.push_back({j, *k});
        }
        // Size: the rest pose's extent.
        double size = 0;
        {
            const auto p = world(ref->skeleton, ref->clip, 0);
            for (const auto& a : p)
                for (const auto& b : p) size = std::max(size, norm(a - b));
        }
        // What float32 storage allows: each stored number is rounded by up to 2⁻²⁴ of itself, and
        // a joint's position is a sum over its chain of rotated offsets (rotations rounded too),
        // so its error is of the order of 2⁻²⁴ · depth · (|root position| + chain length).
        double reach = 0;  // the largest |root position| + chain length
        std::size_t depth = 0;
        {
            std::vector<double> chain(ref->skeleton.size(), 0);
            std::vector<std::size_t> level(ref->skeleton.size(), 1);
            for (std::size_t j = 0; j < ref->skeleton.size(); ++j) {
                const int p = ref->skeleton.parent(j);
                chain[j] = norm(ref->skeleton.rest(j).translation) + (p >= 0 ? chain[std::size_t(p)] : 0);
                level[j] = p >= 0 ? level[std::size_t(p)] + 1 : 1;
                depth = std::max(depth, level[j]);
            }
            double root = 0;
            for (std::size_t k = 0; k < frames; ++k)
                root = std::max(root, norm(world(ref->skeleton, ref->clip, double(k) * file.frame_time)[0]));
            reach = root + *std::max_element(chain.begin(), chain.end());
        }
        const double storage = std::ldexp(1.0, -24) * double(depth) * reach / size;
        double worst = 0;
        const double step = frames > 1 ? got->clip.duration() / double(frames - 1) : 0;
        for (std::size_t k = 0; k < frames; ++k) {
            const auto a = world(ref->skeleton, ref->clip, double(k) * file.frame_time);
            const auto b = world(got->skeleton, got->clip, double(k) * step);
            for (const auto& [i, j] : pairs) worst = std::max(worst, norm(a[i] - b[j]) / size);
        }
        std::printf("[orient] %s: %zu frames, %zu joints, size %.4g, largest position error %.3g of the size "
                    "(float storage: %.3g, depth %zu)\n",
                    f.file.c_str(), frames, got->skeleton.size(), size, worst, storage, depth);
        EXPECT_LE(worst, 1e-4);
        // Blender computes in float32 too (its matrices): measured up to 1.5× the storage estimate.
        EXPECT_LE(worst, 2 * storage);
    }
}

}  // namespace

namespace {

// Local rotations of every frame, by joint name.
std::map<std::string, std::vector<Quat<double>>> local_rotations(const io::Bvh& b) {
    auto a = io::to_animation<double>(b);
    EXPECT_TRUE(a);
    std::map<std::string, std::vector<Quat<double>>> out;
    anim::Pose<double> pose = anim::Pose<double>::rest(a->skeleton);
    anim::ClipSampler<double> sampler(a->clip);
    for (std::size_t k = 0; k < b.frames; ++k) {
        sampler.sample(double(k) * b.frame_time, pose);
        for (std::size_t j = 0; j < a->skeleton.size(); ++j) out[a->skeleton.name(j)].push_back(pose.rotations[j]);
    }
    return out;
}

// BVH → FBX (Blender) → orient → BVH text → orient: the frame count, and each joint's rotation at
// every frame, as the original's, once the rest rotations Blender gave the bones are zeroed.
TEST(Assimp, BvhThroughFbxAndBackKeepsFramesAndRotations) {
    for (const Fixture& f : fixtures()) {
        SCOPED_TRACE(f.file);
        if (!fs::exists(f.bvh)) continue;  // said by the test above
        auto original = io::read_bvh_file(f.bvh);
        ASSERT_TRUE(original);
        io::SceneReadOptions o;
        o.metres_per_unit = 1;
        o.zero_rest = true;
        auto got = io::read_scene<double>(data("fbx/" + f.file), o);
        ASSERT_TRUE(got) << got.error().message;
        ASSERT_TRUE(got->take_info.key_rate);
        io::BvhFromClipOptions co;
        co.bake.frame_time = 1 / *got->take_info.key_rate;
        auto bvh = io::to_bvh(io::bvh_hierarchy(got->skeleton, got->clip), got->clip, co);
        ASSERT_TRUE(bvh) << bvh.error().message;
        auto back = io::read_bvh(io::write_bvh(*bvh));
        ASSERT_TRUE(back) << back.error().message;
        const io::Bvh& a = original->bvh;
        const io::Bvh& b = back->bvh;
        EXPECT_EQ(b.frames, a.frames);
        EXPECT_NEAR(b.frame_time, a.frame_time, 1e-6 * a.frame_time);
        const auto ra = local_rotations(a), rb = local_rotations(b);
        double worst = 0;
        for (const auto& [name, qs] : ra) {
            const auto it = rb.find(name);
            ASSERT_NE(it, rb.end()) << name;
            ASSERT_EQ(it->second.size(), qs.size());
            for (std::size_t k = 0; k < qs.size(); ++k) worst = std::max(worst, angular_distance(qs[k], it->second[k]));
        }
        // The joints the file adds above the BVH's (Blender's armature) hold no rotation.
        for (const auto& [name, qs] : rb) {
            if (ra.count(name)) continue;
            for (const auto& q : qs) EXPECT_LE(angular_distance(q, Quat<double>::identity()), 1e-6) << name;
        }
        std::printf("[orient] %s → BVH: %zu frames, largest rotation error %.3g rad\n", f.file.c_str(), b.frames,
                    worst);
        // Float32 storage of the angles (FBX: Euler degrees; Collada: matrices) and Blender's float
        // arithmetic: a few 2⁻²⁴ of a turn.
        EXPECT_LE(worst, 1e-5);
    }
}

}  // namespace

namespace {

// data/fbx/walk01_pivots_ascii.fbx (data/fbx/make_ascii_fbx.py): ASCII FBX, Z-up, with pre- and
// post-rotations, rotation offsets and pivots, all six rotation orders, a skinned mesh holding
// the bind pose, and two takes, one with uneven key times. Every one of them must be undone.
TEST(Assimp, PivotsOrdersAxesBindPoseAndTakesOfAnAsciiFbx) {
    const std::string path = data("fbx/walk01_pivots_ascii.fbx");
    auto bvh = io::read_bvh_file(data("bvh/walk01.bvh"));
    ASSERT_TRUE(bvh);
    const io::Bvh& file = bvh->bvh;
    auto ref = io::to_animation<double>(file);
    ASSERT_TRUE(ref);

    auto info = io::describe_scene(path);
    ASSERT_TRUE(info) << info.error().message;
    EXPECT_EQ(info->joints, 19u);
    std::size_t helpers = 0;
    for (const auto& n : info->nodes)
        if (n.folded_into >= 0) {
            ++helpers;
            EXPECT_NE(n.name.find("_$AssimpFbx$_"), std::string::npos) << n.name;
            EXPECT_EQ(n.joint, -1) << n.name;
            EXPECT_EQ(n.name.rfind(info->nodes[std::size_t(n.folded_into)].name + "_$AssimpFbx$_", 0), 0u) << n.name;
        }
    EXPECT_GE(helpers, 19u * 3);  // at least Translation, PreRotation and Rotation of every joint
    ASSERT_EQ(info->takes.size(), 2u);
    EXPECT_EQ(info->takes[0].name, "Walk");
    EXPECT_EQ(info->takes[1].name, "WalkEnd");
    EXPECT_FALSE(info->takes[0].key_rate);  // uneven keys
    ASSERT_TRUE(info->takes[1].key_rate);
    EXPECT_NEAR(*info->takes[1].key_rate, 1 / file.frame_time, 1e-6);
    ASSERT_TRUE(info->up && info->front);
    EXPECT_EQ(info->up->z, 1.0);
    EXPECT_EQ(info->front->y, -1.0);
    EXPECT_EQ(info->metres_per_unit, 0.01);

    std::vector<std::size_t> walk, end;
    for (std::size_t f = 0; f < 60; ++f)
        if (f <= 30 || f % 3 != 0) walk.push_back(f);
    for (std::size_t f = 60; f < file.frames; ++f) end.push_back(f);
    const double size = 159.0;  // walk01's extent (the test above)
    for (const auto& [take, frames] : {std::pair{std::string("Walk"), walk}, std::pair{std::string("1"), end}}) {
        SCOPED_TRACE(take);
        io::SceneReadOptions o;
        o.take = take;
        o.metres_per_unit = 0.01;  // centimetres, the BVH's numbers
        auto got = io::read_scene<double>(path, o);
        ASSERT_TRUE(got) << got.error().message;
        for (const auto& w : got->warnings) ADD_FAILURE() << w;
        ASSERT_EQ(got->skeleton.size(), 19u);
        EXPECT_EQ(got->rest, "bind pose");
        EXPECT_NEAR(got->clip.duration(), double(frames.back() - frames.front()) * file.frame_time, 1e-9);
        // The keys keep the file's times: one per frame kept, uneven where the file's are.
        const auto hips = got->skeleton.find("Hips");
        ASSERT_TRUE(hips);
        ASSERT_TRUE(got->clip.joint(*hips).rotation);
        EXPECT_EQ(got->clip.joint(*hips).rotation->size(), frames.size());
        std::vector<std::pair<std::size_t, std::size_t>> pairs;
        for (std::size_t j = 0; j < ref->skeleton.size(); ++j) pairs.push_back({j, *got->skeleton.find(ref->skeleton.name(j))});
        // The rest pose is the bind pose, the BVH's zero pose (not the models' transforms, frame 10).
        {
            anim::Pose<double> rest = anim::Pose<double>::rest(got->skeleton), zero = anim::Pose<double>::rest(ref->skeleton);
            std::vector<anim::Transform<double>> a(ref->skeleton.size()), b(got->skeleton.size());
            anim::local_to_model(ref->skeleton, zero, a);
            anim::local_to_model(got->skeleton, rest, b);
            for (const auto& [i, j] : pairs) EXPECT_LE(norm(a[i].translation - b[j].translation), 1e-4) << i;
        }
        double worst = 0;
        for (std::size_t f : frames) {
            const auto a = world(ref->skeleton, ref->clip, double(f) * file.frame_time);
            const auto b = world(got->skeleton, got->clip, double(f - frames.front()) * file.frame_time);
            for (const auto& [i, j] : pairs) worst = std::max(worst, norm(a[i] - b[j]) / size);
        }
        std::printf("[orient] walk01_pivots_ascii.fbx take %s: %zu keys, largest position error %.3g of the size\n",
                    take.c_str(), frames.size(), worst);
        EXPECT_LE(worst, 2e-6);
    }
}

}  // namespace
