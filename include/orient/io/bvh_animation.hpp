#pragma once
/// \file io/bvh_animation.hpp
/// A BVH file as a skeleton with a clip (`to_animation`, the reader's direction), and a clip
/// written back as BVH motion in any rotation order (`to_bvh`). Conventions as in
/// `io/bvh.hpp` (docs/file_formats.md).

#include <orient/anim/clip.hpp>
#include <orient/anim/skeleton.hpp>
#include <orient/io/bvh.hpp>

#include <optional>
#include <vector>

namespace orient::io {

/// A skeleton with a clip, as converted from a BVH file.
template <std::floating_point T>
struct Animation {
    /// The file's joints.
    anim::Skeleton<T> skeleton;
    /// Its motion.
    anim::Clip<T> clip;
    double frame_time;  ///< the file's
    double duration_slack;  ///< the uncertainty of the clip's duration from the rounded frame time (seconds)

    /// Baking at `seconds_per_frame` over this clip's whole duration, as read; the
    /// file's own `frame_time` gives its frames back one to one.
    [[nodiscard]] anim::BakeOptions bake_options(double seconds_per_frame) const {
        anim::BakeOptions b;
        b.frame_time = seconds_per_frame;
        b.duration_slack = duration_slack;
        return b;
    }
};

/// The BVH's skeleton (OFFSETs as rest translations) and its motion as a clip with keys at
/// every frame (frame k at k · frame_time) interpolated by `mode`. Rotation channels, in
/// whatever number and order, become one quaternion per frame (the product of the axis
/// rotations in channel order). End Sites are not joints of the skeleton.
template <std::floating_point T>
[[nodiscard]] Result<Animation<T>> to_animation(const Bvh& bvh, Interpolation mode = Interpolation::slerp);

/// A BVH hierarchy (no motion) for a skeleton from elsewhere (glTF), to write a clip of it with
/// `to_bvh`: the skeleton's joints in its order, their rest translations as OFFSETs, position
/// channels on the roots and rotation channels (ZXY until `to_bvh` chooses) on every joint, as
/// BVH files have them; a BVH has no rest rotation, so the rest rotations live in the rotation
/// channels. Names keep their text, with each control character (a tab, a line break) replaced
/// by '_' (a BVH name ends at the line's end).
template <std::floating_point T>
[[nodiscard]] Bvh bvh_hierarchy(const anim::Skeleton<T>& skeleton);
/// The same with position channels also on every joint whose translation `clip` animates (an
/// FBX or glTF hips joint under an armature node), so that `to_bvh` loses no motion.
template <std::floating_point T>
[[nodiscard]] Bvh bvh_hierarchy(const anim::Skeleton<T>& skeleton, const anim::Clip<T>& clip);

/// How a clip becomes BVH frames (`to_bvh`).
struct BvhFromClipOptions {
    /// The frames written (`anim::bake`): their frame time (becomes the file's `Frame Time`),
    /// the slack of the clip's duration, and a progress callback.
    anim::BakeOptions bake;
    /// Rotation order for every joint (intrinsic, Tait–Bryan: BVH names each axis's channel
    /// once, so `ZXZ` cannot be written); unset: keep each joint's order from `like`, or ZXY
    /// for joints without one.
    std::optional<EulerOrder> order;
    /// Per-joint orders (one entry per joint, or empty): where set, they take precedence over
    /// `order` for that joint.
    std::vector<std::optional<EulerOrder>> joint_orders;
    /// Make each joint's Euler angles continuous over time (`euler_filter`); off, each frame's
    /// angles are the canonical ones of its rotation (`to_euler`).
    bool filter_euler = false;
};

/// A BVH with the hierarchy of `like` (names, offsets, End Sites, which joints have position
/// channels) and the motion of `clip` baked by `options.bake` (`anim::bake`: frames over the
/// clip's whole duration, the last at its end; none for a clip with nothing animated and no
/// duration), with rotations written as Euler angles in the chosen order (intrinsic; three
/// rotation channels per joint).
template <std::floating_point T>
[[nodiscard]] Result<Bvh> to_bvh(const Bvh& like, const anim::Clip<T>& clip, const BvhFromClipOptions& options = {});

/// The same from frames already baked (blended or edited frame by frame): every frame of
/// `frames`, at its frame time, in the channels `like` has (`options.bake` is not used).
template <std::floating_point T>
[[nodiscard]] Result<Bvh> to_bvh(const Bvh& like, const anim::BakedClip<T>& frames,
                                 const BvhFromClipOptions& options = {});

}  // namespace orient::io
