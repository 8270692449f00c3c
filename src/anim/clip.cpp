// Value tracks, clips, clip sampling and resampling.
#include <orient/anim/clip.hpp>

#include "../keys.hpp"
#include "../segments.hpp"
#include "../track_sample.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace orient::anim {

namespace {
template <std::floating_point T>
bool finite(T v) {
    return std::isfinite(v);
}
template <std::floating_point T>
bool finite(const Vec3<T>& v) {
    return std::isfinite(v.x + v.y + v.z);
}
}  // namespace

ValueInterpolation value_interpolation(Interpolation mode) noexcept {
    switch (mode) {
        case Interpolation::step: return ValueInterpolation::step;
        case Interpolation::slerp:
        case Interpolation::nlerp: return ValueInterpolation::linear;
        default: return ValueInterpolation::cubic;
    }
}

template <std::floating_point T, class V>
Result<ValueTrack<T, V>> ValueTrack<T, V>::create(std::span<const T> times, std::span<const V> values,
                                                  ValueInterpolation mode) {
    if (values.empty()) return Error{ErrorCode::invalid_argument, "a track needs at least 1 key", 0, 0};
    if (mode == ValueInterpolation::cubic_spline)
        return Error{ErrorCode::invalid_argument, "a cubic_spline track takes tangents: use create_cubic_spline", 0, 0};
    if (times.size() != values.size())
        return Error{ErrorCode::invalid_argument,
                     std::to_string(values.size()) + " values but " + std::to_string(times.size()) + " times", 0, 0};
    if (auto e = detail::check_times(times)) return *e;
    for (std::size_t i = 0; i < values.size(); ++i)
        if (!finite(values[i])) return detail::key_error(i, "value is not finite");
    ValueTrack r;
    r.times_.assign(times.begin(), times.end());
    r.values_.assign(values.begin(), values.end());
    r.mode_ = mode;
    if (mode == ValueInterpolation::cubic) {
        // Tangents per unit time: one-sided at the ends, inside the interval-weighted mean of
        // the two neighbouring slopes (exact for quadratics, any spacing).
        const std::size_t n = values.size();
        r.out_.assign(n, V{});
        for (std::size_t i = 0; i + 1 < n; ++i) {
            const V slope = (T(1) / (times[i + 1] - times[i])) * (values[i + 1] - values[i]);
            if (i == 0) r.out_[0] = slope;
            if (i + 2 == n) r.out_[n - 1] = slope;
        }
        for (std::size_t i = 1; i + 1 < n; ++i) {
            const T h0 = times[i] - times[i - 1], h1 = times[i + 1] - times[i];
            const V s0 = (T(1) / h0) * (values[i] - values[i - 1]), s1 = (T(1) / h1) * (values[i + 1] - values[i]);
            r.out_[i] = (T(1) / (h0 + h1)) * (h1 * s0 + h0 * s1);
        }
        r.in_ = r.out_;
    }
    return r;
}

template <std::floating_point T, class V>
Result<ValueTrack<T, V>> ValueTrack<T, V>::create_cubic_spline(std::span<const T> times, std::span<const V> in_tangents,
                                                               std::span<const V> values,
                                                               std::span<const V> out_tangents) {
    if (in_tangents.size() != values.size() || out_tangents.size() != values.size())
        return Error{ErrorCode::invalid_argument, "CUBICSPLINE needs an in-tangent, a value and an out-tangent per key",
                     0, 0};
    auto r = create(times, values, ValueInterpolation::linear);
    if (!r) return r;
    for (std::size_t i = 0; i < values.size(); ++i)
        if (!finite(in_tangents[i]) || !finite(out_tangents[i])) return detail::key_error(i, "tangent is not finite");
    ValueTrack v = std::move(r).value();
    v.mode_ = ValueInterpolation::cubic_spline;
    v.in_.assign(in_tangents.begin(), in_tangents.end());
    v.out_.assign(out_tangents.begin(), out_tangents.end());
    return v;
}

