#pragma once
/// \file euler_filter.hpp
/// Making sequences of Euler angles continuous: the other solution of a triple, and the
/// Euler filter of animation curve editors, for all 24 conventions.

#include <orient/euler.hpp>

#include <concepts>
#include <span>

namespace orient {

/// The other triple of the same convention that denotes the same rotation:
/// `(a + π, π − b, c + π)` for Tait–Bryan sequences, `(a + π, −b, c + π)` for proper ones
/// (angles not wrapped, so it may leave the canonical ranges).
template <std::floating_point T>
[[nodiscard]] EulerAngles<T> alternate_solution(const EulerAngles<T>& e) noexcept;

/// The Euler filter: writes to `out` the continuous equivalent of the sequence `in` (a BVH
/// channel curve, a recorded attitude). `out[0]` is `in[0]`; each later `out[i]` denotes the
/// same rotation as `in[i]` and is, among the 2π shifts of its angles and the alternate
/// solution, the triple closest to `out[i − 1]` (least sum of squared angle differences).
/// At gimbal lock (middle angle within 8 ε of its singularity), where only the sum or
/// difference of the first and third angles is defined, it splits that between them as
/// close to `out[i − 1]` as possible. What Blender's and Maya's Euler filters do for curves,
/// for every convention. Requires `in.size() == out.size()` and one convention throughout;
/// `in` and `out` may be the same span (filtering in place). NaN in gives NaN out.
template <std::floating_point T>
void euler_filter(std::span<const EulerAngles<T>> in, std::span<EulerAngles<T>> out) noexcept;

}  // namespace orient
