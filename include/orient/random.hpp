#pragma once
/// \file random.hpp
/// Rotations drawn uniformly (by the Haar measure: every orientation equally likely), from any
/// C++ random bit generator.

#include <orient/quat.hpp>

#include <cmath>
#include <concepts>
#include <numbers>
#include <random>

namespace orient {

/// The rotation of Shoemake's subgroup algorithm ("Uniform random rotations", Graphics Gems III,
/// 1992) for u₁, u₂, u₃ in [0, 1): the unit quaternion `(√(1−u₁) sin 2πu₂, √(1−u₁) cos 2πu₂,
/// √u₁ sin 2πu₃, √u₁ cos 2πu₃)` as `x, y, z, w`, made canonical (w ≥ 0, as every orient
/// function that chooses between q and −q: `canonical`). Uniform u's give rotations uniform by
/// the Haar measure (every orientation equally likely). Computed in double; unit within 1 ε of
/// T. For callers that bring their own uniforms (the Python package draws them from NumPy's
/// generators).
template <std::floating_point T>
[[nodiscard]] Quat<T> rotation_from_uniforms(double u1, double u2, double u3) noexcept {
    const double a = 2 * std::numbers::pi * u2, b = 2 * std::numbers::pi * u3;
    const double r1 = std::sqrt(1 - u1), r2 = std::sqrt(u1);
    const double x = r1 * std::sin(a), y = r1 * std::cos(a), z = r2 * std::sin(b), w = r2 * std::cos(b);
    const double n = std::sqrt(x * x + y * y + z * z + w * w);  // 1 up to rounding: made exact to T
    return canonical(Quat<T>::from_xyzw(T(x / n), T(y / n), T(z / n), T(w / n)));
}

/// A uniformly distributed random rotation drawn from any C++ random bit generator: three
/// uniforms on [0, 1) through `rotation_from_uniforms`. The sequence for a seed depends on the
/// standard library's `uniform_real_distribution`.
template <std::floating_point T, std::uniform_random_bit_generator G>
[[nodiscard]] Quat<T> random_rotation(G& generator) {
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    const double u1 = uniform(generator), u2 = uniform(generator), u3 = uniform(generator);
    return rotation_from_uniforms<T>(u1, u2, u3);
}

}  // namespace orient
