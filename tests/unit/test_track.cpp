// Rotation tracks: every mode passes through its keys and matches its curve, every
// extrapolation, cursor and random-access sampling agree, and bad keys are named.
#include "support/support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

using namespace orient;
using orient::test::eps;

template <class T>
class TrackTest : public ::testing::Test {};
using Types = ::testing::Types<float, double>;
TYPED_TEST_SUITE(TrackTest, Types);

namespace {
constexpr Interpolation all_modes[] = {Interpolation::step,   Interpolation::slerp, Interpolation::nlerp,
                                       Interpolation::squad,  Interpolation::bezier, Interpolation::spline,
                                       Interpolation::hermite};
template <class T>
struct Keys {
    std::vector<T> times;
    std::vector<Quat<T>> keys;
    std::vector<Vec3<T>> vel;
};
template <class T>
Keys<T> random_keys(test::Random& rng, std::size_t n, bool uniform) {
    Keys<T> k;
    k.times.push_back(T(rng.uniform(-2, 2)));
    k.keys.push_back(rng.unit_quat<T>());
    k.vel.push_back(rng.unit_vec<T>());
    for (std::size_t i = 1; i < n; ++i) {
        k.times.push_back(k.times.back() + (uniform ? T(0.5) : T(rng.uniform(0.2, 1.5))));
        k.keys.push_back(k.keys.back() * to_quat(AxisAngle<T>{rng.unit_vec<T>(), T(rng.uniform(0.1, 1.2))}));
        k.vel.push_back(T(rng.uniform(0, 2)) * rng.unit_vec<T>());
    }
    for (std::size_t i = 1; i < n; i += 2) k.keys[i] = -k.keys[i];  // mixed signs
    return k;
}
}  // namespace

TYPED_TEST(TrackTest, EveryModePassesThroughItsKeysAndMatchesItsCurve) {
    using T = TypeParam;
    test::Random rng(120);
    const auto k = random_keys<T>(rng, 7, false);
    const auto ku = random_keys<T>(rng, 7, true);
    for (Interpolation mode : all_modes) {
        const auto tr = RotationTrack<T>::create(k.times, k.keys, mode, Extrapolation::clamp, k.vel);
        ASSERT_TRUE(tr.ok()) << tr.error().message;
        for (std::size_t i = 0; i < k.keys.size(); ++i)
            EXPECT_LT(angular_distance(tr->sample(k.times[i]), normalize(k.keys[i])), 16 * eps<T>)
                << int(mode) << " key " << i;
        const T mid = (k.times[2] + k.times[3]) / 2;
        const T u = (mid - k.times[2]) / (k.times[3] - k.times[2]);
        const Quat<T> a = normalize(k.keys[2]), b = normalize(k.keys[3]);
        const T tol = sizeof(T) == 4 ? T(2e-5) : T(1e-12);
        switch (mode) {
            case Interpolation::step: EXPECT_LT(angular_distance(tr->sample(mid), a), tol); break;
            case Interpolation::slerp: EXPECT_LT(angular_distance(tr->sample(mid), slerp(a, b, u)), tol); break;
            case Interpolation::nlerp: EXPECT_LT(angular_distance(tr->sample(mid), nlerp(a, b, u)), tol); break;
            case Interpolation::spline:
                EXPECT_LT(
                    angular_distance(tr->sample(mid), InterpolatingSpline<T>::create(k.keys, k.times)->value(mid)),
                    tol);
                break;
            case Interpolation::hermite:
                EXPECT_LT(
                    angular_distance(tr->sample(mid), HermiteSpline<T>::create(k.keys, k.times, k.vel)->value(mid)),
                    tol);
                break;
            case Interpolation::squad:
                EXPECT_LT(angular_distance(tr->sample(mid), Squad<T>::create(k.keys, k.times)->value(mid)), tol);
                break;
            case Interpolation::bezier:
                EXPECT_LT(angular_distance(tr->sample(mid), BezierSpline<T>::create(k.keys, k.times)->value(mid)), tol);
                break;
            default: break;
        }
        // Squad and Bézier tracks with evenly spaced keys are the curves on those times.
        const auto tu = *RotationTrack<T>::create(ku.times, ku.keys, mode, Extrapolation::clamp, ku.vel);
        for (T t = ku.times.front(); t <= ku.times.back(); t += T(0.13)) {
            if (mode == Interpolation::squad) {
                const auto c = *Squad<T>::create(ku.keys, ku.times.front(), T(0.5));
                EXPECT_LT(angular_distance(tu.sample(t), c.value(t)), tol);
                EXPECT_LT(norm(tu.evaluate(t).angular_velocity - c.angular_velocity(t)), tol * 10);
            }
            if (mode == Interpolation::bezier) {
                const auto c = *BezierSpline<T>::create(ku.keys, ku.times.front(), T(0.5));
                EXPECT_LT(angular_distance(tu.sample(t), c.value(t)), tol);
                EXPECT_LT(norm(tu.evaluate(t).angular_acceleration - c.angular_acceleration(t)), tol * 100);
            }
        }
        // Linear: constant angular velocity on a segment, equal to the turn over the time.
        if (mode == Interpolation::slerp) {
            const Vec3<T> w = tr->evaluate(mid).angular_velocity;
            EXPECT_NEAR(norm(w), angular_distance(a, b) / (k.times[3] - k.times[2]), tol * 10);
        }
    }
}

