// Clip compression (anim/compressed_clip.hpp): the bound holds at every frame and midpoint,
// checked here independently of the compressor's own check (its sample() against the baked
// frames and their slerp, through the hierarchy); sampling allocates nothing; still channels
// cost nothing; bad options and clips it cannot hold are errors.
#include <orient/anim/compressed_clip.hpp>
#include <orient/interpolate.hpp>
#include <orient/io/bvh_animation.hpp>

#include "anim_support.hpp"

#include <cstdio>
#include <limits>
#include <utility>

namespace {

// The largest virtual-vertex error of `c`, sampled and taken to object space in T, against the
// frames it was made from (in double); and the largest distance of a vertex from the origin.
template <class T>
std::pair<double, double> measured_error(const Skeleton<T>& s, const BakedClip<T>& f, const CompressedClip<T>& c,
                                         double distance) {
    const std::size_t J = s.size();
    Pose<T> pose = Pose<T>::rest(s);
    std::vector<Transform<T>> got(J);
    std::vector<Transform<double>> want(J);
    double worst = 0, reach = 0;
    for (std::size_t k = 0; k < f.frames; ++k)
        for (int half = 0; half < (k + 1 < f.frames ? 2 : 1); ++half) {
            const double t = half ? 0.5 * (f.time(k) + f.time(k + 1)) : f.time(k);
            c.sample(T(t), pose);
            local_to_model(s, pose, std::span<Transform<T>>(got));
            for (std::size_t j = 0; j < J; ++j) {
                Quat<T> q = f.rotation(k, j);
                Vec3<T> p = f.translation(k, j);
                if (half) q = slerp(q, f.rotation(k + 1, j), T(0.5)), p = p + (f.translation(k + 1, j) - p) * T(0.5);
                const Transform<double> local{Quat<double>::from_wxyz(q.w, q.x, q.y, q.z), {p.x, p.y, p.z}, {1, 1, 1}};
                const int parent = s.parent(j);
                want[j] = parent < 0 ? local : compose(want[std::size_t(parent)], local);
                const auto& g = got[j];
                const Quat<double> gr = Quat<double>::from_wxyz(g.rotation.w, g.rotation.x, g.rotation.y, g.rotation.z);
                const Vec3<double> gt{g.translation.x, g.translation.y, g.translation.z};
                reach = std::max(reach, norm(want[j].translation) + distance);
                worst = std::max(worst, norm(gt - want[j].translation));
                for (const Vec3<double>& axis : {Vec3<double>{distance, 0, 0}, Vec3<double>{0, distance, 0},
                                                 Vec3<double>{0, 0, distance}})
                    worst = std::max(worst, norm((gt + rotate(gr, axis)) - (want[j].translation + rotate(want[j].rotation, axis))));
            }
        }
    return {worst, reach};
}

template <class T>
void bound_holds(const char* file, double frame_time, double bound) {
    const auto b = io::read_bvh_file(std::string(ORIENT_SOURCE_DIR) + "/data/bvh/" + file);
    ASSERT_TRUE(b);
    const auto a = io::to_animation<T>(b->bvh);
    ASSERT_TRUE(a);
    CompressionOptions o;
    o.error = bound;
    o.bake.frame_time = frame_time;
    o.bake.duration_slack = a->duration_slack;
    const auto c = CompressedClip<T>::compress(a->skeleton, a->clip, o);
    ASSERT_TRUE(c) << c.error().message;
    const auto f = bake(a->clip, o.bake);
    ASSERT_TRUE(f);
    EXPECT_EQ(c->frame_count(), f->frames);
    const auto [measured, reach] = measured_error(a->skeleton, *f, *c, o.distance);
    // The compressor verifies the decoded pose with forward kinematics in double; sampling and
    // forward kinematics in T add T's rounding of the positions (a few roundings per joint of
    // the chain: 16 of T's epsilon times the largest distance from the origin).
    const double rounding = 16 * double(std::numeric_limits<T>::epsilon()) * reach;
    EXPECT_LE(c->report().max_error, bound);
    EXPECT_LE(measured, bound * (1 + 1e-9) + rounding);
    EXPECT_NEAR(measured, c->report().max_error, rounding);
    EXPECT_GT(c->report().ratio, 3.0);
    std::printf("[orient] %s at %.4g fps, bound %g (%s): ratio %.2f, largest error %.3g (in double %.3g; T's "
                "rounding up to %.2g); %.2f MB of raw frames a second\n",
                file, 1 / frame_time, bound, sizeof(T) == 4 ? "float" : "double", c->report().ratio, measured,
                c->report().max_error, rounding, double(c->report().raw_bytes) / 1e6 / c->report().seconds);
}

}  // namespace

