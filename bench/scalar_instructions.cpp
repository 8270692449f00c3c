// Instruction counts of the scalar fast tier beside Eigen's and GLM's, for the same operations
// on the same inputs: each runs a fixed 200 passes over 1024 elements, one element at a time on
// arrays of structures, through the bodies orient_bench times (bench/elements.hpp), so that
// `valgrind --tool=callgrind` counts the same instructions on every run. scripts/instructions.py
// counts inside scalar_loops:: (libm's sines and arctangents included). A binary of its own,
// without libhwy, whose start-up valgrind 3.19 cannot run (RDTSCP).
//
//     orient_scalar_instructions IMPL/OP [float|double]     IMPL: scalar_fast, scalar_eigen, scalar_glm
#include "elements.hpp"

#include <cstdio>
#include <functional>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

namespace {

using namespace orient;
constexpr std::size_t kN = 1024;
constexpr int kRepeats = 200;

// Arrays of structures for the scalar loops, with the field names bench/elements.hpp reads.
template <class Q, class V, class M, class T>
struct Rows {
    std::vector<Q> qa, qb, qo, a, b, o;
    std::vector<V> vv, ve, vr, vo, v, e, r;
    std::vector<M> mm, mo, m;
    std::vector<T> t, s;
};

enum class Peer { fast, eigen, glm };

namespace scalar_loops {
// noinline: callgrind counts what runs inside these (and what they call).
template <bench::Op op, Peer peer, class D>
[[gnu::noinline]] void run(D& d) {
    for (std::size_t i = 0; i < d.t.size(); ++i) {
        if constexpr (peer == Peer::fast) bench::orient_element<op, Accuracy::fast>(d, i);
        if constexpr (peer == Peer::eigen) bench::eigen_element<op>(d, i);
        if constexpr (peer == Peer::glm) bench::glm_element<op>(d, i);
    }
}
}  // namespace scalar_loops

// The scalar fast tier's operations, each for orient's fast tier, Eigen and GLM: the same unit
// quaternions for all three (and the matrices, ZYX Euler angles and rotation vectors of them).
template <class T>
std::map<std::string, std::function<void()>> scalar_ops(std::mt19937_64& g) {
    using O = Rows<Quat<T>, Vec3<T>, Mat3<T>, T>;
    using E = Rows<Eigen::Quaternion<T>, Eigen::Matrix<T, 3, 1>, Eigen::Matrix<T, 3, 3>, T>;
    using G = Rows<glm::qua<T, glm::defaultp>, glm::vec<3, T, glm::defaultp>, glm::mat<3, 3, T, glm::defaultp>, T>;
    auto o = std::make_shared<O>();
    auto e = std::make_shared<E>();
    auto gl = std::make_shared<G>();
    std::normal_distribution<double> nd;
    std::uniform_real_distribution<double> ud(0, 1);
    for (std::size_t i = 0; i < kN; ++i) {
        const auto unit = [&] { return normalize(Quat<T>::from_xyzw(T(nd(g)), T(nd(g)), T(nd(g)), T(nd(g)))); };
        const Quat<T> p = unit(), q = unit();
        const Mat3<T> m = to_matrix(p);
        const auto ang = to_euler(p, bench::kOrder).euler.angles;
        const Vec3<T> r = to_rotation_vector(p).vector, ev{ang[0], ang[1], ang[2]};
        o->qa.push_back(p), o->qb.push_back(q), o->mm.push_back(m), o->ve.push_back(ev), o->vr.push_back(r);
        e->a.emplace_back(p.w, p.x, p.y, p.z), e->b.emplace_back(q.w, q.x, q.y, q.z);
        gl->a.emplace_back(p.w, p.x, p.y, p.z), gl->b.emplace_back(q.w, q.x, q.y, q.z);
        e->e.emplace_back(ev.x, ev.y, ev.z), e->r.emplace_back(r.x, r.y, r.z);
        // GLM's Euler constructor takes (x, y, z) angles and composes qz·qy·qx: intrinsic ZYX.
        gl->e.emplace_back(ev.z, ev.y, ev.x), gl->r.emplace_back(r.x, r.y, r.z);
        e->m.emplace_back(), gl->m.emplace_back();
        for (int j = 0; j < 3; ++j)
            for (int k = 0; k < 3; ++k) e->m.back()(j, k) = m(j, k), gl->m.back()[k][j] = m(j, k);  // column-major
        const T t = T(ud(g));
        o->t.push_back(t), e->t.push_back(t), gl->t.push_back(t);
    }
    const auto outputs = [](auto& d) {
        d.qo.resize(kN), d.o.resize(kN), d.vo.resize(kN), d.mo.resize(kN), d.s.resize(kN);
    };
    outputs(*o), outputs(*e), outputs(*gl);
    std::map<std::string, std::function<void()>> ops;
    const auto add = [&]<bench::Op op>(const char* name) {
        ops[std::string("scalar_fast/") + name] = [o] { scalar_loops::run<op, Peer::fast>(*o); };
        ops[std::string("scalar_eigen/") + name] = [e] { scalar_loops::run<op, Peer::eigen>(*e); };
        ops[std::string("scalar_glm/") + name] = [gl] { scalar_loops::run<op, Peer::glm>(*gl); };
    };
    using bench::Op;
    add.template operator()<Op::multiply>("multiply");
    add.template operator()<Op::quat_to_matrix>("quat_to_matrix");
    add.template operator()<Op::matrix_to_quat>("matrix_to_quat");
    add.template operator()<Op::euler_to_quat>("euler_to_quat");
    add.template operator()<Op::quat_to_euler>("quat_to_euler");
    add.template operator()<Op::rotvec_to_quat>("rotvec_to_quat");
    add.template operator()<Op::quat_to_rotvec>("quat_to_rotvec");
    add.template operator()<Op::nlerp>("nlerp");
    add.template operator()<Op::nlerp_shared_t>("nlerp_shared_t");
    add.template operator()<Op::slerp>("slerp");
    add.template operator()<Op::slerp_shared_t>("slerp_shared_t");
    return ops;
}

template <class T>
int run(const std::string& op) {
    std::mt19937_64 g(3);
    const auto ops = scalar_ops<T>(g);
    const auto it = ops.find(op);
    if (it == ops.end()) {
        std::fprintf(stderr, "orient_scalar_instructions: unknown operation '%s'; one of:", op.c_str());
        for (const auto& [name, f] : ops) std::fprintf(stderr, " %s", name.c_str());
        std::fprintf(stderr, "\n");
        return 2;
    }
    for (int r = 0; r < kRepeats; ++r) it->second();
    std::printf("%s %s: %d × %zu elements\n", op.c_str(), sizeof(T) == 4 ? "float" : "double", kRepeats, kN);
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2 || argc > 3) {
        std::fprintf(stderr, "usage: orient_scalar_instructions IMPL/OP [float|double]\n");
        return 2;
    }
    const std::string type = argc == 3 ? argv[2] : "float";
    if (type != "float" && type != "double") {
        std::fprintf(stderr, "orient_scalar_instructions: type must be float or double, not '%s'\n", type.c_str());
        return 2;
    }
    return type == "float" ? run<float>(argv[1]) : run<double>(argv[1]);
}
