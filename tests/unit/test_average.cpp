// Weighted mean (Markley) and the fast normalised-sum blend.
#include "support/support.hpp"

#include <gtest/gtest.h>

#include <vector>

using namespace orient;
using orient::test::eps;

template <class T>
class AverageTest : public ::testing::Test {};
using Types = ::testing::Types<float, double>;
TYPED_TEST_SUITE(AverageTest, Types);

namespace {
template <class T>
T objective(const Quat<T>& q, const std::vector<Quat<T>>& qs, const std::vector<T>& ws) {
    T f = 0;
    for (std::size_t i = 0; i < qs.size(); ++i) f += (ws.empty() ? T(1) : ws[i]) * dot(q, qs[i]) * dot(q, qs[i]);
    return f;
}
template <class T>
std::vector<Quat<T>> cluster(test::Random& rng, const Quat<T>& centre, std::size_t n, double spread) {
    std::vector<Quat<T>> qs;
    for (std::size_t i = 0; i < n; ++i) {
        const Vec3<T> axis = rng.unit_vec<T>();
        const Quat<T> d = to_quat(AxisAngle<T>{axis, T(rng.uniform(0, spread))});
        qs.push_back((i % 2 ? T(-1) : T(1)) * (centre * d));  // mixed signs on purpose
    }
    return qs;
}
}  // namespace

TYPED_TEST(AverageTest, MaximisesTheChordalObjective) {
    using T = TypeParam;
    test::Random rng(70);
    for (int n = 0; n < 100; ++n) {
        const auto qs = cluster<T>(rng, rng.unit_quat<T>(), 2 + std::size_t(n % 9), 1.5);
        std::vector<T> ws;
        for (std::size_t i = 0; i < qs.size(); ++i) ws.push_back(T(rng.uniform(0.1, 2)));
        const auto m = average<T>(qs, ws);
        ASSERT_TRUE(m.has_value());
        EXPECT_NEAR(norm(*m), 1, 2 * eps<T>);
        EXPECT_GE(m->w, T(0));
        const T best = objective(*m, qs, ws);
        // No nearby unit quaternion does better (it is the maximiser, not a saddle).
        for (int k = 0; k < 50; ++k) {
            const Quat<T> other = *m * to_quat(AxisAngle<T>{rng.unit_vec<T>(), T(rng.uniform(1e-3, 0.5))});
            EXPECT_LE(objective(other, qs, ws), best * (1 + 8 * eps<T>));
        }
    }
}

TYPED_TEST(AverageTest, KnownMeansAndInvariances) {
    using T = TypeParam;
    test::Random rng(71);
    for (int n = 0; n < 100; ++n) {
        const auto a = rng.unit_quat<T>(), b = rng.unit_quat<T>();
        // Identical inputs, either sign: that rotation.
        const std::vector<Quat<T>> same{a, -a, a};
        EXPECT_LT(angular_distance(*average<T>(same), a), 16 * eps<T>);
        // Two rotations, equal weights: the geodesic midpoint.
        const std::vector<Quat<T>> two{a, -b};
        if (angular_distance(a, b) < T(3)) {
            EXPECT_LT(angular_distance(*average<T>(two), slerp(a, b, T(0.5))), 64 * eps<T>);
            EXPECT_LT(angular_distance(*blend<T>(two), slerp(a, b, T(0.5))), 64 * eps<T>);
        }
        // Bi-invariance: rotating every input on the left or the right rotates the mean.
        const auto qs = cluster<T>(rng, rng.unit_quat<T>(), 7, 2.0);
        const auto m = *average<T>(qs);
        const Quat<T> r = rng.unit_quat<T>();
        std::vector<Quat<T>> left, right;
        for (const auto& q : qs) left.push_back(r * q), right.push_back(q * r);
        EXPECT_LT(angular_distance(*average<T>(left), r * m), T(sizeof(T) == 4 ? 2e-5 : 1e-12));
        EXPECT_LT(angular_distance(*average<T>(right), m * r), T(sizeof(T) == 4 ? 2e-5 : 1e-12));
    }
}

TYPED_TEST(AverageTest, UndefinedMeansAreReported) {
    using T = TypeParam;
    const auto id = Quat<T>::identity(), x = Quat<T>::from_wxyz(0, 1, 0, 0);
    EXPECT_FALSE(average<T>(std::vector<Quat<T>>{}).has_value());
    const std::vector<Quat<T>> half_turn{id, x};  // π apart, equal weights: a tie
    EXPECT_FALSE(average<T>(half_turn).has_value());
    EXPECT_FALSE(average<T>(half_turn, std::vector<T>{0, 0}).has_value());
    EXPECT_FALSE(average<T>(half_turn, std::vector<T>{1, -1}).has_value());
    EXPECT_TRUE(average<T>(half_turn, std::vector<T>{2, 1}).has_value());
    EXPECT_LT(angular_distance(*average<T>(half_turn, std::vector<T>{2, 1}), id), 4 * eps<T>);
    const T nan = std::numeric_limits<T>::quiet_NaN();
    const std::vector<Quat<T>> bad{id, Quat<T>::from_wxyz(nan, 0, 0, 0)};
    EXPECT_FALSE(average<T>(bad).has_value());
    EXPECT_FALSE(blend<T>(bad).has_value());
    const std::vector<Quat<T>> opposite{id, -id};  // the same rotation: blend aligns signs
    EXPECT_LT(angular_distance(*blend<T>(opposite), id), eps<T>);
    EXPECT_FALSE(blend<T>(std::vector<Quat<T>>{}).has_value());
}

TYPED_TEST(AverageTest, BlendApproachesTheMeanForClusters) {
    using T = TypeParam;
    test::Random rng(72);
    // The blend's error against the exact mean, for clusters of 10 with angles up to `spread`.
    // It shrinks like spread³: the normalised sum is the mean to second order.
    for (double spread : {0.5, 0.1, 0.02}) {
        T worst = 0;
        for (int n = 0; n < 200; ++n) {
            const auto qs = cluster<T>(rng, rng.unit_quat<T>(), 10, spread);
            worst = std::max(worst, angular_distance(*blend<T>(qs), *average<T>(qs)));
        }
        EXPECT_LT(worst, T(0.1 * spread * spread * spread) + 64 * eps<T>) << "spread " << spread;
        std::printf("[blend vs average] spread %.2f rad: max difference %.3g rad\n", spread, double(worst));
    }
}
