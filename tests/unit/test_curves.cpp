// Curves: the cumulative B-spline, Bézier (de Casteljau with slerp) and squad. Analytic
// angular velocity and acceleration against finite differences of value(t), continuity at the
// knots, passing through keys, bi-invariance, sign blindness.
#include "support/support.hpp"

#include <gtest/gtest.h>

#include <vector>

using namespace orient;
using orient::test::eps;

template <class T>
class CurveTest : public ::testing::Test {};
using Types = ::testing::Types<float, double>;
TYPED_TEST_SUITE(CurveTest, Types);

namespace {
template <class T>
std::vector<Quat<T>> random_controls(test::Random& rng, std::size_t n, double step) {
    std::vector<Quat<T>> c{rng.unit_quat<T>()};
    while (c.size() < n) c.push_back(c.back() * to_quat(AxisAngle<T>{rng.unit_vec<T>(), T(rng.uniform(0.1, step))}));
    return c;
}
template <class T>
T vdiff(const Vec3<T>& a, const Vec3<T>& b) {
    return norm(a - b);
}
// Central differences of the rotation and of the analytic angular velocity, in long double
// arithmetic on the curve's own values (so the rounding of T dominates only the step).
template <class Curve, class T>
Vec3<T> fd_velocity(const Curve& s, T t, T h) {
    const Quat<T> d = s.value(t + h) * conjugate(s.value(t - h));
    return to_rotation_vector(d).vector / (2 * h);
}
// Analytic derivatives of `curve` at random times against central differences of value(t)
// (velocity) and of the analytic velocity (acceleration), away from knots.
template <class Curve, class T>
void check_derivatives(const Curve& curve, test::Random& rng, std::size_t knots) {
    const T h = sizeof(T) == 4 ? T(2e-3) : T(1e-5);
    const T tol = sizeof(T) == 4 ? T(1e-3) : T(1e-7);
    const T span = curve.end_time() - curve.start_time();
    for (int k = 0; k < 25; ++k) {
        T t = T(rng.uniform(double(curve.start_time() + 2 * h), double(curve.end_time() - 2 * h)));
        // Keep the stencil inside one segment: the acceleration may jump at knots.
        const T seg = span / T(knots);
        const T local = std::fmod(t - curve.start_time(), seg);
        if (local < 3 * h || seg - local < 3 * h) t += 6 * h;
        if (t > curve.end_time() - 2 * h) continue;
        const auto p = curve.evaluate(t);
        EXPECT_NEAR(norm(p.rotation), 1, 4 * eps<T>);
        const T scale = std::max(T(1), norm(p.angular_velocity));
        EXPECT_LT(vdiff(p.angular_velocity, fd_velocity(curve, t, h)), tol * scale) << "t " << t;
        const Vec3<T> fa = (curve.angular_velocity(t + h) - curve.angular_velocity(t - h)) / (2 * h);
        EXPECT_LT(vdiff(p.angular_acceleration, fa), tol * 10 * std::max(T(1), norm(p.angular_acceleration)))
            << "t " << t;
        const Quat<T> db = conjugate(curve.value(t - h)) * curve.value(t + h);
        EXPECT_LT(vdiff(p.body_angular_velocity(), to_rotation_vector(db).vector / (2 * h)), tol * scale);
    }
}
}  // namespace

TYPED_TEST(CurveTest, BezierAndSquadDerivativesMatchFiniteDifferences) {
    using T = TypeParam;
    test::Random rng(103);
    for (int n = 0; n < 10; ++n) {
        const auto c = random_controls<T>(rng, 2 + std::size_t(n % 5), 1.5);
        const auto b = BezierCurve<T>::create(c, T(-1), T(rng.uniform(0.5, 3)));
        ASSERT_TRUE(b.ok());
        check_derivatives<BezierCurve<T>, T>(*b, rng, 1);
        const auto s = Squad<T>::create(c, T(0.25), T(rng.uniform(0.3, 2)));
        ASSERT_TRUE(s.ok());
        check_derivatives<Squad<T>, T>(*s, rng, s->segments());
    }
}

