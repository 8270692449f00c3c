#pragma once
/// \file batch.hpp
/// Batched operations on many rotations at once, over structure-of-arrays spans (one span per
/// component), in `float` and `double`. SIMD kernels (Google Highway) chosen at run time for
/// the best instruction set this CPU has (SSE4, AVX2, AVX-512, NEON where built), one dispatch
/// per call; `set_path(Path::scalar)` forces the scalar reference path. Part of the
/// `orient::batch` library; nothing of Highway in this header.
///
/// Each function (overloaded for float and double, so that `Quats` pass where `ConstQuats` are
/// taken) processes `n = out.size()` elements; every input span must have at least
/// that many (precondition, checked by `ORIENT_ASSERT` in checked builds). Spans need no
/// particular alignment and may not overlap unless an input is the very same span as the
/// output (in-place use). Bounds against the scalar functions of `quat.hpp` and
/// `rotation_matrix.hpp` are stated per function (ε = machine epsilon of T) and tested on
/// every compiled target; NaN lanes give NaN and leave other lanes alone.

#include <concepts>
#include <cstddef>
#include <span>

namespace orient::batch {

/// Quaternions as four component arrays.
template <std::floating_point T>
struct Quats {
    std::span<T> x, y, z, w;
    [[nodiscard]] std::size_t size() const noexcept { return x.size(); }
};
template <std::floating_point T>
struct ConstQuats {
    std::span<const T> x, y, z, w;
    ConstQuats() = default;
    ConstQuats(std::span<const T> x_, std::span<const T> y_, std::span<const T> z_, std::span<const T> w_)
        : x(x_), y(y_), z(z_), w(w_) {}
    ConstQuats(const Quats<T>& q) : x(q.x), y(q.y), z(q.z), w(q.w) {}  // NOLINT: implicit by design
    [[nodiscard]] std::size_t size() const noexcept { return x.size(); }
};

/// Vectors as three component arrays.
template <std::floating_point T>
struct Vecs {
    std::span<T> x, y, z;
    [[nodiscard]] std::size_t size() const noexcept { return x.size(); }
};
template <std::floating_point T>
struct ConstVecs {
    std::span<const T> x, y, z;
    ConstVecs() = default;
    ConstVecs(std::span<const T> x_, std::span<const T> y_, std::span<const T> z_) : x(x_), y(y_), z(z_) {}
    ConstVecs(const Vecs<T>& v) : x(v.x), y(v.y), z(v.z) {}  // NOLINT: implicit by design
    [[nodiscard]] std::size_t size() const noexcept { return x.size(); }
};

/// 3×3 matrices as nine arrays, `m[3 * row + col]`, row-major like `Mat3`.
template <std::floating_point T>
struct Mats {
    std::span<T> m[9];
    [[nodiscard]] std::size_t size() const noexcept { return m[0].size(); }
};

/// `q / |q|`, per element. Within 2 ε (components) of `normalize(q)`. Zero gives NaN, as there.
void normalize(ConstQuats<float> q, Quats<float> out) noexcept;
void normalize(ConstQuats<double> q, Quats<double> out) noexcept;

/// `conj(q)`, exact.
void conjugate(ConstQuats<float> q, Quats<float> out) noexcept;
void conjugate(ConstQuats<double> q, Quats<double> out) noexcept;

/// The Hamilton product `a b`, per element. Within 4 ε (components, unit inputs) of `a * b`
/// (the kernels may fuse multiply-adds).
void multiply(ConstQuats<float> a, ConstQuats<float> b, Quats<float> out) noexcept;
void multiply(ConstQuats<double> a, ConstQuats<double> b, Quats<double> out) noexcept;

/// `q v q*` for unit q, per element. Within 6 ε · |v| of `rotate(q, v)`.
void rotate(ConstQuats<float> q, ConstVecs<float> v, Vecs<float> out) noexcept;
void rotate(ConstQuats<double> q, ConstVecs<double> v, Vecs<double> out) noexcept;

/// The rotation matrix of q (scaled by 2/|q|², as `to_matrix`), per element. Within 4 ε of
/// `to_matrix(q)` (which computes float in double; the float kernel computes in float).
void to_matrix(ConstQuats<float> q, Mats<float> out) noexcept;
void to_matrix(ConstQuats<double> q, Mats<double> out) noexcept;

/// `nlerp(a, b, t)` per element: b flipped to a's hemisphere, linear blend, normalised. With
/// one `t` per element, or one shared `t`. Within 3 ε (components) of `nlerp`.
void nlerp(ConstQuats<float> a, ConstQuats<float> b, std::span<const float> t, Quats<float> out) noexcept;
void nlerp(ConstQuats<double> a, ConstQuats<double> b, std::span<const double> t, Quats<double> out) noexcept;
void nlerp(ConstQuats<float> a, ConstQuats<float> b, float t, Quats<float> out) noexcept;
void nlerp(ConstQuats<double> a, ConstQuats<double> b, double t, Quats<double> out) noexcept;

/// Which implementation the batch functions use.
enum class Path : unsigned char {
    best,    ///< the best SIMD target this CPU supports (default)
    scalar,  ///< the scalar reference: orient's one-at-a-time functions in a loop
};
void set_path(Path path) noexcept;
[[nodiscard]] Path path() noexcept;

/// The name of the SIMD target the next call will use ("AVX3", "AVX2", "SSE4", …, or
/// "scalar" when forced).
[[nodiscard]] const char* target_name() noexcept;

}  // namespace orient::batch
