// Crowd playback on every SIMD target, one and two threads, against orient's scalar path: the
// same frame pair and weight, nlerp of the rotation keys, lerp of the translations, and
// local_to_model of the pose; and, at frame times, the clip's own sampler.
#include <orient/batch/crowd.hpp>
#include <orient/axis_angle.hpp>
#include <orient/interpolate.hpp>

#include <hwy/targets.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "support/support.hpp"

using namespace orient;
using namespace orient::anim;

namespace {

struct Scene {
    Skeleton<float> skeleton;
    Clip<float> clip;
};

// 31 joints in chains off a root (a mocap body's shape), rotation tracks on every joint and a
// translation track on the root, 1.2 s of keys at 50 Hz.
Scene make_scene(test::Random& rng) {
    const int parents[31] = {-1, 0,  1,  2,  3,  4,  0,  6,  7,  8,  9,  0,  11, 12, 13, 14,
                             15, 13, 17, 18, 19, 20, 21, 20, 13, 24, 25, 26, 27, 28, 27};
    std::vector<RawJoint<float>> raw;
    for (int j = 0; j < 31; ++j) {
        std::string name = "j";
        name += std::to_string(j);
        raw.push_back(
            {name, parents[j],
             Vec3<float>{float(rng.uniform(-10, 10)), float(rng.uniform(-10, 10)), float(rng.uniform(-10, 10))},
             Quat<float>::identity()});
    }
    Skeleton<float> skeleton = *Skeleton<float>::create(raw);
    std::vector<float> times;
    for (int k = 0; k <= 60; ++k) times.push_back(float(k) * 0.02f);
    std::vector<JointTracks<float>> tracks(31);
    for (std::size_t j = 0; j < 31; ++j) {
        std::vector<Quat<float>> q{rng.unit_quat<float>()};
        for (std::size_t k = 1; k < times.size(); ++k)
            q.push_back(q.back() * to_quat(AxisAngle<float>{rng.unit_vec<float>(), 0.2f}));
        tracks[j].rotation = *RotationTrack<float>::create(times, q, Interpolation::slerp);
    }
    std::vector<Vec3<float>> v;
    for (float t : times) v.push_back({t, 3.0f * t, -t});
    tracks[0].translation = *TranslationTrack<float>::create(times, v);
    Clip<float> clip = *Clip<float>::create(skeleton, 1.2f, tracks);
    return {std::move(skeleton), std::move(clip)};
}

// The scalar reference for one character at time t.
Pose<float> reference_pose(const Skeleton<float>& s, const CrowdClip& c, float t) {
    const float u = std::min(std::max(t * c.fps(), 0.0f), float(c.frames() - 1));
    const float f = std::min(std::floor(u), float(c.frames() >= 2 ? c.frames() - 2 : 0));
    const float alpha = std::min(u - f, 1.0f);
    const std::size_t f0 = std::size_t(f), f1 = f0 + (c.frames() >= 2 ? 1 : 0);
    Pose<float> p = Pose<float>::rest(s);
    for (std::size_t j = 0; j < s.size(); ++j) {
        const auto q = [&](std::size_t fr) {
            return Quat<float>::from_xyzw(c.key(j, 0, fr), c.key(j, 1, fr), c.key(j, 2, fr), c.key(j, 3, fr));
        };
        p.rotations[j] = nlerp(q(f0), q(f1), alpha);
        for (unsigned k = 0; k < 3; ++k) {
            const float a = c.key(j, 4 + k, f0), b = c.key(j, 4 + k, f1);
            (&p.translations[j].x)[k] = a + alpha * (b - a);
        }
    }
    return p;
}

}  // namespace

