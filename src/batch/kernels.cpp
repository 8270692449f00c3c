// Batched quaternion kernels over structure-of-arrays spans, compiled once per SIMD target by
// Google Highway (foreach_target) and chosen at run time (HWY_DYNAMIC_DISPATCH). Full vectors
// go through the SIMD body; the last n mod lanes elements go through the scalar functions, so
// every length and alignment is handled. The scalar functions are also the forced path and
// the tests' oracle.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "batch/kernels.cpp"
#include <hwy/foreach_target.h>  // must come before highway.h
#include <hwy/highway.h>

#include <orient/batch.hpp>
#include <orient/interpolate.hpp>
#include <orient/quat.hpp>
#include <orient/rotation_matrix.hpp>

#include <atomic>
#include <cstddef>
#include <cstdint>

// The scalar loops, written once (this file is compiled once per target, the guard keeps one
// copy): from element i to n, orient's scalar functions. They finish each SIMD kernel's last
// n mod lanes elements and are the whole of the forced scalar path.
#ifndef ORIENT_BATCH_SCALAR_LOOPS
#define ORIENT_BATCH_SCALAR_LOOPS
namespace orient::batch::loops {
template <class T>
Quat<T> quat(const T* x, const T* y, const T* z, const T* w, std::size_t i) {
    return Quat<T>::from_xyzw(x[i], y[i], z[i], w[i]);
}
template <class T>
void store(const Quat<T>& q, T* x, T* y, T* z, T* w, std::size_t i) {
    x[i] = q.x, y[i] = q.y, z[i] = q.z, w[i] = q.w;
}
template <class T>
void normalize(const T* x, const T* y, const T* z, const T* w, T* ox, T* oy, T* oz, T* ow, std::size_t i, std::size_t n) {
    for (; i < n; ++i) store(orient::normalize(quat(x, y, z, w, i)), ox, oy, oz, ow, i);
}
template <class T>
void conjugate(const T* x, const T* y, const T* z, const T* w, T* ox, T* oy, T* oz, T* ow, std::size_t i, std::size_t n) {
    for (; i < n; ++i) store(orient::conjugate(quat(x, y, z, w, i)), ox, oy, oz, ow, i);
}
template <class T>
void multiply(const T* ax, const T* ay, const T* az, const T* aw, const T* bx, const T* by, const T* bz, const T* bw,
              T* ox, T* oy, T* oz, T* ow, std::size_t i, std::size_t n) {
    for (; i < n; ++i) store(quat(ax, ay, az, aw, i) * quat(bx, by, bz, bw, i), ox, oy, oz, ow, i);
}
template <class T>
void rotate(const T* qx, const T* qy, const T* qz, const T* qw, const T* vx, const T* vy, const T* vz, T* ox, T* oy,
            T* oz, std::size_t i, std::size_t n) {
    for (; i < n; ++i) {
        const Vec3<T> r = orient::rotate(quat(qx, qy, qz, qw, i), Vec3<T>{vx[i], vy[i], vz[i]});
        ox[i] = r.x, oy[i] = r.y, oz[i] = r.z;
    }
}
template <class T>
void to_matrix(const T* qx, const T* qy, const T* qz, const T* qw, T* const* m, std::size_t i, std::size_t n) {
    for (; i < n; ++i) {
        const Mat3<T> r = orient::to_matrix(quat(qx, qy, qz, qw, i));
        for (unsigned k = 0; k < 9; ++k) m[k][i] = r.data[k];
    }
}
template <class T>
void nlerp(const T* ax, const T* ay, const T* az, const T* aw, const T* bx, const T* by, const T* bz, const T* bw,
           const T* t, bool shared, T* ox, T* oy, T* oz, T* ow, std::size_t i, std::size_t n) {
    for (; i < n; ++i)
        store(orient::nlerp(quat(ax, ay, az, aw, i), quat(bx, by, bz, bw, i), shared ? t[0] : t[i]), ox, oy, oz, ow, i);
}
}  // namespace orient::batch::loops
#endif  // ORIENT_BATCH_SCALAR_LOOPS

HWY_BEFORE_NAMESPACE();
namespace orient::batch::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

