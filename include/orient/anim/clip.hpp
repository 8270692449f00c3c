#pragma once
/// \file anim/clip.hpp
/// Animation clips: per-joint rotation tracks (any `Interpolation` mode of `RotationTrack`) and
/// translation tracks, named scalar tracks, a duration and looping; sampling into a
/// caller-provided pose without allocation; baking into frames at a fixed rate, and resampling.

#include <orient/anim/skeleton.hpp>
#include <orient/track.hpp>

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace orient::anim {

/// How a value (translation, scalar) track interpolates.
enum class ValueInterpolation : unsigned char {
    step,  ///< the earlier key until the next one
    linear,  ///< straight lines between keys
    cubic,  ///< C¹ cubic Hermite with tangents from central differences weighted by the intervals
    cubic_spline,  ///< glTF CUBICSPLINE: cubic Hermite with given in- and out-tangents per key
};

/// The value interpolation that goes with a rotation mode: step → step, linear and nlerp →
/// linear, the smooth modes (and cubic_spline, which needs tangents of its own) → cubic.
[[nodiscard]] ValueInterpolation value_interpolation(Interpolation mode) noexcept;

/// Keys of a value `V` (a `T` or a `Vec3<T>`) at strictly increasing times; times outside are
/// clamped (a clip maps its time into range first).
template <std::floating_point T, class V>
class ValueTrack {
public:
    /// At least 1 key, as many times (finite, strictly increasing) as values (finite).
    static Result<ValueTrack> create(std::span<const T> times, std::span<const V> values,
                                     ValueInterpolation mode = ValueInterpolation::linear);
    /// glTF CUBICSPLINE (`ValueInterpolation::cubic_spline`): between keys k and k + 1, with
    /// t_d their distance and s ∈ [0, 1], `(2s³ − 3s² + 1) v_k + t_d (s³ − 2s² + s) b_k +
    /// (−2s³ + 3s²) v_{k+1} + t_d (s³ − s²) a_{k+1}` for in-tangents a and out-tangents b.
    static Result<ValueTrack> create_cubic_spline(std::span<const T> times, std::span<const V> in_tangents,
                                                  std::span<const V> values, std::span<const V> out_tangents);

    /// The number of keys.
    [[nodiscard]] std::size_t size() const noexcept { return values_.size(); }
    /// The first key's time.
    [[nodiscard]] T start_time() const noexcept { return times_.front(); }
    /// The last key's time.
    [[nodiscard]] T end_time() const noexcept { return times_.back(); }
    /// How the track interpolates.
    [[nodiscard]] ValueInterpolation interpolation() const noexcept { return mode_; }
    /// The value at `t`; `cursor` (start at 0) makes forward playback O(1).
    [[nodiscard]] V evaluate(T t, std::size_t& cursor) const noexcept;
    /// \overload
    [[nodiscard]] V evaluate(T t) const noexcept {
        std::size_t cursor = 0;
        return evaluate(t, cursor);
    }

private:
    ValueTrack() = default;
    std::vector<T> times_;
    std::vector<V> values_, in_, out_;  // tangents per unit time (cubic modes)
    ValueInterpolation mode_ = ValueInterpolation::linear;
};

/// A joint's translation over time.
template <std::floating_point T>
using TranslationTrack = ValueTrack<T, Vec3<T>>;
/// A named scalar channel's value over time (a blend shape weight, a foot contact).
template <std::floating_point T>
using ScalarTrack = ValueTrack<T, T>;
/// A joint's scale per axis over time (glTF's scale channels; BVH has none).
template <std::floating_point T>
using ScaleTrack = ValueTrack<T, Vec3<T>>;

/// The tracks of one joint; a joint without a track keeps its rest value.
template <std::floating_point T>
struct JointTracks {
    /// The local rotation over time, if animated.
    std::optional<RotationTrack<T>> rotation;
    /// The local translation over time, if animated.
    std::optional<TranslationTrack<T>> translation;
    /// The local scale over time, if animated (glTF; BVH has none).
    std::optional<ScaleTrack<T>> scale;
};

/// A named scalar channel.
template <std::floating_point T>
struct NamedScalarTrack {
    /// The channel's name, unique within its clip.
    std::string name;
    /// Its values over time.
    ScalarTrack<T> track;
};

/// An immutable clip for one skeleton: tracks per joint, scalar channels, the duration (time
/// runs over [0, duration]) and whether it loops. Built by `create` and sampled by a
/// `ClipSampler`.
template <std::floating_point T>
class Clip {
public:
    /// `joints` has one entry per joint of `skeleton`; `duration` finite and ≥ 0; scalar names
    /// unique and non-empty. Errors name the joint or channel.
    static Result<Clip> create(const Skeleton<T>& skeleton, T duration, std::vector<JointTracks<T>> joints,
                               std::vector<NamedScalarTrack<T>> scalars = {}, bool looping = false);

    /// Seconds: the clip runs over [0, duration].
    [[nodiscard]] T duration() const noexcept { return duration_; }
    /// Whether times beyond the duration wrap around (`clip_time`).
    [[nodiscard]] bool looping() const noexcept { return looping_; }
    /// The number of joints, the skeleton's.
    [[nodiscard]] std::size_t joint_count() const noexcept { return joints_.size(); }
    /// Joint `j`'s tracks.
    [[nodiscard]] const JointTracks<T>& joint(std::size_t j) const noexcept { return joints_[j]; }
    /// The scalar channels, in order.
    [[nodiscard]] const std::vector<NamedScalarTrack<T>>& scalars() const noexcept { return scalars_; }
    /// Joint `j`'s rest transform (the skeleton's), used where it has no track.
    [[nodiscard]] const Transform<T>& rest(std::size_t j) const noexcept { return rest_[j]; }
    /// Whether any joint has a scale track or a rest scale other than 1.
    [[nodiscard]] bool scaled() const noexcept { return scaled_; }
    /// The clip's time for an outside time: wrapped into [0, duration] when looping, clamped
    /// otherwise.
    [[nodiscard]] T clip_time(T t) const noexcept;

private:
    Clip() = default;
    std::vector<JointTracks<T>> joints_;
    std::vector<Transform<T>> rest_;
    std::vector<NamedScalarTrack<T>> scalars_;
    T duration_ = T(0);
    bool looping_ = false, scaled_ = false;
};

/// Samples one clip, remembering a cursor per track so that forward playback costs O(1) per
/// track. Construct once (it allocates its cursors); `sample` never allocates.
template <std::floating_point T>
class ClipSampler {
public:
    /// Lifetime: the sampler keeps a pointer to `clip`, which must outlive it (and not move).
    explicit ClipSampler(const Clip<T>& clip);
    /// A temporary clip would be destroyed at the end of the statement, leaving the sampler
    /// dangling: keep the clip in a variable first.
    explicit ClipSampler(const Clip<T>&& clip) = delete;
    /// Writes every joint's local rotation, translation and scale, and every scalar, at time `t`
    /// into `out`, which must already have the clip's joint and scalar counts (e.g. from
    /// `Pose<T>::rest`); un-animated joints get their rest values.
    void sample(T t, Pose<T>& out) noexcept { sample_clip_time(clip_->clip_time(t), out); }
    /// As `sample`, at a time already in [0, duration] (not wrapped or clamped again: a
    /// looping clip at its duration gives its last keys, not its first).
    void sample_clip_time(T t, Pose<T>& out) noexcept;

private:
    const Clip<T>* clip_;
    std::vector<std::size_t> rotation_cursors_, translation_cursors_, scale_cursors_, scalar_cursors_;
};

/// How a clip is baked into frames at a fixed rate (`bake`).
struct BakeOptions {
    /// Seconds from one frame to the next: positive and finite (1/fps; a file's own `Frame
    /// Time` to keep its frames exactly).
    double frame_time = 1.0 / 30.0;
    /// Seconds by which the clip's duration may exceed a whole number of frames and still count
    /// as that number: the uncertainty of a duration read from a file whose frame time is
    /// rounded in the text (`io::Animation::duration_slack`), or whose key times are floats
    /// (`io::GltfAnimation::duration_slack`). 0 for an exact duration. At most half a frame
    /// counts (`frame_count`).
    double duration_slack = 0;
    /// Frames × values per frame (7 per joint, 10 if the clip is scaled; 1 per scalar) beyond this are an error, not an
    /// allocation that the system kills.
    std::size_t max_values = 100'000'000;
    /// Called with the fraction of frames done, if set (a progress bar).
    std::function<void(double)> progress;
};

/// The number of frames k = 0 … K that cover `duration` at `frame_time` seconds apart: K is the
/// least whole number with K · frame_time ≥ duration − min(slack, frame_time / 2), so the last
/// frame reaches the end of the clip (a duration that is not a whole number of frames gains less
/// than one frame and never loses its end). The slack counts at most half a frame whatever the
/// clip's length: a duration of K frames give or take its slack is always K + 1 frames, so a
/// file baked at its own frame time keeps every frame. None when `frame_time` is not positive
/// and finite, `duration` is negative or not finite, or there would be more than `max_frames`.
[[nodiscard]] std::optional<std::size_t> frame_count(double duration, double frame_time, double slack = 0,
                                                     std::size_t max_frames = 100'000'000) noexcept;

/// How many frames `bake(clip, options)` makes: `frame_count` of the clip's duration, with the
/// slack widened by T's rounding of the duration and at most as many frames as
/// `options.max_values` allows. None exactly when `bake` fails.
template <std::floating_point T>
[[nodiscard]] std::optional<std::size_t> frame_count(const Clip<T>& clip, const BakeOptions& options) noexcept;

/// A clip baked into frames: every joint's local rotation and translation, and every scalar,
/// at frame k = 0 … frames − 1. Frame k is the clip at k · frame_time, except the last, which is
/// the clip at its duration (the end of the motion, however the duration falls between frames).
template <std::floating_point T>
struct BakedClip {
    /// Seconds from one frame to the next.
    double frame_time = 0;
    double end_time = 0;  ///< the clip's duration: the time of the last frame
    std::size_t frames = 0;  ///< how many frames
    std::size_t joints = 0;  ///< joints per frame
    std::size_t scalar_count = 0;  ///< scalars per frame
    std::vector<Quat<T>> rotations;  ///< frames × joints, frame by frame (rest where not animated)
    std::vector<Vec3<T>> translations;  ///< frames × joints, frame by frame (rest where not animated)
    std::vector<T> scalars;  ///< frames × scalar_count, frame by frame
    /// frames × joints, frame by frame, when the clip is `scaled()`; empty when every joint's
    /// scale is 1 throughout (BVH's clips), which `scale()` reads as 1.
    std::vector<Vec3<T>> scales;

    /// The time frame `k` was sampled at.
    [[nodiscard]] double time(std::size_t k) const noexcept {
        return k + 1 == frames ? end_time : double(k) * frame_time;
    }
    /// Joint `joint`'s local rotation at frame `frame`.
    [[nodiscard]] const Quat<T>& rotation(std::size_t frame, std::size_t joint) const noexcept {
        return rotations[frame * joints + joint];
    }
    /// Joint `joint`'s local translation at frame `frame`.
    [[nodiscard]] const Vec3<T>& translation(std::size_t frame, std::size_t joint) const noexcept {
        return translations[frame * joints + joint];
    }
    /// \overload
    [[nodiscard]] Quat<T>& rotation(std::size_t frame, std::size_t joint) noexcept {
        return rotations[frame * joints + joint];
    }
    /// \overload
    [[nodiscard]] Vec3<T>& translation(std::size_t frame, std::size_t joint) noexcept {
        return translations[frame * joints + joint];
    }
    /// Joint `joint`'s local scale at frame `frame` (1, 1, 1 when the clip does not scale).
    [[nodiscard]] Vec3<T> scale(std::size_t frame, std::size_t joint) const noexcept {
        return scales.empty() ? Vec3<T>{T(1), T(1), T(1)} : scales[frame * joints + joint];
    }
    /// Scalar channel `k` at frame `frame`.
    [[nodiscard]] T scalar(std::size_t frame, std::size_t k) const noexcept {
        return scalars[frame * scalar_count + k];
    }
};

/// The clip sampled at frames `options.frame_time` apart over its whole duration (see
/// `frame_count` and `BakedClip`); at a clip's own key times the frames are its keys, no
/// time falling between them. One
/// mechanism for every writer of fixed-rate frames (BVH, glTF, `resample`, crowds). Errors: a
/// frame time that is not positive and finite, or more than `options.max_values` values.
template <std::floating_point T>
[[nodiscard]] Result<BakedClip<T>> bake(const Clip<T>& clip, const BakeOptions& options);

/// The clip baked at `options` (`bake`) and stored again as linear (slerp) tracks, one key per
/// frame — what a BVH or a LINEAR glTF channel holds. The duration is kept.
template <std::floating_point T>
[[nodiscard]] Result<Clip<T>> resample(const Skeleton<T>& skeleton, const Clip<T>& clip, const BakeOptions& options);

/// Frames (baked, then edited: retargeted, posed by IK, built from arrays) as a clip of linear
/// (slerp) tracks, one key per frame at its time: a rotation track for every joint, a
/// translation track where a joint's translation ever differs from its rest, a scale track for
/// every joint when the frames scale. The duration is the last frame's time. Errors: frames for
/// another joint count.
template <std::floating_point T>
[[nodiscard]] Result<Clip<T>> clip_from_frames(const Skeleton<T>& skeleton, const BakedClip<T>& frames,
                                               bool looping = false);

}  // namespace orient::anim
