#pragma once
/// \file average.hpp
/// Means of many orientations: the exact weighted chordal mean, and a fast approximate blend.

#include <orient/quat.hpp>

#include <concepts>
#include <optional>
#include <span>

namespace orient {

/// Weighted mean of unit quaternions: the unit quaternion q maximising Σ wᵢ (q · qᵢ)², i.e.
/// the rotation minimising the weighted sum of squared chordal distances ‖R − Rᵢ‖²_F (Markley,
/// Cheng, Crassidis & Oshman, "Averaging quaternions", J. Guidance, Control, and Dynamics
/// 30(4), 2007): the eigenvector of the largest eigenvalue of M = Σ wᵢ qᵢ qᵢᵀ, found by
/// Jacobi's method on the 4×4 symmetric matrix. Signs of the inputs do not matter (q and −q
/// are the same rotation). Returns `w ≥ 0`. `weights` empty means equal weights; otherwise
/// it must be as long as `quats` (precondition), with non-negative entries. Returns
/// `std::nullopt` when the mean is not defined: no input, all weights zero, a negative
/// weight, a non-finite input, or two eigenvalues tied for largest (e.g. two rotations π
/// apart with equal weights).
template <std::floating_point T>
[[nodiscard]] std::optional<Quat<T>> average(std::span<const Quat<T>> quats, std::span<const T> weights = {});

/// Fast approximate blend: `normalize(Σ wᵢ sᵢ qᵢ)` with each sign sᵢ = ±1 putting qᵢ in the
/// hemisphere of the first input. For two inputs it is nlerp. It agrees with `average` to
/// second order in the spread of the inputs and skips the 4×4 eigenproblem; measured over
/// clusters of 10 rotations (tests/unit/test_average.cpp), it differs from `average` by at
/// most 1.5e-3 rad when they lie within 0.5 rad of a centre, 1.5e-5 rad within 0.1 rad and
/// 2e-7 rad within 0.02 rad (error ∝ spread³). `weights` as for `average`. `std::nullopt` when the
/// weighted sum is zero or not finite, or a weight is negative.
template <std::floating_point T>
[[nodiscard]] std::optional<Quat<T>> blend(std::span<const Quat<T>> quats, std::span<const T> weights = {});

}  // namespace orient