template <std::floating_point T, class V>
V ValueTrack<T, V>::evaluate(T t, std::size_t& cursor) const noexcept {
    if (values_.size() == 1) return values_[0];
    if (std::isnan(t)) return T(t) * values_[0];
    const std::size_t i = detail::find_segment(times_, t, cursor);
    const T tc = std::clamp(t, times_.front(), times_.back());
    const T h = times_[i + 1] - times_[i], u = (tc - times_[i]) / h;
    switch (mode_) {
        case ValueInterpolation::step: return tc >= times_[i + 1] ? values_[i + 1] : values_[i];
        // At the later key's own time its value exactly (a + 1·(b − a) need not round to b).
        case ValueInterpolation::linear: return tc >= times_[i + 1] ? values_[i + 1] : values_[i] + u * (values_[i + 1] - values_[i]);
        case ValueInterpolation::cubic:
        case ValueInterpolation::cubic_spline: break;
    }
    const T u2 = u * u, u3 = u2 * u;
    const T h00 = T(2) * u3 - T(3) * u2 + T(1), h01 = T(3) * u2 - T(2) * u3;
    const T h10 = u3 - T(2) * u2 + u, h11 = u3 - u2;
    return h00 * values_[i] + h01 * values_[i + 1] + (h * h10) * out_[i] + (h * h11) * in_[i + 1];
}

template <std::floating_point T>
Result<Clip<T>> Clip<T>::create(const Skeleton<T>& skeleton, T duration, std::vector<JointTracks<T>> joints,
                                std::vector<NamedScalarTrack<T>> scalars, bool looping) {
    if (joints.size() != skeleton.size())
        return Error{ErrorCode::invalid_argument,
                     "the clip has tracks for " + std::to_string(joints.size()) + " joints, the skeleton has " +
                         std::to_string(skeleton.size()),
                     0, 0};
    if (!std::isfinite(duration) || duration < T(0))
        return Error{ErrorCode::invalid_argument, "the clip's duration must be finite and not negative", 0, 0};
    for (std::size_t i = 0; i < scalars.size(); ++i) {
        if (scalars[i].name.empty())
            return Error{ErrorCode::invalid_argument, "scalar channel " + std::to_string(i) + " has no name", 0, 0};
        for (std::size_t k = 0; k < i; ++k)
            if (scalars[k].name == scalars[i].name)
                return Error{ErrorCode::invalid_argument, "scalar channel name '" + scalars[i].name + "' is used twice",
                             0, 0};
    }
    Clip c;
    c.joints_ = std::move(joints);
    c.scalars_ = std::move(scalars);
    for (std::size_t j = 0; j < skeleton.size(); ++j) {
        c.rest_.push_back(skeleton.rest(j));
        const Vec3<T>& s = skeleton.rest(j).scale;
        if (c.joints_[j].scale || s.x != T(1) || s.y != T(1) || s.z != T(1)) c.scaled_ = true;
    }
    c.duration_ = duration;
    c.looping_ = looping;
    return c;
}

template <std::floating_point T>
T Clip<T>::clip_time(T t) const noexcept {
    if (std::isnan(t) || duration_ == T(0)) return std::isnan(t) ? t : T(0);
    if (looping_) {
        T u = std::fmod(t, duration_);
        if (u < T(0)) u += duration_;
        return u;
    }
    return std::clamp(t, T(0), duration_);
}

template <std::floating_point T>
ClipSampler<T>::ClipSampler(const Clip<T>& clip)
    : clip_(&clip),
      rotation_cursors_(clip.joint_count(), 0),
      translation_cursors_(clip.joint_count(), 0),
      scale_cursors_(clip.joint_count(), 0),
      scalar_cursors_(clip.scalars().size(), 0) {}

template <std::floating_point T>
void ClipSampler<T>::sample_clip_time(T ct, Pose<T>& out) noexcept {
    const Clip<T>& c = *clip_;
    for (std::size_t j = 0; j < c.joint_count(); ++j) {
        const JointTracks<T>& jt = c.joint(j);
        out.rotations[j] =
            jt.rotation ? detail::TrackPlayback::sample(*jt.rotation, ct, rotation_cursors_[j]) : c.rest(j).rotation;
        out.translations[j] =
            jt.translation ? jt.translation->evaluate(ct, translation_cursors_[j]) : c.rest(j).translation;
        out.scales[j] = jt.scale ? jt.scale->evaluate(ct, scale_cursors_[j]) : c.rest(j).scale;
    }
    for (std::size_t k = 0; k < c.scalars().size(); ++k)
        out.scalars[k] = c.scalars()[k].track.evaluate(ct, scalar_cursors_[k]);
}

std::optional<std::size_t> frame_count(double duration, double frame_time, double slack,
                                       std::size_t max_frames) noexcept {
    if (!(frame_time > 0) || !std::isfinite(frame_time) || !(duration >= 0) || !std::isfinite(duration) ||
        !(slack >= 0))
        return std::nullopt;
    const double n = duration / frame_time;
    // The slack, in frames (never more than half a frame, however long the clip: a slack that
    // grew with the clip once dropped frames by the hundred), plus the rounding of the division
    // itself (a few ε of n), so that a duration of exactly K frames never gains a frame.
    const double frames_slack = std::min(slack / frame_time, 0.5);
    const double k = std::ceil(n - frames_slack - 8 * std::numeric_limits<double>::epsilon() * n);
    if (!(k < double(max_frames))) return std::nullopt;
    return static_cast<std::size_t>(std::max(k, 0.0)) + 1;
}