template <class T>
void Normalize(const T* HWY_RESTRICT x, const T* HWY_RESTRICT y, const T* HWY_RESTRICT z, const T* HWY_RESTRICT w,
               T* ox, T* oy, T* oz, T* ow, std::size_t n) {
    const hn::ScalableTag<T> d;
    const std::size_t N = hn::Lanes(d);
    const auto one = hn::Set(d, T(1));
    std::size_t i = 0;
    for (; i + N <= n; i += N) {
        const auto vx = hn::LoadU(d, x + i), vy = hn::LoadU(d, y + i), vz = hn::LoadU(d, z + i), vw = hn::LoadU(d, w + i);
        const auto s = hn::MulAdd(vw, vw, hn::MulAdd(vz, vz, hn::MulAdd(vy, vy, hn::Mul(vx, vx))));
        const auto inv = hn::Div(one, hn::Sqrt(s));
        hn::StoreU(hn::Mul(vx, inv), d, ox + i);
        hn::StoreU(hn::Mul(vy, inv), d, oy + i);
        hn::StoreU(hn::Mul(vz, inv), d, oz + i);
        hn::StoreU(hn::Mul(vw, inv), d, ow + i);
    }
    loops::normalize(x, y, z, w, ox, oy, oz, ow, i, n);
}

template <class T>
void Conjugate(const T* x, const T* y, const T* z, const T* w, T* ox, T* oy, T* oz, T* ow, std::size_t n) {
    const hn::ScalableTag<T> d;
    const std::size_t N = hn::Lanes(d);
    std::size_t i = 0;
    for (; i + N <= n; i += N) {
        hn::StoreU(hn::Neg(hn::LoadU(d, x + i)), d, ox + i);
        hn::StoreU(hn::Neg(hn::LoadU(d, y + i)), d, oy + i);
        hn::StoreU(hn::Neg(hn::LoadU(d, z + i)), d, oz + i);
        hn::StoreU(hn::LoadU(d, w + i), d, ow + i);
    }
    loops::conjugate(x, y, z, w, ox, oy, oz, ow, i, n);
}

template <class T>
void Multiply(const T* ax, const T* ay, const T* az, const T* aw, const T* bx, const T* by, const T* bz, const T* bw,
              T* ox, T* oy, T* oz, T* ow, std::size_t n) {
    const hn::ScalableTag<T> d;
    const std::size_t N = hn::Lanes(d);
    std::size_t i = 0;
    for (; i + N <= n; i += N) {
        const auto x1 = hn::LoadU(d, ax + i), y1 = hn::LoadU(d, ay + i), z1 = hn::LoadU(d, az + i), w1 = hn::LoadU(d, aw + i);
        const auto x2 = hn::LoadU(d, bx + i), y2 = hn::LoadU(d, by + i), z2 = hn::LoadU(d, bz + i), w2 = hn::LoadU(d, bw + i);
        // w = w1w2 − x1x2 − y1y2 − z1z2, x = w1x2 + x1w2 + y1z2 − z1y2, …
        const auto w = hn::NegMulAdd(z1, z2, hn::NegMulAdd(y1, y2, hn::NegMulAdd(x1, x2, hn::Mul(w1, w2))));
        const auto x = hn::NegMulAdd(z1, y2, hn::MulAdd(y1, z2, hn::MulAdd(x1, w2, hn::Mul(w1, x2))));
        const auto y = hn::MulAdd(z1, x2, hn::MulAdd(y1, w2, hn::NegMulAdd(x1, z2, hn::Mul(w1, y2))));
        const auto z = hn::MulAdd(z1, w2, hn::NegMulAdd(y1, x2, hn::MulAdd(x1, y2, hn::Mul(w1, z2))));
        hn::StoreU(x, d, ox + i);
        hn::StoreU(y, d, oy + i);
        hn::StoreU(z, d, oz + i);
        hn::StoreU(w, d, ow + i);
    }
    loops::multiply(ax, ay, az, aw, bx, by, bz, bw, ox, oy, oz, ow, i, n);
}