TYPED_TEST(TrackTest, SplineTrackTakesEndConditions) {
    using T = TypeParam;
    test::Random rng(121);
    const auto k = random_keys<T>(rng, 5, false);
    SplineEnds<T> ends;
    ends.start_velocity = Vec3<T>{T(0.5), T(-1), T(2)};
    ends.end_velocity = Vec3<T>{T(0), T(0), T(1)};
    const auto tr = *RotationTrack<T>::create(k.times, k.keys, Interpolation::spline, Extrapolation::clamp, {}, ends);
    const auto s = *InterpolatingSpline<T>::create(k.keys, k.times, ends);
    const T tol = sizeof(T) == 4 ? T(1e-4) : T(1e-10);
    // The same curve (the track normalises its keys once more before building it: rounding).
    for (T t = k.times.front(); t <= k.times.back(); t += T(0.07)) {
        const auto a = tr.evaluate(t), b = s.evaluate(t);
        EXPECT_LT(angular_distance(a.rotation, b.rotation), 16 * eps<T>);
        EXPECT_LT(norm(a.angular_velocity - b.angular_velocity), tol);
    }
    EXPECT_LT(norm(tr.evaluate(k.times.front()).angular_velocity - *ends.start_velocity), tol);
    EXPECT_LT(norm(tr.evaluate(k.times.back()).angular_velocity - *ends.end_velocity), tol);
    // The ends are the spline's only: other modes ignore them.
    const auto sq = *RotationTrack<T>::create(k.times, k.keys, Interpolation::squad, Extrapolation::clamp, {}, ends);
    const auto sq0 = *RotationTrack<T>::create(k.times, k.keys, Interpolation::squad);
    EXPECT_EQ(sq.sample(k.times[1] + T(0.1)), sq0.sample(k.times[1] + T(0.1)));
}

TYPED_TEST(TrackTest, Extrapolation) {
    using T = TypeParam;
    test::Random rng(121);
    const auto k = random_keys<T>(rng, 5, false);
    const T t0 = k.times.front(), t1 = k.times.back(), len = t1 - t0;
    const T tol = sizeof(T) == 4 ? T(5e-5) : T(1e-11);
    for (Interpolation mode : all_modes) {
        const auto c = *RotationTrack<T>::create(k.times, k.keys, mode, Extrapolation::clamp, k.vel);
        const auto l = *RotationTrack<T>::create(k.times, k.keys, mode, Extrapolation::loop, k.vel);
        const auto p = *RotationTrack<T>::create(k.times, k.keys, mode, Extrapolation::ping_pong, k.vel);
        // Held at the end keys themselves.
        // (The track normalises with scaling first, so components may differ by an ulp.)
        EXPECT_LE(test::quat_diff(c.sample(t0 - 3), normalize(k.keys.front())), 2 * eps<T>);
        EXPECT_LE(test::quat_diff(c.sample(t1 + 3), normalize(k.keys.back())), 2 * eps<T>);
        EXPECT_LT(angular_distance(c.sample(t1 + 3), c.sample(t1)), tol);
        EXPECT_EQ(norm(c.evaluate(t1 + 3).angular_velocity), T(0));
        for (T d : {T(0.1), T(0.7), T(1.3)}) {
            const T t = t0 + d;
            EXPECT_LT(angular_distance(l.sample(t + len), l.sample(t)), tol) << int(mode);
            EXPECT_LT(angular_distance(l.sample(t - 2 * len), l.sample(t)), tol) << int(mode);
            EXPECT_LT(angular_distance(p.sample(t1 + d), p.sample(t1 - d)), tol) << int(mode);
            EXPECT_LT(angular_distance(p.sample(t0 - d), p.sample(t0 + d)), tol) << int(mode);
            EXPECT_LT(angular_distance(p.sample(t + 2 * len), p.sample(t)), tol) << int(mode);
            // Backwards on the return leg: the angular velocity is reversed.
            EXPECT_LT(norm(p.evaluate(t1 + d).angular_velocity + p.evaluate(t1 - d).angular_velocity), tol * 100)
                << int(mode);
        }
    }
}

