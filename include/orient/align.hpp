#pragma once
/// \file align.hpp
/// The rotation that best aligns two sets of vectors (Wahba's problem), with its residual and
/// the covariance of its error: what attitude determination from vector observations (star
/// trackers, sun sensors, magnetometers) and point-set registration (Kabsch) need.

#include <orient/mat3.hpp>
#include <orient/quat.hpp>
#include <orient/result.hpp>
#include <orient/vec3.hpp>

#include <concepts>
#include <span>

namespace orient {

/// The result of `align_vectors`: the rotation, how well it fits, whether it is unique, and its error's covariance.
template <std::floating_point T>
struct Alignment {
    /// The rotation C minimising Σ wᵢ |aᵢ − C bᵢ|² (unit quaternion, w ≥ 0).
    Quat<T> rotation;
    /// The root of that sum at the optimum, √(Σ wᵢ |aᵢ − C bᵢ|²), summed directly from the
    /// residuals (so that a perfect fit gives 0, not the root of a cancellation).
    T rssd = 0;
    /// False when the vectors do not determine the rotation: all aᵢ (or all bᵢ) on one line
    /// (a single pair, or parallel pairs), so any turn about that line fits as well. `rotation`
    /// is then the smallest rotation that fits (the shortest arc between the lines).
    bool unique = true;
    /// The covariance of C's error (a small rotation vector in the frame of the aᵢ) per unit
    /// variance of the measurements weighted by wᵢ: `(tr(M) I − M)⁻¹` with `M = B Cᵀ` and
    /// `B = Σ wᵢ aᵢ bᵢᵀ` (Markley, "Attitude determination using vector observations and the
    /// singular value decomposition", J. Astronautical Sciences 36(3), 1988). Infinite (or
    /// NaN) entries when `unique` is false.
    Mat3<T> covariance{};
};

/// Solves Wahba's problem by Davenport's q-method (the quaternion of the largest eigenvalue of
/// the 4×4 matrix K built from B, by Jacobi's method; Davenport 1968, as presented by Markley &
/// Mortari, "Quaternion attitude estimation using vector observations", J. Astronautical
/// Sciences 48(2–3), 2000), computed in double (long double for long double). Always a proper
/// rotation, never a reflection. Accuracy (docs/accuracy.md): against the long-double optimum of
/// the same pairs, within 4 ε times the problem's condition λ₁/(λ₁ − λ₂) (measured 2.2 ε; the
/// raw error is 0.95 ε RMS in double, larger only for nearly degenerate sets of vectors, where
/// the optimum itself moves by ε over the gap). `weights` empty means all 1; otherwise one per pair,
/// non-negative and finite. Errors: `a` and `b` of different lengths or empty, a non-finite
/// vector, a bad weight, or every weight zero; each names the offending index.
template <std::floating_point T>
[[nodiscard]] Result<Alignment<T>> align_vectors(std::span<const Vec3<T>> a, std::span<const Vec3<T>> b,
                                                 std::span<const T> weights = {});

}  // namespace orient
