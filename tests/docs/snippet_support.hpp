#pragma once
// What the programs made from documentation pages share (tests/docs/snippets.cmake): the headers
// the pages use, and SAME(orient, theirs), which compares orient's result with a peer's (GLM,
// Eigen, or a plain value) and counts a failure, printed with the page's line, when they differ
// by more than a few ε. Quaternions compare as rotations (q and −q are the same).
#define GLM_ENABLE_EXPERIMENTAL
#include <orient/align.hpp>
#include <orient/anim/transform.hpp>
#include <orient/average.hpp>
#include <orient/construct.hpp>
#include <orient/eigen.hpp>
#include <orient/glm.hpp>
#include <orient/orient.hpp>

#include <Eigen/Geometry>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/gtx/quaternion.hpp>

#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

namespace orient::doc {

inline int& failures() {
    static int n = 0;
    return n;
}
inline int report() {
    std::printf("%d comparison(s) failed\n", failures());
    return failures() == 0 ? 0 : 1;
}

// Everything as doubles, and the tolerance of the type compared (a few ε, scaled by the values).
template <class T>
std::vector<double> numbers(const Quat<T>& q) {
    return {double(q.x), double(q.y), double(q.z), double(q.w)};
}
template <class T>
std::vector<double> numbers(const Vec3<T>& v) {
    return {double(v.x), double(v.y), double(v.z)};
}
template <class T>
std::vector<double> numbers(const Mat3<T>& m) {
    return {m.data.begin(), m.data.end()};
}
template <class T, std::size_t N>
std::vector<double> numbers(const std::array<T, N>& a) {
    return {a.begin(), a.end()};
}
inline std::vector<double> numbers(double x) { return {x}; }
template <class T>
std::vector<double> numbers(const glm::qua<T>& q) {
    return numbers(from_glm(q));
}
template <class T>
std::vector<double> numbers(const glm::vec<3, T>& v) {
    return {double(v.x), double(v.y), double(v.z)};
}
template <class T>
std::vector<double> numbers(const glm::mat<3, 3, T>& m) {
    return numbers(from_glm(m));
}
template <class T>
std::vector<double> numbers(const glm::mat<4, 4, T>& m) {  // column-major, as to_mat4's default
    const T* p = glm::value_ptr(m);
    return {p, p + 16};
}
template <class T>
std::vector<double> numbers(const Eigen::Quaternion<T>& q) {
    return numbers(from_eigen(q));
}
template <class T>
std::vector<double> numbers(const Eigen::Matrix<T, 3, 1>& v) {
    return {double(v.x()), double(v.y()), double(v.z())};
}
template <class T>
std::vector<double> numbers(const Eigen::Matrix<T, 3, 3>& m) {
    return numbers(from_eigen(m));
}

template <class A>
constexpr bool is_quat = false;
template <class T>
constexpr bool is_quat<Quat<T>> = true;

template <class A, class B>
void same(const A& ours, const B& theirs, double eps, const char* what, int line) {
    const std::vector<double> a = numbers(ours), b = numbers(theirs);
    double d = a.size() == b.size() ? 0 : std::numeric_limits<double>::infinity(), flipped = d;
    for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) {
        const double scale = std::fmax(1.0, std::fabs(b[i]));
        d = std::fmax(d, std::fabs(a[i] - b[i]) / scale);
        flipped = std::fmax(flipped, std::fabs(a[i] + b[i]) / scale);
    }
    if (is_quat<A>) d = std::fmin(d, flipped);  // q and −q are one rotation
    if (!(d <= 16 * eps)) {
        ++failures();
        std::printf("line %d: %s differ by %.3g (more than 16 ε)\n", line, what, d);
    }
}

template <class A>
double eps_of(const A&) {
    return 1.2e-7;  // float's: the pages compare float results unless they say otherwise
}
inline double eps_of(const Quat<double>&) { return 2.3e-16; }
inline double eps_of(const Vec3<double>&) { return 2.3e-16; }
inline double eps_of(const std::array<double, 3>&) { return 2.3e-16; }
inline double eps_of(double) { return 2.3e-16; }

}  // namespace orient::doc

#define SAME(ours, ...) ::orient::doc::same((ours), (__VA_ARGS__), ::orient::doc::eps_of(ours), #ours " and " #__VA_ARGS__, __LINE__)
