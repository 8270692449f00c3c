// The alternate Euler solution and the Euler filter, in all 24 conventions.
#include "support/support.hpp"

#include <gtest/gtest.h>

#include <vector>

using namespace orient;
using orient::test::eps;

template <class T>
class EulerFilterTest : public ::testing::Test {};
using Types = ::testing::Types<float, double>;
TYPED_TEST_SUITE(EulerFilterTest, Types);

namespace {
template <class T>
T largest_step(const std::vector<EulerAngles<T>>& e) {
    T m = 0;
    for (std::size_t i = 1; i < e.size(); ++i)
        for (std::size_t k = 0; k < 3; ++k) m = std::max(m, std::fabs(e[i].angles[k] - e[i - 1].angles[k]));
    return m;
}
template <class T>
std::vector<EulerAngles<T>> filtered(const std::vector<EulerAngles<T>>& in) {
    std::vector<EulerAngles<T>> out(in.size());
    euler_filter<T>(in, out);
    return out;
}
// Rotation tolerance for a triple: unwrapped angles grow, and their rounding (ε·|angle|) with
// them; a few ε per radian of the largest angle.
template <class T>
T tol_rot(const EulerAngles<T>& e) {
    const T m = std::max({std::fabs(e.angles[0]), std::fabs(e.angles[1]), std::fabs(e.angles[2])});
    return T(16) * eps<T> * (T(1) + m);
}
}  // namespace

TYPED_TEST(EulerFilterTest, AlternateSolutionIsTheSameRotation) {
    using T = TypeParam;
    test::Random rng(80);
    for (const auto& o : euler_order::all)
        for (int n = 0; n < 50; ++n) {
            const auto e = rng.euler<T>(o);
            const auto alt = alternate_solution(e);
            EXPECT_LT(angular_distance(to_quat(alt), to_quat(e)), 16 * eps<T>) << to_string(o);
            EXPECT_GT(std::fabs(alt.angles[0] - e.angles[0]), T(3));  // a genuinely different triple
        }
}

TYPED_TEST(EulerFilterTest, RecoversPathsCrossingPlusMinus180InAllConventions) {
    using T = TypeParam;
    constexpr double pi = std::numbers::pi;
    for (const auto& o : euler_order::all) {
        // First and third angles wind through several turns (crossing ±180° again and again),
        // the middle one stays clear of the lock; the canonical angles jump by 2π.
        const double mid = o.is_proper() ? pi / 2 : 0.3;
        std::vector<EulerAngles<T>> truth, in;
        const int n = 1000;
        for (int i = 0; i <= n; ++i) {
            const double t = double(i) / n;
            const EulerAngles<T> e{{T(1 + 4 * pi * t), T(mid + 0.3 * std::sin(2 * pi * t)), T(-2 - 6 * pi * t)}, o};
            truth.push_back(e);
            in.push_back(to_euler(to_quat(e), o).euler);
        }
        EXPECT_GT(largest_step(in), T(6)) << to_string(o);  // the input jumps by 2π
        const auto out = filtered(in);
        // The filter gives back the smooth path itself, up to the 2π shift of the first sample.
        for (std::size_t i = 0; i < in.size(); ++i)
            for (std::size_t k = 0; k < 3; ++k)
                EXPECT_NEAR(out[i].angles[k] - truth[i].angles[k], out[0].angles[k] - truth[0].angles[k],
                            T(sizeof(T) == 4 ? 1e-4 : 1e-11))
                    << to_string(o) << " sample " << i;
    }
}