namespace {
template <std::floating_point T>
std::size_t values_per_frame(const Clip<T>& clip) {
    return (clip.scaled() ? 10 : 7) * clip.joint_count() + clip.scalars().size();
}
}  // namespace

template <std::floating_point T>
std::optional<std::size_t> frame_count(const Clip<T>& clip, const BakeOptions& options) noexcept {
    const std::size_t max_frames =
        std::max<std::size_t>(options.max_values / std::max<std::size_t>(values_per_frame(clip), 1), 1);
    // The duration is known to T's precision at best: a float duration of 1.2 s is 1.2000000477.
    const double slack =
        options.duration_slack + 4 * double(std::numeric_limits<T>::epsilon()) * double(clip.duration());
    return frame_count(double(clip.duration()), options.frame_time, slack, max_frames);
}

template <std::floating_point T>
Result<BakedClip<T>> bake(const Clip<T>& clip, const BakeOptions& options) {
    const double ft = options.frame_time;
    if (!(ft > 0) || !std::isfinite(ft))
        return Error{ErrorCode::invalid_argument, "the frame time must be positive and finite", 0, 0};
    const std::size_t per_frame = values_per_frame(clip);
    const auto count = frame_count(clip, options);
    if (!count) {
        const double frames = std::floor(double(clip.duration()) / ft) + 1;
        return Error{ErrorCode::invalid_argument,
                     "baking " + std::to_string(double(clip.duration())) + " s at " + std::to_string(1 / ft) +
                         " frames per second makes " + std::to_string(frames) + " frames × " +
                         std::to_string(per_frame) + " values, more than the limit of " +
                         std::to_string(options.max_values) + " values",
                     0, 0};
    }
    BakedClip<T> b;
    b.frame_time = ft;
    b.end_time = double(clip.duration());
    b.frames = *count;
    b.joints = clip.joint_count();
    b.scalar_count = clip.scalars().size();
    b.rotations.assign(b.frames * b.joints, Quat<T>::identity());
    b.translations.assign(b.frames * b.joints, Vec3<T>{});
    b.scalars.assign(b.frames * b.scalar_count, T(0));
    if (clip.scaled()) b.scales.assign(b.frames * b.joints, Vec3<T>{T(1), T(1), T(1)});
    ClipSampler<T> sampler(clip);
    Pose<T> pose;
    pose.rotations.assign(b.joints, Quat<T>::identity());
    pose.translations.assign(b.joints, Vec3<T>{});
    pose.scales.assign(b.joints, Vec3<T>{T(1), T(1), T(1)});
    pose.scalars.assign(b.scalar_count, T(0));
    for (std::size_t f = 0; f < b.frames; ++f) {
        // The last frame is the clip's end; the others are at k · frame_time, the same product
        // that a file's key times come from, so that keys at those times are met exactly.
        sampler.sample_clip_time(f + 1 == b.frames ? clip.duration() : T(double(f) * ft), pose);
        std::copy(pose.rotations.begin(), pose.rotations.end(), b.rotations.begin() + std::ptrdiff_t(f * b.joints));
        std::copy(pose.translations.begin(), pose.translations.end(),
                  b.translations.begin() + std::ptrdiff_t(f * b.joints));
        std::copy(pose.scalars.begin(), pose.scalars.end(), b.scalars.begin() + std::ptrdiff_t(f * b.scalar_count));
        if (!b.scales.empty())
            std::copy(pose.scales.begin(), pose.scales.end(), b.scales.begin() + std::ptrdiff_t(f * b.joints));
        if (options.progress) options.progress(double(f + 1) / double(b.frames));
    }
    return b;
}

