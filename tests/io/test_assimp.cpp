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
        double worst = 0;
        const double step = frames > 1 ? got->clip.duration() / double(frames - 1) : 0;
        for (std::size_t k = 0; k < frames; ++k) {
            const auto a = world(ref->skeleton, ref->clip, double(k) * file.frame_time);
            const auto b = world(got->skeleton, got->clip, double(k) * step);
            for (const auto& [i, j] : pairs) worst = std::max(worst, norm(a[i] - b[j]) / size);
        }
        std::printf("[orient] %s: %zu frames, %zu joints, size %.4g, largest position error %.3g of the size\n",
                    f.file.c_str(), frames, got->skeleton.size(), size, worst);
        EXPECT_LE(worst, 1e-4);
    }
}

}  // namespace