template <class T>
void Rotate(const T* qx, const T* qy, const T* qz, const T* qw, const T* vx, const T* vy, const T* vz, T* ox, T* oy,
            T* oz, std::size_t n) {
    const hn::ScalableTag<T> d;
    const std::size_t N = hn::Lanes(d);
    const auto two = hn::Set(d, T(2));
    std::size_t i = 0;
    for (; i + N <= n; i += N) {
        const auto ux = hn::LoadU(d, qx + i), uy = hn::LoadU(d, qy + i), uz = hn::LoadU(d, qz + i), w = hn::LoadU(d, qw + i);
        const auto x = hn::LoadU(d, vx + i), y = hn::LoadU(d, vy + i), z = hn::LoadU(d, vz + i);
        // t = 2 u × v; v' = v + w t + u × t (as the scalar rotate).
        const auto tx = hn::Mul(two, hn::MulSub(uy, z, hn::Mul(uz, y)));
        const auto ty = hn::Mul(two, hn::MulSub(uz, x, hn::Mul(ux, z)));
        const auto tz = hn::Mul(two, hn::MulSub(ux, y, hn::Mul(uy, x)));
        hn::StoreU(hn::Add(hn::MulAdd(w, tx, x), hn::MulSub(uy, tz, hn::Mul(uz, ty))), d, ox + i);
        hn::StoreU(hn::Add(hn::MulAdd(w, ty, y), hn::MulSub(uz, tx, hn::Mul(ux, tz))), d, oy + i);
        hn::StoreU(hn::Add(hn::MulAdd(w, tz, z), hn::MulSub(ux, ty, hn::Mul(uy, tx))), d, oz + i);
    }
    loops::rotate(qx, qy, qz, qw, vx, vy, vz, ox, oy, oz, i, n);
}

template <class T>
void ToMatrix(const T* qx, const T* qy, const T* qz, const T* qw, T* const* m, std::size_t n) {
    const hn::ScalableTag<T> d;
    const std::size_t N = hn::Lanes(d);
    const auto one = hn::Set(d, T(1)), two = hn::Set(d, T(2));
    std::size_t i = 0;
    for (; i + N <= n; i += N) {
        const auto x = hn::LoadU(d, qx + i), y = hn::LoadU(d, qy + i), z = hn::LoadU(d, qz + i), w = hn::LoadU(d, qw + i);
        const auto s = hn::Div(two, hn::MulAdd(w, w, hn::MulAdd(z, z, hn::MulAdd(y, y, hn::Mul(x, x)))));
        const auto x2 = hn::Mul(x, s), y2 = hn::Mul(y, s), z2 = hn::Mul(z, s);
        const auto xx = hn::Mul(x, x2), yy = hn::Mul(y, y2), zz = hn::Mul(z, z2);
        const auto xy = hn::Mul(x, y2), xz = hn::Mul(x, z2), yz = hn::Mul(y, z2);
        const auto wx = hn::Mul(w, x2), wy = hn::Mul(w, y2), wz = hn::Mul(w, z2);
        hn::StoreU(hn::Sub(one, hn::Add(yy, zz)), d, m[0] + i);
        hn::StoreU(hn::Sub(xy, wz), d, m[1] + i);
        hn::StoreU(hn::Add(xz, wy), d, m[2] + i);
        hn::StoreU(hn::Add(xy, wz), d, m[3] + i);
        hn::StoreU(hn::Sub(one, hn::Add(xx, zz)), d, m[4] + i);
        hn::StoreU(hn::Sub(yz, wx), d, m[5] + i);
        hn::StoreU(hn::Sub(xz, wy), d, m[6] + i);
        hn::StoreU(hn::Add(yz, wx), d, m[7] + i);
        hn::StoreU(hn::Sub(one, hn::Add(xx, yy)), d, m[8] + i);
    }
    loops::to_matrix(qx, qy, qz, qw, m, i, n);
}

// nlerp with the per-element t at `t` (stride 1), or the shared t[0] when `shared`.
template <class T>
void Nlerp(const T* ax, const T* ay, const T* az, const T* aw, const T* bx, const T* by, const T* bz, const T* bw,
           const T* t, bool shared, T* ox, T* oy, T* oz, T* ow, std::size_t n) {
    const hn::ScalableTag<T> d;
    const std::size_t N = hn::Lanes(d);
    const auto one = hn::Set(d, T(1)), zero = hn::Zero(d);
    const auto ts = hn::Set(d, shared ? t[0] : T(0));  // t[0] exists only when shared (or n > 0)
    std::size_t i = 0;
    for (; i + N <= n; i += N) {
        const auto x1 = hn::LoadU(d, ax + i), y1 = hn::LoadU(d, ay + i), z1 = hn::LoadU(d, az + i), w1 = hn::LoadU(d, aw + i);
        auto x2 = hn::LoadU(d, bx + i), y2 = hn::LoadU(d, by + i), z2 = hn::LoadU(d, bz + i), w2 = hn::LoadU(d, bw + i);
        const auto tv = shared ? ts : hn::LoadU(d, t + i);
        // b into a's hemisphere: negate where a·b < 0 (as the scalar nlerp).
        const auto dotv = hn::MulAdd(w1, w2, hn::MulAdd(z1, z2, hn::MulAdd(y1, y2, hn::Mul(x1, x2))));
        const auto flip = hn::Lt(dotv, zero);
        x2 = hn::IfThenElse(flip, hn::Neg(x2), x2), y2 = hn::IfThenElse(flip, hn::Neg(y2), y2);
        z2 = hn::IfThenElse(flip, hn::Neg(z2), z2), w2 = hn::IfThenElse(flip, hn::Neg(w2), w2);
        const auto u = hn::Sub(one, tv);
        const auto x = hn::MulAdd(tv, x2, hn::Mul(u, x1)), y = hn::MulAdd(tv, y2, hn::Mul(u, y1));
        const auto z = hn::MulAdd(tv, z2, hn::Mul(u, z1)), w = hn::MulAdd(tv, w2, hn::Mul(u, w1));
        const auto inv = hn::Div(one, hn::Sqrt(hn::MulAdd(w, w, hn::MulAdd(z, z, hn::MulAdd(y, y, hn::Mul(x, x))))));
        hn::StoreU(hn::Mul(x, inv), d, ox + i);
        hn::StoreU(hn::Mul(y, inv), d, oy + i);
        hn::StoreU(hn::Mul(z, inv), d, oz + i);
        hn::StoreU(hn::Mul(w, inv), d, ow + i);
    }
    loops::nlerp(ax, ay, az, aw, bx, by, bz, bw, t, shared, ox, oy, oz, ow, i, n);
}

