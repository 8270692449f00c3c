// Pose blending, additive layers and crossfades.
#include <orient/anim/blend.hpp>
#include <orient/interpolate.hpp>

#include <algorithm>
#include <cmath>

namespace orient::anim {

template <std::floating_point T>
void blend_poses(std::span<const BlendLayer<T>> layers, Pose<T>& out) noexcept {
    const std::size_t joints = out.size();
    for (std::size_t j = 0; j < joints; ++j) {
        Quat<T> sum = Quat<T>::from_xyzw(T(0), T(0), T(0), T(0));
        Vec3<T> tsum{}, ssum{};
        T wsum = T(0);
        const Quat<T>* first = nullptr;
        for (const BlendLayer<T>& l : layers) {
            const T w = l.mask.empty() ? l.weight : l.weight * l.mask[j];
            if (w == T(0)) continue;
            const Quat<T>& q = l.pose->rotations[j];
            if (!first) first = &q;
            // Align to the first contributing rotation: q and −q are the same rotation.
            sum = sum + (dot(*first, q) < T(0) ? -w : w) * q;
            tsum = tsum + w * l.pose->translations[j];
            ssum = ssum + w * l.pose->scales[j];
            wsum += w;
        }
        if (wsum == T(0)) continue;
        const auto n = try_normalize(sum);
        out.rotations[j] = n ? *n : *first;  // a zero sum needs opposite rotations at equal weights
        out.translations[j] = (T(1) / wsum) * tsum;
        out.scales[j] = (T(1) / wsum) * ssum;
    }
    for (std::size_t k = 0; k < out.scalars.size(); ++k) {
        T s = T(0), wsum = T(0);
        for (const BlendLayer<T>& l : layers) s += l.weight * l.pose->scalars[k], wsum += l.weight;
        if (wsum != T(0)) out.scalars[k] = s / wsum;
    }
}

template <std::floating_point T>
void difference(const Pose<T>& pose, const Pose<T>& reference, Pose<T>& out) noexcept {
    for (std::size_t j = 0; j < pose.size(); ++j) {
        out.rotations[j] = conjugate(reference.rotations[j]) * pose.rotations[j];
        out.translations[j] = pose.translations[j] - reference.translations[j];
        const Vec3<T>&a = pose.scales[j], &b = reference.scales[j];
        out.scales[j] = {a.x / b.x, a.y / b.y, a.z / b.z};
    }
    for (std::size_t k = 0; k < pose.scalars.size(); ++k) out.scalars[k] = pose.scalars[k] - reference.scalars[k];
}

template <std::floating_point T>
void apply_additive(const Pose<T>& base, const Pose<T>& delta, T weight, Pose<T>& out) noexcept {
    if (weight == T(0)) {  // exactly the base
        if (&out != &base) out = base;
        return;
    }
    for (std::size_t j = 0; j < base.size(); ++j) {
        const Quat<T> d = weight == T(1) ? delta.rotations[j] : slerp(Quat<T>::identity(), delta.rotations[j], weight);
        out.rotations[j] = base.rotations[j] * d;
        out.translations[j] = base.translations[j] + weight * delta.translations[j];
        const Vec3<T> one{T(1), T(1), T(1)};
        out.scales[j] = times(base.scales[j], one + weight * (delta.scales[j] - one));
    }
    for (std::size_t k = 0; k < base.scalars.size(); ++k) out.scalars[k] = base.scalars[k] + weight * delta.scalars[k];
}

template <std::floating_point T>
Crossfade<T>::Crossfade(const Skeleton<T>& skeleton, const Clip<T>& a, const Clip<T>& b, T start, T duration)
    : a_(a), b_(b), scratch_(Pose<T>::rest(skeleton, b.scalars().size())), start_(start), duration_(duration) {}

template <std::floating_point T>
T Crossfade<T>::weight(T t) const noexcept {
    if (!(duration_ > T(0))) return t >= start_ ? T(1) : T(0);
    const T u = std::clamp((t - start_) / duration_, T(0), T(1));
    return u * u * (T(3) - T(2) * u);
}

template <std::floating_point T>
void Crossfade<T>::sample(T t, Pose<T>& out) noexcept {
    const T w = weight(t);
    if (w < T(1)) a_.sample(t, out);
    if (w == T(0)) return;
    b_.sample(t, scratch_);
    if (w == T(1)) {
        out = scratch_;  // same sizes: copies without allocating
        return;
    }
    const BlendLayer<T> layers[2] = {{&out, T(1) - w, {}}, {&scratch_, w, {}}};
    blend_poses<T>(layers, out);
}

template <std::floating_point T>
void blend_into(BakedClip<T>& frames, const Skeleton<T>& skeleton, const Clip<T>& other, T weight,
                std::span<const T> mask) {
    ClipSampler<T> sampler(other);
    if (frames.scales.empty() && other.scaled())  // the other clip scales: the frames gain their scales
        frames.scales.assign(frames.frames * frames.joints, Vec3<T>{T(1), T(1), T(1)});
    Pose<T> theirs = Pose<T>::rest(skeleton, other.scalars().size());
    for (std::size_t f = 0; f < frames.frames; ++f) {
        sampler.sample(T(frames.time(f)), theirs);
        for (std::size_t j = 0; j < frames.joints; ++j) {
            // Two poses: the rotation at the weight along the geodesic (slerp, exact at any
            // angle; a normalised sum would be up to 0.13 rad off for a 179° pair at 0.3),
            // translations and scales by linear interpolation.
            const T w = mask.empty() ? weight : weight * mask[j];
            frames.rotation(f, j) = slerp(frames.rotation(f, j), theirs.rotations[j], w);
            frames.translation(f, j) = frames.translation(f, j) + w * (theirs.translations[j] - frames.translation(f, j));
            if (!frames.scales.empty()) {
                Vec3<T>& s = frames.scales[f * frames.joints + j];
                s = s + w * (theirs.scales[j] - s);
            }
        }
    }
}

#define ORIENT_ANIM_BLEND(T)                                                            \
    template void blend_poses(std::span<const BlendLayer<T>>, Pose<T>&) noexcept;       \
    template void difference(const Pose<T>&, const Pose<T>&, Pose<T>&) noexcept;        \
    template void apply_additive(const Pose<T>&, const Pose<T>&, T, Pose<T>&) noexcept; \
    template class Crossfade<T>;                                                        \
    template void blend_into(BakedClip<T>&, const Skeleton<T>&, const Clip<T>&, T, std::span<const T>);
ORIENT_ANIM_BLEND(float)
ORIENT_ANIM_BLEND(double)
#undef ORIENT_ANIM_BLEND

}  // namespace orient::anim
