// Wahba's problem (align.hpp), rotation groups and reduction (groups.hpp), Davenport angles
// (davenport.hpp), and the spline forms the Python package's RotationSpline uses (curves.hpp).
#include <orient/align.hpp>
#include <orient/axis_angle.hpp>
#include <orient/curves.hpp>
#include <orient/davenport.hpp>
#include <orient/euler.hpp>
#include <orient/groups.hpp>
#include <orient/random.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "support/support.hpp"

using namespace orient;

namespace {
double distance(const Quat<double>& a, const Quat<double>& b) { return angular_distance(a, b); }
}  // namespace

TEST(AlignVectors, RecoversTheRotationAndItsCovariance) {
    std::mt19937_64 g(test::seed());
    std::normal_distribution<double> n(0, 1);
    for (int trial = 0; trial < 200; ++trial) {
        const Quat<double> c = random_rotation<double>(g);
        std::vector<Vec3<double>> a, b;
        for (int i = 0; i < 6; ++i) {
            b.push_back({n(g), n(g), n(g)});
            a.push_back(rotate(c, b.back()));
        }
        const auto r = align_vectors<double>(a, b);
        ASSERT_TRUE(r.ok());
        EXPECT_LE(distance(r->rotation, c), 1e-14);
        EXPECT_GE(r->rotation.w, 0);
        EXPECT_TRUE(r->unique);
        EXPECT_LE(r->rssd, 1e-14);
        // The covariance is symmetric positive definite.
        const auto& P = r->covariance;
        EXPECT_NEAR(P(0, 1), P(1, 0), 1e-12);
        EXPECT_GT(P(0, 0), 0);
        EXPECT_GT(P(0, 0) * P(1, 1) - P(0, 1) * P(1, 0), 0);
    }
}

TEST(AlignVectors, WeightsNoiseAndReflectionsNever) {
    // Noisy pairs: the residual is the one of the returned rotation, and a heavier weight pulls
    // the fit towards its pair. A reflected set still gives a proper rotation.
    const std::vector<Vec3<double>> b{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    const std::vector<Vec3<double>> a{{1, 0.01, 0}, {0, 1, 0}, {0, 0, -1}};
    const auto r = align_vectors<double>(a, b);
    ASSERT_TRUE(r.ok());
    double sum = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        const Vec3<double> d = a[i] - rotate(r->rotation, b[i]);
        sum += dot(d, d);
    }
    EXPECT_NEAR(r->rssd, std::sqrt(sum), 1e-15);
    EXPECT_NEAR(norm(r->rotation), 1, 1e-15);
    const std::vector<double> w{1, 1, 0};
    const auto r2 = align_vectors<double>(a, b, w);
    ASSERT_TRUE(r2.ok());
    EXPECT_LT(r2->rssd, r->rssd);
}

TEST(AlignVectors, OnePairIsTheShortestArcExactly) {
    const std::vector<Vec3<double>> a{{1, -1, 1}}, b{{1, 1, -1}};
    const auto r = align_vectors<double>(a, b);
    ASSERT_TRUE(r.ok());
    EXPECT_FALSE(r->unique);
    EXPECT_EQ(r->rssd, 0);
    EXPECT_LE(norm(rotate(r->rotation, b[0]) - a[0]), 1e-15);
    // The smallest rotation that fits: its angle is the angle between the vectors.
    EXPECT_NEAR(to_axis_angle(r->rotation).angle, std::acos(-1.0 / 3.0), 1e-15);
    EXPECT_FALSE(std::isfinite(r->covariance(0, 0)));
}

TEST(AlignVectors, BadInputIsAnErrorThatSaysWhich) {
    const std::vector<Vec3<double>> a{{1, 0, 0}, {0, 1, 0}}, b{{1, 0, 0}};
    EXPECT_NE(align_vectors<double>(a, b).error().message.find("2 vectors in a but 1 in b"), std::string::npos);
    const std::vector<Vec3<double>> c{{1, 0, 0}, {0, std::nan(""), 0}};
    EXPECT_NE(align_vectors<double>(a, c).error().message.find("the pair at index 1 is not finite"), std::string::npos);
    const std::vector<double> w{1, -1};
    // The index named as an index, and the value itself (not "weight 0", which reads as a value).
    EXPECT_NE(align_vectors<double>(a, a, w).error().message.find("weight at index 1 is -1: negative"),
              std::string::npos);
    const std::vector<double> zero{0, 0};
    EXPECT_FALSE(align_vectors<double>(a, a, zero).ok());
}

TEST(RotationGroups, SizesClosureAndUniqueness) {
    const std::pair<const char*, std::size_t> groups[] = {{"I", 60}, {"O", 24}, {"T", 12}, {"C1", 1},
                                                          {"C7", 7}, {"D1", 2}, {"D6", 12}};
    for (Axis axis : {Axis::x, Axis::y, Axis::z})
        for (const auto& [name, size] : groups) {
            const auto g = rotation_group<double>(name, axis);
            ASSERT_TRUE(g.ok()) << name;
            ASSERT_EQ(g->size(), size) << name;
            EXPECT_EQ(distance((*g)[0], Quat<double>::identity()), 0);
            for (const auto& p : *g)
                for (const auto& q : *g) {  // closed under composition
                    double best = 10;
                    for (const auto& r : *g) best = std::min(best, distance(p * q, r));
                    EXPECT_LE(best, 1e-14) << name;
                }
            for (std::size_t i = 0; i < g->size(); ++i)
                for (std::size_t j = i + 1; j < g->size(); ++j) EXPECT_GT(distance((*g)[i], (*g)[j]), 0.1) << name;
        }
    EXPECT_NE(rotation_group<double>("C0").error().message.find("positive"), std::string::npos);
    EXPECT_NE(rotation_group<double>("Q").error().message.find("must be one of"), std::string::npos);
    EXPECT_FALSE(rotation_group<double>("D").ok());
    EXPECT_FALSE(rotation_group<double>("C3x").ok());
}