// Non-template entry points, one per type, for the dispatch tables.
#define ORIENT_BATCH_ENTRIES(T, S)                                                                              \
    void Normalize##S(const T* x, const T* y, const T* z, const T* w, T* ox, T* oy, T* oz, T* ow, std::size_t n) { \
        Normalize(x, y, z, w, ox, oy, oz, ow, n);                                                              \
    }                                                                                                          \
    void Conjugate##S(const T* x, const T* y, const T* z, const T* w, T* ox, T* oy, T* oz, T* ow, std::size_t n) { \
        Conjugate(x, y, z, w, ox, oy, oz, ow, n);                                                              \
    }                                                                                                          \
    void Multiply##S(const T* ax, const T* ay, const T* az, const T* aw, const T* bx, const T* by, const T* bz,   \
                     const T* bw, T* ox, T* oy, T* oz, T* ow, std::size_t n) {                                  \
        Multiply(ax, ay, az, aw, bx, by, bz, bw, ox, oy, oz, ow, n);                                           \
    }                                                                                                          \
    void Rotate##S(const T* qx, const T* qy, const T* qz, const T* qw, const T* vx, const T* vy, const T* vz,     \
                   T* ox, T* oy, T* oz, std::size_t n) {                                                        \
        Rotate(qx, qy, qz, qw, vx, vy, vz, ox, oy, oz, n);                                                     \
    }                                                                                                          \
    void ToMatrix##S(const T* qx, const T* qy, const T* qz, const T* qw, T* const* m, std::size_t n) {           \
        ToMatrix(qx, qy, qz, qw, m, n);                                                                        \
    }                                                                                                          \
    void Nlerp##S(const T* ax, const T* ay, const T* az, const T* aw, const T* bx, const T* by, const T* bz,      \
                  const T* bw, const T* t, bool shared, T* ox, T* oy, T* oz, T* ow, std::size_t n) {          \
        Nlerp(ax, ay, az, aw, bx, by, bz, bw, t, shared, ox, oy, oz, ow, n);                                  \
    }
// The target this copy was compiled for (for target_name()).
std::int64_t CompiledTarget() { return HWY_TARGET; }

ORIENT_BATCH_ENTRIES(float, F32)
ORIENT_BATCH_ENTRIES(double, F64)
#undef ORIENT_BATCH_ENTRIES

}  // namespace orient::batch::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace orient::batch {

HWY_EXPORT(CompiledTarget);
HWY_EXPORT(NormalizeF32);
HWY_EXPORT(NormalizeF64);
HWY_EXPORT(ConjugateF32);
HWY_EXPORT(ConjugateF64);
HWY_EXPORT(MultiplyF32);
HWY_EXPORT(MultiplyF64);
HWY_EXPORT(RotateF32);
HWY_EXPORT(RotateF64);
HWY_EXPORT(ToMatrixF32);
HWY_EXPORT(ToMatrixF64);
HWY_EXPORT(NlerpF32);
HWY_EXPORT(NlerpF64);

namespace {
std::atomic<Path> current_path{Path::best};
bool scalar() noexcept { return current_path.load(std::memory_order_relaxed) == Path::scalar; }
}  // namespace