TYPED_TEST(CurveTest, BezierEndsAtItsEndControlsAndDegreeOneIsSlerp) {
    using T = TypeParam;
    test::Random rng(104);
    for (int n = 0; n < 20; ++n) {
        const auto c = random_controls<T>(rng, 2 + std::size_t(n % 6), 1.0);
        const auto b = *BezierCurve<T>::create(c);
        EXPECT_EQ(b.degree(), c.size() - 1);
        EXPECT_LT(angular_distance(b.value(T(0)), c.front()), 4 * eps<T>);
        EXPECT_LT(angular_distance(b.value(T(1)), c.back()), 4 * eps<T>);
        // Tangent at the start along the first leg: ω(0) = degree · (rotation vector c0 → c1).
        const Vec3<T> leg = rotate(c[0], to_rotation_vector(conjugate(c[0]) * c[1]).vector);
        EXPECT_LT(vdiff(b.angular_velocity(T(0)), T(b.degree()) * leg), T(sizeof(T) == 4 ? 1e-5 : 1e-12));
    }
    const auto a = rng.unit_quat<T>(), z = rng.unit_quat<T>();
    const std::vector<Quat<T>> two{a, -z};
    const auto line = *BezierCurve<T>::create(two, T(0), T(2));
    for (T t : {T(0), T(0.3), T(1), T(1.7), T(2)}) {
        EXPECT_LT(angular_distance(line.value(t), slerp(a, z, t / 2)), 8 * eps<T>);
        // Constant angular speed.
        EXPECT_NEAR(norm(line.angular_velocity(t)), angular_distance(a, z) / 2, T(sizeof(T) == 4 ? 1e-5 : 1e-12));
        EXPECT_LT(norm(line.angular_acceleration(t)), T(sizeof(T) == 4 ? 1e-5 : 1e-12));
    }
}

TYPED_TEST(CurveTest, BezierSplinePassesThroughKeysAndIsC1) {
    using T = TypeParam;
    test::Random rng(106);
    for (int n = 0; n < 10; ++n) {
        const auto keys = random_controls<T>(rng, 3 + std::size_t(n % 6), 1.2);
        std::vector<Quat<T>> mixed = keys;
        for (std::size_t i = 0; i < mixed.size(); i += 2) mixed[i] = -mixed[i];
        const T dt = T(rng.uniform(0.3, 2));
        const auto s = *BezierSpline<T>::create(mixed, T(1), dt);
        EXPECT_EQ(s.segments(), keys.size() - 1);
        for (std::size_t i = 0; i < keys.size(); ++i)
            EXPECT_LT(angular_distance(s.value(T(1) + T(i) * dt), keys[i]), 8 * eps<T>);
        const T d = sizeof(T) == 4 ? T(1e-3) : T(1e-7);
        for (std::size_t k = 1; k + 1 < keys.size(); ++k) {
            const T tk = T(1) + T(k) * dt;
            const auto l = s.evaluate(tk - d), r = s.evaluate(tk + d);
            EXPECT_LT(vdiff(l.angular_velocity, r.angular_velocity), 100 * d / (dt * dt)) << "key " << k;  // C¹
        }
        check_derivatives<BezierSpline<T>, T>(s, rng, s.segments());
        // Bi-invariance.
        const Quat<T> r = rng.unit_quat<T>();
        std::vector<Quat<T>> left;
        for (const auto& q : keys) left.push_back(r * q);
        const auto sl = *BezierSpline<T>::create(left, T(1), dt);
        for (T t = s.start_time(); t <= s.end_time(); t += dt / 7)
            EXPECT_LT(angular_distance(sl.value(t), r * s.value(t)), T(sizeof(T) == 4 ? 2e-5 : 1e-12));
    }
}