TEST(RotationGroups, ReduceFindsTheSmallestEquivalent) {
    const auto g = *rotation_group<double>("O");
    std::mt19937_64 gen(test::seed());
    for (int trial = 0; trial < 50; ++trial) {
        const Quat<double> p = random_rotation<double>(gen);
        const auto r = reduce<double>(p, g, {});
        const double angle = to_axis_angle(r.rotation).angle;
        for (const auto& l : g) EXPECT_LE(angle, to_axis_angle(l * p).angle + 1e-14);
        EXPECT_LE(distance(r.rotation, g[r.left] * p), 1e-15);
        // Every rotation reduces under the cube's group to within its fundamental region.
        EXPECT_LE(angle, 1.1);
    }
    const auto none = reduce<double>(Quat<double>::identity(), {}, {});
    EXPECT_EQ(none.left, 0u);
}

TEST(Davenport, CoordinateAxesAreEulerAndArbitraryAxesRoundTrip) {
    std::mt19937_64 g(test::seed());
    const Vec3<double> e[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    for (const EulerOrder& order : euler_order::all) {
        const auto d = DavenportAxes<double>::create({e[int(order.first)], e[int(order.second)], e[int(order.third)]},
                                                     order.frame);
        ASSERT_TRUE(d.ok());
        for (int trial = 0; trial < 200; ++trial) {
            const Quat<double> q = random_rotation<double>(g);
            const auto r = to_davenport(q, *d);
            const auto eu = to_euler(q, order);
            for (std::size_t k = 0; k < 3; ++k) EXPECT_NEAR(r.angles[k], eu.euler.angles[k], 1e-12) << to_string(order);
            EXPECT_LE(distance(to_quat(*d, r.angles), q), 8 * test::eps<double>);
        }
    }
    const double c = std::cos(0.4), s = std::sin(0.4);
    for (Frame f : {Frame::intrinsic, Frame::extrinsic}) {
        const auto d =
            DavenportAxes<double>::create({Vec3<double>{1, 1, 0}, Vec3<double>{0, 0, 2}, Vec3<double>{c, -s, 0}}, f);
        ASSERT_TRUE(d.ok());
        for (int trial = 0; trial < 500; ++trial) {
            const Quat<double> q = random_rotation<double>(g);
            const auto r = to_davenport(q, *d);
            EXPECT_LE(distance(to_quat(*d, r.angles), q), 8 * test::eps<double>);
        }
        // At gimbal lock (the middle angle λ, the angle from the first axis to the third about
        // the second) the third angle is zero and the rotation is kept.
        const auto& ax = d->axes;
        const Vec3<double> e1 = f == Frame::intrinsic ? ax[0] : ax[2], e3 = f == Frame::intrinsic ? ax[2] : ax[0];
        const double lambda = std::atan2(dot(cross(e1, ax[1]), e3), dot(e1, e3));
        const Quat<double> q = to_quat(*d, {0.7, lambda, 0.2});
        const auto r = to_davenport(q, *d);
        EXPECT_TRUE(r.gimbal_lock);
        EXPECT_EQ(r.angles[2], 0.0);
        EXPECT_LE(distance(to_quat(*d, r.angles), q), 8 * test::eps<double>);
    }
    EXPECT_FALSE(DavenportAxes<double>::create({Vec3<double>{1, 0, 0}, Vec3<double>{1, 1, 0}, Vec3<double>{0, 0, 1}},
                                               Frame::intrinsic)
                     .ok());
}

TEST(InterpolatingSplineForm, StartFrameAndExtendReproduceAGeodesic) {
    // Two keys with the chord's velocity at both ends: the geodesic, at constant rate, also
    // before and after the keys when the segments are extended.
    const Quat<double> a = Quat<double>::identity(), b = to_quat(RotationVector<double>{{0.3, -0.2, 0.5}});
    const std::vector<Quat<double>> keys{a, b};
    const std::vector<double> times{0, 2};
    const Vec3<double> w = Vec3<double>{0.3, -0.2, 0.5} / 2.0;
    const SplineEnds<double> ends{w, w};
    for (SegmentFrame frame : {SegmentFrame::start, SegmentFrame::midpoint}) {
        const auto s = InterpolatingSpline<double>::create(keys, times, ends, SplineForm{Outside::extend, frame});
        ASSERT_TRUE(s.ok());
        for (double t : {-1.0, 0.5, 1.0, 3.0}) {
            const Quat<double> want = to_quat(RotationVector<double>{{0.3 * t / 2, -0.2 * t / 2, 0.5 * t / 2}});
            EXPECT_LE(distance(s->value(t), want), 1e-14) << t;
            EXPECT_LE(norm(s->angular_velocity(t) - w), 1e-13) << t;
        }
        const auto clamped = InterpolatingSpline<double>::create(keys, times, ends, SplineForm{Outside::clamp, frame});
        EXPECT_LE(distance(clamped->value(3.0), b), 1e-15);
    }
}
