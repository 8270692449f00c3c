// A repeatable figure for regressions: runs one batch operation (or the crowd update) a fixed
// number of times on fixed data, so that `valgrind --tool=callgrind` counts the same
// instructions on every run (timings vary; instruction counts do not). scripts/instructions.py
// counts only inside orient::batch; the operation "none" only builds the data.
//
//     orient_instructions OP [float|double]      OP: see the table below
#include <orient/batch/crowd.hpp>
#include <orient/axis_angle.hpp>
#include <orient/batch.hpp>
#include <orient/euler.hpp>
#include <orient/rotation_matrix.hpp>

#include <cstdio>
#include <cstring>
#include <functional>
#include <map>
#include <random>
#include <string>
#include <vector>

namespace {

using namespace orient;
constexpr std::size_t kN = 1024;
constexpr int kRepeats = 200;

template <class T>
int run(const std::string& op) {
    std::mt19937_64 g(3);
    std::normal_distribution<double> nd;
    std::vector<T> a[4], b[4], v[3], m[9], e[3], t(kN), out[9];
    for (auto* arrs : {a, b})
        for (int k = 0; k < 4; ++k) arrs[k].resize(kN);
    for (auto& x : v) x.resize(kN);
    for (auto& x : m) x.resize(kN);
    for (auto& x : e) x.resize(kN);
    for (auto& x : out) x.resize(kN);
    for (std::size_t i = 0; i < kN; ++i) {
        const Quat<T> p = normalize(Quat<T>::from_xyzw(T(nd(g)), T(nd(g)), T(nd(g)), T(nd(g))));
        const Quat<T> q = normalize(Quat<T>::from_xyzw(T(nd(g)), T(nd(g)), T(nd(g)), T(nd(g))));
        a[0][i] = p.x, a[1][i] = p.y, a[2][i] = p.z, a[3][i] = p.w, b[0][i] = q.x, b[1][i] = q.y, b[2][i] = q.z,
        b[3][i] = q.w;
        const Mat3<T> r = to_matrix(p);
        for (unsigned k = 0; k < 9; ++k) m[k][i] = r.data[k];
        const auto ang = to_euler(p, intrinsic::ZYX).euler.angles;
        for (int k = 0; k < 3; ++k) e[k][i] = ang[std::size_t(k)], v[k][i] = T(nd(g));
        t[i] = T(0.5 + 0.4 * std::sin(double(i)));
    }
    const batch::ConstQuats<T> A{a[0], a[1], a[2], a[3]}, B{b[0], b[1], b[2], b[3]};
    const batch::Quats<T> O{out[0], out[1], out[2], out[3]};
    const batch::ConstVecs<T> V{v[0], v[1], v[2]}, E{e[0], e[1], e[2]};
    const batch::Vecs<T> OV{out[0], out[1], out[2]};
    batch::Mats<T> OM;
    batch::ConstMats<T> M;
    for (int k = 0; k < 9; ++k) OM.m[k] = out[k], M.m[k] = m[k];
    const auto fast = batch::Accuracy::fast;
    const std::map<std::string, std::function<void()>> ops = {
        {"none", [] {}},
        {"multiply", [&] { batch::multiply(A, B, O); }},
        {"rotate", [&] { batch::rotate(A, V, OV); }},
        {"normalize", [&] { batch::normalize(A, O); }},
        {"quat_to_matrix", [&] { batch::to_matrix(A, OM); }},
        {"quat_to_matrix_fast", [&] { batch::to_matrix(A, OM, fast); }},
        {"matrix_to_quat", [&] { batch::to_quat(M, O); }},
        {"matrix_to_quat_fast", [&] { batch::to_quat(M, O, fast); }},
        {"euler_to_quat", [&] { batch::to_quat(E, intrinsic::ZYX, O); }},
        {"euler_to_quat_fast", [&] { batch::to_quat(E, intrinsic::ZYX, O, fast); }},
        {"quat_to_euler", [&] { batch::to_euler(A, intrinsic::ZYX, OV); }},
        {"quat_to_euler_fast", [&] { batch::to_euler(A, intrinsic::ZYX, OV, {}, fast); }},
        {"rotvec_to_quat", [&] { batch::from_rotation_vector(V, O); }},
        {"quat_to_rotvec", [&] { batch::to_rotation_vector(A, OV); }},
        {"nlerp", [&] { batch::nlerp(A, B, std::span<const T>(t), O); }},
        {"slerp", [&] { batch::slerp(A, B, std::span<const T>(t), O); }},
        {"slerp_fast", [&] { batch::slerp(A, B, std::span<const T>(t), O, fast); }},
        {"slerp_shared_t", [&] { batch::slerp(A, B, T(0.3), O); }},
        {"slerp_shared_t_fast", [&] { batch::slerp(A, B, T(0.3), O, fast); }},
        {"angular_distance", [&] { batch::angular_distance(A, B, std::span<T>(out[0])); }},
    };
    const auto it = ops.find(op);
    if (it == ops.end()) {
        std::fprintf(stderr, "orient_instructions: unknown operation '%s'; one of:", op.c_str());
        for (const auto& [name, f] : ops) std::fprintf(stderr, " %s", name.c_str());
        std::fprintf(stderr, "\n");
        return 2;
    }
    for (int r = 0; r < kRepeats; ++r) it->second();
    std::printf("%s %s: %d × %zu elements on %s\n", op.c_str(), sizeof(T) == 4 ? "float" : "double", kRepeats, kN,
                batch::target_name());
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2 || argc > 3) {
        std::fprintf(stderr, "usage: orient_instructions OP [float|double]\n");
        return 2;
    }
    const std::string type = argc == 3 ? argv[2] : "float";
    if (type != "float" && type != "double") {
        std::fprintf(stderr, "orient_instructions: type must be float or double, not '%s'\n", type.c_str());
        return 2;
    }
    return type == "float" ? run<float>(argv[1]) : run<double>(argv[1]);
}