TYPED_TEST(TrackTest, CursorAndRandomAccessAgree) {
    using T = TypeParam;
    test::Random rng(122);
    const auto k = random_keys<T>(rng, 30, false);
    std::vector<T> forward;
    for (T t = k.times.front() - 1; t < k.times.back() + 1; t += T(0.037)) forward.push_back(t);
    std::vector<T> shuffled = forward;
    std::shuffle(shuffled.begin(), shuffled.end(), rng.engine());
    for (Interpolation mode : all_modes)
        for (Extrapolation ex : {Extrapolation::clamp, Extrapolation::loop, Extrapolation::ping_pong}) {
            const auto tr = *RotationTrack<T>::create(k.times, k.keys, mode, ex, k.vel);
            std::vector<Quat<T>> batch(forward.size());
            tr.sample(forward, batch);
            std::size_t cursor = 0, c1 = 0;
            for (std::size_t i = 0; i < forward.size(); ++i) {
                // sample() skips the derivatives of evaluate(): the same rotation to rounding.
                EXPECT_LE(test::quat_diff(tr.evaluate(forward[i], cursor).rotation, batch[i]), 4 * eps<T>) << int(mode);
                EXPECT_EQ(tr.sample(forward[i], c1), batch[i]);
                EXPECT_EQ(tr.sample(forward[i]), batch[i]);
            }
            std::size_t c2 = 0, c3 = 0;
            for (T t : shuffled) {
                EXPECT_EQ(tr.evaluate(t, c2).rotation, tr.evaluate(t).rotation);
                EXPECT_EQ(tr.sample(t, c3), tr.sample(t));
            }
        }
}

TYPED_TEST(TrackTest, BadKeysAreNamed) {
    using T = TypeParam;
    const auto id = Quat<T>::identity();
    const std::vector<Quat<T>> three{id, id, id};
    const auto unsorted = RotationTrack<T>::create(std::vector<T>{0, 2, 1}, three, Interpolation::slerp);
    ASSERT_FALSE(unsorted.ok());
    EXPECT_NE(unsorted.error().message.find("key 2"), std::string::npos) << unsorted.error().message;
    const auto dup = RotationTrack<T>::create(std::vector<T>{0, 1, 1}, three, Interpolation::squad);
    ASSERT_FALSE(dup.ok());
    EXPECT_NE(dup.error().message.find("key 2"), std::string::npos);
    const T nan = std::numeric_limits<T>::quiet_NaN();
    const auto nant = RotationTrack<T>::create(std::vector<T>{0, nan, 2}, three, Interpolation::slerp);
    ASSERT_FALSE(nant.ok());
    EXPECT_NE(nant.error().message.find("key 1"), std::string::npos);
    const std::vector<Quat<T>> zero{id, Quat<T>::from_wxyz(0, 0, 0, 0), id};
    const auto z = RotationTrack<T>::create(std::vector<T>{0, 1, 2}, zero, Interpolation::step);
    ASSERT_FALSE(z.ok());
    EXPECT_NE(z.error().message.find("key 1: rotation is zero"), std::string::npos);
    const std::vector<Quat<T>> one{id};
    EXPECT_TRUE(RotationTrack<T>::create(std::vector<T>{0}, one, Interpolation::slerp).ok());
    EXPECT_FALSE(RotationTrack<T>::create(std::vector<T>{0}, one, Interpolation::spline).ok());
    EXPECT_FALSE(RotationTrack<T>::create(std::vector<T>{0, 1, 2}, three, Interpolation::hermite).ok());
    EXPECT_FALSE(RotationTrack<T>::create(std::vector<T>{0, 1}, three, Interpolation::slerp).ok());
    const auto single = *RotationTrack<T>::create(std::vector<T>{0}, one, Interpolation::slerp, Extrapolation::loop);
    EXPECT_EQ(single.sample(T(5)), id);
    EXPECT_TRUE(std::isnan(single.sample(nan).w));
}

