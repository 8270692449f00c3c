// The scalar fast tier (orient/fast.hpp) against the default tier, within the bounds the header
// states, on random and hard inputs: all 24 Euler conventions, gimbal lock, half turns, tiny
// rotations. Every result finite. The worst error of each is printed.
#include <orient/fast.hpp>
#include <orient/orient.hpp>

#include "support/support.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <numbers>

using namespace orient;
using orient::test::eps;
using orient::test::quat_diff;

template <class T>
class FastTest : public ::testing::Test {};
using Types = ::testing::Types<float, double>;
TYPED_TEST_SUITE(FastTest, Types);

namespace {

template <class T>
bool finite(const Quat<T>& q) {
    return std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z);
}

// Random unit quaternions and the hard ones.
template <class T>
std::vector<Quat<T>> inputs(test::Random& rng, int n = 2000) {
    std::vector<Quat<T>> q = test::hard_quats<T>();
    for (int i = 0; i < n; ++i) q.push_back(rng.unit_quat<T>());
    return q;
}

template <class T>
void report(const char* what, T worst) {
    std::printf("[fast tier] %-22s %-6s worst %.2f eps\n", what, sizeof(T) == 4 ? "float" : "double",
                double(worst / eps<T>));
}

}  // namespace

TYPED_TEST(FastTest, QuaternionToMatrixAndBack) {
    using T = TypeParam;
    test::Random rng(701);
    T worst_m = 0, worst_q = 0;
    for (const auto& q : inputs<T>(rng)) {
        const Mat3<T> a = to_matrix(q), f = to_matrix(q, Accuracy::fast);
        worst_m = std::max(worst_m, test::mat_diff(a, f));
        // Back, from the accurate matrix: Shepperd's method against Sarabandi–Thomas.
        const Quat<T> qa = to_quat(a), qf = to_quat(a, Accuracy::fast);
        ASSERT_TRUE(finite(qf));
        EXPECT_GE(qf.w, T(0));
        worst_q = std::max(worst_q, quat_diff(qa, qf));
    }
    EXPECT_LE(worst_m, 8 * eps<T>);
    EXPECT_LE(worst_q, 8 * eps<T>);
    report("quat -> matrix", worst_m);
    report("matrix -> quat", worst_q);
    // Accuracy::accurate is the default function itself.
    const auto q = rng.unit_quat<T>();
    EXPECT_EQ(to_matrix(q, Accuracy::accurate), to_matrix(q));
}

TYPED_TEST(FastTest, EulerToQuaternionInEveryConvention) {
    using T = TypeParam;
    test::Random rng(702);
    T worst = 0;
    for (const auto& o : euler_order::all) {
        std::vector<EulerAngles<T>> angles;
        for (int i = 0; i < 200; ++i) angles.push_back(rng.euler<T>(o));
        for (double mid : test::lock_angles(o)) angles.push_back({{rng.angle<T>(), T(mid), rng.angle<T>()}, o});
        angles.push_back({{T(std::numbers::pi), T(0), T(-std::numbers::pi)}, o});
        for (const auto& e : angles) {
            const Quat<T> f = to_quat(e, Accuracy::fast);
            ASSERT_TRUE(finite(f));
            worst = std::max(worst, quat_diff(to_quat(e), f));
        }
    }
    EXPECT_LE(worst, 8 * eps<T>);
    report("euler -> quat", worst);
}

TYPED_TEST(FastTest, QuaternionToEulerInEveryConventionAndAtLock) {
    using T = TypeParam;
    test::Random rng(703);
    T worst_angle = 0, worst_rotation = 0;
    for (const auto& o : euler_order::all) {
        std::vector<Quat<T>> qs = inputs<T>(rng, 300);
        for (double mid : test::lock_angles(o))
            for (int i = 0; i < 20; ++i)
                qs.push_back(to_quat(EulerAngles<T>{{rng.angle<T>(), T(mid), rng.angle<T>()}, o}));
        for (const auto& q : qs) {
            const auto a = to_euler(q, o), f = to_euler(q, o, Accuracy::fast);
            for (T v : f.euler.angles) ASSERT_TRUE(std::isfinite(v));
            EXPECT_EQ(f.euler.order, o);
            // The rotation the fast angles give (through the accurate conversion) is the input's.
            worst_rotation = std::max(worst_rotation, quat_diff(q, to_quat(f.euler)));
            // The angles themselves, where they are well conditioned: away from the lock, where
            // the outer angles' error grows as ε over the distance.
            const T mid = a.euler.angles[1];
            const T distance = o.is_proper() ? std::min(std::fabs(mid), T(std::numbers::pi) - std::fabs(mid))
                                             : T(std::numbers::pi / 2) - std::fabs(mid);
            if (distance < T(0.1)) continue;
            for (std::size_t k = 0; k < 3; ++k) {
                T d = std::fabs(a.euler.angles[k] - f.euler.angles[k]);
                d = std::min(d, T(2 * std::numbers::pi) - d);  // ±π are one angle
                worst_angle = std::max(worst_angle, d);
            }
        }
        // Exactly at lock, fast says so, as the default does.
        const auto lock = to_quat(EulerAngles<double>{{0.3, test::lock_angles(o)[0], 0}, o});
        const Quat<T> ql = test::cast<T>(lock);
        if (to_euler(ql, o).gimbal_lock) {
            EXPECT_TRUE(to_euler(ql, o, Accuracy::fast).gimbal_lock) << to_string(o);
        }
    }
    EXPECT_LE(worst_angle, 8 * eps<T>);
    EXPECT_LE(worst_rotation, 8 * eps<T>);
    report("quat -> euler (angles)", worst_angle);
    report("quat -> euler (q)", worst_rotation);
}

