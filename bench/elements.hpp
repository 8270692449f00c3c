#pragma once
// One element of each scalar operation, for orient (either tier), Eigen 3.4 and GLM, each on its
// own types in arrays of structures: the loops of bench/bench_batch.cpp (timed) and of
// bench/instructions.cpp (counted under callgrind) run the same bodies. A data type D has, for
// orient, `qa qb qo` (Quat), `vv ve vr vo` (Vec3), `mm mo` (Mat3), `t s` (T); for the peers
// `a b o`, `v e r vo`, `m mo`, `t s` of their types. The Euler angles are ZYX (intrinsic
// z–y–x: what Eigen and GLM compute).
#include <orient/accuracy.hpp>
#include <orient/axis_angle.hpp>
#include <orient/euler.hpp>
#include <orient/fast.hpp>
#include <orient/interpolate.hpp>
#include <orient/quat.hpp>
#include <orient/rotation_matrix.hpp>

#include <Eigen/Geometry>
#define GLM_FORCE_XYZW_ONLY
#define GLM_ENABLE_EXPERIMENTAL
#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/quaternion.hpp>

#include <cstddef>
#include <type_traits>

namespace orient::bench {

enum class Op {
    multiply,
    rotate,
    normalize,
    quat_to_matrix,
    matrix_to_quat,
    euler_to_quat,
    quat_to_euler,
    rotvec_to_quat,
    quat_to_rotvec,
    nlerp,
    nlerp_shared_t,
    slerp,
    slerp_shared_t,
    angular_distance
};
inline constexpr EulerOrder kOrder = intrinsic::ZYX;
inline constexpr double kSharedT = 0.3;

template <class D>
using Scalar = std::remove_cvref_t<decltype(std::declval<D&>().t[0])>;

template <Op op, Accuracy a, class D>
inline void orient_element(D& d, std::size_t i) {
    using T = Scalar<D>;
    if constexpr (op == Op::multiply) d.qo[i] = multiply(d.qa[i], d.qb[i], a);
    if constexpr (op == Op::rotate) d.vo[i] = rotate(d.qa[i], d.vv[i]);
    if constexpr (op == Op::normalize) d.qo[i] = normalize(d.qa[i]);
    if constexpr (op == Op::quat_to_matrix) d.mo[i] = to_matrix(d.qa[i], a);
    if constexpr (op == Op::matrix_to_quat) d.qo[i] = to_quat(d.mm[i], a);
    if constexpr (op == Op::euler_to_quat)
        d.qo[i] = to_quat(EulerAngles<T>{{d.ve[i].x, d.ve[i].y, d.ve[i].z}, kOrder}, a);
    if constexpr (op == Op::quat_to_euler) {
        const auto e = to_euler(d.qa[i], kOrder, a).euler.angles;
        d.vo[i] = {e[0], e[1], e[2]};
    }
    if constexpr (op == Op::rotvec_to_quat) d.qo[i] = to_quat(RotationVector<T>{d.vr[i]}, a);
    if constexpr (op == Op::quat_to_rotvec) d.vo[i] = to_rotation_vector(d.qa[i], a).vector;
    if constexpr (op == Op::nlerp) d.qo[i] = nlerp(d.qa[i], d.qb[i], d.t[i], a);
    if constexpr (op == Op::nlerp_shared_t) d.qo[i] = nlerp(d.qa[i], d.qb[i], T(kSharedT), a);
    if constexpr (op == Op::slerp) d.qo[i] = slerp(d.qa[i], d.qb[i], d.t[i], a);
    if constexpr (op == Op::slerp_shared_t) d.qo[i] = slerp(d.qa[i], d.qb[i], T(kSharedT), a);
    if constexpr (op == Op::angular_distance) d.s[i] = angular_distance(d.qa[i], d.qb[i]);
}

template <Op op, class D>
inline void eigen_element(D& d, std::size_t i) {
    using T = Scalar<D>;
    using Q = Eigen::Quaternion<T>;
    using V = Eigen::Matrix<T, 3, 1>;
    using AA = Eigen::AngleAxis<T>;
    if constexpr (op == Op::multiply) d.o[i] = d.a[i] * d.b[i];
    if constexpr (op == Op::rotate) d.vo[i] = d.a[i] * d.v[i];
    if constexpr (op == Op::normalize) d.o[i] = d.a[i].normalized();
    if constexpr (op == Op::quat_to_matrix) d.mo[i] = d.a[i].toRotationMatrix();
    if constexpr (op == Op::matrix_to_quat) d.o[i] = Q(d.m[i]);
    if constexpr (op == Op::euler_to_quat)
        d.o[i] = AA(d.e[i].x(), V::UnitZ()) * AA(d.e[i].y(), V::UnitY()) * AA(d.e[i].z(), V::UnitX());
    if constexpr (op == Op::quat_to_euler) d.vo[i] = d.a[i].toRotationMatrix().eulerAngles(2, 1, 0);
    if constexpr (op == Op::rotvec_to_quat) {
        const T angle = d.r[i].norm();
        d.o[i] = angle > T(0) ? Q(AA(angle, d.r[i] / angle)) : Q::Identity();
    }
    if constexpr (op == Op::quat_to_rotvec) {
        const AA aa(d.a[i]);
        d.vo[i] = aa.angle() * aa.axis();
    }
    if constexpr (op == Op::nlerp || op == Op::nlerp_shared_t) {
        const T t = op == Op::nlerp ? d.t[i] : T(kSharedT);
        const Q& b = d.b[i];
        d.o[i] = Q((d.a[i].coeffs() * (T(1) - t) + (d.a[i].dot(b) < 0 ? -b.coeffs() : b.coeffs()) * t).normalized());
    }
    if constexpr (op == Op::slerp) d.o[i] = d.a[i].slerp(d.t[i], d.b[i]);
    if constexpr (op == Op::slerp_shared_t) d.o[i] = d.a[i].slerp(T(kSharedT), d.b[i]);
    if constexpr (op == Op::angular_distance) d.s[i] = d.a[i].angularDistance(d.b[i]);
}

template <Op op, class D>
inline void glm_element(D& d, std::size_t i) {
    using T = Scalar<D>;
    using Q = glm::qua<T, glm::defaultp>;
    if constexpr (op == Op::multiply) d.o[i] = d.a[i] * d.b[i];
    if constexpr (op == Op::rotate) d.vo[i] = d.a[i] * d.v[i];
    if constexpr (op == Op::normalize) d.o[i] = glm::normalize(d.a[i]);
    if constexpr (op == Op::quat_to_matrix) d.mo[i] = glm::mat3_cast(d.a[i]);
    if constexpr (op == Op::matrix_to_quat) d.o[i] = glm::quat_cast(d.m[i]);
    if constexpr (op == Op::euler_to_quat) d.o[i] = Q(d.e[i]);
    if constexpr (op == Op::quat_to_euler) d.vo[i] = glm::eulerAngles(d.a[i]);
    if constexpr (op == Op::rotvec_to_quat) {
        const T angle = glm::length(d.r[i]);
        d.o[i] = angle > T(0) ? glm::angleAxis(angle, d.r[i] / angle) : Q(1, 0, 0, 0);
    }
    if constexpr (op == Op::quat_to_rotvec) d.vo[i] = glm::angle(d.a[i]) * glm::axis(d.a[i]);
    if constexpr (op == Op::nlerp || op == Op::nlerp_shared_t) {
        const T t = op == Op::nlerp ? d.t[i] : T(kSharedT);
        const Q& b = d.b[i];
        d.o[i] = glm::normalize(glm::lerp(d.a[i], glm::dot(d.a[i], b) < 0 ? -b : b, t));
    }
    if constexpr (op == Op::slerp) d.o[i] = glm::slerp(d.a[i], d.b[i], d.t[i]);
    if constexpr (op == Op::slerp_shared_t) d.o[i] = glm::slerp(d.a[i], d.b[i], T(kSharedT));
    if constexpr (op == Op::angular_distance) d.s[i] = glm::angle(glm::inverse(d.a[i]) * d.b[i]);
}

}  // namespace orient::bench
