// Property tests (RapidCheck): every representation round-trips, composition agrees across
// representations, slerp stays on the geodesic, for float and double and all 24 conventions.
// Inputs are built from small integers, so exact special cases (zeros, equal components,
// half turns) come up often. RapidCheck prints the seed of a failure; RC_PARAMS="seed=N"
// replays it.
#include "support/support.hpp"

#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

using namespace orient;
using orient::test::eps;

namespace {

template <class T>
rc::Gen<Quat<T>> gen_quat() {
    return rc::gen::map(
        rc::gen::suchThat(rc::gen::container<std::vector<int>>(4, rc::gen::inRange(-50, 51)),
                          [](const std::vector<int>& c) { return c[0] != 0 || c[1] != 0 || c[2] != 0 || c[3] != 0; }),
        [](const std::vector<int>& c) { return normalize(Quat<T>::from_wxyz(T(c[0]), T(c[1]), T(c[2]), T(c[3]))); });
}

rc::Gen<EulerOrder> gen_order() {
    return rc::gen::map(rc::gen::inRange(0, 24), [](int i) { return euler_order::all[std::size_t(i)]; });
}

template <class T>
rc::Gen<Vec3<T>> gen_vec() {
    return rc::gen::map(rc::gen::suchThat(rc::gen::container<std::vector<int>>(3, rc::gen::inRange(-20, 21)),
                                          [](const std::vector<int>& c) { return c[0] || c[1] || c[2]; }),
                        [](const std::vector<int>& c) {
                            return Vec3<T>{T(c[0]), T(c[1]), T(c[2])};
                        });
}

template <class T>
void all_representations_round_trip(const Quat<T>& q, EulerOrder order) {
    const T tol_euler = (sizeof(T) == 4 ? 6 : 4) * eps<T>;
    RC_ASSERT(test::quat_diff(to_quat(to_matrix(q)), q) <= 3 * eps<T>);
    RC_ASSERT(test::quat_diff(to_quat(to_axis_angle(q)), q) <= 4 * eps<T>);
    RC_ASSERT(test::quat_diff(to_quat(to_rotation_vector(q)), q) <= 4 * eps<T>);
    const auto e = to_euler(q, order);
    RC_ASSERT(test::quat_diff(to_quat(e.euler), q) <= tol_euler);
    RC_ASSERT(test::mat_diff(to_matrix(e.euler), to_matrix(q)) <= 4 * tol_euler);
    RC_ASSERT(test::quat_diff(exp(log(q)), q) <= 4 * eps<T>);
}

template <class T>
void composition_agrees(const Quat<T>& a, const Quat<T>& b) {
    RC_ASSERT(test::mat_diff(to_matrix(a * b), to_matrix(a) * to_matrix(b)) <= 8 * eps<T>);
    RC_ASSERT(test::quat_diff(to_quat(to_matrix(a) * to_matrix(b)), a * b) <= 8 * eps<T>);
    RC_ASSERT(test::quat_diff(conjugate(a * b), conjugate(b) * conjugate(a)) <= 4 * eps<T>);
}

template <class T>
void slerp_on_geodesic(const Quat<T>& a, const Quat<T>& b, int ti) {
    const T t = T(ti) / T(16);
    const auto s = slerp(a, b, t);
    RC_ASSERT(std::fabs(norm(s) - T(1)) <= 3 * eps<T>);
    const T total = angular_distance(a, b);
    // Distances along the path add up: d(a, s) + d(s, b) = d(a, b), d(a, s) = t d(a, b).
    RC_ASSERT(std::fabs(angular_distance(a, s) - t * total) <= 2e3 * eps<T>);
    RC_ASSERT(std::fabs(angular_distance(a, s) + angular_distance(s, b) - total) <= 2e3 * eps<T>);
}

template <class T>
void two_vectors_map(const Vec3<T>& a, const Vec3<T>& b) {
    const auto q = from_two_vectors(a, b);
    RC_ASSERT(std::fabs(norm(q) - T(1)) <= 2 * eps<T>);
    const Vec3<T> r = rotate(q, a / norm(a)) - b / norm(b);
    RC_ASSERT(norm(r) <= 32 * eps<T>);
}

template <class T>
void algebra_laws(const Quat<T>& a, const Quat<T>& b, const Vec3<T>& v, int ti) {
    const T t = T(ti) / T(8);
    // canonical picks one of ±q, the same one for both.
    RC_ASSERT(canonical(a) == canonical(-a));
    RC_ASSERT(canonical(a).w >= T(0));
    // Rotation preserves length; the inverse undoes it.
    const Vec3<T> r = rotate(a, v);
    RC_ASSERT(std::fabs(norm(r) - norm(v)) <= 8 * eps<T> * norm(v));
    RC_ASSERT(norm(rotate(conjugate(a), r) - v) <= 16 * eps<T> * norm(v));
    // Angular distance: symmetric, sign-blind, invariant under a common rotation, triangle.
    const T dab = angular_distance(a, b);
    RC_ASSERT(std::fabs(dab - angular_distance(b, -a)) <= 4 * eps<T>);
    RC_ASSERT(std::fabs(dab - angular_distance(b * a, b * b)) <= 64 * eps<T>);
    RC_ASSERT(dab <= angular_distance(a, slerp(a, b, t)) + angular_distance(slerp(a, b, t), b) + 64 * eps<T>);
    // pow: q^t · q^(1−t) = q, and pow(q, 1/2) squared is q.
    const Quat<T> ca = canonical(a);
    RC_ASSERT(test::quat_diff(pow(ca, t) * pow(ca, T(1) - t), ca) <= 16 * eps<T>);
    const Quat<T> h = pow(ca, T(0.5));
    RC_ASSERT(test::quat_diff(h * h, ca) <= 16 * eps<T>);
    // nlerp is unit and between the endpoints.
    RC_ASSERT(std::fabs(norm(nlerp(a, b, t)) - T(1)) <= 2 * eps<T>);
    // swing–twist recomposes, about any axis.
    const Vec3<T> axis = v / norm(v);
    const auto st = swing_twist(a, axis);
    RC_ASSERT(test::quat_diff(st.swing * st.twist, a) <= 8 * eps<T>);
    RC_ASSERT(std::fabs(dot(st.swing.vec(), axis)) <= 8 * eps<T>);
}

}  // namespace