TYPED_TEST(CurveTest, SquadPassesThroughKeysAndIsC1) {
    using T = TypeParam;
    test::Random rng(105);
    const auto keys = random_controls<T>(rng, 7, 1.2);
    const auto s = *Squad<T>::create(keys, T(0), T(1));
    for (std::size_t i = 0; i < keys.size(); ++i) EXPECT_LT(angular_distance(s.value(T(i)), keys[i]), 4 * eps<T>);
    const T d = sizeof(T) == 4 ? T(1e-3) : T(1e-7);
    for (int knot = 1; knot < 6; ++knot) {
        const auto l = s.evaluate(T(knot) - d), r = s.evaluate(T(knot) + d);
        EXPECT_LT(vdiff(l.angular_velocity, r.angular_velocity), 50 * d);  // C¹
    }
    // Mixed signs and bi-invariance.
    const Quat<T> r = rng.unit_quat<T>();
    std::vector<Quat<T>> flipped, left, right;
    for (std::size_t i = 0; i < keys.size(); ++i)
        flipped.push_back(i % 3 ? keys[i] : -keys[i]), left.push_back(r * keys[i]), right.push_back(keys[i] * r);
    const auto sf = *Squad<T>::create(flipped), sl = *Squad<T>::create(left), sr = *Squad<T>::create(right);
    const T tol = sizeof(T) == 4 ? T(2e-5) : T(1e-12);
    for (int k = 0; k <= 30; ++k) {
        const T t = T(6) * T(k) / T(30);
        EXPECT_LT(angular_distance(sf.value(t), s.value(t)), tol);
        EXPECT_LT(angular_distance(sl.value(t), r * s.value(t)), tol);
        EXPECT_LT(angular_distance(sr.value(t), s.value(t) * r), tol);
        EXPECT_LT(vdiff(sl.angular_velocity(t), rotate(r, s.angular_velocity(t))), tol * 10);
    }
    EXPECT_FALSE(Squad<T>::create(std::vector<Quat<T>>{keys[0]}).ok());
    EXPECT_FALSE(BezierCurve<T>::create(keys, T(1), T(1)).ok());
}

TYPED_TEST(CurveTest, BSplineDerivativesMatchFiniteDifferences) {
    using T = TypeParam;
    test::Random rng(100);
    const T h = sizeof(T) == 4 ? T(2e-3) : T(1e-5);
    const T tol = sizeof(T) == 4 ? T(1e-3) : T(1e-7);
    for (int n = 0; n < 20; ++n) {
        const auto c = random_controls<T>(rng, 8, 1.2);
        const T dt = T(rng.uniform(0.2, 2));
        const auto s = CumulativeBSpline<T>::create(c, T(0.5), dt);
        ASSERT_TRUE(s.ok());
        for (int k = 0; k < 25; ++k) {
            const T t = T(rng.uniform(double(s->start_time() + 2 * h), double(s->end_time() - 2 * h)));
            const auto p = s->evaluate(t);
            EXPECT_NEAR(norm(p.rotation), 1, 4 * eps<T>);
            const T scale = std::max(T(1), norm(p.angular_velocity));
            EXPECT_LT(vdiff(p.angular_velocity, fd_velocity(*s, t, h)), tol * scale) << "t " << t;
            const Vec3<T> fa = (s->angular_velocity(t + h) - s->angular_velocity(t - h)) / (2 * h);
            EXPECT_LT(vdiff(p.angular_acceleration, fa), tol * std::max(T(1), norm(p.angular_acceleration)) * 10)
                << "t " << t;
            // Body frame: R⁻¹ ω equals 2 q̄ q̇ from differences of the body-frame increments.
            const Quat<T> db = conjugate(s->value(t - h)) * s->value(t + h);
            EXPECT_LT(vdiff(p.body_angular_velocity(), to_rotation_vector(db).vector / (2 * h)), tol * scale);
        }
    }
}

TYPED_TEST(CurveTest, BSplineIsC2AtTheKnots) {
    using T = TypeParam;
    test::Random rng(101);
    const auto c = random_controls<T>(rng, 9, 1.5);
    const auto s = CumulativeBSpline<T>::create(c, T(0), T(1));
    ASSERT_TRUE(s.ok());
    EXPECT_EQ(s->segments(), 6u);
    const T d = sizeof(T) == 4 ? T(1e-3) : T(1e-7);
    for (int knot = 1; knot < 6; ++knot) {
        const auto l = s->evaluate(T(knot) - d), r = s->evaluate(T(knot) + d);
        // One-sided limits agree: value, velocity and acceleration, to O(d) (the jerk).
        EXPECT_LT(angular_distance(l.rotation, r.rotation), 20 * d);
        EXPECT_LT(vdiff(l.angular_velocity, r.angular_velocity), 20 * d);
        EXPECT_LT(vdiff(l.angular_acceleration, r.angular_acceleration), 200 * d);
    }
}