void set_path(Path p) noexcept { current_path.store(p, std::memory_order_relaxed); }
Path path() noexcept { return current_path.load(std::memory_order_relaxed); }
const char* target_name() noexcept {
    if (scalar()) return "scalar";
    return hwy::TargetName(HWY_DYNAMIC_DISPATCH(CompiledTarget)());
}

#define ORIENT_CHECK_SIZES(cond) ORIENT_ASSERT(cond, "batch: an input span is shorter than the output")

template <std::floating_point T>
void normalize_impl(ConstQuats<T> q, Quats<T> out) noexcept {
    const std::size_t n = out.size();
    ORIENT_CHECK_SIZES(q.x.size() >= n && q.y.size() >= n && q.z.size() >= n && q.w.size() >= n);
    if (scalar()) return loops::normalize(q.x.data(), q.y.data(), q.z.data(), q.w.data(), out.x.data(), out.y.data(), out.z.data(), out.w.data(), 0, n);
    if constexpr (sizeof(T) == 4)
        HWY_DYNAMIC_DISPATCH(NormalizeF32)(q.x.data(), q.y.data(), q.z.data(), q.w.data(), out.x.data(), out.y.data(), out.z.data(), out.w.data(), n);
    else
        HWY_DYNAMIC_DISPATCH(NormalizeF64)(q.x.data(), q.y.data(), q.z.data(), q.w.data(), out.x.data(), out.y.data(), out.z.data(), out.w.data(), n);
}

template <std::floating_point T>
void conjugate_impl(ConstQuats<T> q, Quats<T> out) noexcept {
    const std::size_t n = out.size();
    ORIENT_CHECK_SIZES(q.x.size() >= n && q.y.size() >= n && q.z.size() >= n && q.w.size() >= n);
    if (scalar()) return loops::conjugate(q.x.data(), q.y.data(), q.z.data(), q.w.data(), out.x.data(), out.y.data(), out.z.data(), out.w.data(), 0, n);
    if constexpr (sizeof(T) == 4)
        HWY_DYNAMIC_DISPATCH(ConjugateF32)(q.x.data(), q.y.data(), q.z.data(), q.w.data(), out.x.data(), out.y.data(), out.z.data(), out.w.data(), n);
    else
        HWY_DYNAMIC_DISPATCH(ConjugateF64)(q.x.data(), q.y.data(), q.z.data(), q.w.data(), out.x.data(), out.y.data(), out.z.data(), out.w.data(), n);
}

template <std::floating_point T>
void multiply_impl(ConstQuats<T> a, ConstQuats<T> b, Quats<T> out) noexcept {
    const std::size_t n = out.size();
    ORIENT_CHECK_SIZES(a.x.size() >= n && a.y.size() >= n && a.z.size() >= n && a.w.size() >= n && b.x.size() >= n &&
                       b.y.size() >= n && b.z.size() >= n && b.w.size() >= n);
    if (scalar())
        return loops::multiply(a.x.data(), a.y.data(), a.z.data(), a.w.data(), b.x.data(), b.y.data(), b.z.data(), b.w.data(), out.x.data(), out.y.data(), out.z.data(), out.w.data(), 0, n);
    if constexpr (sizeof(T) == 4)
        HWY_DYNAMIC_DISPATCH(MultiplyF32)(a.x.data(), a.y.data(), a.z.data(), a.w.data(), b.x.data(), b.y.data(), b.z.data(), b.w.data(), out.x.data(), out.y.data(), out.z.data(), out.w.data(), n);
    else
        HWY_DYNAMIC_DISPATCH(MultiplyF64)(a.x.data(), a.y.data(), a.z.data(), a.w.data(), b.x.data(), b.y.data(), b.z.data(), b.w.data(), out.x.data(), out.y.data(), out.z.data(), out.w.data(), n);
}

template <std::floating_point T>
void rotate_impl(ConstQuats<T> q, ConstVecs<T> v, Vecs<T> out) noexcept {
    const std::size_t n = out.size();
    ORIENT_CHECK_SIZES(q.x.size() >= n && q.y.size() >= n && q.z.size() >= n && q.w.size() >= n && v.x.size() >= n &&
                       v.y.size() >= n && v.z.size() >= n);
    if (scalar())
        return loops::rotate(q.x.data(), q.y.data(), q.z.data(), q.w.data(), v.x.data(), v.y.data(), v.z.data(), out.x.data(), out.y.data(), out.z.data(), 0, n);
    if constexpr (sizeof(T) == 4)
        HWY_DYNAMIC_DISPATCH(RotateF32)(q.x.data(), q.y.data(), q.z.data(), q.w.data(), v.x.data(), v.y.data(), v.z.data(), out.x.data(), out.y.data(), out.z.data(), n);
    else
        HWY_DYNAMIC_DISPATCH(RotateF64)(q.x.data(), q.y.data(), q.z.data(), q.w.data(), v.x.data(), v.y.data(), v.z.data(), out.x.data(), out.y.data(), out.z.data(), n);
}