TEST(Crowd, EveryTargetBothThreadCountsMatchTheScalarPath) {
    test::Random rng(601);
    const Scene scene = make_scene(rng);
    const CrowdClip clip = *CrowdClip::create(scene.skeleton, scene.clip, 50.0);
    ASSERT_EQ(clip.frames(), 61u);
    const std::size_t n = 37;  // two full blocks and a partial one
    std::vector<float> times(n);
    for (auto& t : times) t = float(rng.uniform(-0.1, 1.3));  // some clamped at either end
    times[5] = 0.4f;  // a frame time exactly
    double worst_rot = 0, worst_pos = 0;
    for (const std::int64_t target : hwy::SupportedAndGeneratedTargets()) {
        hwy::SetSupportedTargetsForTest(target);
        for (const unsigned threads : {1u, 2u}) {
            SCOPED_TRACE(std::string(hwy::TargetName(target)) + " threads=" + std::to_string(threads));
            Crowd crowd(scene.skeleton, n, threads);
            crowd.update(clip, times);
            for (std::size_t c = 0; c < n; ++c) {
                const Pose<float> pose = reference_pose(scene.skeleton, clip, times[c]);
                std::vector<Transform<float>> model(scene.skeleton.size());
                local_to_model(scene.skeleton, pose, std::span<Transform<float>>(model));
                for (std::size_t j = 0; j < scene.skeleton.size(); ++j) {
                    const Transform<float> l = crowd.local(c, j), m = crowd.model(c, j);
                    const double dl = angular_distance(l.rotation, pose.rotations[j]);
                    const double dm = angular_distance(m.rotation, model[j].rotation);
                    const double dp = norm(m.translation - model[j].translation);
                    worst_rot = std::max({worst_rot, dl, dm}), worst_pos = std::max(worst_pos, dp);
                    // Float: a few ε per joint along chains up to 8 deep, positions ~100 units away.
                    EXPECT_LE(dl, 4e-7) << c << " " << j;
                    EXPECT_LE(dm, 4e-6) << c << " " << j;
                    EXPECT_LE(dp, 2e-4) << c << " " << j;
                    EXPECT_LE(norm(l.translation - pose.translations[j]), 1e-6f) << c << " " << j;
                }
            }
            // Only the sampling step, then only local → model: the same result as the fused step.
            Crowd split(scene.skeleton, n, threads);
            split.sample(clip, times);
            split.local_to_model();
            for (std::size_t c = 0; c < n; ++c)
                for (std::size_t j = 0; j < scene.skeleton.size(); ++j) {
                    EXPECT_EQ(split.model(c, j).rotation, crowd.model(c, j).rotation);
                    EXPECT_EQ(split.model(c, j).translation, crowd.model(c, j).translation);
                }
        }
    }
    hwy::SetSupportedTargetsForTest(0);
    std::printf("[orient] crowd vs scalar: largest rotation difference %.3g rad, position %.3g\n", worst_rot,
                worst_pos);
}

TEST(Crowd, FrameTimesReproduceTheClipAndRestPoseBeforeAnyUpdate) {
    test::Random rng(602);
    const Scene scene = make_scene(rng);
    const CrowdClip clip = *CrowdClip::create(scene.skeleton, scene.clip, 50.0);
    Crowd crowd(scene.skeleton, 3);
    for (std::size_t j = 0; j < scene.skeleton.size(); ++j)
        EXPECT_EQ(crowd.local(2, j).translation, scene.skeleton.rest(j).translation);
    const std::vector<float> times{0.0f, 0.5f, 1.2f};
    crowd.update(clip, times);
    ClipSampler<float> sampler(scene.clip);
    Pose<float> pose = Pose<float>::rest(scene.skeleton);
    for (std::size_t c = 0; c < 3; ++c) {
        sampler.sample(times[c], pose);
        for (std::size_t j = 0; j < scene.skeleton.size(); ++j)
            EXPECT_LE(angular_distance(crowd.local(c, j).rotation, pose.rotations[j]), 1e-6f) << c << " " << j;
    }
}

TEST(Crowd, ClipForAnotherSkeletonOrBadRateIsAnError) {
    test::Random rng(603);
    const Scene scene = make_scene(rng);
    std::vector<RawJoint<float>> raw{{"root", -1, {}, Quat<float>::identity()}};
    const Skeleton<float> other = *Skeleton<float>::create(raw);
    const auto wrong = CrowdClip::create(other, scene.clip, 30.0);
    ASSERT_FALSE(wrong.ok());
    EXPECT_NE(wrong.error().message.find("joints"), std::string::npos);
    EXPECT_FALSE(CrowdClip::create(scene.skeleton, scene.clip, 0.0).ok());
    EXPECT_FALSE(CrowdClip::create(scene.skeleton, scene.clip, std::nan("")).ok());
}