TYPED_TEST(CurveTest, BSplineIsBiInvariantAndSignBlind) {
    using T = TypeParam;
    test::Random rng(102);
    const auto c = random_controls<T>(rng, 7, 1.0);
    const Quat<T> r = rng.unit_quat<T>();
    std::vector<Quat<T>> left, right, flipped;
    for (std::size_t i = 0; i < c.size(); ++i) {
        left.push_back(r * c[i]);
        right.push_back(c[i] * r);
        flipped.push_back(i % 2 ? -c[i] : c[i]);
    }
    const auto s = *CumulativeBSpline<T>::create(c);
    const auto sl = *CumulativeBSpline<T>::create(left);
    const auto sr = *CumulativeBSpline<T>::create(right);
    const auto sf = *CumulativeBSpline<T>::create(flipped);
    const T tol = sizeof(T) == 4 ? T(2e-5) : T(1e-12);
    for (int k = 0; k <= 40; ++k) {
        const T t = s.start_time() + (s.end_time() - s.start_time()) * T(k) / T(40);
        const auto p = s.evaluate(t);
        EXPECT_LT(angular_distance(sl.value(t), r * p.rotation), tol);
        EXPECT_LT(vdiff(sl.angular_velocity(t), rotate(r, p.angular_velocity)), tol * 10);
        EXPECT_LT(angular_distance(sr.value(t), p.rotation * r), tol);
        EXPECT_LT(vdiff(sr.angular_velocity(t), p.angular_velocity), tol * 10);  // world ω unchanged
        EXPECT_LT(angular_distance(sf.value(t), p.rotation), tol);
        EXPECT_LT(vdiff(sf.angular_acceleration(t), p.angular_acceleration), tol * 100);
    }
}

TYPED_TEST(CurveTest, BSplineKnownCasesAndRange) {
    using T = TypeParam;
    // Equally spaced rotations about one axis: the curve turns at constant speed about it.
    const Vec3<T> z{0, 0, 1};
    std::vector<Quat<T>> c;
    for (int i = 0; i < 6; ++i) c.push_back(to_quat(AxisAngle<T>{z, T(0.3) * T(i)}));
    const auto s = *CumulativeBSpline<T>::create(c, T(0), T(2));
    for (T t : {T(0), T(1.3), T(4), T(5.9)}) {
        const auto p = s.evaluate(t);
        EXPECT_LT(vdiff(p.angular_velocity, Vec3<T>{0, 0, T(0.15)}), 64 * eps<T>);
        EXPECT_LT(norm(p.angular_acceleration), 64 * eps<T>);
        // Starts at the second control (the B-spline averages its neighbours).
        EXPECT_LT(angular_distance(p.rotation, to_quat(AxisAngle<T>{z, T(0.3) + T(0.15) * t})), 64 * eps<T>);
    }
    // Clamped outside its range.
    EXPECT_EQ(s.value(T(-5)), s.value(s.start_time()));
    EXPECT_EQ(s.value(T(100)), s.value(s.end_time()));
    EXPECT_TRUE(std::isnan(s.value(std::numeric_limits<T>::quiet_NaN()).w));
}

TYPED_TEST(CurveTest, BSplineRejectsBadControls) {
    using T = TypeParam;
    const auto id = Quat<T>::identity();
    const std::vector<Quat<T>> three{id, id, id};
    const auto few = CumulativeBSpline<T>::create(three);
    ASSERT_FALSE(few.ok());
    EXPECT_NE(few.error().message.find("at least 4"), std::string::npos);
    const std::vector<Quat<T>> zero{id, id, Quat<T>::from_wxyz(0, 0, 0, 0), id};
    const auto z = CumulativeBSpline<T>::create(zero);
    ASSERT_FALSE(z.ok());
    EXPECT_NE(z.error().message.find("control rotation 2"), std::string::npos);
    const std::vector<Quat<T>> four{id, id, id, id};
    EXPECT_FALSE(CumulativeBSpline<T>::create(four, T(0), T(0)).ok());
    EXPECT_FALSE(CumulativeBSpline<T>::create(four, std::numeric_limits<T>::infinity(), T(1)).ok());
}