TYPED_TEST(EulerFilterTest, EachStepIsTheClosestEquivalentTriple) {
    using T = TypeParam;
    test::Random rng(81);
    for (const auto& o : euler_order::all) {
        // A random smooth path of rotations spinning about two axes, passing wherever it may.
        const Quat<T> start = rng.unit_quat<T>();
        const Vec3<T> w1 = rng.unit_vec<T>(), w2 = rng.unit_vec<T>();
        std::vector<EulerAngles<T>> in;
        const int n = 720;
        for (int i = 0; i <= n; ++i) {
            const T t = T(i) / T(n);
            const Quat<T> q = start * to_quat(AxisAngle<T>{w1, T(4 * std::numbers::pi) * t}) *
                to_quat(AxisAngle<T>{w2, T(2 * std::numbers::pi) * t});
            in.push_back(to_euler(q, o).euler);
        }
        const auto out = filtered(in);
        for (std::size_t i = 1; i < in.size(); ++i) {
            EXPECT_LT(angular_distance(to_quat(out[i]), to_quat(in[i])), tol_rot(out[i])) << to_string(o) << " " << i;
            // No 2π shift of either solution is closer to the previous output.
            T chosen = 0;
            for (std::size_t k = 0; k < 3; ++k)
                chosen += (out[i].angles[k] - out[i - 1].angles[k]) * (out[i].angles[k] - out[i - 1].angles[k]);
            for (const auto& cand : {in[i], alternate_solution(in[i])})
                for (int s0 = -2; s0 <= 2; ++s0)
                    for (int s2 = -2; s2 <= 2; ++s2) {
                        const T two_pi = T(2 * std::numbers::pi);
                        const T d0 = cand.angles[0] + T(s0) * two_pi - out[i - 1].angles[0];
                        const T d1 = wrap_angle(cand.angles[1] - out[i - 1].angles[1]);
                        const T d2 = cand.angles[2] + T(s2) * two_pi - out[i - 1].angles[2];
                        EXPECT_GE(d0 * d0 + d1 * d1 + d2 * d2, chosen * (1 - T(1e-3)) - T(1e-9))
                            << to_string(o) << " " << i;
                    }
        }
    }
}

TYPED_TEST(EulerFilterTest, ContinuousThroughGimbalLockInAllConventions) {
    using T = TypeParam;
    for (const auto& o : euler_order::all) {
        for (double lock : test::lock_angles(o)) {
            // First and third angles move slowly while the middle angle passes exactly through
            // the singularity; the canonical decomposition flips to the other solution on the
            // far side and loses the split at the lock itself.
            std::vector<EulerAngles<T>> truth, in;
            const int n = 200;
            for (int i = 0; i <= n; ++i) {
                const double u = double(i - n / 2) / double(n);  // −½ … ½, 0 at i = n/2
                const EulerAngles<T> e{{T(2.5 + 0.6 * u), T(lock + 0.8 * u), T(-2.9 + 0.4 * u)}, o};
                truth.push_back(e);
                in.push_back(to_euler(to_quat(e), o).euler);
            }
            const auto out = filtered(in);
            for (std::size_t i = 0; i < in.size(); ++i)
                EXPECT_LT(angular_distance(to_quat(out[i]), to_quat(in[i])), tol_rot(out[i])) << to_string(o);
            EXPECT_GT(largest_step(in), T(1)) << to_string(o) << " lock " << lock;
            // The truth moves by 0.004 rad a step; the filter recovers a path as smooth.
            EXPECT_LT(largest_step(out), T(0.02)) << to_string(o) << " lock " << lock;
        }
    }
}

TYPED_TEST(EulerFilterTest, InPlaceEmptyAndFirstSample) {
    using T = TypeParam;
    std::vector<EulerAngles<T>> none;
    euler_filter<T>(none, none);  // no-op
    const T d = std::numbers::pi_v<T> / 180;
    std::vector<EulerAngles<T>> v{{{170 * d, 0, 0}, intrinsic::ZYX},
                                  {{-175 * d, 0, 0}, intrinsic::ZYX},
                                  {{-160 * d, 0, 0}, intrinsic::ZYX}};
    euler_filter<T>(v, v);
    EXPECT_EQ(v[0].angles[0], 170 * d);
    EXPECT_NEAR(v[1].angles[0], 185 * d, 16 * eps<T>);
    EXPECT_NEAR(v[2].angles[0], 200 * d, 16 * eps<T>);
}