TYPED_TEST(FastTest, RotationVectorsBothWays) {
    using T = TypeParam;
    test::Random rng(704);
    T worst_q = 0, worst_r = 0;
    std::vector<Vec3<T>> vs{{0, 0, 0}, {T(1e-20), 0, 0}, {0, T(1e-6), 0}, {T(1e-3), T(-1e-3), T(2e-3)}};
    for (int i = 0; i < 2000; ++i) vs.push_back(T(rng.uniform(0, 3.14159)) * rng.unit_vec<T>());
    for (double a : {0.01, 0.5, 3.0, 3.14159265, 6.0, 12.0}) vs.push_back(T(a) * rng.unit_vec<T>());
    for (const auto& v : vs) {
        const Quat<T> a = to_quat(RotationVector<T>{v}), f = to_quat(RotationVector<T>{v}, Accuracy::fast);
        ASSERT_TRUE(finite(f));
        worst_q = std::max(worst_q, quat_diff(a, f));
    }
    for (const auto& q : inputs<T>(rng)) {
        const Vec3<T> a = to_rotation_vector(q).vector, f = to_rotation_vector(q, Accuracy::fast).vector;
        ASSERT_TRUE(std::isfinite(f.x) && std::isfinite(f.y) && std::isfinite(f.z));
        // Near a half turn q and −q give opposite vectors of length π: compare the rotations.
        const T d = norm(a - f) / std::max(T(1), norm(a));
        const T dq = quat_diff(to_quat(RotationVector<T>{a}), to_quat(RotationVector<T>{f}));
        worst_r = std::max(worst_r, std::min(d, dq));
    }
    // Half turns with w = +0 and w = −0: the tiers give the same vector of the two of length π,
    // not its opposite (the sign of w is taken with −0 counted positive, as `w < 0` does).
    for (const T w : {T(0), T(-0.0)})
        for (const auto& v : {Vec3<T>{1, 0, 0}, Vec3<T>{0, T(-0.6), T(0.8)}}) {
            const Quat<T> q = Quat<T>::from_wxyz(w, v.x, v.y, v.z);
            const Vec3<T> a = to_rotation_vector(q).vector, f = to_rotation_vector(q, Accuracy::fast).vector;
            worst_r = std::max(worst_r, norm(a - f) / norm(a));
        }
    EXPECT_LE(worst_q, 8 * eps<T>);
    EXPECT_LE(worst_r, 8 * eps<T>);
    report("rotvec -> quat", worst_q);
    report("quat -> rotvec", worst_r);
}

TYPED_TEST(FastTest, Multiply) {
    using T = TypeParam;
    test::Random rng(706);
    T worst = 0;
    const auto qs = inputs<T>(rng, 1000);
    for (std::size_t i = 0; i < qs.size(); ++i) {
        const Quat<T>& a = qs[i];
        const Quat<T>& b = qs[(i * 5 + 1) % qs.size()];
        const Quat<T> f = multiply(a, b, Accuracy::fast);
        worst = std::max(worst, quat_diff(a * b, f));
        EXPECT_EQ(multiply(a, b, Accuracy::accurate), a * b);
    }
    EXPECT_LE(worst, 8 * eps<T>);
    report("multiply", worst);
}

TYPED_TEST(FastTest, SlerpAndNlerp) {
    using T = TypeParam;
    test::Random rng(705);
    T worst_s = 0, worst_n = 0;
    const auto qs = inputs<T>(rng, 1000);
    for (std::size_t i = 0; i < qs.size(); ++i) {
        const Quat<T>& a = qs[i];
        // A random partner, close ones (down to 1e-7 rad), and the same.
        std::vector<Quat<T>> partners{qs[(i * 7 + 3) % qs.size()], a, -a};
        for (double angle : {1e-7, 1e-5, 1e-4, 2e-4, 1e-3, 0.1})
            partners.push_back(a * to_quat(RotationVector<T>{T(angle) * rng.unit_vec<T>()}));
        for (const auto& b : partners)
            for (T t : {T(0), T(0.25), T(rng.uniform(0, 1)), T(1)}) {
                const Quat<T> fs = slerp(a, b, t, Accuracy::fast), fn = nlerp(a, b, t, Accuracy::fast);
                ASSERT_TRUE(finite(fs) && finite(fn));
                worst_s = std::max(worst_s, quat_diff(slerp(a, b, t), fs));
                worst_n = std::max(worst_n, quat_diff(nlerp(a, b, t), fn));
            }
    }
    // Orthogonal pairs, one with a dot product of −0 (every product −0): the tiers take the same
    // hemisphere (`dot < 0` is false for −0).
    const Quat<T> id = Quat<T>::identity(), minus_x = Quat<T>::from_xyzw(T(-1), T(-0.0), T(-0.0), T(-0.0));
    for (const auto& [a, b] : {std::pair{id, minus_x}, std::pair{id, Quat<T>::from_xyzw(T(1), T(0), T(0), T(0))}})
        for (T t : {T(0.25), T(0.5), T(0.75)}) {
            worst_s = std::max(worst_s, quat_diff(slerp(a, b, t), slerp(a, b, t, Accuracy::fast)));
            worst_n = std::max(worst_n, quat_diff(nlerp(a, b, t), nlerp(a, b, t, Accuracy::fast)));
        }
    EXPECT_LE(worst_s, 16 * eps<T>);
    EXPECT_LE(worst_n, 8 * eps<T>);
    report("slerp", worst_s);
    report("nlerp", worst_n);
}