TEST(CompressedClip, TheBoundHoldsAtEveryFrameAndMidpoint) {
    for (double bound : {0.1, 0.01, 0.001}) {
        bound_holds<float>("walk01.bvh", 1 / 24.0, bound);  // centimetres, 3 cm vertices
        bound_holds<float>("cmu_walk.bvh", 1 / 24.0, bound);
        bound_holds<double>("cmu_walk.bvh", 1 / 120.0, bound);
    }
}

TEST(CompressedClip, SamplingAllocatesNothingAndStillChannelsCostNothing) {
    const auto b = io::read_bvh_file(std::string(ORIENT_SOURCE_DIR) + "/data/bvh/walk01.bvh");
    const auto a = io::to_animation<float>(b->bvh);
    const auto c = CompressedClip<float>::compress(a->skeleton, a->clip, {});
    ASSERT_TRUE(c) << c.error().message;
    Pose<float> pose = Pose<float>::rest(a->skeleton);
    allocations = 0;
    counting = true;
    for (float t = -1; t < c->duration() + 1; t += 0.01f) c->sample(t, pose);
    counting = false;
    EXPECT_EQ(allocations.load(), 0);
    // A clip that holds the rest pose throughout keeps no track at all.
    std::vector<JointTracks<float>> none(a->skeleton.size());
    const auto still = *Clip<float>::create(a->skeleton, 2.0f, none);
    const auto s = CompressedClip<float>::compress(a->skeleton, still, {});
    ASSERT_TRUE(s);
    EXPECT_LT(s->report().compressed_bytes, 32 + 2 * a->skeleton.size() + 1);
    s->sample(1.0f, pose);
    for (std::size_t j = 0; j < a->skeleton.size(); ++j) {
        EXPECT_EQ(pose.rotations[j], a->skeleton.rest(j).rotation);
        EXPECT_EQ(pose.translations[j], a->skeleton.rest(j).translation);
    }
}

TEST(CompressedClip, BadOptionsAndClipsAreErrors) {
    const auto b = io::read_bvh_file(std::string(ORIENT_SOURCE_DIR) + "/data/bvh/walk01.bvh");
    const auto a = io::to_animation<float>(b->bvh);
    for (auto set : {+[](CompressionOptions& o) { o.error = 0; }, +[](CompressionOptions& o) { o.error = NAN; },
                     +[](CompressionOptions& o) { o.distance = -1; }, +[](CompressionOptions& o) { o.segment_frames = 1; },
                     +[](CompressionOptions& o) { o.bake.frame_time = 0; }}) {
        CompressionOptions o;
        set(o);
        EXPECT_FALSE(CompressedClip<float>::compress(a->skeleton, a->clip, o));
    }
    std::vector<JointTracks<float>> scaled(a->skeleton.size());
    scaled[0].scale = *ScaleTrack<float>::create(std::vector<float>{0.0f}, std::vector<Vec3<float>>{{2, 2, 2}});
    const auto clip = *Clip<float>::create(a->skeleton, 1.0f, scaled);
    const auto r = CompressedClip<float>::compress(a->skeleton, clip, {});
    ASSERT_FALSE(r);
    EXPECT_NE(r.error().message.find("scales"), std::string::npos);
}
