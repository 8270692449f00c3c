// Curves: the cumulative B-spline, Bézier (de Casteljau with slerp) and squad. Analytic
// angular velocity and acceleration against finite differences of value(t), continuity at the
// knots, passing through keys, bi-invariance, sign blindness.
#include "support/support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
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
void check_derivatives(const Curve& curve, test::Random& rng, std::vector<T> knots) {
    const T h = sizeof(T) == 4 ? T(2e-3) : T(1e-5);
    const T tol = sizeof(T) == 4 ? T(1e-3) : T(1e-7);
    for (int k = 0; k < 25; ++k) {
        const T t = T(rng.uniform(double(curve.start_time() + 2 * h), double(curve.end_time() - 2 * h)));
        // Keep the stencil inside one segment: the acceleration may jump at knots.
        bool near_knot = false;
        for (T kt : knots) near_knot = near_knot || std::fabs(t - kt) < 3 * h;
        if (near_knot) continue;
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
// Knot times of a curve of `segments` uniform segments.
template <class Curve, class T = decltype(std::declval<Curve>().start_time())>
std::vector<T> uniform_knots(const Curve& c, std::size_t segments) {
    std::vector<T> k;
    for (std::size_t i = 0; i <= segments; ++i)
        k.push_back(c.start_time() + (c.end_time() - c.start_time()) * T(i) / T(segments));
    return k;
}
}  // namespace

TYPED_TEST(CurveTest, BezierAndSquadDerivativesMatchFiniteDifferences) {
    using T = TypeParam;
    test::Random rng(103);
    for (int n = 0; n < 10; ++n) {
        const auto c = random_controls<T>(rng, 2 + std::size_t(n % 5), 1.5);
        const auto b = BezierCurve<T>::create(c, T(-1), T(rng.uniform(0.5, 3)));
        ASSERT_TRUE(b.ok());
        check_derivatives<BezierCurve<T>, T>(*b, rng, uniform_knots(*b, 1));
        const auto s = Squad<T>::create(c, T(0.25), T(rng.uniform(0.3, 2)));
        ASSERT_TRUE(s.ok());
        check_derivatives<Squad<T>, T>(*s, rng, uniform_knots(*s, s->segments()));
    }
}

TYPED_TEST(CurveTest, BezierEndsAtItsEndControlsAndDegreeOneIsSlerp) {
    using T = TypeParam;
    test::Random rng(104);
    for (int n = 0; n < 20; ++n) {
        const auto c = random_controls<T>(rng, 2 + std::size_t(n % 6), 1.0);
        const auto b = *BezierCurve<T>::create(c);
        EXPECT_EQ(b.degree(), c.size() - 1);
        // Exactly the end controls, up to the final rounding (components within 2 ε).
        EXPECT_LE(test::quat_diff(b.value(T(0)), normalize(c.front())), 2 * eps<T>);
        EXPECT_LE(test::quat_diff(b.value(T(1)), normalize(c.back())), 2 * eps<T>);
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

TYPED_TEST(CurveTest, DeCasteljauLevelsAreTheCurvesConstruction) {
    using T = TypeParam;
    test::Random rng(105);
    for (int n = 0; n < 20; ++n) {
        auto c = random_controls<T>(rng, 2 + std::size_t(n % 6), 1.0);
        c[1] = -c[1];  // signs do not matter: level 0 is flipped as the curve flips it
        const auto b = *BezierCurve<T>::create(c);
        const T u = T(rng.uniform(0, 1));
        const auto levels = *de_casteljau_levels<T>(c, u);
        ASSERT_EQ(levels.size(), c.size());
        for (std::size_t k = 0; k < levels.size(); ++k) {
            ASSERT_EQ(levels[k].size(), c.size() - k);
            // Level k + 1, point i: on the great arc from point i to point i + 1 of level k, a
            // fraction u of the way (slerp's own arithmetic, to a few ε).
            if (k + 1 == levels.size()) continue;
            for (std::size_t i = 0; i + 1 < levels[k].size(); ++i) {
                EXPECT_LT(angular_distance(levels[k + 1][i], slerp(levels[k][i], levels[k][i + 1], u)),
                          T(sizeof(T) == 4 ? 1e-5 : 1e-13));
            }
        }
        EXPECT_LT(test::quat_diff(levels[0][1], normalize(-c[1])), 2 * eps<T>);  // flipped into c0's hemisphere
        // The last level is the curve's point, by the same arithmetic.
        EXPECT_EQ(test::quat_diff(levels.back().front(), b.value(u)), T(0));
    }
    const std::vector<Quat<T>> one{Quat<T>::identity()};
    EXPECT_FALSE(de_casteljau_levels<T>(one, T(0.5)));
    const std::vector<Quat<T>> zero{Quat<T>::identity(), Quat<T>::from_wxyz(0, 0, 0, 0)};
    EXPECT_FALSE(de_casteljau_levels<T>(zero, T(0.5)));
}

TYPED_TEST(CurveTest, BezierSplineSegmentsAreBezierCurves) {
    using T = TypeParam;
    test::Random rng(107);
    const auto keys = random_controls<T>(rng, 5, 1.2);
    const std::vector<T> times{T(0), T(0.5), T(2), T(2.25), T(3)};
    const auto s = *BezierSpline<T>::create(keys, times);
    for (T t : {T(-1), T(0), T(0.2), T(0.5), T(1.1), T(2.2), T(2.9), T(3), T(4)}) {
        const auto seg = s.segment_at(t);
        const T tc = std::clamp(t, times.front(), times.back());
        EXPECT_LE(times[seg.index], tc);
        EXPECT_LE(tc, times[seg.index + 1]);
        EXPECT_NEAR(seg.u, (tc - times[seg.index]) / (times[seg.index + 1] - times[seg.index]), 4 * eps<T>);
        const auto curve = *BezierCurve<T>::create(std::span<const Quat<T>>(seg.controls));
        EXPECT_LT(test::quat_diff(curve.value(seg.u), s.value(t)), 4 * eps<T>) << "t = " << t;
        // The segment starts and ends at its keys.
        EXPECT_LT(angular_distance(seg.controls[0], keys[seg.index]), T(sizeof(T) == 4 ? 1e-3 : 1e-7));
        EXPECT_LT(angular_distance(seg.controls[3], keys[seg.index + 1]), T(sizeof(T) == 4 ? 1e-3 : 1e-7));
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
        for (std::size_t i = 0; i < keys.size(); ++i) {
            // The key time as computed here carries rounding (ε·t); the curve moves |ω| per unit time.
            const T tk = T(1) + T(i) * dt;
            const T slack = 2 * norm(s.angular_velocity(tk)) * eps<T> * (T(1) + std::fabs(tk));
            EXPECT_LE(test::quat_diff(s.value(tk), normalize(keys[i])), 2 * eps<T> + slack);
        }
        const T d = sizeof(T) == 4 ? T(1e-3) : T(1e-7);
        for (std::size_t k = 1; k + 1 < keys.size(); ++k) {
            const T tk = T(1) + T(k) * dt;
            const auto l = s.evaluate(tk - d), r = s.evaluate(tk + d);
            EXPECT_LT(vdiff(l.angular_velocity, r.angular_velocity), 100 * d / (dt * dt)) << "key " << k;  // C¹
        }
        check_derivatives<BezierSpline<T>, T>(s, rng, uniform_knots(s, s.segments()));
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
    for (std::size_t i = 0; i < keys.size(); ++i)
        EXPECT_LE(test::quat_diff(s.value(T(i)), normalize(keys[i])), 2 * eps<T>);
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

// Unevenly spaced keys: squad and the Bézier spline stay C¹ in time (the velocity is the same
// on both sides of every key), hit the keys, and their derivatives are exact.
TYPED_TEST(CurveTest, SquadAndBezierSplineAreC1InTimeForUnevenKeys) {
    using T = TypeParam;
    test::Random rng(107);
    for (int n = 0; n < 10; ++n) {
        const auto keys = random_controls<T>(rng, 3 + std::size_t(n % 5), 1.2);
        std::vector<T> times{T(rng.uniform(-1, 1))};
        while (times.size() < keys.size()) times.push_back(times.back() + T(rng.uniform(0.2, 2.5)));
        const auto squad = Squad<T>::create(keys, times);
        const auto bezier = BezierSpline<T>::create(keys, times);
        ASSERT_TRUE(squad.ok() && bezier.ok());
        const T d = sizeof(T) == 4 ? T(1e-3) : T(1e-7);
        const auto c1 = [&](const auto& curve, const char* name) {
            for (std::size_t i = 0; i < keys.size(); ++i)
                EXPECT_LE(test::quat_diff(curve.value(times[i]), normalize(keys[i])), 4 * eps<T>)
                    << name << " key " << i;
            for (std::size_t k = 1; k + 1 < keys.size(); ++k) {
                const auto l = curve.evaluate(times[k] - d), r = curve.evaluate(times[k] + d);
                // Either side differs from the key's velocity by at most |α| d; a jump would be O(1).
                const T bound = 4 * d * std::max({T(1), norm(l.angular_acceleration), norm(r.angular_acceleration)});
                EXPECT_LT(vdiff(l.angular_velocity, r.angular_velocity), bound) << name << " key " << k;
            }
            check_derivatives(curve, rng, times);
        };
        c1(*squad, "squad");
        c1(*bezier, "bezier spline");
        // Even spacing given as times is the uniform construction.
        std::vector<T> even;
        for (std::size_t i = 0; i < keys.size(); ++i) even.push_back(T(0.5) * T(i));
        const auto su = *Squad<T>::create(keys, T(0), T(0.5)), st = *Squad<T>::create(keys, even);
        const auto bu = *BezierSpline<T>::create(keys, T(0), T(0.5)), bt = *BezierSpline<T>::create(keys, even);
        for (T t = 0; t <= even.back(); t += T(0.07)) {
            EXPECT_LE(test::quat_diff(su.value(t), st.value(t)), 8 * eps<T>);
            EXPECT_LE(test::quat_diff(bu.value(t), bt.value(t)), 8 * eps<T>);
        }
    }
    const std::vector<Quat<T>> two{Quat<T>::identity(), Quat<T>::identity()};
    const std::vector<T> same{T(1), T(1)}, one{T(1)};
    EXPECT_NE(Squad<T>::create(two, same).error().message.find("key 1"), std::string::npos);
    EXPECT_FALSE(BezierSpline<T>::create(two, one).ok());
}

TYPED_TEST(CurveTest, BSplineDerivativesMatchFiniteDifferences) {
    using T = TypeParam;
    test::Random rng(100);
    for (int n = 0; n < 20; ++n) {
        const auto c = random_controls<T>(rng, 8, 1.2);
        const auto s = CumulativeBSpline<T>::create(c, T(0.5), T(rng.uniform(0.2, 2)));
        ASSERT_TRUE(s.ok());
        check_derivatives<CumulativeBSpline<T>, T>(*s, rng, uniform_knots(*s, s->segments()));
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

TYPED_TEST(CurveTest, BSplineAtEvenTimesIsTheUniformOne) {
    using T = TypeParam;
    test::Random rng(108);
    const auto c = random_controls<T>(rng, 7, 1.3);
    std::vector<T> times;
    for (int i = 0; i < 7; ++i) times.push_back(T(-0.5) + T(0.75) * T(i));
    const auto u = CumulativeBSpline<T>::create(c, T(-0.5) + T(0.75), T(0.75));
    const auto n = CumulativeBSpline<T>::create(c, std::span<const T>(times));
    ASSERT_TRUE(u.ok() && n.ok());
    EXPECT_EQ(n->start_time(), times[1]);
    EXPECT_EQ(n->end_time(), times[5]);
    EXPECT_NEAR(double(u->end_time()), double(n->end_time()), 8 * double(eps<T>));
    const T tol = sizeof(T) == 4 ? T(2e-6) : T(1e-13);
    for (int k = 0; k <= 60; ++k) {
        const T t = n->start_time() + (n->end_time() - n->start_time()) * T(k) / T(60);
        const auto a = u->evaluate(t), b = n->evaluate(t);
        EXPECT_LT(angular_distance(a.rotation, b.rotation), tol) << t;
        EXPECT_LT(vdiff(a.angular_velocity, b.angular_velocity), 10 * tol) << t;
        EXPECT_LT(vdiff(a.angular_acceleration, b.angular_acceleration), 100 * tol) << t;
    }
}

TYPED_TEST(CurveTest, BSplineAtUnevenTimesIsC2WithExactDerivatives) {
    using T = TypeParam;
    test::Random rng(109);
    for (int trial = 0; trial < 10; ++trial) {
        const std::size_t count = 4 + std::size_t(trial % 5);
        const auto c = random_controls<T>(rng, count, 1.2);
        std::vector<T> times{T(rng.uniform(-1, 1))};
        while (times.size() < count) times.push_back(times.back() + T(rng.uniform(0.3, 2.5)));
        const auto s = CumulativeBSpline<T>::create(c, std::span<const T>(times));
        ASSERT_TRUE(s.ok()) << s.error().message;
        EXPECT_EQ(s->start_time(), times[1]);
        EXPECT_EQ(s->end_time(), times[count - 2]);
        const std::vector<T> knots(times.begin() + 1, times.end() - 1);
        check_derivatives<CumulativeBSpline<T>, T>(*s, rng, knots);
        // C² across the inner knots: the one-sided limits agree to O(d).
        const T d = sizeof(T) == 4 ? T(1e-3) : T(1e-7);
        for (std::size_t i = 1; i + 1 < knots.size(); ++i) {
            const auto l = s->evaluate(knots[i] - d), r = s->evaluate(knots[i] + d);
            EXPECT_LT(angular_distance(l.rotation, r.rotation), 20 * d);
            EXPECT_LT(vdiff(l.angular_velocity, r.angular_velocity), 40 * d);
            EXPECT_LT(vdiff(l.angular_acceleration, r.angular_acceleration), 400 * d);
        }
    }
}

namespace {
// de Boor's algorithm: the degree-p B-spline with control values P on knots u at t in the span
// [u_k, u_{k+1}] (a different road from the library's basis functions).
template <class T>
T de_boor(std::size_t k, T t, const std::vector<T>& u, const std::vector<T>& P, std::size_t p) {
    std::vector<T> d(p + 1);
    for (std::size_t j = 0; j <= p; ++j) d[j] = P[j + k - p];
    for (std::size_t r = 1; r <= p; ++r)
        for (std::size_t j = p; j >= r; --j) {
            const T alpha = (t - u[j + k - p]) / (u[j + 1 + k - r] - u[j + k - p]);
            d[j] = (1 - alpha) * d[j - 1] + alpha * d[j];
        }
    return d[p];
}
}  // namespace

TYPED_TEST(CurveTest, BSplineAtUnevenTimesAboutOneAxisIsTheScalarBSplineOfTheAngles) {
    using T = TypeParam;
    // Controls about one axis at angles θ_i: rotations about one axis commute, so the curve
    // turns about it by the scalar cubic B-spline of the angles on the same knots, and at its
    // derivative's rate: both computed here by de Boor's algorithm, on the knots the header
    // documents (u_{i+2} = t_i, two more reflected at each end).
    const Vec3<T> z{0, 0, 1};
    const std::vector<T> times{T(0), T(0.5), T(2), T(2.25), T(4), T(4.5), T(7)};
    const std::vector<T> theta{T(0), T(0.3), T(-0.4), T(1.1), T(0.9), T(2.0), T(1.5)};
    std::vector<Quat<T>> c;
    for (T a : theta) c.push_back(to_quat(AxisAngle<T>{z, a}));
    const auto s = *CumulativeBSpline<T>::create(c, std::span<const T>(times));
    const std::size_t n = times.size();
    std::vector<T> u(n + 4);
    for (std::size_t i = 0; i < n; ++i) u[i + 2] = times[i];
    u[1] = 2 * u[2] - u[3], u[0] = 2 * u[1] - u[2], u[n + 2] = 2 * u[n + 1] - u[n], u[n + 3] = 2 * u[n + 2] - u[n + 1];
    // The derivative: degree 2 on the inner knots, controls 3 (θ_{i+1} − θ_i) / (u_{i+4} − u_{i+1}).
    const std::vector<T> du(u.begin() + 1, u.end() - 1);
    std::vector<T> dtheta;
    for (std::size_t i = 0; i + 1 < n; ++i) dtheta.push_back(3 * (theta[i + 1] - theta[i]) / (u[i + 4] - u[i + 1]));
    const T tol = sizeof(T) == 4 ? T(4e-6) : T(1e-13);
    for (int step = 0; step <= 50; ++step) {
        const T t = s.start_time() + (s.end_time() - s.start_time()) * T(step) / T(50);
        std::size_t k = 3;
        while (k + 1 < n && t >= u[k + 1]) ++k;
        const auto p = s.evaluate(t);
        const T angle = de_boor(k, t, u, theta, 3), rate = de_boor(k - 1, t, du, dtheta, 2);
        EXPECT_LT(angular_distance(p.rotation, to_quat(AxisAngle<T>{z, angle})), tol) << t;
        EXPECT_LT(vdiff(p.angular_velocity, Vec3<T>{0, 0, rate}), 10 * tol) << t;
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
    const std::vector<T> uneven{T(0), T(1), T(1), T(2)}, short_times{T(0), T(1), T(2)};
    const auto same = CumulativeBSpline<T>::create(four, std::span<const T>(uneven));
    ASSERT_FALSE(same.ok());
    EXPECT_NE(same.error().message.find("key 2: time 1 is not after key 1's 1"), std::string::npos)
        << same.error().message;
    const auto few_times = CumulativeBSpline<T>::create(four, std::span<const T>(short_times));
    ASSERT_FALSE(few_times.ok());
    EXPECT_NE(few_times.error().message.find("4 control rotations but 3 times"), std::string::npos);
}

TYPED_TEST(CurveTest, HermiteHitsKeysWithTheGivenVelocities) {
    using T = TypeParam;
    test::Random rng(107);
    for (int n = 0; n < 10; ++n) {
        const std::size_t count = 2 + std::size_t(n % 6);
        const auto keys = random_controls<T>(rng, count, 1.2);
        std::vector<T> times{T(rng.uniform(-1, 1))};
        std::vector<Vec3<T>> vel;
        for (std::size_t i = 0; i < count; ++i) {
            if (i) times.push_back(times.back() + T(rng.uniform(0.2, 2)));
            vel.push_back(T(rng.uniform(0, 2)) * rng.unit_vec<T>());
        }
        std::vector<Quat<T>> mixed = keys;
        for (std::size_t i = 1; i < mixed.size(); i += 2) mixed[i] = -mixed[i];
        const auto s = HermiteSpline<T>::create(mixed, times, vel);
        ASSERT_TRUE(s.ok()) << s.error().message;
        const T tol = sizeof(T) == 4 ? T(1e-5) : T(1e-12);
        for (std::size_t i = 0; i < count; ++i) {
            const auto p = s->evaluate(times[i]);
            EXPECT_LE(test::quat_diff(p.rotation, normalize(keys[i])), 4 * eps<T>);
            EXPECT_LT(vdiff(p.angular_velocity, vel[i]), tol * 10) << "key " << i;
            if (i > 0) {  // arriving from the left: the same velocity (C¹)
                const T d = sizeof(T) == 4 ? T(1e-3) : T(1e-7);
                EXPECT_LT(vdiff(s->angular_velocity(times[i] - d), vel[i]), 200 * d) << "key " << i;
            }
        }
        check_derivatives<HermiteSpline<T>, T>(*s, rng, times);
        // Bi-invariance: rotating keys on the left rotates the curve and its world velocities.
        const Quat<T> r = rng.unit_quat<T>();
        std::vector<Quat<T>> left;
        std::vector<Vec3<T>> lvel;
        for (std::size_t i = 0; i < count; ++i) left.push_back(r * keys[i]), lvel.push_back(rotate(r, vel[i]));
        const auto sl = *HermiteSpline<T>::create(left, times, lvel);
        for (int k = 0; k <= 20; ++k) {
            const T t = s->start_time() + (s->end_time() - s->start_time()) * T(k) / T(20);
            EXPECT_LT(angular_distance(sl.value(t), r * s->value(t)), tol * 2);
        }
    }
    // Bad input names the key.
    const auto id = Quat<T>::identity();
    const std::vector<Quat<T>> k3{id, id, id};
    const std::vector<Vec3<T>> v3(3);
    const auto unsorted = HermiteSpline<T>::create(k3, std::vector<T>{0, 2, 1}, v3);
    ASSERT_FALSE(unsorted.ok());
    EXPECT_NE(unsorted.error().message.find("key 2"), std::string::npos) << unsorted.error().message;
    EXPECT_FALSE(HermiteSpline<T>::create(k3, std::vector<T>{0, 1}, v3).ok());
    const auto dup = HermiteSpline<T>::create(k3, std::vector<T>{0, 1, 1}, v3);
    ASSERT_FALSE(dup.ok());
    EXPECT_NE(dup.error().message.find("key 2"), std::string::npos);
}

TYPED_TEST(CurveTest, GltfCubicSplineIsTheSpecificationsFormula) {
    using T = TypeParam;
    test::Random rng(108);
    const std::size_t count = 5;
    std::vector<T> times{T(0)};
    std::vector<Quat<T>> in, val, out;
    for (std::size_t i = 0; i < count; ++i) {
        if (i) times.push_back(times.back() + T(rng.uniform(0.3, 1.5)));
        val.push_back(rng.unit_quat<T>());
        const auto tangent = [&] {
            return Quat<T>::from_wxyz(T(rng.uniform(-0.5, 0.5)), T(rng.uniform(-0.5, 0.5)), T(rng.uniform(-0.5, 0.5)),
                                      T(rng.uniform(-0.5, 0.5)));
        };
        in.push_back(tangent()), out.push_back(tangent());
    }
    for (std::size_t i = 1; i < count; ++i)
        if (dot(val[i], val[i - 1]) < 0) val[i] = -val[i];  // as an exporter writes them
    const auto g = GltfCubicSpline<T>::create(times, in, val, out);
    ASSERT_TRUE(g.ok()) << g.error().message;
    for (std::size_t i = 0; i < count; ++i)
        EXPECT_LT(test::quat_diff(g->value(times[i]), normalize(val[i])), 4 * eps<T>);
    // Against the formula evaluated here in long double.
    for (int k = 0; k < 200; ++k) {
        const T t = T(rng.uniform(0, double(times.back())));
        std::size_t i = 0;
        while (i + 2 < count && t >= times[i + 1]) ++i;
        using L = long double;
        const L td = L(times[i + 1]) - L(times[i]), s = (L(t) - L(times[i])) / td;
        const L h00 = 2 * s * s * s - 3 * s * s + 1, h10 = s * s * s - 2 * s * s + s, h01 = -2 * s * s * s + 3 * s * s,
                h11 = s * s * s - s * s;
        const auto c = [&](const Quat<T>& q) { return Quat<L>::from_xyzw(q.x, q.y, q.z, q.w); };
        const Quat<L> p = h00 * c(val[i]) + (td * h10) * c(out[i]) + h01 * c(val[i + 1]) + (td * h11) * c(in[i + 1]);
        const Quat<L> expect = normalize(p);
        const Quat<T> got = g->value(t);
        EXPECT_LT(test::quat_diff(Quat<L>::from_xyzw(got.x, got.y, got.z, got.w), expect), L(8) * L(eps<T>));
    }
    check_derivatives<GltfCubicSpline<T>, T>(*g, rng, times);
    const auto bad = GltfCubicSpline<T>::create(std::vector<T>{0, 0}, std::span(in).first(2), std::span(val).first(2),
                                                std::span(out).first(2));
    EXPECT_FALSE(bad.ok());
}

TYPED_TEST(CurveTest, InterpolatingSplineIsC2ThroughKeysWithChosenEnds) {
    using T = TypeParam;
    test::Random rng(109);
    const T tol = sizeof(T) == 4 ? T(2e-4) : T(1e-9);
    for (int n = 0; n < 12; ++n) {
        const std::size_t count = 2 + std::size_t(n % 7);
        const auto keys = random_controls<T>(rng, count, 1.4);
        std::vector<T> times{T(rng.uniform(-1, 1))};
        for (std::size_t i = 1; i < count; ++i) times.push_back(times.back() + T(rng.uniform(0.2, 2)));
        SplineEnds<T> ends;
        if (n % 3 == 1) ends.start_velocity = T(rng.uniform(0, 2)) * rng.unit_vec<T>();
        if (n % 3 != 0) ends.end_velocity = T(rng.uniform(0, 2)) * rng.unit_vec<T>();
        const auto s = InterpolatingSpline<T>::create(keys, times, ends);
        ASSERT_TRUE(s.ok()) << s.error().message;
        for (std::size_t i = 0; i < count; ++i)
            EXPECT_LE(test::quat_diff(s->value(times[i]), normalize(keys[i])), 4 * eps<T>) << "key " << i;
        // C²: one-sided limits of velocity and acceleration agree at the inner keys.
        const T d = sizeof(T) == 4 ? T(1e-3) : T(1e-6);
        for (std::size_t i = 1; i + 1 < count; ++i) {
            const auto l = s->evaluate(times[i] - d), r = s->evaluate(times[i] + d);
            const T scale = std::max(T(1), norm(l.angular_acceleration));
            EXPECT_LT(vdiff(l.angular_velocity, r.angular_velocity), 100 * d * scale) << "key " << i;
            EXPECT_LT(vdiff(l.angular_acceleration, r.angular_acceleration), 1000 * d * scale) << "key " << i;
        }
        // End conditions.
        const auto p0 = s->evaluate(times.front()), p1 = s->evaluate(times.back());
        if (ends.start_velocity)
            EXPECT_LT(vdiff(p0.angular_velocity, *ends.start_velocity), tol);
        else
            EXPECT_LT(norm(p0.angular_acceleration), tol * 10);
        if (ends.end_velocity)
            EXPECT_LT(vdiff(p1.angular_velocity, *ends.end_velocity), tol);
        else
            EXPECT_LT(norm(p1.angular_acceleration), tol * 10);
        check_derivatives<InterpolatingSpline<T>, T>(*s, rng, times);
        // Bi-invariance.
        const Quat<T> q = rng.unit_quat<T>();
        std::vector<Quat<T>> left;
        for (const auto& k : keys) left.push_back(q * k);
        SplineEnds<T> lends;
        if (ends.start_velocity) lends.start_velocity = rotate(q, *ends.start_velocity);
        if (ends.end_velocity) lends.end_velocity = rotate(q, *ends.end_velocity);
        const auto sl = *InterpolatingSpline<T>::create(left, times, lends);
        for (int k = 0; k <= 20; ++k) {
            const T t = s->start_time() + (s->end_time() - s->start_time()) * T(k) / T(20);
            EXPECT_LT(angular_distance(sl.value(t), q * s->value(t)), tol);
        }
    }
}

TYPED_TEST(CurveTest, InterpolatingSplineKnownCaseAndErrors) {
    using T = TypeParam;
    // Equal turns about one axis at equal times: constant angular velocity, natural ends.
    const Vec3<T> axis = normalize(Quat<T>::from_wxyz(0, 1, 2, 2)).vec();
    std::vector<Quat<T>> keys;
    std::vector<T> times;
    for (int i = 0; i < 6; ++i)
        keys.push_back(to_quat(AxisAngle<T>{axis, T(0.4) * T(i)})), times.push_back(T(0.5) * T(i));
    const auto s = *InterpolatingSpline<T>::create(keys, times);
    for (T t : {T(0), T(0.3), T(1.1), T(2.5)}) {
        EXPECT_LT(vdiff(s.angular_velocity(t), T(0.8) * axis), T(sizeof(T) == 4 ? 1e-5 : 1e-12));
        EXPECT_LT(norm(s.angular_acceleration(t)), T(sizeof(T) == 4 ? 1e-4 : 1e-11));
    }
    const auto id = Quat<T>::identity();
    const std::vector<Quat<T>> two{id, id};
    const auto bad = InterpolatingSpline<T>::create(two, std::vector<T>{1, 1});
    ASSERT_FALSE(bad.ok());
    EXPECT_NE(bad.error().message.find("key 1"), std::string::npos);
    const std::vector<Quat<T>> half{id, Quat<T>::from_wxyz(0, 1, 0, 0)};
    EXPECT_FALSE(InterpolatingSpline<T>::create(half, std::vector<T>{0, 1}).ok());
}

TYPED_TEST(CurveTest, NoJumpsForWidelySpreadKeys) {
    using T = TypeParam;
    test::Random rng(110);
    // Keys up to 2.6 rad apart: the inner slerps of squad and de Casteljau then see endpoints
    // more than 90° apart; the curves must still be continuous (no hemisphere flips inside).
    for (int n = 0; n < 20; ++n) {
        const auto keys = random_controls<T>(rng, 6, 2.6);
        const auto sq = *Squad<T>::create(keys);
        const auto bs = *BezierSpline<T>::create(keys);
        const auto bc = *BezierCurve<T>::create(keys, T(0), T(5));
        const int steps = 2000;
        for (const auto* name : {"squad", "bezier spline", "bezier curve"}) {
            T worst = 0;
            Quat<T> prev = Quat<T>::identity();
            for (int k = 0; k <= steps; ++k) {
                const T t = T(5) * T(k) / T(steps);
                const Quat<T> q = name[0] == 's' ? sq.value(t) : (name[7] == 's' ? bs.value(t) : bc.value(t));
                if (k) worst = std::max(worst, angular_distance(prev, q));
                prev = q;
            }
            EXPECT_LT(worst, T(0.2)) << name;  // a jump would be of order 1
        }
    }
}

TYPED_TEST(CurveTest, TimeReversalAndRightInvariance) {
    using T = TypeParam;
    test::Random rng(111);
    const T tol = sizeof(T) == 4 ? T(5e-5) : T(1e-11);
    for (int n = 0; n < 10; ++n) {
        const std::size_t count = 3 + std::size_t(n % 5);
        const auto keys = random_controls<T>(rng, count, 1.3);
        std::vector<T> times{T(0)};
        for (std::size_t i = 1; i < count; ++i) times.push_back(times.back() + T(rng.uniform(0.3, 1.5)));
        std::vector<Vec3<T>> vel;
        for (std::size_t i = 0; i < count; ++i) vel.push_back(T(rng.uniform(0, 1.5)) * rng.unit_vec<T>());
        // The same keys backwards in time: t ↦ T − t (and velocities negated for Hermite).
        std::vector<Quat<T>> rk(keys.rbegin(), keys.rend());
        std::vector<T> rt;
        for (auto it = times.rbegin(); it != times.rend(); ++it) rt.push_back(times.back() - *it);
        std::vector<Vec3<T>> rv;
        for (auto it = vel.rbegin(); it != vel.rend(); ++it) rv.push_back(-*it);
        const Quat<T> r = rng.unit_quat<T>();
        std::vector<Quat<T>> right;
        for (const auto& k : keys) right.push_back(k * r);
        const T len = times.back();
        const auto check = [&](const char* name, auto&& fwd, auto&& back, auto&& rot, T span) {
            for (int k = 0; k < 24; ++k) {
                const T t = span * (T(k) + T(0.37)) / T(24);  // off the knots, where α may jump
                const auto p = fwd(t);
                // Time reversal: the curve through the reversed keys is this curve backwards — same
                // rotations, opposite angular velocity, same acceleration.
                EXPECT_LT(angular_distance(back(span - t).rotation, p.rotation), tol) << name << " t " << t;
                EXPECT_LT(norm(back(span - t).angular_velocity + p.angular_velocity), tol * 10) << name;
                EXPECT_LT(norm(back(span - t).angular_acceleration - p.angular_acceleration), tol * 100) << name;
                // Right-invariance: keys·r gives curve·r, with the same world angular velocity.
                EXPECT_LT(angular_distance(rot(t).rotation, p.rotation * r), tol) << name;
                EXPECT_LT(norm(rot(t).angular_velocity - p.angular_velocity), tol * 10) << name;
            }
        };
        {
            const auto f = *Squad<T>::create(keys), b = *Squad<T>::create(rk), g = *Squad<T>::create(right);
            check(
                "squad", [&](T t) { return f.evaluate(t); }, [&](T t) { return b.evaluate(t); },
                [&](T t) { return g.evaluate(t); }, T(count - 1));
        }
        {
            const auto f = *BezierSpline<T>::create(keys), b = *BezierSpline<T>::create(rk),
                       g = *BezierSpline<T>::create(right);
            check(
                "bezier spline", [&](T t) { return f.evaluate(t); }, [&](T t) { return b.evaluate(t); },
                [&](T t) { return g.evaluate(t); }, T(count - 1));
        }
        {
            const auto f = *BezierCurve<T>::create(keys), b = *BezierCurve<T>::create(rk),
                       g = *BezierCurve<T>::create(right);
            check(
                "bezier curve", [&](T t) { return f.evaluate(t); }, [&](T t) { return b.evaluate(t); },
                [&](T t) { return g.evaluate(t); }, T(1));
        }
        {
            const auto f = *InterpolatingSpline<T>::create(keys, times), b = *InterpolatingSpline<T>::create(rk, rt),
                       g = *InterpolatingSpline<T>::create(right, times);
            check(
                "C2 spline", [&](T t) { return f.evaluate(t); }, [&](T t) { return b.evaluate(t); },
                [&](T t) { return g.evaluate(t); }, len);
        }
        {
            const auto f = *HermiteSpline<T>::create(keys, times, vel), b = *HermiteSpline<T>::create(rk, rt, rv),
                       g = *HermiteSpline<T>::create(right, times, vel);
            check(
                "hermite", [&](T t) { return f.evaluate(t); }, [&](T t) { return b.evaluate(t); },
                [&](T t) { return g.evaluate(t); }, len);
        }
    }
}

namespace {
// Outside its time range a curve holds its end: the end's rotation, and zero angular velocity
// and acceleration (a held rotation does not turn), whatever the curve.
template <class Curve, class T>
void expect_held_outside(const Curve& c, const char* what, T tol) {
    const T t0 = c.start_time(), t1 = c.end_time(), span = t1 - t0;
    for (T out : {T(1e-3) * span, T(0.5) * span, T(10) * span}) {
        for (const auto& [t, end] : {std::pair{t0 - out, t0}, std::pair{t1 + out, t1}}) {
            const auto p = c.evaluate(t);
            EXPECT_LE(test::quat_diff(p.rotation, c.evaluate(end).rotation), tol) << what << " at " << t;
            EXPECT_EQ(norm(p.angular_velocity), T(0)) << what << " at " << t;
            EXPECT_EQ(norm(p.angular_acceleration), T(0)) << what << " at " << t;
        }
    }
    // Inside, the derivatives are the curve's own (not zeroed): somewhere they are not 0.
    EXPECT_GT(norm(c.evaluate(t0 + T(0.37) * span).angular_velocity), T(0)) << what;
}
}  // namespace

TYPED_TEST(CurveTest, EveryCurveHoldsItsEndsWithZeroDerivativesOutsideItsRange) {
    using T = TypeParam;
    test::Random rng(112);
    for (int n = 0; n < 6; ++n) {
        const std::size_t count = 4 + std::size_t(n);
        const auto keys = random_controls<T>(rng, count, 1.0);
        std::vector<T> times{T(rng.uniform(-1, 1))};
        std::vector<Vec3<T>> vel;
        for (std::size_t i = 0; i < count; ++i) {
            if (i) times.push_back(times.back() + T(rng.uniform(0.2, 2)));
            vel.push_back(T(rng.uniform(0, 2)) * rng.unit_vec<T>());
        }
        const std::span<const T> ts(times);
        const T tol = 4 * eps<T>;
        expect_held_outside(*CumulativeBSpline<T>::create(keys, ts), "bspline (uneven)", tol);
        expect_held_outside(*CumulativeBSpline<T>::create(keys, T(0.5), T(0.7)), "bspline (uniform)", tol);
        expect_held_outside(*BezierCurve<T>::create(keys, T(-1), T(2)), "bezier curve", tol);
        expect_held_outside(*BezierSpline<T>::create(keys, times), "bezier spline", tol);
        expect_held_outside(*Squad<T>::create(keys, times), "squad", tol);
        expect_held_outside(*HermiteSpline<T>::create(keys, times, vel), "hermite", tol);
        expect_held_outside(*InterpolatingSpline<T>::create(keys, times, SplineEnds<T>{}), "spline", tol);
        std::vector<Quat<T>> in, out;
        for (std::size_t i = 0; i < count; ++i) in.push_back(Quat<T>::identity()), out.push_back(Quat<T>::identity());
        std::vector<Quat<T>> values = keys;
        for (std::size_t i = 1; i < count; ++i)
            if (dot(values[i], values[i - 1]) < 0) values[i] = -values[i];
        expect_held_outside(*GltfCubicSpline<T>::create(ts, in, values, out), "glTF cubic spline", tol);
    }
}

TYPED_TEST(CurveTest, EveryCurveIsFiniteOnKeysThatNearlyCoincide) {
    // Keys a tiny angle apart (down to the smallest the type can tell from 0, as a key file
    // whose second key has one huge component gives them: (0,1,0,0) and (9,2e114,1,1)): every curve's rotation, angular
    // velocity and acceleration stay finite, and the rotation stays a unit quaternion.
    using T = TypeParam;
    test::Random rng(113);
    const int smallest = std::numeric_limits<T>::min_exponent10;
    for (int e = -1; e >= smallest; e -= (e > -20 ? 1 : 7)) {
        const T angle = T(std::pow(10.0, e)) * T(rng.uniform(1, 9));
        // An axis-aligned first key, so that the keys' small components can be that small.
        const Quat<T> bases[] = {Quat<T>::identity(), Quat<T>::from_xyzw(T(1), T(0), T(0), T(0)),
                                 Quat<T>::from_xyzw(T(0), T(1), T(0), T(0)), Quat<T>::from_xyzw(T(0), T(0), T(1), T(0))};
        const Quat<T> a = bases[(-e) % 4];
        const Quat<T> step = to_quat(AxisAngle<T>{rng.unit_vec<T>(), angle});
        const std::vector<Quat<T>> keys{a, a * step, a * step * step, a};
        const std::vector<T> times{T(0), T(1), T(2.5), T(3)};
        const std::vector<Vec3<T>> vel(keys.size(), Vec3<T>{T(0), T(0), T(0)});
        const auto check = [&](const char* what, const auto& c) {
            for (T t : {T(0), T(0.3), T(1), T(1.7), T(2.9), T(3)}) {
                const auto p = c.evaluate(t);
                const T r[] = {p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z};
                const T v[] = {p.angular_velocity.x, p.angular_velocity.y, p.angular_velocity.z,
                               p.angular_acceleration.x, p.angular_acceleration.y, p.angular_acceleration.z};
                for (T x : r) ASSERT_TRUE(std::isfinite(x)) << what << " angle " << angle << " t " << t;
                for (T x : v) ASSERT_TRUE(std::isfinite(x)) << what << " angle " << angle << " t " << t;
                EXPECT_NEAR(norm(p.rotation), 1, 4 * eps<T>) << what << " angle " << angle;
            }
        };
        const std::span<const T> ts(times);
        check("bspline", *CumulativeBSpline<T>::create(keys, ts));
        check("bezier curve", *BezierCurve<T>::create(keys, T(0), T(3)));
        check("bezier spline", *BezierSpline<T>::create(keys, times));
        check("squad", *Squad<T>::create(keys, times));
        check("hermite", *HermiteSpline<T>::create(keys, times, vel));
        check("spline", *InterpolatingSpline<T>::create(keys, times, SplineEnds<T>{}));
        const std::vector<Quat<T>> ident(keys.size(), Quat<T>::identity());
        check("glTF cubic spline", *GltfCubicSpline<T>::create(ts, ident, keys, ident));
        for (Interpolation mode : {Interpolation::slerp, Interpolation::nlerp, Interpolation::squad,
                                   Interpolation::bezier, Interpolation::spline})
            check("track", *RotationTrack<T>::create(ts, keys, mode));
    }
}

TYPED_TEST(CurveTest, EveryCurveIsFiniteOnHalfTurnsAndReversals) {
    // Keys among the identity and the half turns about x, y and z, with either sign — a quarter
    // turn apart on the sphere, reversing (X, Z, X), repeating, antipodal — in every sequence of
    // four: every curve that accepts them is finite and unit everywhere (the Bézier spline was
    // NaN from the second key on for I, X, Z, X: the keys fuzzer's find).
    using T = TypeParam;
    const Quat<T> basis[] = {Quat<T>::identity(), Quat<T>::from_xyzw(1, 0, 0, 0), Quat<T>::from_xyzw(0, 1, 0, 0),
                             Quat<T>::from_xyzw(0, 0, 1, 0), Quat<T>::from_xyzw(0, 0, 0, -1),
                             Quat<T>::from_xyzw(-1, 0, 0, 0)};
    const std::vector<T> times{T(0), T(1), T(2), T(3.5)};
    const std::span<const T> ts(times);
    const std::vector<Vec3<T>> vel(4, Vec3<T>{T(0), T(1), T(0)});
    int accepted = 0;
    for (int code = 0; code < 6 * 6 * 6 * 6; ++code) {
        std::vector<Quat<T>> keys;
        for (int k = 0, c = code; k < 4; ++k, c /= 6) keys.push_back(basis[c % 6]);
        const auto check = [&](const char* what, const auto& curve) {
            ++accepted;
            for (T t = T(-0.5); t <= T(4); t += T(0.125)) {
                const auto p = curve.evaluate(t);
                const T v[] = {p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z,
                               p.angular_velocity.x, p.angular_velocity.y, p.angular_velocity.z,
                               p.angular_acceleration.x, p.angular_acceleration.y, p.angular_acceleration.z};
                for (T x : v) ASSERT_TRUE(std::isfinite(x)) << what << " keys " << code << " t " << t;
                ASSERT_NEAR(norm(p.rotation), 1, 8 * eps<T>) << what << " keys " << code << " t " << t;
            }
        };
        const auto each = [&](const char* what, const auto& made) {
            if (made) check(what, *made);
        };
        each("bspline", CumulativeBSpline<T>::create(keys, ts));
        each("bezier curve", BezierCurve<T>::create(keys, T(0), T(3.5)));
        each("bezier spline", BezierSpline<T>::create(keys, times));
        each("squad", Squad<T>::create(keys, times));
        each("hermite", HermiteSpline<T>::create(keys, times, vel));
        each("spline", InterpolatingSpline<T>::create(keys, times, SplineEnds<T>{}));
        for (Interpolation mode : {Interpolation::slerp, Interpolation::nlerp, Interpolation::squad,
                                   Interpolation::bezier, Interpolation::spline})
            each("track", RotationTrack<T>::create(ts, keys, mode));
    }
    EXPECT_GT(accepted, 1296);  // most curves accept most of these keys
}
