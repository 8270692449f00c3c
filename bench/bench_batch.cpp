// Batch kernels against the scalar path and the peers, on the same data in one run: orient
// batch (structure of arrays), orient scalar (one Quat at a time), Eigen 3.4 and GLM (their
// quaternion types, arrays of structures). N = 1024 (in cache) and N = 4·10⁶ (memory).
#include <orient/batch.hpp>
#include <orient/interpolate.hpp>
#include <orient/quat.hpp>
#include <orient/rotation_matrix.hpp>

#include <Eigen/Geometry>
#include <benchmark/benchmark.h>
#define GLM_FORCE_XYZW_ONLY
#include <glm/gtc/quaternion.hpp>

#include <random>
#include <vector>

namespace {

using namespace orient;

template <class T>
struct Soa {
    std::vector<T> x, y, z, w, vx, vy, vz, ox, oy, oz, ow;
    std::vector<std::vector<T>> m;
    explicit Soa(std::size_t n) : m(9, std::vector<T>(n)) {
        std::mt19937_64 g(11);
        std::normal_distribution<double> nd;
        for (auto* a : {&x, &y, &z, &w, &vx, &vy, &vz, &ox, &oy, &oz, &ow}) a->resize(n);
        for (std::size_t i = 0; i < n; ++i) {
            const Quat<T> q = normalize(Quat<T>::from_xyzw(T(nd(g)), T(nd(g)), T(nd(g)), T(nd(g))));
            x[i] = q.x, y[i] = q.y, z[i] = q.z, w[i] = q.w;
            vx[i] = T(nd(g)), vy[i] = T(nd(g)), vz[i] = T(nd(g));
        }
    }
    batch::ConstQuats<T> q() const { return {x, y, z, w}; }
    batch::Quats<T> out() { return {ox, oy, oz, ow}; }
};

enum class Op { multiply, rotate, to_matrix, normalize, nlerp_shared };

template <class T>
void set_items(benchmark::State& s, std::size_t n) {
    s.SetItemsProcessed(s.iterations() * static_cast<benchmark::IterationCount>(n));
}

template <class T, Op op>
void orient_batch(benchmark::State& s) {
    const auto n = static_cast<std::size_t>(s.range(0));
    Soa<T> d(n);
    for (auto _ : s) {
        if constexpr (op == Op::multiply) batch::multiply(d.q(), d.q(), d.out());
        if constexpr (op == Op::rotate) batch::rotate(d.q(), batch::ConstVecs<T>{d.vx, d.vy, d.vz}, batch::Vecs<T>{d.ox, d.oy, d.oz});
        if constexpr (op == Op::normalize) batch::normalize(d.q(), d.out());
        if constexpr (op == Op::nlerp_shared) batch::nlerp(d.q(), batch::ConstQuats<T>{d.w, d.z, d.y, d.x}, T(0.3), d.out());
        if constexpr (op == Op::to_matrix) {
            batch::Mats<T> m;
            for (unsigned k = 0; k < 9; ++k) m.m[k] = d.m[k];
            batch::to_matrix(d.q(), m);
        }
        benchmark::ClobberMemory();
    }
    set_items<T>(s, n);
    s.SetLabel(batch::target_name());
}

template <class T, Op op>
void orient_scalar(benchmark::State& s) {
    const auto n = static_cast<std::size_t>(s.range(0));
    Soa<T> d(n);
    std::vector<Quat<T>> q(n), o(n);
    std::vector<Vec3<T>> v(n), ov(n);
    std::vector<Mat3<T>> m(n);
    for (std::size_t i = 0; i < n; ++i) q[i] = Quat<T>::from_xyzw(d.x[i], d.y[i], d.z[i], d.w[i]), v[i] = {d.vx[i], d.vy[i], d.vz[i]};
    for (auto _ : s) {
        for (std::size_t i = 0; i < n; ++i) {
            if constexpr (op == Op::multiply) o[i] = q[i] * q[i];
            if constexpr (op == Op::rotate) ov[i] = rotate(q[i], v[i]);
            if constexpr (op == Op::normalize) o[i] = normalize(q[i]);
            if constexpr (op == Op::nlerp_shared) o[i] = nlerp(q[i], q[n - 1 - i], T(0.3));
            if constexpr (op == Op::to_matrix) m[i] = to_matrix(q[i]);
        }
        benchmark::ClobberMemory();
    }
    set_items<T>(s, n);
}

template <class T, Op op>
void eigen(benchmark::State& s) {
    const auto n = static_cast<std::size_t>(s.range(0));
    Soa<T> d(n);
    using Q = Eigen::Quaternion<T>;
    using V = Eigen::Matrix<T, 3, 1>;
    std::vector<Q, Eigen::aligned_allocator<Q>> q(n), o(n);
    std::vector<V, Eigen::aligned_allocator<V>> v(n), ov(n);
    std::vector<Eigen::Matrix<T, 3, 3>, Eigen::aligned_allocator<Eigen::Matrix<T, 3, 3>>> m(n);
    for (std::size_t i = 0; i < n; ++i) q[i] = Q(d.w[i], d.x[i], d.y[i], d.z[i]), v[i] = V(d.vx[i], d.vy[i], d.vz[i]);
    for (auto _ : s) {
        for (std::size_t i = 0; i < n; ++i) {
            if constexpr (op == Op::multiply) o[i] = q[i] * q[i];
            if constexpr (op == Op::rotate) ov[i] = q[i] * v[i];
            if constexpr (op == Op::normalize) o[i] = q[i].normalized();
            if constexpr (op == Op::nlerp_shared) {
                const Q& b = q[n - 1 - i];
                o[i] = Q((q[i].coeffs() * T(0.7) + (q[i].dot(b) < 0 ? -b.coeffs() : b.coeffs()) * T(0.3)).normalized());
            }
            if constexpr (op == Op::to_matrix) m[i] = q[i].toRotationMatrix();
        }
        benchmark::ClobberMemory();
    }
    set_items<T>(s, n);
}

template <class T, Op op>
void glm_(benchmark::State& s) {
    const auto n = static_cast<std::size_t>(s.range(0));
    Soa<T> d(n);
    using Q = glm::qua<T, glm::defaultp>;
    using V = glm::vec<3, T, glm::defaultp>;
    std::vector<Q> q(n), o(n);
    std::vector<V> v(n), ov(n);
    std::vector<glm::mat<3, 3, T, glm::defaultp>> m(n);
    for (std::size_t i = 0; i < n; ++i) q[i] = Q(d.w[i], d.x[i], d.y[i], d.z[i]), v[i] = V(d.vx[i], d.vy[i], d.vz[i]);
    for (auto _ : s) {
        for (std::size_t i = 0; i < n; ++i) {
            if constexpr (op == Op::multiply) o[i] = q[i] * q[i];
            if constexpr (op == Op::rotate) ov[i] = q[i] * v[i];
            if constexpr (op == Op::normalize) o[i] = glm::normalize(q[i]);
            if constexpr (op == Op::nlerp_shared) {
                const Q& b = q[n - 1 - i];
                o[i] = glm::normalize(glm::lerp(q[i], glm::dot(q[i], b) < 0 ? -b : b, T(0.3)));
            }
            if constexpr (op == Op::to_matrix) m[i] = glm::mat3_cast(q[i]);
        }
        benchmark::ClobberMemory();
    }
    set_items<T>(s, n);
}

#define ORIENT_PEERS(T, OP, NAME)                                                                                 \
    BENCHMARK(orient_batch<T, Op::OP>)->Name(NAME "/" #T "/orient_batch")->Arg(1024)->Arg(4000000);              \
    BENCHMARK(orient_scalar<T, Op::OP>)->Name(NAME "/" #T "/orient_scalar")->Arg(1024)->Arg(4000000);            \
    BENCHMARK(eigen<T, Op::OP>)->Name(NAME "/" #T "/eigen")->Arg(1024)->Arg(4000000);                            \
    BENCHMARK(glm_<T, Op::OP>)->Name(NAME "/" #T "/glm")->Arg(1024)->Arg(4000000);
ORIENT_PEERS(float, multiply, "multiply")
ORIENT_PEERS(double, multiply, "multiply")
ORIENT_PEERS(float, rotate, "rotate")
ORIENT_PEERS(double, rotate, "rotate")
ORIENT_PEERS(float, to_matrix, "quat_to_matrix")
ORIENT_PEERS(double, to_matrix, "quat_to_matrix")
ORIENT_PEERS(float, normalize, "normalize")
ORIENT_PEERS(double, normalize, "normalize")
ORIENT_PEERS(float, nlerp_shared, "nlerp_shared_t")
ORIENT_PEERS(double, nlerp_shared, "nlerp_shared_t")

}  // namespace