template <std::floating_point T>
void to_matrix_impl(ConstQuats<T> q, Mats<T> out) noexcept {
    const std::size_t n = out.size();
    ORIENT_CHECK_SIZES(q.x.size() >= n && q.y.size() >= n && q.z.size() >= n && q.w.size() >= n);
    T* m[9];
    for (unsigned k = 0; k < 9; ++k) {
        ORIENT_CHECK_SIZES(out.m[k].size() >= n);
        m[k] = out.m[k].data();
    }
    if (scalar()) return loops::to_matrix(q.x.data(), q.y.data(), q.z.data(), q.w.data(), m, 0, n);
    if constexpr (sizeof(T) == 4)
        HWY_DYNAMIC_DISPATCH(ToMatrixF32)(q.x.data(), q.y.data(), q.z.data(), q.w.data(), m, n);
    else
        HWY_DYNAMIC_DISPATCH(ToMatrixF64)(q.x.data(), q.y.data(), q.z.data(), q.w.data(), m, n);
}

template <std::floating_point T>
void nlerp_impl(ConstQuats<T> a, ConstQuats<T> b, const T* t, bool shared, std::size_t tsize, Quats<T> out) noexcept {
    const std::size_t n = out.size();
    ORIENT_CHECK_SIZES(a.x.size() >= n && a.y.size() >= n && a.z.size() >= n && a.w.size() >= n && b.x.size() >= n &&
                       b.y.size() >= n && b.z.size() >= n && b.w.size() >= n && (shared || tsize >= n));
    (void)tsize;
    if (n == 0) return;
    if (scalar())
        return loops::nlerp(a.x.data(), a.y.data(), a.z.data(), a.w.data(), b.x.data(), b.y.data(), b.z.data(), b.w.data(), t, shared, out.x.data(), out.y.data(), out.z.data(), out.w.data(), 0, n);
    if constexpr (sizeof(T) == 4)
        HWY_DYNAMIC_DISPATCH(NlerpF32)(a.x.data(), a.y.data(), a.z.data(), a.w.data(), b.x.data(), b.y.data(), b.z.data(), b.w.data(), t, shared, out.x.data(), out.y.data(), out.z.data(), out.w.data(), n);
    else
        HWY_DYNAMIC_DISPATCH(NlerpF64)(a.x.data(), a.y.data(), a.z.data(), a.w.data(), b.x.data(), b.y.data(), b.z.data(), b.w.data(), t, shared, out.x.data(), out.y.data(), out.z.data(), out.w.data(), n);
}

#define ORIENT_BATCH_INSTANTIATE(T)                                                                                \
    void normalize(ConstQuats<T> q, Quats<T> out) noexcept { normalize_impl<T>(q, out); }                          \
    void conjugate(ConstQuats<T> q, Quats<T> out) noexcept { conjugate_impl<T>(q, out); }                          \
    void multiply(ConstQuats<T> a, ConstQuats<T> b, Quats<T> out) noexcept { multiply_impl<T>(a, b, out); }        \
    void rotate(ConstQuats<T> q, ConstVecs<T> v, Vecs<T> out) noexcept { rotate_impl<T>(q, v, out); }              \
    void to_matrix(ConstQuats<T> q, Mats<T> out) noexcept { to_matrix_impl<T>(q, out); }                          \
    void nlerp(ConstQuats<T> a, ConstQuats<T> b, std::span<const T> t, Quats<T> out) noexcept {                    \
        nlerp_impl<T>(a, b, t.data(), false, t.size(), out);                                                       \
    }                                                                                                              \
    void nlerp(ConstQuats<T> a, ConstQuats<T> b, T t, Quats<T> out) noexcept { nlerp_impl<T>(a, b, &t, true, 1, out); }
ORIENT_BATCH_INSTANTIATE(float)
ORIENT_BATCH_INSTANTIATE(double)

}  // namespace orient::batch
#endif  // HWY_ONCE
