#pragma once
// Shared test helpers: seeded random rotations (seed printed, ORIENT_SEED overrides), the
// hard cases of docs/design.md §6, and tolerances in units of machine epsilon.

#include <orient/orient.hpp>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <random>
#include <vector>

namespace orient::test {

template <class T>
constexpr T eps = std::numeric_limits<T>::epsilon();

/// The seed for this run: ORIENT_SEED if set, else a fixed default. Printed once.
inline std::uint64_t seed() {
    static const std::uint64_t s = [] {
        const char* env = std::getenv("ORIENT_SEED");
        const std::uint64_t v = env ? std::strtoull(env, nullptr, 10) : 20261212u;
        std::printf("[orient] random seed %llu (set ORIENT_SEED to override)\n", static_cast<unsigned long long>(v));
        return v;
    }();
    return s;
}

/// Random numbers for tests, seeded from `seed()` plus a per-use salt.
class Random {
public:
    explicit Random(std::uint64_t salt = 0) : gen_(seed() ^ (salt * 0x9E3779B97F4A7C15ull)) {}

    double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(gen_); }
    double normal() { return normal_(gen_); }

    /// Uniformly distributed unit quaternion (normal deviates, normalised in long double,
    /// rounded to T, normalised again in T).
    template <class T>
    Quat<T> unit_quat() {
        long double c[4], n = 0;
        do {
            n = 0;
            for (auto& v : c) v = normal(), n += v * v;
        } while (n < 1e-6L);
        n = std::sqrt(n);
        return normalize(Quat<T>::from_wxyz(T(c[0] / n), T(c[1] / n), T(c[2] / n), T(c[3] / n)));
    }

    template <class T>
    Vec3<T> unit_vec() {
        const auto q = unit_quat<double>();
        const Vec3<double> v = q.vec() / norm(q.vec());
        return {T(v.x), T(v.y), T(v.z)};
    }

    template <class T>
    T angle() {  // in (−π, π]
        return T(uniform(-3.141592653589793, 3.141592653589793));
    }

    /// Euler angles in the canonical ranges of `order`.
    template <class T>
    EulerAngles<T> euler(EulerOrder order) {
        const double half_pi = 1.5707963267948966;
        const double mid = order.is_proper() ? uniform(0.0, 2 * half_pi) : uniform(-half_pi, half_pi);
        return {{angle<T>(), T(mid), angle<T>()}, order};
    }

    std::mt19937_64& engine() { return gen_; }

private:
    std::mt19937_64 gen_;
    std::normal_distribution<double> normal_;
};

/// The middle angles at which `order` is at gimbal lock.
inline std::vector<double> lock_angles(EulerOrder order) {
    const double pi = 3.141592653589793238;
    if (order.is_proper()) return {0.0, pi};
    return {-pi / 2, pi / 2};
}

/// Curated hard rotations (docs/design.md §6): identity, near-identity, exactly and nearly π,
/// quarter turns about axes, small and diagonal axes, each in both signs.
template <class T>
std::vector<Quat<T>> hard_quats() {
    std::vector<Quat<T>> out;
    const T tiny = T(1e-8), e = eps<T>;
    const T s = T(1) / std::sqrt(T(2)), h = T(0.5);
    const Quat<T> base[] = {
        Quat<T>::identity(),
        Quat<T>::from_wxyz(T(1), tiny, T(0), T(0)),
        Quat<T>::from_wxyz(T(1), tiny, -tiny, tiny),
        Quat<T>::from_wxyz(T(1), e, T(0), T(0)),
        Quat<T>::from_wxyz(T(0), T(1), T(0), T(0)),
        Quat<T>::from_wxyz(T(0), T(0), T(1), T(0)),
        Quat<T>::from_wxyz(T(0), T(0), T(0), T(1)),
        Quat<T>::from_wxyz(T(0), s, s, T(0)),
        Quat<T>::from_wxyz(T(0), h, h, s),
        Quat<T>::from_wxyz(tiny, T(1), T(0), T(0)),
        Quat<T>::from_wxyz(tiny, T(0), s, s),
        Quat<T>::from_wxyz(e, T(0), T(0), T(1)),
        Quat<T>::from_wxyz(s, s, T(0), T(0)),
        Quat<T>::from_wxyz(s, T(0), s, T(0)),
        Quat<T>::from_wxyz(s, T(0), T(0), s),
        Quat<T>::from_wxyz(h, h, h, h),
        Quat<T>::from_wxyz(h, -h, h, -h),
        Quat<T>::from_wxyz(T(0.6), T(0.8), T(0), T(0)),
    };
    for (const auto& q : base) {
        const Quat<T> n = normalize(q);
        out.push_back(n);
        out.push_back(-n);
        // One ulp away in w.
        Quat<T> u = n;
        u.w = std::nextafter(u.w, T(2));
        out.push_back(normalize(u));
    }
    return out;
}

/// Largest component difference after putting `b` on `a`'s side (q ≡ −q).
template <class T>
T quat_diff(const Quat<T>& a, const Quat<T>& b) {
    const Quat<T> bb = dot(a, b) < T(0) ? -b : b;
    const Quat<T> d = a - bb;
    return std::fmax(std::fmax(std::fabs(d.x), std::fabs(d.y)), std::fmax(std::fabs(d.z), std::fabs(d.w)));
}

template <class T>
T mat_diff(const Mat3<T>& a, const Mat3<T>& b) {
    T m = 0;
    for (unsigned i = 0; i < 9; ++i) m = std::fmax(m, std::fabs(a.data[i] - b.data[i]));
    return m;
}

template <class T, class U>
Quat<T> cast(const Quat<U>& q) {
    return Quat<T>::from_wxyz(T(q.w), T(q.x), T(q.y), T(q.z));
}

}  // namespace orient::test
