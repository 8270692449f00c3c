#pragma once
// Locating the segment of a time among sorted knot times, with a cursor: O(1) when samples
// move forward by at most four segments (the common case in playback), O(log n) otherwise.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

namespace orient::detail {

/// Segment i (0 ≤ i < times.size() − 1) with times[i] ≤ t < times[i + 1] after clamping t into
/// [times.front(), times.back()] (the last segment also takes t = times.back()), so that a
/// key's own time starts its segment and the key is hit exactly; NaN gives 0. `cursor` is the
/// segment of the previous call and is updated. Requires at least two strictly increasing
/// times.
template <class T>
std::size_t find_segment(const std::vector<T>& times, T t, std::size_t& cursor) {
    const std::size_t n = times.size() - 1;
    if (std::isnan(t)) return cursor = 0;
    if (cursor >= n) cursor = 0;
    const auto inside = [&](std::size_t i) {
        return times[i] <= t && (t < times[i + 1] || (i + 1 == n && t <= times[n]));
    };
    if (inside(cursor)) return cursor;
    // Playback moves forward by a few keys per frame (120 Hz keys at 60 Hz: two): a short walk
    // forward before the binary search.
    if (t > times[cursor])
        for (std::size_t i = cursor + 1; i < n && i <= cursor + 4; ++i)
            if (inside(i)) return cursor = i;
    const T tc = std::clamp(t, times.front(), times.back());
    std::size_t i = static_cast<std::size_t>(std::upper_bound(times.begin(), times.end(), tc) - times.begin());
    i = i == 0 ? 0 : std::min(i - 1, n - 1);
    return cursor = i;
}

/// The segment of t (clamped into the knots' range) and the fraction u ∈ [0, 1] of the way
/// through it, computed in C; NaN gives segment 0 and u NaN. With `extend`, t itself is not
/// clamped: before the first knot u < 0 in the first segment, after the last u > 1 in the last.
template <class C, class T>
std::pair<std::size_t, C> locate(const std::vector<T>& times, T t, std::size_t& cursor, bool extend = false) {
    const std::size_t i = find_segment(times, t, cursor);
    if (std::isnan(t)) return {0, C(t)};
    const C tc = extend ? C(t) : std::clamp(C(t), C(times.front()), C(times.back()));
    return {i, (tc - C(times[i])) / (C(times[i + 1]) - C(times[i]))};
}

/// The n knot times t0, t0 + dt, t0 + 2 dt, …
template <class T>
std::vector<T> uniform_times(T t0, T dt, std::size_t n) {
    std::vector<T> t(n);
    for (std::size_t i = 0; i < n; ++i) t[i] = t0 + T(i) * dt;
    return t;
}

}  // namespace orient::detail
