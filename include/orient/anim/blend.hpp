#pragma once
/// \file anim/blend.hpp
/// Blending poses: a weighted blend of N poses with optional per-joint weight masks, additive
/// layers, and the crossfade between two clips. Rotations are blended as quaternions (each
/// aligned to the hemisphere of the first contributing one, then the normalised weighted sum),
/// translations and scalars linearly. None of these allocate.

#include <orient/anim/clip.hpp>
#include <orient/anim/skeleton.hpp>
#include <orient/detail/contiguous.hpp>

#include <initializer_list>
#include <span>

namespace orient::anim {

/// One input of `blend_poses`: a pose, its weight, and optionally a per-joint mask that multiplies
/// the weight joint by joint (empty: 1 everywhere; otherwise one value per joint). A view:
/// the pose and the mask's values must outlive the layer.
template <std::floating_point T>
struct BlendLayer {
    /// The pose blended (not owned).
    const Pose<T>* pose = nullptr;
    /// Its weight (any finite value; the weights are normalised by their sum per joint).
    T weight = T(1);
    /// Per-joint factors of the weight: empty for 1 everywhere, otherwise one per joint (not owned).
    std::span<const T> mask = {};
};

/// `out` = the weighted blend of the layers, joint by joint. Where the weights of a joint sum
/// to zero (every layer masked out), `out` keeps what it had there — so pre-filling `out` with
/// a base pose makes masked joints fall back to it. Every pose, `out` included, has the same
/// joint and scalar counts (precondition). Scalars use the unmasked weights. (`orient::blend`
/// is the quaternions' blend, which this one uses joint by joint.)
template <std::floating_point T>
void blend_poses(std::span<const BlendLayer<T>> layers, Pose<T>& out) noexcept;

/// The same, for the layers as written in place: `blend_poses({{&walk, 0.7f}, {&run, 0.3f}}, out)`.
template <std::floating_point T>
void blend_poses(std::initializer_list<BlendLayer<T>> layers, Pose<T>& out) noexcept {
    blend_poses(std::span<const BlendLayer<T>>(layers.begin(), layers.size()), out);
}

/// The same, for any contiguous range of layers: a `std::vector`, a `std::array`, a C array, a
/// fixed-size `std::span`.
template <std::floating_point T, detail::contiguous_of<const BlendLayer<T>> Layers>
void blend_poses(const Layers& layers, Pose<T>& out) noexcept {
    blend_poses(std::span<const BlendLayer<T>>(std::data(layers), std::size(layers)), out);
}

/// The old name of `blend_poses`, kept for one release: beside `orient::blend` (quaternions) it
/// read as the same thing.
template <std::floating_point T>
[[deprecated("anim::blend is anim::blend_poses (orient::blend blends quaternions)")]] void blend(
    std::span<const BlendLayer<T>> layers, Pose<T>& out) noexcept {
    blend_poses(layers, out);
}

/// The additive difference of `pose` from `reference`: rotations `reference⁻¹ · pose`,
/// translations and scalars `pose − reference`.
template <std::floating_point T>
void difference(const Pose<T>& pose, const Pose<T>& reference, Pose<T>& out) noexcept;

/// `out` = `base` with the additive layer `delta` applied at `weight` (0: base, 1: the full
/// difference): rotations `base · slerp(1, delta, weight)`, translations and scalars
/// `base + weight · delta`. `out` may be `base`.
template <std::floating_point T>
void apply_additive(const Pose<T>& base, const Pose<T>& delta, T weight, Pose<T>& out) noexcept;

/// Blends clip `other` into baked frames, frame by frame: each frame k becomes the blend of
/// itself and `other` sampled at `frames.time(k)` at weight w = `weight` (times `mask[j]` for
/// joint j when a mask is given; `other` holds its ends where it is shorter): rotations by
/// slerp (the geodesic at w, the shorter way), translations and scales by lerp.
/// `skeleton` is the frames' (and `other`'s: the same joints, in the same order, precondition)
/// and `other`'s scalars are not blended. What `orient bvh blend` and the Python package's
/// blending do; allocates one pose per call.
template <std::floating_point T>
void blend_into(BakedClip<T>& frames, const Skeleton<T>& skeleton, const Clip<T>& other, T weight,
                std::span<const T> mask = {});

/// A crossfade from clip `a` to clip `b`: before `start` it is `a`, after `start + duration`
/// it is `b`, and in between the blend with b's weight rising smoothly (smoothstep, so the
/// motion has no velocity kink at either end of the window). Both clips sampled at the same
/// time. Construct once (allocates its scratch pose and cursors); `sample` does not allocate.
template <std::floating_point T>
class Crossfade {
public:
    /// Lifetime: keeps pointers to `a` and `b` (not to `skeleton`), which must outlive it.
    Crossfade(const Skeleton<T>& skeleton, const Clip<T>& a, const Clip<T>& b, T start, T duration);
    /// Temporary clips would leave the crossfade dangling: keep them in variables first.
    Crossfade(const Skeleton<T>&, const Clip<T>&&, const Clip<T>&, T, T) = delete;
    Crossfade(const Skeleton<T>&, const Clip<T>&, const Clip<T>&&, T, T) = delete;
    Crossfade(const Skeleton<T>&, const Clip<T>&&, const Clip<T>&&, T, T) = delete;
    /// b's weight at time `t`.
    [[nodiscard]] T weight(T t) const noexcept;
    /// `out` must have the skeleton's joint count and the clips' scalar count.
    void sample(T t, Pose<T>& out) noexcept;

private:
    ClipSampler<T> a_, b_;
    Pose<T> scratch_;
    T start_, duration_;
};

}  // namespace orient::anim
