// Every batch operation against the scalar path and the peers, on the same data in one run:
// orient batch (structure of arrays; float both accurate and fast), orient scalar (one value
// at a time), Eigen 3.4 and GLM (their own types, arrays of structures), and a non-temporal
// copy moving the same bytes (the memory floor). N = 1024 (in cache) and N = 4·10⁶ (memory);
// the scalar and peer loops also at N = 1024 visited in a random order (`Visit::shuffled`).
// Names are operation/type/implementation/N; scripts/performance.py turns the JSON into
// docs/performance.md.
#include "call_overhead.hpp"
#include "elements.hpp"

#include <orient/axis_angle.hpp>
#include <orient/batch.hpp>
#include <orient/fast.hpp>
#include <orient/euler.hpp>
#include <orient/interpolate.hpp>
#include <orient/quat.hpp>
#include <orient/rotation_matrix.hpp>

#include <benchmark/benchmark.h>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include <cstdint>
#include <cstring>
#include <map>
#include <memory>
#include <random>
#include <span>
#include <vector>

// GCC 12 reports a "potential null pointer dereference" inside std::vector<glm::qua>::resize
// (a false positive of its inliner, not of this code).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wnull-dereference"
#endif

namespace {

using namespace orient;

// The array-of-structures data of the scalar and peer loops, placed the way the arena below
// places the component arrays: 64-byte aligned, each array 7 cache lines further round the
// 4 KiB page than the one allocated before it. Left to malloc, equal-sized vectors land 4 KiB +
// 16 bytes apart from wherever the heap happens to be, and whether a loop's loads alias its
// stores modulo 4 KiB changed from run to run (the same binary measured orient's scalar float
// nlerp at 293 M/s in one full run and 88 M/s in the next, GLM's at 244 and 121).
void* spaced_allocate(std::size_t bytes) {
    static std::size_t count = 0;
    const std::size_t offset = count++ * 7 * 64 % 4096;
    char* base = static_cast<char*>(::operator new (bytes + 4096 + 64, std::align_val_t{4096}));
    char* p = base + 64 + offset;
    std::memcpy(p - sizeof base, &base, sizeof base);  // for the deallocation
    return p;
}
void spaced_deallocate(void* p) noexcept {
    char* base;
    std::memcpy(&base, static_cast<char*>(p) - sizeof base, sizeof base);
    ::operator delete (base, std::align_val_t{4096});
}
template <class T>
struct Spaced {
    using value_type = T;
    Spaced() = default;
    template <class U>
    Spaced(const Spaced<U>&) noexcept {}  // NOLINT: rebinding, implicit by design
    T* allocate(std::size_t n) { return static_cast<T*>(spaced_allocate(n * sizeof(T))); }
    void deallocate(T* p, std::size_t) noexcept { spaced_deallocate(p); }
    friend bool operator==(const Spaced&, const Spaced&) noexcept { return true; }
};
template <class T>
using Vector = std::vector<T, Spaced<T>>;

using namespace orient::bench;  // the element bodies, Op, kOrder, kSharedT (elements.hpp)

// Per element: bytes read and written by the operation in SoA (for the copy floor).
struct Bytes {
    unsigned in, out;
};
constexpr Bytes components(Op op) {
    switch (op) {
        case Op::multiply: return {8, 4};
        case Op::rotate: return {7, 3};
        case Op::normalize: return {4, 4};
        case Op::quat_to_matrix: return {4, 9};
        case Op::matrix_to_quat: return {9, 4};
        case Op::euler_to_quat: return {3, 4};
        case Op::quat_to_euler: return {4, 3};
        case Op::rotvec_to_quat: return {3, 4};
        case Op::quat_to_rotvec: return {4, 3};
        case Op::nlerp:
        case Op::slerp: return {9, 4};
        case Op::nlerp_shared_t:
        case Op::slerp_shared_t: return {8, 4};
        case Op::angular_distance: return {8, 1};
    }
    return {0, 0};
}

// Where the structure-of-arrays component arrays live. `arena`: each 64-byte aligned, with a
// gap of 7 cache lines between consecutive arrays, so that at N = 1024 no two arrays of one
// operation share their offset modulo 4 KiB (the loads of a later vector would otherwise wait on
// the stores of an earlier one, "4K aliasing", and 13 arrays would compete for the same 12-way
// L1 sets) — the placement docs/performance.md recommends. `vectors`: one std::vector per array,
// as malloc places them (16-byte aligned, offsets modulo 4 KiB a multiple of 16 apart).
enum class Placement { arena, vectors };

// The same inputs for everyone: unit quaternions a and b, vectors, matrices of a, Euler angles
// of a, rotation vectors, t in [0, 1]. Built once per (type, N, placement) and kept.
template <class T>
struct Data {
    std::span<T> a[4], b[4], v[3], m[9], e[3], r[3], t, out[9];
    std::span<T> s;  // the scalar loops' scalar output: out[0]
    Vector<Quat<T>> qa, qb, qo;
    Vector<Vec3<T>> vv, ve, vr, vo;
    Vector<Mat3<T>> mm, mo;
    std::vector<std::vector<T>> vectors;
    std::unique_ptr<T[]> arena;
    Data(std::size_t n, Placement placement) {
        std::vector<std::span<T>*> arrays;
        for (auto* group : {&a, &b})
            for (auto& x : *group) arrays.push_back(&x);
        for (auto& x : v) arrays.push_back(&x);
        for (auto& x : m) arrays.push_back(&x);
        for (auto& x : e) arrays.push_back(&x);
        for (auto& x : r) arrays.push_back(&x);
        arrays.push_back(&t);
        for (auto& x : out) arrays.push_back(&x);
        constexpr std::size_t line = 64 / sizeof(T), gap = 7 * line;
        if (placement == Placement::arena) {
            const std::size_t stride = (n + line - 1) / line * line + gap;
            arena.reset(new T[stride * arrays.size() + line]);
            T* base = arena.get() + (line - reinterpret_cast<std::uintptr_t>(arena.get()) % 64 / sizeof(T)) % line;
            for (std::size_t k = 0; k < arrays.size(); ++k) *arrays[k] = std::span<T>(base + k * stride, n);
        } else {
            vectors.resize(arrays.size());
            for (std::size_t k = 0; k < arrays.size(); ++k) vectors[k].resize(n), *arrays[k] = vectors[k];
        }
        std::mt19937_64 g(11);
        std::normal_distribution<double> nd;
        std::uniform_real_distribution<double> ud(0, 1);
        qa.resize(n), qb.resize(n), qo.resize(n), vv.resize(n), ve.resize(n), vr.resize(n), vo.resize(n), mm.resize(n),
            mo.resize(n);
        for (std::size_t i = 0; i < n; ++i) {
            const auto unit = [&] { return normalize(Quat<T>::from_xyzw(T(nd(g)), T(nd(g)), T(nd(g)), T(nd(g)))); };
            const Quat<T> p = unit(), q = unit();
            qa[i] = p, qb[i] = q;
            a[0][i] = p.x, a[1][i] = p.y, a[2][i] = p.z, a[3][i] = p.w;
            b[0][i] = q.x, b[1][i] = q.y, b[2][i] = q.z, b[3][i] = q.w;
            vv[i] = {T(nd(g)), T(nd(g)), T(nd(g))};
            v[0][i] = vv[i].x, v[1][i] = vv[i].y, v[2][i] = vv[i].z;
            mm[i] = to_matrix(p);
            for (unsigned k = 0; k < 9; ++k) m[k][i] = mm[i].data[k];
            const auto ang = to_euler(p, kOrder).euler.angles;
            ve[i] = {ang[0], ang[1], ang[2]};
            e[0][i] = ang[0], e[1][i] = ang[1], e[2][i] = ang[2];
            vr[i] = to_rotation_vector(p).vector;
            r[0][i] = vr[i].x, r[1][i] = vr[i].y, r[2][i] = vr[i].z;
            t[i] = T(ud(g));
        }
        s = out[0];
    }
    static Data& get(std::size_t n, Placement placement = Placement::arena) {
        static std::map<std::pair<std::size_t, Placement>, std::unique_ptr<Data>> cache;
        auto& p = cache[{n, placement}];
        if (!p) p = std::make_unique<Data>(n, placement);
        return *p;
    }
    batch::ConstQuats<T> A() const { return {a[0], a[1], a[2], a[3]}; }
    batch::ConstQuats<T> B() const { return {b[0], b[1], b[2], b[3]}; }
    batch::Quats<T> Oq() { return {out[0], out[1], out[2], out[3]}; }
    batch::Vecs<T> Ov() { return {out[0], out[1], out[2]}; }
    batch::Mats<T> Om() {
        batch::Mats<T> o;
        for (unsigned k = 0; k < 9; ++k) o.m[k] = out[k];
        return o;
    }
    batch::ConstMats<T> M() const {
        batch::ConstMats<T> o;
        for (unsigned k = 0; k < 9; ++k) o.m[k] = m[k];
        return o;
    }
};

void finish(benchmark::State& s, std::size_t n) {
    s.SetItemsProcessed(s.iterations() * static_cast<benchmark::IterationCount>(n));
}

// The order in which the scalar and peer loops visit their N elements. `sequential`: 0 … N − 1
// every pass, so at N = 1024 each pass repeats the last and a branchy loop (GLM's matrix →
// quaternion) learns its branches. `shuffled`: the same N elements, in cache, in the order of a
// stream of 2^20 random indices that each pass continues, so no pattern of branch outcomes
// repeats within a million elements and a branch on the data is as unpredictable as from
// memory, while the inputs stay in L1. The index costs every implementation the same one load.
enum class Visit { sequential, shuffled };

// The next N indices of the stream (each in [0, N)), for N dividing 2^20.
const std::uint32_t* shuffled_indices(std::size_t n) {
    constexpr std::size_t kStream = std::size_t(1) << 20;
    static std::map<std::size_t, std::pair<std::vector<std::uint32_t>, std::size_t>> streams;
    auto& [stream, next] = streams[n];
    if (stream.empty()) {
        std::mt19937_64 g(29);
        std::uniform_int_distribution<std::uint32_t> u(0, static_cast<std::uint32_t>(n - 1));
        stream.resize(kStream);
        for (auto& x : stream) x = u(g);
    }
    const std::uint32_t* p = stream.data() + next;
    next = (next + n) % kStream;
    return p;
}

// Runs body(i) for the N elements of one pass in the order `visit` names.
template <Visit visit, class Body>
inline void for_each_element(std::size_t n, Body&& body) {
    if constexpr (visit == Visit::sequential) {
        for (std::size_t i = 0; i < n; ++i) body(i);
    } else {
        const std::uint32_t* order = shuffled_indices(n);
        for (std::size_t k = 0; k < n; ++k) body(std::size_t(order[k]));
    }
}

template <class T, Op op>
void orient_batch(benchmark::State& s, batch::Accuracy acc, Placement placement = Placement::arena) {
    const auto n = static_cast<std::size_t>(s.range(0));
    Data<T>& d = Data<T>::get(n, placement);
    for (auto _ : s) {
        if constexpr (op == Op::multiply) batch::multiply(d.A(), d.B(), d.Oq());
        if constexpr (op == Op::rotate) batch::rotate(d.A(), batch::ConstVecs<T>{d.v[0], d.v[1], d.v[2]}, d.Ov());
        if constexpr (op == Op::normalize) batch::normalize(d.A(), d.Oq());
        if constexpr (op == Op::quat_to_matrix) batch::to_matrix(d.A(), d.Om(), acc);
        if constexpr (op == Op::matrix_to_quat) batch::to_quat(d.M(), d.Oq(), acc);
        if constexpr (op == Op::euler_to_quat)
            batch::to_quat(batch::ConstVecs<T>{d.e[0], d.e[1], d.e[2]}, kOrder, d.Oq(), acc);
        if constexpr (op == Op::quat_to_euler) batch::to_euler(d.A(), kOrder, d.Ov(), {}, acc);
        if constexpr (op == Op::rotvec_to_quat)
            batch::from_rotation_vector(batch::ConstVecs<T>{d.r[0], d.r[1], d.r[2]}, d.Oq(), acc);
        if constexpr (op == Op::quat_to_rotvec) batch::to_rotation_vector(d.A(), d.Ov(), acc);
        if constexpr (op == Op::nlerp) batch::nlerp(d.A(), d.B(), std::span<const T>(d.t), d.Oq());
        if constexpr (op == Op::nlerp_shared_t) batch::nlerp(d.A(), d.B(), T(kSharedT), d.Oq());
        if constexpr (op == Op::slerp) batch::slerp(d.A(), d.B(), std::span<const T>(d.t), d.Oq(), acc);
        if constexpr (op == Op::slerp_shared_t) batch::slerp(d.A(), d.B(), T(kSharedT), d.Oq(), acc);
        if constexpr (op == Op::angular_distance) batch::angular_distance(d.A(), d.B(), d.out[0], acc);
        benchmark::ClobberMemory();
    }
    finish(s, n);
    s.SetLabel(batch::target_name());
    const Bytes b = components(op);  // the working set, for docs/performance.md's cache column
    s.counters["bytes_per_element"] = double((b.in + b.out) * sizeof(T));
}

// The same operations (accurate) on arrays of structures — the Quat, Vec3 and Mat3 arrays the
// scalar and peer columns use — through batch.hpp's row functions.
template <class T, Op op>
void orient_batch_rows(benchmark::State& s) {
    const auto n = static_cast<std::size_t>(s.range(0));
    Data<T>& d = Data<T>::get(n);
    const std::span<Quat<T>> q(d.qo);
    const std::span<Vec3<T>> v(d.vo);
    for (auto _ : s) {
        if constexpr (op == Op::multiply) batch::multiply(d.qa, d.qb, q);
        if constexpr (op == Op::rotate) batch::rotate(d.qa, d.vv, v);
        if constexpr (op == Op::normalize) batch::normalize(d.qa, q);
        if constexpr (op == Op::quat_to_matrix) batch::to_matrix(d.qa, std::span(d.mo));
        if constexpr (op == Op::matrix_to_quat) batch::to_quat(d.mm, q);
        if constexpr (op == Op::euler_to_quat) batch::to_quat(d.ve, kOrder, q);
        if constexpr (op == Op::quat_to_euler) batch::to_euler(d.qa, kOrder, v);
        if constexpr (op == Op::rotvec_to_quat) batch::from_rotation_vector(d.vr, q);
        if constexpr (op == Op::quat_to_rotvec) batch::to_rotation_vector(d.qa, v);
        if constexpr (op == Op::nlerp) batch::nlerp(d.qa, d.qb, std::span<const T>(d.t), q);
        if constexpr (op == Op::nlerp_shared_t) batch::nlerp(d.qa, d.qb, T(kSharedT), q);
        if constexpr (op == Op::slerp) batch::slerp(d.qa, d.qb, std::span<const T>(d.t), q);
        if constexpr (op == Op::slerp_shared_t) batch::slerp(d.qa, d.qb, T(kSharedT), q);
        if constexpr (op == Op::angular_distance) batch::angular_distance(d.qa, d.qb, d.out[0]);
        benchmark::ClobberMemory();
    }
    finish(s, n);
}

template <class T, Op op>
void orient_batch_accurate(benchmark::State& s) {
    orient_batch<T, op>(s, batch::Accuracy::accurate);
}
template <class T, Op op>
void orient_batch_fast(benchmark::State& s) {
    orient_batch<T, op>(s, batch::Accuracy::fast);
}
// The fast variant again, on arrays placed by std::vector (what placement costs).
template <class T, Op op>
void orient_batch_fast_vectors(benchmark::State& s) {
    orient_batch<T, op>(s, batch::Accuracy::fast, Placement::vectors);
}

// The scalar functions in a loop: the default tier, or with `fast` the fast tier
// (orient/fast.hpp, `Accuracy::fast`) for the operations it has.
template <class T, Op op, bool fast = false, Visit visit = Visit::sequential>
void orient_scalar(benchmark::State& s) {
    const auto n = static_cast<std::size_t>(s.range(0));
    Data<T>& d = Data<T>::get(n);
    constexpr Accuracy a = fast ? Accuracy::fast : Accuracy::accurate;
    if constexpr (visit == Visit::shuffled) shuffled_indices(n);  // the stream is built outside the timing
    for (auto _ : s) {
        for_each_element<visit>(n, [&](std::size_t i) { orient_element<op, a>(d, i); });
        benchmark::ClobberMemory();
    }
    finish(s, n);
}

// The product through a call (bench/call_overhead.cpp): plain C++, or (float) SSE2 intrinsics.
template <class T, bool sse, Visit visit = Visit::sequential>
void orient_call(benchmark::State& s) {
    const auto n = static_cast<std::size_t>(s.range(0));
    Data<T>& d = Data<T>::get(n);
    if constexpr (visit == Visit::shuffled) shuffled_indices(n);  // the stream is built outside the timing
    for (auto _ : s) {
        for_each_element<visit>(n, [&](std::size_t i) {
            if constexpr (sse)
                d.qo[i] = orient::bench::multiply_call_sse(d.qa[i], d.qb[i]);
            else
                d.qo[i] = orient::bench::multiply_call_plain(d.qa[i], d.qb[i]);
        });
        benchmark::ClobberMemory();
    }
    finish(s, n);
}

template <class T>
struct EigenData {
    using Q = Eigen::Quaternion<T>;
    using V = Eigen::Matrix<T, 3, 1>;
    using M = Eigen::Matrix<T, 3, 3>;
    Vector<Q> a, b, o;  // 64-byte aligned: more than Eigen's fixed-size types need
    Vector<V> v, e, r, vo;
    Vector<M> m, mo;
    Vector<T> t, s;
    explicit EigenData(const Data<T>& d) {
        const std::size_t n = d.qa.size();
        a.resize(n), b.resize(n), o.resize(n), v.resize(n), e.resize(n), r.resize(n), vo.resize(n), m.resize(n),
            mo.resize(n);
        t.assign(d.t.begin(), d.t.end()), s.resize(n);
        for (std::size_t i = 0; i < n; ++i) {
            a[i] = Q(d.qa[i].w, d.qa[i].x, d.qa[i].y, d.qa[i].z), b[i] = Q(d.qb[i].w, d.qb[i].x, d.qb[i].y, d.qb[i].z);
            v[i] = V(d.vv[i].x, d.vv[i].y, d.vv[i].z), e[i] = V(d.ve[i].x, d.ve[i].y, d.ve[i].z);
            r[i] = V(d.vr[i].x, d.vr[i].y, d.vr[i].z);
            for (int j = 0; j < 3; ++j)
                for (int k = 0; k < 3; ++k) m[i](j, k) = d.mm[i](j, k);
        }
    }
    static EigenData& get(std::size_t n) {
        static std::map<std::size_t, std::unique_ptr<EigenData>> cache;
        auto& p = cache[n];
        if (!p) p = std::make_unique<EigenData>(Data<T>::get(n));
        return *p;
    }
};

template <class T, Op op, Visit visit = Visit::sequential>
void eigen(benchmark::State& s) {
    const auto n = static_cast<std::size_t>(s.range(0));
    auto& d = EigenData<T>::get(n);
    if constexpr (visit == Visit::shuffled) shuffled_indices(n);  // the stream is built outside the timing
    for (auto _ : s) {
        for_each_element<visit>(n, [&](std::size_t i) { eigen_element<op>(d, i); });
        benchmark::ClobberMemory();
    }
    finish(s, n);
}

template <class T>
struct GlmData {
    using Q = glm::qua<T, glm::defaultp>;
    using V = glm::vec<3, T, glm::defaultp>;
    using M = glm::mat<3, 3, T, glm::defaultp>;
    Vector<Q> a, b, o;
    Vector<V> v, e, r, vo;
    Vector<M> m, mo;
    Vector<T> t, s;
    explicit GlmData(const Data<T>& d) {
        const std::size_t n = d.qa.size();
        a.resize(n), b.resize(n), o.resize(n), v.resize(n), e.resize(n), r.resize(n), vo.resize(n), m.resize(n),
            mo.resize(n);
        t.assign(d.t.begin(), d.t.end()), s.resize(n);
        for (std::size_t i = 0; i < n; ++i) {
            a[i] = Q(d.qa[i].w, d.qa[i].x, d.qa[i].y, d.qa[i].z), b[i] = Q(d.qb[i].w, d.qb[i].x, d.qb[i].y, d.qb[i].z);
            v[i] = V(d.vv[i].x, d.vv[i].y, d.vv[i].z);
            // GLM's Euler constructor takes (x, y, z) angles and composes qz·qy·qx: intrinsic ZYX.
            e[i] = V(d.ve[i].z, d.ve[i].y, d.ve[i].x);
            r[i] = V(d.vr[i].x, d.vr[i].y, d.vr[i].z);
            for (int j = 0; j < 3; ++j)
                for (int k = 0; k < 3; ++k) m[i][k][j] = d.mm[i](j, k);  // column-major
        }
    }
    static GlmData& get(std::size_t n) {
        static std::map<std::size_t, std::unique_ptr<GlmData>> cache;
        auto& p = cache[n];
        if (!p) p = std::make_unique<GlmData>(Data<T>::get(n));
        return *p;
    }
};

template <class T, Op op, Visit visit = Visit::sequential>
void glm_(benchmark::State& s) {
    const auto n = static_cast<std::size_t>(s.range(0));
    auto& d = GlmData<T>::get(n);
    if constexpr (visit == Visit::shuffled) shuffled_indices(n);  // the stream is built outside the timing
    for (auto _ : s) {
        for_each_element<visit>(n, [&](std::size_t i) { glm_element<op>(d, i); });
        benchmark::ClobberMemory();
    }
    finish(s, n);
}

// The memory floor: reading the operation's input bytes and writing its output bytes, as a
// copy with non-temporal stores of (in + out)/2 components per element (the same traffic, no
// read for ownership of the destination).
template <class T, Op op>
void nt_copy(benchmark::State& s) {
    const auto n = static_cast<std::size_t>(s.range(0));
    const Bytes b = components(op);
    const std::size_t bytes = n * sizeof(T) * (b.in + b.out) / 2;
    static std::map<std::size_t, std::pair<std::vector<float>, std::vector<float>>> buffers;
    auto& [src, dst] = buffers[bytes];
    if (src.empty()) src.assign(bytes / sizeof(float) + 16, 1.0f), dst.assign(bytes / sizeof(float) + 16, 0.0f);
    for (auto _ : s) {
#if defined(__SSE2__)
        float* d = dst.data() + (16 - reinterpret_cast<std::uintptr_t>(dst.data()) % 64 / sizeof(float)) % 16;
        const float* p = src.data();
        const std::size_t count = bytes / sizeof(float) / 16 * 16;
        for (std::size_t i = 0; i < count; i += 16) {
            _mm_stream_ps(d + i, _mm_loadu_ps(p + i));
            _mm_stream_ps(d + i + 4, _mm_loadu_ps(p + i + 4));
            _mm_stream_ps(d + i + 8, _mm_loadu_ps(p + i + 8));
            _mm_stream_ps(d + i + 12, _mm_loadu_ps(p + i + 12));
        }
        _mm_sfence();
#else
        std::memcpy(dst.data(), src.data(), bytes);
#endif
        benchmark::ClobberMemory();
    }
    finish(s, n);
}

#define ORIENT_BENCH_TYPE(T, OP)                                                                                      \
    BENCHMARK(orient_batch_accurate<T, Op::OP>)->Name(#OP "/" #T "/orient_batch")->Arg(256)->Arg(1024)->Arg(4000000); \
    BENCHMARK(orient_batch_rows<T, Op::OP>)->Name(#OP "/" #T "/orient_batch_rows")->Arg(1024)->Arg(4000000);          \
    BENCHMARK(orient_scalar<T, Op::OP>)->Name(#OP "/" #T "/orient_scalar")->Arg(1024)->Arg(4000000);                  \
    BENCHMARK(eigen<T, Op::OP>)->Name(#OP "/" #T "/eigen")->Arg(1024)->Arg(4000000);                                  \
    BENCHMARK(glm_<T, Op::OP>)->Name(#OP "/" #T "/glm")->Arg(1024)->Arg(4000000);                                     \
    BENCHMARK(orient_scalar<T, Op::OP, false, Visit::shuffled>)                                                       \
        ->Name(#OP "/" #T "/orient_scalar_shuffled")                                                                  \
        ->Arg(1024);                                                                                                  \
    BENCHMARK(eigen<T, Op::OP, Visit::shuffled>)->Name(#OP "/" #T "/eigen_shuffled")->Arg(1024);                      \
    BENCHMARK(glm_<T, Op::OP, Visit::shuffled>)->Name(#OP "/" #T "/glm_shuffled")->Arg(1024);                         \
    BENCHMARK(nt_copy<T, Op::OP>)->Name(#OP "/" #T "/nt_copy")->Arg(4000000);
#define ORIENT_BENCH(OP)                        \
    ORIENT_BENCH_TYPE(float, OP)                \
    ORIENT_BENCH_TYPE(double, OP)               \
    BENCHMARK(orient_batch_fast<float, Op::OP>) \
        ->Name(#OP "/float/orient_batch_fast")  \
        ->Arg(256)                              \
        ->Arg(1024)                             \
        ->Arg(4000000);                         \
    BENCHMARK(orient_batch_fast_vectors<float, Op::OP>)->Name(#OP "/float/orient_batch_fast_vectors")->Arg(1024);

ORIENT_BENCH(multiply)
ORIENT_BENCH(rotate)
ORIENT_BENCH(normalize)
ORIENT_BENCH(quat_to_matrix)
ORIENT_BENCH(matrix_to_quat)
ORIENT_BENCH(euler_to_quat)
ORIENT_BENCH(quat_to_euler)
ORIENT_BENCH(rotvec_to_quat)
ORIENT_BENCH(quat_to_rotvec)
ORIENT_BENCH(nlerp)
ORIENT_BENCH(nlerp_shared_t)
ORIENT_BENCH(slerp)
ORIENT_BENCH(slerp_shared_t)
ORIENT_BENCH(angular_distance)
// For double, the fast variant differs from the accurate one only here (Shepperd's method).
BENCHMARK(orient_batch_fast<double, Op::matrix_to_quat>)
    ->Name("matrix_to_quat/double/orient_batch_fast")
    ->Arg(256)
    ->Arg(1024)
    ->Arg(4000000);
// The scalar fast tier, for the operations it has.
#define ORIENT_BENCH_FAST(OP)                                                                                        \
    BENCHMARK(orient_scalar<float, Op::OP, true>)->Name(#OP "/float/orient_scalar_fast")->Arg(1024)->Arg(4000000);   \
    BENCHMARK(orient_scalar<double, Op::OP, true>)->Name(#OP "/double/orient_scalar_fast")->Arg(1024)->Arg(4000000); \
    BENCHMARK(orient_scalar<float, Op::OP, true, Visit::shuffled>)                                                   \
        ->Name(#OP "/float/orient_scalar_fast_shuffled")                                                             \
        ->Arg(1024);                                                                                                 \
    BENCHMARK(orient_scalar<double, Op::OP, true, Visit::shuffled>)                                                  \
        ->Name(#OP "/double/orient_scalar_fast_shuffled")                                                            \
        ->Arg(1024);
ORIENT_BENCH_FAST(multiply)
ORIENT_BENCH_FAST(quat_to_matrix)
ORIENT_BENCH_FAST(matrix_to_quat)
ORIENT_BENCH_FAST(euler_to_quat)
ORIENT_BENCH_FAST(quat_to_euler)
ORIENT_BENCH_FAST(rotvec_to_quat)
ORIENT_BENCH_FAST(quat_to_rotvec)
ORIENT_BENCH_FAST(nlerp)
ORIENT_BENCH_FAST(nlerp_shared_t)
ORIENT_BENCH_FAST(slerp)
ORIENT_BENCH_FAST(slerp_shared_t)
BENCHMARK(orient_call<float, false>)->Name("multiply/float/call_plain")->Arg(1024)->Arg(4000000);
BENCHMARK(orient_call<double, false>)->Name("multiply/double/call_plain")->Arg(1024)->Arg(4000000);
BENCHMARK(orient_call<float, true>)->Name("multiply/float/call_sse")->Arg(1024)->Arg(4000000);
BENCHMARK(orient_call<float, false, Visit::shuffled>)->Name("multiply/float/call_plain_shuffled")->Arg(1024);
BENCHMARK(orient_call<double, false, Visit::shuffled>)->Name("multiply/double/call_plain_shuffled")->Arg(1024);
BENCHMARK(orient_call<float, true, Visit::shuffled>)->Name("multiply/float/call_sse_shuffled")->Arg(1024);

}  // namespace
