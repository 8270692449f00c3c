#pragma once
// The playback path of step, slerp and nlerp rotation tracks (RotationTrack::sample), defined
// here rather than in track.cpp so that ClipSampler (anim/clip.cpp), which runs it once per
// joint per frame, can inline it (bench/bench_playback.cpp measures the pair).
#include <orient/interpolate.hpp>
#include <orient/track.hpp>

#include "numeric.hpp"
#include "segments.hpp"

#include <cmath>

namespace orient {

namespace detail {

struct TrackPlayback {
    template <std::floating_point T>
    static Quat<T> sample(const RotationTrack<T>& track, T time, std::size_t& cursor) noexcept {
        using Wide = typename RotationTrack<T>::Wide;
        const Interpolation mode = track.mode_;
        const bool plain = mode == Interpolation::step || mode == Interpolation::slerp || mode == Interpolation::nlerp;
        if (std::isnan(time) || !plain) return track.evaluate(time, cursor).rotation;
        const std::vector<T>& times = track.times_;
        const std::vector<Quat<T>>& keys = track.keys_;
        const std::size_t n = keys.size();
        if (n == 1) return keys[0];
        // Inside the keys' span (all of playback but its ends) the time is its own; only outside
        // does the extrapolation rule map it.
        T t = time;
        if (!(t > times.front() && t < times.back())) {
            const auto m = track.map_time(time);
            t = m.t;
            if (m.held || t >= times.back()) return t >= times.back() ? keys[n - 1] : keys[0];
        }
        // The cursor's segment or one a few keys on (forward playback moves a few keys per frame:
        // 120 Hz keys at 60 Hz, two), before the general search. find_segment walks the same way,
        // but with the checks for NaN and for the last key's own time, which t (inside the span,
        // above) does not need: calling it here cost 1.5 ns per joint (bench_playback.cpp).
        std::size_t i = cursor;
        if (i + 1 < n && times[i] <= t) {
            for (int k = 0; k < 4 && i + 2 < n && t >= times[i + 1]; ++k) ++i;
            if (t < times[i + 1])
                cursor = i;
            else
                i = find_segment(times, t, cursor);
        } else {
            i = find_segment(times, t, cursor);
        }
        // At a key's own time, the key itself (slerp at u = 1 need not round to it).
        if (t >= times[i + 1]) return keys[i + 1];
        if (mode == Interpolation::step || t == times[i]) return keys[i];
        const auto& arc = track.arcs_[i];
        const Wide u = (Wide(t) - Wide(times[i])) * arc.rate;
        if (mode == Interpolation::nlerp) return nlerp(keys[i], keys[i + 1], T(u));
        // slerp: cos(uω)·a + sin(uω)·p with the segment's arc (RotationTrack::create). For a float
        // track this is computed in double from an a and p orthonormal to double's rounding, so
        // its norm is 1 far within float's; a double track takes one Newton step towards unit
        // length, as slerp does.
        Wide s, c;
        sin_cos_for<T>(u * arc.omega, s, c);
        const Quat<Wide> r = c * convert<Wide>(keys[i]) + s * arc.p;
        if constexpr (sizeof(T) <= 4)
            return convert<T>(r);
        else
            return ((Wide(3) - squared_norm(r)) / Wide(2)) * r;
    }
};

}  // namespace detail

template <std::floating_point T>
Quat<T> RotationTrack<T>::sample(T time, std::size_t& cursor) const noexcept {
    return detail::TrackPlayback::sample(*this, time, cursor);
}

}  // namespace orient