namespace {

// Which tracks a clip made from frames has, per joint.
struct TrackSet {
    bool rotation = false, translation = false, scale = false;
};

// The frames as linear (slerp) tracks, one key per frame at its time, where `which` says; the
// scalar channels named `scalar_names`.
template <class T, class Which>
Result<Clip<T>> frames_to_clip(const Skeleton<T>& skeleton, const BakedClip<T>& b, T duration, Which which,
                               const std::vector<std::string>& scalar_names, bool looping) {
    const std::size_t frames = b.frames;
    std::vector<T> times(frames);
    // Strictly increasing: frame_count leaves more than T's rounding of the duration between the
    // last whole frame and the end.
    for (std::size_t k = 0; k < frames; ++k) times[k] = T(b.time(k));
    std::vector<JointTracks<T>> joints(b.joints);
    std::vector<Quat<T>> q(frames);
    std::vector<Vec3<T>> v(frames);
    for (std::size_t j = 0; j < b.joints; ++j) {
        const TrackSet w = which(j);
        if (w.rotation) {
            for (std::size_t k = 0; k < frames; ++k) q[k] = b.rotation(k, j);
            auto r = RotationTrack<T>::create(times, q, Interpolation::slerp);
            if (!r) return r.error();
            joints[j].rotation = std::move(r).value();
        }
        if (w.translation) {
            for (std::size_t k = 0; k < frames; ++k) v[k] = b.translation(k, j);
            auto r = TranslationTrack<T>::create(times, v, ValueInterpolation::linear);
            if (!r) return r.error();
            joints[j].translation = std::move(r).value();
        }
        if (w.scale) {
            for (std::size_t k = 0; k < frames; ++k) v[k] = b.scale(k, j);
            auto r = ScaleTrack<T>::create(times, v, ValueInterpolation::linear);
            if (!r) return r.error();
            joints[j].scale = std::move(r).value();
        }
    }
    std::vector<NamedScalarTrack<T>> scalars;
    std::vector<T> s(frames);
    for (std::size_t c = 0; c < b.scalar_count; ++c) {
        for (std::size_t k = 0; k < frames; ++k) s[k] = b.scalar(k, c);
        auto r = ScalarTrack<T>::create(times, s, ValueInterpolation::linear);
        if (!r) return r.error();
        scalars.push_back({c < scalar_names.size() ? scalar_names[c] : "scalar" + std::to_string(c), std::move(r).value()});
    }
    return Clip<T>::create(skeleton, duration, std::move(joints), std::move(scalars), looping);
}

}  // namespace

template <std::floating_point T>
Result<Clip<T>> resample(const Skeleton<T>& skeleton, const Clip<T>& clip, const BakeOptions& options) {
    auto baked = bake(clip, options);
    if (!baked) return baked.error();
    std::vector<std::string> names;
    for (const auto& s : clip.scalars()) names.push_back(s.name);
    return frames_to_clip(
        skeleton, *baked, clip.duration(),
        [&](std::size_t j) {
            const auto& t = clip.joint(j);
            return TrackSet{t.rotation.has_value(), t.translation.has_value(), t.scale.has_value()};
        },
        names, clip.looping());
}

template <std::floating_point T>
Result<Clip<T>> clip_from_frames(const Skeleton<T>& skeleton, const BakedClip<T>& frames, bool looping) {
    if (frames.joints != skeleton.size())
        return Error{ErrorCode::invalid_argument,
                     "clip_from_frames: the frames have " + std::to_string(frames.joints) + " joints, the skeleton " +
                         std::to_string(skeleton.size()),
                     0, 0};
    if (frames.frames == 0)
        return Clip<T>::create(skeleton, T(0), std::vector<JointTracks<T>>(skeleton.size()), {}, looping);
    return frames_to_clip(
        skeleton, frames, T(frames.time(frames.frames - 1)),
        [&](std::size_t j) {
            bool moves = false;
            for (std::size_t k = 0; k < frames.frames && !moves; ++k)
                moves = frames.translation(k, j) != skeleton.rest(j).translation;
            return TrackSet{true, moves, !frames.scales.empty()};
        },
        {}, looping);
}

#define ORIENT_ANIM_CLIP(T)                                                                       \
    template class ValueTrack<T, T>;                                                              \
    template class ValueTrack<T, Vec3<T>>;                                                        \
    template class Clip<T>;                                                                       \
    template class ClipSampler<T>;                                                                \
    template struct BakedClip<T>;                                                                 \
    template Result<BakedClip<T>> bake(const Clip<T>&, const BakeOptions&);                       \
    template std::optional<std::size_t> frame_count(const Clip<T>&, const BakeOptions&) noexcept; \
    template Result<Clip<T>> resample(const Skeleton<T>&, const Clip<T>&, const BakeOptions&);                    \
    template Result<Clip<T>> clip_from_frames(const Skeleton<T>&, const BakedClip<T>&, bool);
ORIENT_ANIM_CLIP(float)
ORIENT_ANIM_CLIP(double)
#undef ORIENT_ANIM_CLIP

}  // namespace orient::anim
