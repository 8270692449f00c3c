// Matrix → quaternion (accurate and fast), orthonormality checks, nearest rotation.
#include <orient/rotation_matrix.hpp>

#include <orient/detail/shepperd.hpp>

#include "numeric.hpp"

#include <algorithm>
#include <cmath>

namespace orient {

namespace {

template <std::floating_point T>
T sq(T v) noexcept {
    return v * v;
}

// |c| where c = ½ sqrt(1 + t) if t > η, else ½ sqrt(n / (3 − t)), n the sum of squares of the
// three off-diagonal terms that determine c: Sarabandi & Thomas (2018), eqs. for each of w,
// x, y, z. For small 1 + t the diagonal form cancels; the off-diagonal form does not. The
// paper takes η = 0; measured here (tests/accuracy), η = −½ (diagonal form whenever
// |c| > 0.35) lowers the largest error over 2·10⁶ rotations from 0.70 ε to 0.60 ε.
template <std::floating_point T>
T magnitude(T t, T n) noexcept {
    return t > T(-0.5) ? T(0.5) * std::sqrt(T(1) + t) : T(0.5) * std::sqrt(n / (T(3) - t));
}

}  // namespace

template <std::floating_point T>
Quat<T> to_quat(const Mat3<T>& mt) noexcept {
    if constexpr (sizeof(T) <= 4) {
        // float: Shepperd's method in double (one square root, one division), rounded once.
        // A float rotation matrix is orthonormal only to within its rounding, and the methods
        // differ in how that noise reaches the quaternion: measured (docs/accuracy.md) 0.42 ε
        // against 0.35 ε for Sarabandi–Thomas in double, both within the 0.75 ε target, at a
        // third of the cost (four square roots).
        const Quat<double> q = detail::shepperd<double, true>(Mat3<double>::from_rows(
            mt(0, 0), mt(0, 1), mt(0, 2), mt(1, 0), mt(1, 1), mt(1, 2), mt(2, 0), mt(2, 1), mt(2, 2)));
        return Quat<T>::from_xyzw(T(q.x), T(q.y), T(q.z), T(q.w));
    }
    // double and long double: computed in themselves.
    using C = T;
    const Mat3<C>& m = mt;
    const C r11 = m(0, 0), r22 = m(1, 1), r33 = m(2, 2);
    const C d32 = m(2, 1) - m(1, 2), d13 = m(0, 2) - m(2, 0), d21 = m(1, 0) - m(0, 1);
    const C s12 = m(0, 1) + m(1, 0), s13 = m(0, 2) + m(2, 0), s23 = m(1, 2) + m(2, 1);

    C w = magnitude(r11 + r22 + r33, sq(d32) + sq(d13) + sq(d21));
    C x = magnitude(r11 - r22 - r33, sq(d32) + sq(s12) + sq(s13));
    C y = magnitude(r22 - r11 - r33, sq(d13) + sq(s12) + sq(s23));
    C z = magnitude(r33 - r11 - r22, sq(d21) + sq(s13) + sq(s23));

    // Signs relative to the largest component, which is taken positive: each other sign is
    // that of the one sum or difference that equals 4·pivot·component (Shepperd). The
    // pivot is ≥ ½, so those terms are far from zero whenever the component is not tiny.
    if (w >= x && w >= y && w >= z) {
        x = std::copysign(x, d32), y = std::copysign(y, d13), z = std::copysign(z, d21);
    } else if (x >= y && x >= z) {
        w = std::copysign(w, d32), y = std::copysign(y, s12), z = std::copysign(z, s13);
    } else if (y >= z) {
        w = std::copysign(w, d13), x = std::copysign(x, s12), z = std::copysign(z, s23);
    } else {
        w = std::copysign(w, d21), x = std::copysign(x, s13), y = std::copysign(y, s23);
    }
    const Quat<T> q = Quat<T>::from_wxyz(T(w), T(x), T(y), T(z));
    return std::signbit(w) ? -q : q;
}

template <std::floating_point T>
Quat<T> to_quat_fast(const Mat3<T>& m) noexcept {
    return detail::shepperd(m);
}

template <std::floating_point T>
T orthonormality_error(const Mat3<T>& m) noexcept {
    const Mat3<T> g = transpose(m) * m;
    T e = T(0);
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            const T d = std::fabs(g(i, j) - (i == j ? T(1) : T(0)));
            e = (d > e || std::isnan(d)) ? d : e;
        }
    return e;
}

template <std::floating_point T>
bool is_rotation(const Mat3<T>& m, T tolerance) noexcept {
    return orthonormality_error(m) <= tolerance && determinant(m) > T(0);
}

namespace {

template <std::floating_point T>
Mat3<T> cofactor(const Mat3<T>& m) noexcept {
    Mat3<T> c;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            const int i1 = (i + 1) % 3, i2 = (i + 2) % 3, j1 = (j + 1) % 3, j2 = (j + 2) % 3;
            c(i, j) = m(i1, j1) * m(i2, j2) - m(i1, j2) * m(i2, j1);
        }
    return c;
}

}  // namespace

template <std::floating_point T>
Orthonormalized<T> orthonormalize(const Mat3<T>& m) noexcept {
    T scale = T(0);
    for (T v : m.data) {
        if (!std::isfinite(v)) return {Mat3<T>::identity(), OrthonormalizeStatus::singular};
        scale = std::max(scale, std::fabs(v));
    }
    if (scale == T(0)) return {Mat3<T>::identity(), OrthonormalizeStatus::singular};
    Mat3<T> x;
    for (unsigned i = 0; i < 9; ++i) x.data[i] = m.data[i] / scale;
    const T det0 = determinant(x);
    // Relative to the largest entry, a determinant this small means the matrix has lost a
    // dimension to rounding: its polar factor is not determined by the data.
    if (!(std::fabs(det0) > T(64) * detail::eps<T>)) return {Mat3<T>::identity(), OrthonormalizeStatus::singular};
    if (det0 < T(0)) return {Mat3<T>::identity(), OrthonormalizeStatus::reflection};

    // Newton's iteration for the orthogonal polar factor, X ← ½(ζX + (ζX)⁻ᵀ),
    // (ζX)⁻ᵀ = cof(X)/(ζ det X), with ζ = |det X|^(−1/3). Converges quadratically; stop
    // when a step changes no entry by more than a few ε, then take one more step.
    bool converged = false;
    for (int iter = 0; iter < 100; ++iter) {
        const T d = determinant(x);
        const T zeta = T(1) / std::cbrt(d);
        const Mat3<T> c = cofactor(x);
        T change = T(0);
        Mat3<T> next;
        for (unsigned i = 0; i < 9; ++i) {
            next.data[i] = T(0.5) * (zeta * x.data[i] + c.data[i] / (zeta * d));
            change = std::max(change, std::fabs(next.data[i] - x.data[i]));
        }
        x = next;
        if (converged) break;
        converged = change <= T(4) * detail::eps<T>;
    }
    return {x, OrthonormalizeStatus::ok};
}

#define ORIENT_INST(T)                                        \
    template Quat<T> to_quat(const Mat3<T>&) noexcept;        \
    template Quat<T> to_quat_fast(const Mat3<T>&) noexcept;   \
    template T orthonormality_error(const Mat3<T>&) noexcept; \
    template bool is_rotation(const Mat3<T>&, T) noexcept;    \
    template Orthonormalized<T> orthonormalize(const Mat3<T>&) noexcept;
ORIENT_INSTANTIATE(ORIENT_INST)
#undef ORIENT_INST

}  // namespace orient