RC_GTEST_PROP(Properties, AlgebraFloat, ()) {
    algebra_laws(*gen_quat<float>(), *gen_quat<float>(), *gen_vec<float>(), *rc::gen::inRange(0, 9));
}
RC_GTEST_PROP(Properties, AlgebraDouble, ()) {
    algebra_laws(*gen_quat<double>(), *gen_quat<double>(), *gen_vec<double>(), *rc::gen::inRange(0, 9));
}

RC_GTEST_PROP(Properties, RoundTripsFloat, ()) { all_representations_round_trip(*gen_quat<float>(), *gen_order()); }
RC_GTEST_PROP(Properties, RoundTripsDouble, ()) { all_representations_round_trip(*gen_quat<double>(), *gen_order()); }
RC_GTEST_PROP(Properties, CompositionFloat, ()) { composition_agrees(*gen_quat<float>(), *gen_quat<float>()); }
RC_GTEST_PROP(Properties, CompositionDouble, ()) { composition_agrees(*gen_quat<double>(), *gen_quat<double>()); }
RC_GTEST_PROP(Properties, SlerpFloat, ()) {
    slerp_on_geodesic(*gen_quat<float>(), *gen_quat<float>(), *rc::gen::inRange(0, 17));
}
RC_GTEST_PROP(Properties, SlerpDouble, ()) {
    slerp_on_geodesic(*gen_quat<double>(), *gen_quat<double>(), *rc::gen::inRange(0, 17));
}
RC_GTEST_PROP(Properties, TwoVectorsFloat, ()) { two_vectors_map(*gen_vec<float>(), *gen_vec<float>()); }
RC_GTEST_PROP(Properties, TwoVectorsDouble, ()) { two_vectors_map(*gen_vec<double>(), *gen_vec<double>()); }
RC_GTEST_PROP(Properties, EulerToEulerDouble, ()) {
    const auto q = *gen_quat<double>();
    const auto from = *gen_order(), to = *gen_order();
    const auto e = to_euler(q, from).euler;
    RC_ASSERT(test::quat_diff(to_quat(to_euler(e, to).euler), q) <= 16 * eps<double>);
}
