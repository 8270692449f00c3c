#pragma once
/// \file track.hpp
/// Keyframe rotation tracks: keys at strictly increasing times, one interpolation mode, an
/// extrapolation rule, and fast sampling (a cursor makes forward playback O(1) per sample).

#include <orient/curves.hpp>
#include <orient/quat.hpp>
#include <orient/result.hpp>

#include <concepts>
#include <optional>
#include <type_traits>
#include <span>
#include <vector>

namespace orient {

/// How a track interpolates between keys.
enum class Interpolation : unsigned char {
    step,  ///< the earlier key until the next one (angular velocity 0)
    slerp,  ///< constant angular velocity on each segment (glTF's and BVH's LINEAR)
    nlerp,  ///< normalised lerp (cheaper, speed varies within a segment)
    squad,  ///< Shoemake's squad, weighted for uneven spacing; C¹
    bezier,  ///< cubic Bézier segments through the keys (Shoemake), tangents per unit time; C¹
    spline,  ///< the C² interpolating spline (natural ends unless given), any spacing
    hermite,  ///< Hermite with the given angular velocity (world frame) at every key, C¹
    cubic_spline,  ///< glTF 2.0 CUBICSPLINE with the file's tangents (`create_cubic_spline`)
    /// The old name of `slerp`, kept for one release: beside `ValueInterpolation::linear`
    /// (lerp) it read as the same thing.
    linear [[deprecated("Interpolation::linear is slerp: write Interpolation::slerp")]] = slerp,
};

/// What a track does before its first key and after its last.
enum class Extrapolation : unsigned char {
    clamp,  ///< hold the end key (angular velocity and acceleration 0)
    loop,  ///< repeat with the track's duration as period
    ping_pong,  ///< play forward, then backward, and so on
};

namespace detail {
struct TrackPlayback;  // the playback path, inlined where clips are sampled (src/track_sample.hpp)
}  // namespace detail

/// A rotation track. Built once (validated), sampled many times.
template <std::floating_point T>
class RotationTrack {
public:
    /// `times` finite and strictly increasing, `keys` finite and non-zero (normalised here),
    /// as many of each; `angular_velocities` one per key for `Interpolation::hermite` (and
    /// ignored otherwise). At least 1 key (2 for the smooth modes, which also need consecutive
    /// keys less than π apart for `spline`); `ends`, the end conditions of `spline` (ignored
    /// otherwise). Errors name the offending key.
    static Result<RotationTrack> create(std::span<const T> times, std::span<const Quat<T>> keys, Interpolation mode,
                                        Extrapolation extrapolation = Extrapolation::clamp,
                                        std::span<const Vec3<T>> angular_velocities = {},
                                        const SplineEnds<T>& ends = {});

    /// A glTF CUBICSPLINE track (`Interpolation::cubic_spline`): an in-tangent, a value and an
    /// out-tangent per key, exactly as `GltfCubicSpline` (values taken as given, not flipped).
    static Result<RotationTrack> create_cubic_spline(std::span<const T> times, std::span<const Quat<T>> in_tangents,
                                                     std::span<const Quat<T>> values,
                                                     std::span<const Quat<T>> out_tangents,
                                                     Extrapolation extrapolation = Extrapolation::clamp);

    /// The first key's time.
    [[nodiscard]] T start_time() const noexcept { return times_.front(); }
    /// The last key's time.
    [[nodiscard]] T end_time() const noexcept { return times_.back(); }
    /// How the track interpolates.
    [[nodiscard]] Interpolation interpolation() const noexcept { return mode_; }
    /// What it does outside its keys.
    [[nodiscard]] Extrapolation extrapolation() const noexcept { return extrapolation_; }
    /// The number of keys.
    [[nodiscard]] std::size_t size() const noexcept { return keys_.size(); }

    /// The rotation and its angular velocity and acceleration (world frame) at time `t`;
    /// `cursor` (start it at 0) remembers the segment between calls, so forward playback costs
    /// O(1) per sample and random access O(log n). NaN time gives NaN.
    [[nodiscard]] CurvePoint<T> evaluate(T t, std::size_t& cursor) const noexcept;
    /// \overload
    [[nodiscard]] CurvePoint<T> evaluate(T t) const noexcept {
        std::size_t cursor = 0;
        return evaluate(t, cursor);
    }
    /// The rotation alone at `t` (what playback needs): as `evaluate(t, cursor).rotation`, to
    /// rounding, but step, slerp and nlerp tracks skip the derivatives (about 5× cheaper).
    [[nodiscard]] Quat<T> sample(T t, std::size_t& cursor) const noexcept;
    /// \overload
    [[nodiscard]] Quat<T> sample(T t) const noexcept {
        std::size_t cursor = 0;
        return sample(t, cursor);
    }
    /// Samples `times` into `out` (same length, precondition), with one cursor throughout.
    void sample(std::span<const T> times, std::span<Quat<T>> out) const noexcept;

private:
    friend struct detail::TrackPlayback;
    RotationTrack() = default;
    // `t` mapped into the keys' span by the extrapolation rule: `sign` −1 on the backward half
    // of ping-pong, `held` when a key is simply held (one key, zero length, clamped).
    struct Mapped {
        T t;
        T sign;
        bool held;
    };
    [[nodiscard]] Mapped map_time(T t) const noexcept;
    // Each slerp and nlerp segment's rate (1 / its duration) and, for slerp, its arc, worked out
    // once (`create`): the angle ω and the unit quaternion p orthogonal to the first key in the
    // plane of both, so that sampling is cos(uω)·a + sin(uω)·p (one sine and cosine, no inverse
    // trigonometry), in double for float tracks.
    using Wide = std::conditional_t<sizeof(T) <= 4, double, T>;
    struct Arc {
        Wide omega;
        Wide rate;  // 1 / (t_{i+1} − t_i): u = (t − t_i)·rate
        Quat<Wide> p;
    };
    std::vector<Arc> arcs_;
    std::vector<T> times_;
    std::vector<Quat<T>> keys_;  // normalised, each in the hemisphere of the one before
    Interpolation mode_ = Interpolation::slerp;
    Extrapolation extrapolation_ = Extrapolation::clamp;
    std::optional<Squad<T>> squad_;
    std::optional<BezierSpline<T>> bezier_;
    std::optional<InterpolatingSpline<T>> spline_;
    std::optional<HermiteSpline<T>> hermite_;
    std::optional<GltfCubicSpline<T>> gltf_;
};

}  // namespace orient
