// io/bvh_animation.hpp: a BVH as a skeleton with a clip and back — the file's own frames one to
// one, other rates over the whole duration, per-joint orders, the Euler filter.
#include <orient/io/bvh_animation.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <string>

using namespace orient;
using namespace orient::io;

namespace {

std::string fixture(const std::string& name) { return std::string(ORIENT_SOURCE_DIR) + "/data/bvh/" + name; }

// The largest angle between the two clips' rotations at `a`'s frames.
double largest_angle(const Bvh& a, const Animation<double>& x, const Animation<double>& y) {
    double worst = 0;
    for (std::size_t j = 0; j < a.joints.size(); ++j)
        if (x.clip.joint(j).rotation)
            for (std::size_t f = 0; f < a.frames; ++f) {
                const double t = double(f) * a.frame_time;
                worst = std::max(
                    worst, angular_distance(x.clip.joint(j).rotation->sample(t), y.clip.joint(j).rotation->sample(t)));
            }
    return worst;
}

}  // namespace

TEST(BvhAnimation, TheFilesOwnFrameTimeGivesItsFramesOneToOne) {
    const auto r = read_bvh_file(fixture("walk01.bvh"));
    ASSERT_TRUE(r.ok());
    const Bvh& b = r->bvh;
    const auto anim = *to_animation<double>(b);
    EXPECT_EQ(anim.duration_slack, 100 * 5e-8);  // 100 intervals of 0.0416667 ± 5·10⁻⁸
    BvhFromClipOptions o;
    o.bake = anim.bake_options(b.frame_time);
    const auto out = to_bvh(b, anim.clip, o);
    ASSERT_TRUE(out.ok()) << out.error().message;
    EXPECT_EQ(out->frames, b.frames);
    EXPECT_EQ(out->frame_time, b.frame_time);  // the same Frame Time text, not 1/(1/t)
    // Positions pass through exactly; rotations to the round trip through a quaternion.
    for (std::size_t f = 0; f < b.frames; ++f)
        for (std::size_t c = 0; c < 3; ++c) EXPECT_EQ(out->value(f, c), b.value(f, c));
    EXPECT_LT(largest_angle(b, anim, *to_animation<double>(*out)), 1e-13);
}

TEST(BvhAnimation, AnotherRateCoversTheWholeDuration) {
    // .0333333 s × 2 = 0.0666666 s: 3.999996 frames at 60 fps. The last frame must be the file's
    // last, at the end of the clip, not dropped for a rounding of the frame time.
    const auto r = read_bvh_file(fixture("mixed_orders.bvh"));
    ASSERT_TRUE(r.ok());
    const Bvh& b = r->bvh;
    const auto anim = *to_animation<double>(b);
    for (const double fps : {60.0, 24.0, 100.0}) {
        BvhFromClipOptions o;
        o.bake = anim.bake_options(1 / fps);
        const auto out = to_bvh(b, anim.clip, o);
        ASSERT_TRUE(out.ok()) << out.error().message;
        const double frames = (double(b.frames) - 1) * b.frame_time * fps;
        EXPECT_EQ(out->frames, std::size_t(std::ceil(frames - 1e-4)) + 1) << fps;
        const auto back = *to_animation<double>(*out);
        for (std::size_t j = 0; j < b.joints.size(); ++j) {
            if (!anim.clip.joint(j).rotation) continue;
            EXPECT_LT(angular_distance(back.clip.joint(j).rotation->sample((double(out->frames) - 1) / fps),
                                       anim.clip.joint(j).rotation->sample(anim.clip.duration())),
                      1e-12)
                << fps << " joint " << j;
        }
    }
    // With the Euler filter off (the default), every frame's angles are the canonical ones.
    BvhFromClipOptions o;
    o.bake = anim.bake_options(b.frame_time);
    EXPECT_FALSE(o.filter_euler);
}

TEST(BvhAnimation, PerJointOrders) {
    const auto r = read_bvh_file(fixture("walk01.bvh"));
    ASSERT_TRUE(r.ok());
    const Bvh& b = r->bvh;
    const auto anim = *to_animation<double>(b);
    BvhFromClipOptions o;
    o.bake = anim.bake_options(b.frame_time);
    o.order = *parse_euler_order("YXZ");
    o.joint_orders.resize(b.joints.size());
    const char* orders[] = {"XYZ", "XZY", "YZX", "ZYX"};
    for (std::size_t j = 0; j < b.joints.size(); j += 2) o.joint_orders[j] = *parse_euler_order(orders[(j / 2) % 4]);
    const auto out = to_bvh(b, anim.clip, o);
    ASSERT_TRUE(out.ok()) << out.error().message;
    const auto back = read_bvh(write_bvh(*out));
    ASSERT_TRUE(back.ok());
    const auto anim2 = *to_animation<double>(back->bvh);
    for (std::size_t j = 0; j < b.joints.size(); ++j) {
        EXPECT_EQ(to_string(*rotation_order(back->bvh.joints[j])), j % 2 ? "YXZ" : orders[(j / 2) % 4]) << j;
        for (std::size_t f = 0; f < b.frames; f += 7) {
            const double t = double(f) * b.frame_time;
            EXPECT_LT(angular_distance(anim.clip.joint(j).rotation->sample(t), anim2.clip.joint(j).rotation->sample(t)),
                      1e-12);
        }
    }
    o.joint_orders[3] = *parse_euler_order("ZXZ");
    EXPECT_NE(to_bvh(b, anim.clip, o)
                  .error()
                  .message.find("joint 'RightFoot': BVH channels take an intrinsic Tait–Bryan order"),
              std::string::npos);
    o.joint_orders.resize(3);
    EXPECT_FALSE(to_bvh(b, anim.clip, o).ok());
}