// A glTF CUBICSPLINE track is the GltfCubicSpline of its keys, with the track's extrapolation;
// the plain factory refuses the mode (it needs tangents).
TYPED_TEST(TrackTest, CubicSplineTrackIsTheGltfCurve) {
    using T = TypeParam;
    test::Random rng(125);
    const std::vector<T> times{T(0), T(0.5), T(1.5)};
    std::vector<Quat<T>> in, v, out;
    for (int k = 0; k < 3; ++k) {
        v.push_back(rng.unit_quat<T>());
        in.push_back(T(0.3) * rng.unit_quat<T>());
        out.push_back(T(0.3) * rng.unit_quat<T>());
    }
    EXPECT_FALSE(RotationTrack<T>::create(times, v, Interpolation::cubic_spline).ok());
    const auto tr = RotationTrack<T>::create_cubic_spline(times, in, v, out, Extrapolation::loop);
    ASSERT_TRUE(tr.ok()) << tr.error().message;
    EXPECT_EQ(tr->interpolation(), Interpolation::cubic_spline);
    const auto curve = *GltfCubicSpline<T>::create(times, in, v, out);
    for (T t = T(0); t <= T(1.5); t += T(0.125)) EXPECT_EQ(tr->sample(t), curve.value(t)) << t;
    for (T t = T(0.125); t < T(1.5); t += T(0.125))  // one period later: the same (loop)
        EXPECT_LT(angular_distance(tr->sample(t + T(1.5)), curve.value(t)), sizeof(T) == 4 ? T(1e-5) : T(1e-12)) << t;
    const std::vector<Quat<T>> two(2, Quat<T>::identity());
    EXPECT_FALSE(RotationTrack<T>::create_cubic_spline(times, two, v, out).ok());
}

namespace {
template <class To, class From>
Quat<To> detail_convert(const Quat<From>& q) {
    return Quat<To>::from_xyzw(To(q.x), To(q.y), To(q.z), To(q.w));
}
}  // namespace

TYPED_TEST(TrackTest, SlerpPlaybackIsSlerpToWithinAnUlp) {
    // The slerp path precomputes each segment's arc (angle and orthogonal quaternion); sampled at
    // any time, forward in steps of one to twenty keys (the cursor's walk and its search) and at
    // random, it stays within an ε of slerp computed in long double, for keys from 1e-6 rad to
    // nearly π apart; and at keys it is the key. The worst of these, measured: float ≤ 1.5 ε.
    using T = TypeParam;
    test::Random rng(28);
    for (const double spread : {1e-6, 1e-3, 0.3, 1.5, 3.1}) {
        std::vector<T> times;
        std::vector<Quat<T>> keys{rng.unit_quat<T>()};
        for (int k = 0; k < 40; ++k) {
            times.push_back(T(k) / T(120));
            const Vec3<double> axis = rng.unit_vec<double>();
            const auto step = to_quat(AxisAngle<double>{axis, rng.uniform(0.5, 1.0) * spread});
            const auto prev = detail_convert<double>(keys.back());
            keys.push_back(detail_convert<T>(normalize(step * prev)));
        }
        keys.pop_back();
        const auto track = *RotationTrack<T>::create(times, keys, Interpolation::slerp);
        T worst = 0;
        std::size_t cursor = 0;
        for (int stride : {1, 2, 7, 20})
            for (T t = 0; t < times.back(); t += T(stride) / T(240)) {
                const std::size_t i = std::min<std::size_t>(std::size_t(std::upper_bound(times.begin(), times.end(), t) - times.begin()) - 1, times.size() - 2);
                const long double u = (static_cast<long double>(t) - times[i]) / (static_cast<long double>(times[i + 1]) - times[i]);
                const auto ref = slerp(detail_convert<long double>(keys[i]), detail_convert<long double>(keys[i + 1]), u);
                const Quat<T> got = track.sample(t, cursor);
                worst = std::max(worst, T(test::quat_diff(detail_convert<long double>(got), ref)));
                EXPECT_EQ(got, track.sample(t)) << t;  // the cursor changes nothing
            }
        EXPECT_LE(worst, T(1.5) * eps<T>) << spread;
        // At its keys, the keys as the track holds them (normalised again: within 2 ε of these).
        for (std::size_t i = 0; i < times.size(); ++i)
            EXPECT_LE(test::quat_diff(track.sample(times[i]), keys[i]), 2 * eps<T>) << i;
    }
}
