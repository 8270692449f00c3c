// The batch conversions and interpolations (matrix ↔ quaternion, Euler in all 24 conventions,
// rotation vectors, axis–angle, slerp, angular distance, AoS ↔ SoA) on every SIMD target
// compiled and supported here, both accuracy variants, every length from 0 to past 3 × the
// widest vector, unaligned spans: each element against the scalar function, within the bound
// orient/batch.hpp states. The largest error seen per operation is printed.
#include <orient/batch.hpp>
#include <orient/euler.hpp>
#include <orient/interpolate.hpp>
#include <orient/rotation_matrix.hpp>

#include <hwy/targets.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "support/support.hpp"

using namespace orient;
using orient::test::eps;

namespace {

// k arrays of n elements, used from offset 1 of n + 2 so that no vector width aligns them,
// with guard values before and after.
template <class T>
struct Arrays {
    static constexpr T guard = T(-7.25);
    std::vector<std::vector<T>> a;
    std::size_t n;
    Arrays(unsigned k, std::size_t count) : a(k, std::vector<T>(count + 2, guard)), n(count) {}
    T& operator()(unsigned k, std::size_t i) { return a[k][i + 1]; }
    T operator()(unsigned k, std::size_t i) const { return a[k][i + 1]; }
    std::span<T> s(unsigned k) { return std::span(a[k]).subspan(1, n); }
    std::span<const T> cs(unsigned k) const { return std::span<const T>(a[k]).subspan(1, n); }
    batch::Quats<T> q(unsigned k0 = 0) { return {s(k0), s(k0 + 1), s(k0 + 2), s(k0 + 3)}; }
    batch::ConstQuats<T> cq(unsigned k0 = 0) const { return {cs(k0), cs(k0 + 1), cs(k0 + 2), cs(k0 + 3)}; }
    batch::Vecs<T> v(unsigned k0 = 0) { return {s(k0), s(k0 + 1), s(k0 + 2)}; }
    batch::ConstVecs<T> cv(unsigned k0 = 0) const { return {cs(k0), cs(k0 + 1), cs(k0 + 2)}; }
    Quat<T> quat(std::size_t i, unsigned k0 = 0) const {
        return Quat<T>::from_xyzw((*this)(k0, i), (*this)(k0 + 1, i), (*this)(k0 + 2, i), (*this)(k0 + 3, i));
    }
    void set(std::size_t i, const Quat<T>& q, unsigned k0 = 0) {
        (*this)(k0, i) = q.x, (*this)(k0 + 1, i) = q.y, (*this)(k0 + 2, i) = q.z, (*this)(k0 + 3, i) = q.w;
    }
    bool guards_intact() const {
        for (const auto& v : a)
            if (v.front() != guard || v.back() != guard) return false;
        return true;
    }
};

// The largest error seen per check, in units of ε of T (relative to max(1, |reference|)).
std::map<std::string, double>& worst() {
    static std::map<std::string, double> w;
    return w;
}

template <class T>
void expect_near(const std::string& what, T got, T want, double bound, std::size_t i) {
    const double err =
        std::fabs(double(got) - double(want)) / (double(eps<T>) * std::max(1.0, std::fabs(double(want))));
    double& w = worst()[what];
    if (err > w || std::isnan(err)) w = std::isnan(err) ? 1e300 : err;
    EXPECT_LE(err, bound) << what << " element " << i << ": got " << got << ", scalar " << want;
}

template <class T>
void expect_quat_near(const std::string& what, const Quat<T>& got, const Quat<T>& want, double bound, std::size_t i) {
    expect_near(what, got.x, want.x, bound, i), expect_near(what, got.y, want.y, bound, i);
    expect_near(what, got.z, want.z, bound, i), expect_near(what, got.w, want.w, bound, i);
}

// Unit quaternions: random, plus the identity, half turns (w = 0) and near-identities.
template <class T>
Quat<T> sample_quat(test::Random& rng, std::size_t i) {
    switch (i % 11) {
        case 3: return Quat<T>::identity();
        case 7:
            return normalize(
                Quat<T>::from_xyzw(T(rng.uniform(-1, 1)), T(rng.uniform(-1, 1)), T(rng.uniform(-1, 1)), T(0)));
        case 9:
            return normalize(Quat<T>::from_xyzw(T(rng.uniform(-1e-4, 1e-4)), T(rng.uniform(-1e-4, 1e-4)), T(0), T(1)));
        default: return rng.unit_quat<T>();
    }
}

template <class T>
void check(test::Random& rng, std::size_t n, batch::Accuracy acc, const std::string& where) {
    const bool fast = acc == batch::Accuracy::fast && sizeof(T) == 4;
    const std::string tag = std::string(sizeof(T) == 4 ? "float" : "double") + (fast ? " fast" : " accurate");
    // The bounds of orient/batch.hpp, in ε of T relative to max(1, |value|). Accurate float
    // computes in double and rounds once: 1 ulp.
    const bool accurate_float = sizeof(T) == 4 && !fast;
    const double conv = accurate_float ? 1.0 : 6.0;
    const double angle_bound = accurate_float ? 1.0 : 8.0;
    const double distance_bound = angle_bound;
    SCOPED_TRACE(where + " " + tag + " n=" + std::to_string(n));

    Arrays<T> q(8, n);  // two sets of unit quaternions
    for (std::size_t i = 0; i < n; ++i) q.set(i, sample_quat<T>(rng, i)), q.set(i, rng.unit_quat<T>(), 4);

    {  // quaternion → matrix → quaternion
        Arrays<T> m(9, n), back(4, n);
        batch::Mats<T> ms;
        for (unsigned k = 0; k < 9; ++k) ms.m[k] = m.s(k);
        batch::to_matrix(q.cq(), ms, acc);
        for (std::size_t i = 0; i < n; ++i) {
            const Mat3<T> r = to_matrix(q.quat(i));
            for (unsigned k = 0; k < 9; ++k) expect_near(tag + " to_matrix", m(k, i), r.data[k], conv, i);
        }
        batch::to_quat(batch::ConstMats<T>(ms), back.q(), acc);
        for (std::size_t i = 0; i < n; ++i) {
            Mat3<T> r;
            for (unsigned k = 0; k < 9; ++k) r.data[k] = m(k, i);
            const Quat<T> want = acc == batch::Accuracy::fast ? to_quat_fast(r) : to_quat(r);
            expect_quat_near(tag + " matrix to_quat", back.quat(i), want, conv, i);
        }
        EXPECT_TRUE(m.guards_intact() && back.guards_intact());
    }
    {  // rotation vectors and axis–angle, both ways
        Arrays<T> r(3, n), o(4, n), rv(3, n), ax(4, n);
        for (std::size_t i = 0; i < n; ++i) {
            const double len = i % 13 == 5 ? 0.0 : (i % 17 == 4 ? 1e5 : rng.uniform(0, 9.5));
            const Vec3<double> u = rng.unit_vec<double>();
            r(0, i) = T(u.x * len), r(1, i) = T(u.y * len), r(2, i) = T(u.z * len);
        }
        batch::from_rotation_vector(r.cv(), o.q(), acc);
        for (std::size_t i = 0; i < n; ++i)
            expect_quat_near(tag + " from_rotation_vector", o.quat(i),
                             to_quat(RotationVector<T>{{r(0, i), r(1, i), r(2, i)}}), conv, i);
        batch::to_rotation_vector(q.cq(), rv.v(), acc);
        for (std::size_t i = 0; i < n; ++i) {
            const Vec3<T> want = to_rotation_vector(q.quat(i)).vector;
            expect_near(tag + " to_rotation_vector", rv(0, i), want.x, angle_bound, i);
            expect_near(tag + " to_rotation_vector", rv(1, i), want.y, angle_bound, i);
            expect_near(tag + " to_rotation_vector", rv(2, i), want.z, angle_bound, i);
        }
        batch::to_axis_angle(q.cq(), ax.v(), ax.s(3), acc);
        for (std::size_t i = 0; i < n; ++i) {
            const AxisAngle<T> want = to_axis_angle(q.quat(i));
            expect_near(tag + " to_axis_angle", ax(0, i), want.axis.x, conv, i);
            expect_near(tag + " to_axis_angle", ax(1, i), want.axis.y, conv, i);
            expect_near(tag + " to_axis_angle", ax(2, i), want.axis.z, conv, i);
            expect_near(tag + " to_axis_angle", ax(3, i), want.angle, angle_bound, i);
        }
        Arrays<T> back(4, n);
        batch::from_axis_angle(ax.cv(), ax.cs(3), back.q(), acc);
        for (std::size_t i = 0; i < n; ++i) {
            const AxisAngle<T> aa{{ax(0, i), ax(1, i), ax(2, i)}, ax(3, i)};
            expect_quat_near(tag + " from_axis_angle", back.quat(i), to_quat(aa), conv, i);
        }
    }
    {  // Euler, every convention: random angles, angles at the lock, one beyond the sine's range
        for (const EulerOrder order : euler_order::all) {
            Arrays<T> e(3, n), o(4, n), back(3, n), lock(1, n);
            for (std::size_t i = 0; i < n; ++i) {
                const auto ang = rng.euler<T>(order).angles;
                for (unsigned k = 0; k < 3; ++k) e(k, i) = ang[k];
                if (i % 7 == 2) e(1, i) = order.is_proper() ? T(0) : T(std::numbers::pi / 2);
                if (i % 19 == 6) e(0, i) = T(5e4);
            }
            batch::to_quat(e.cv(), order, o.q(), acc);
            for (std::size_t i = 0; i < n; ++i) {
                const Quat<T> want = to_quat(EulerAngles<T>{{e(0, i), e(1, i), e(2, i)}, order});
                expect_quat_near(tag + " euler to_quat", o.quat(i), want, conv, i);
            }
            batch::to_euler(o.cq(), order, back.v(), lock.s(0), acc);
            for (std::size_t i = 0; i < n; ++i) {
                const EulerResult<T> want = to_euler(o.quat(i), order);
                const bool locked = lock(0, i) == T(1);
                EXPECT_TRUE(lock(0, i) == T(0) || locked) << i;
                // Near the lock the two may decide differently; each answer must then give the rotation back.
                if (locked == want.gimbal_lock) {
                    for (unsigned k = 0; k < 3; ++k)
                        expect_near(tag + " to_euler",
                                    T(want.euler.angles[k] + wrap_angle(back(k, i) - want.euler.angles[k])),
                                    want.euler.angles[k], angle_bound, i);
                } else {
                    const Quat<T> got = to_quat(EulerAngles<T>{{back(0, i), back(1, i), back(2, i)}, order});
                    EXPECT_LE(angular_distance(got, o.quat(i)), T(16) * eps<T>) << "near-lock element " << i;
                }
            }
            EXPECT_TRUE(e.guards_intact() && o.guards_intact() && back.guards_intact() && lock.guards_intact());
        }
    }
    {  // slerp, per-element and shared t; angular distance
        Arrays<T> t(1, n), o(4, n), os(4, n), dist(1, n);
        for (std::size_t i = 0; i < n; ++i) t(0, i) = T(rng.uniform(-0.25, 1.25));
        // Close pairs exercise the series branch.
        for (std::size_t i = 0; i < n; i += 5) q.set(i, normalize(q.quat(i) + T(1e-3) * q.quat(i, 4)), 4);
        batch::slerp(q.cq(), q.cq(4), t.cs(0), o.q(), acc);
        batch::angular_distance(q.cq(), q.cq(4), dist.s(0), acc);
        for (std::size_t i = 0; i < n; ++i) {
            expect_quat_near(tag + " slerp", o.quat(i), slerp(q.quat(i), q.quat(i, 4), t(0, i)), conv, i);
            expect_near(tag + " angular_distance", dist(0, i), angular_distance(q.quat(i), q.quat(i, 4)),
                        distance_bound, i);
        }
        // A shared t: polynomial weights for t in [−1, 2] (float) or [0, 1] (double), both ends
        // and between; the per-element formula outside. Extrapolation amplifies the inputs' own rounding (unit only
        // to within ε): one bound for every t outside [0, 1].
        for (const double shared : {-1.0, -0.4, 0.0, 0.375, 0.8, 1.0, 1.6, 2.0, 2.5}) {
            batch::slerp(q.cq(), q.cq(4), T(shared), os.q(), acc);
            const std::string name = tag + " slerp shared t" + (shared >= 0 && shared <= 1 ? "" : " outside [0, 1]");
            for (std::size_t i = 0; i < n; ++i)
                expect_quat_near(name, os.quat(i), slerp(q.quat(i), q.quat(i, 4), T(shared)),
                                 shared >= 0 && shared <= 1 ? conv : 12.0, i);
        }
        EXPECT_TRUE(o.guards_intact() && os.guards_intact() && dist.guards_intact());
    }
    {  // AoS ↔ SoA, exact
        std::vector<Quat<T>> aos(n + 1), back(n + 1);
        std::vector<Vec3<T>> vaos(n + 1), vback(n + 1);
        Arrays<T> soa(4, n);
        for (std::size_t i = 0; i < n; ++i) aos[i + 1] = q.quat(i), vaos[i + 1] = q.quat(i).vec();
        batch::to_soa(std::span<const Quat<T>>(aos).subspan(1), soa.q());
        for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(soa.quat(i), aos[i + 1]);
        batch::to_aos(soa.cq(), std::span(back).subspan(1));
        for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(back[i + 1], aos[i + 1]);
        batch::to_soa(std::span<const Vec3<T>>(vaos).subspan(1), soa.v());
        batch::to_aos(soa.cv(), std::span(vback).subspan(1));
        for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(vback[i + 1], vaos[i + 1]);
        EXPECT_TRUE(soa.guards_intact());
    }
}

}  // namespace

template <class T>
class BatchConvert : public ::testing::Test {};
using Types = ::testing::Types<float, double>;
TYPED_TEST_SUITE(BatchConvert, Types);

TYPED_TEST(BatchConvert, EveryTargetEveryLengthBothVariantsMatchScalar) {
    using T = TypeParam;
    test::Random rng(501);
    const std::vector<std::int64_t> list = hwy::SupportedAndGeneratedTargets();
    ASSERT_FALSE(list.empty());
    for (const std::int64_t target : list) {
        hwy::SetSupportedTargetsForTest(target);
        const std::string name = batch::target_name();
        for (const auto acc : {batch::Accuracy::accurate, batch::Accuracy::fast}) {
            for (std::size_t n = 0; n <= 3 * 16 + 2; ++n) check<T>(rng, n, acc, name);
            check<T>(rng, 700, acc, name);
        }
    }
    hwy::SetSupportedTargetsForTest(0);
    for (const auto& [what, err] : worst())
        std::printf("[orient] batch %-32s largest error %.2f eps\n", what.c_str(), err);
    worst().clear();
}

TYPED_TEST(BatchConvert, ForcedScalarPathIsTheScalarFunctions) {
    using T = TypeParam;
    test::Random rng(502);
    batch::set_kernels(batch::Kernels::scalar);
    const std::size_t n = 41;
    Arrays<T> q(4, n), e(3, n), s(4, n);
    for (std::size_t i = 0; i < n; ++i) q.set(i, rng.unit_quat<T>());
    batch::to_euler(q.cq(), intrinsic::ZXZ, e.v());
    batch::slerp(q.cq(), q.cq(), T(0.5), s.q());
    for (std::size_t i = 0; i < n; ++i) {
        const EulerResult<T> want = to_euler(q.quat(i), intrinsic::ZXZ);
        for (unsigned k = 0; k < 3; ++k) EXPECT_EQ(e(k, i), want.euler.angles[k]);
        EXPECT_EQ(s.quat(i), slerp(q.quat(i), q.quat(i), T(0.5)));
    }
    batch::set_kernels(batch::Kernels::best);
}

TYPED_TEST(BatchConvert, NaNLanesGiveNaNAndLeaveTheOthersAlone) {
    using T = TypeParam;
    test::Random rng(503);
    const std::size_t n = 45;
    for (const std::int64_t target : hwy::SupportedAndGeneratedTargets()) {
        hwy::SetSupportedTargetsForTest(target);
        SCOPED_TRACE(batch::target_name());
        Arrays<T> q(4, n), e(3, n), s(4, n), d(1, n);
        for (std::size_t i = 0; i < n; ++i) q.set(i, rng.unit_quat<T>());
        q(1, 9) = std::numeric_limits<T>::quiet_NaN();
        batch::to_euler(q.cq(), intrinsic::XYZ, e.v());
        batch::slerp(q.cq(), q.cq(), T(0.25), s.q());
        batch::angular_distance(q.cq(), q.cq(), d.s(0));
        for (std::size_t i = 0; i < n; ++i) {
            const bool nan = i == 9;
            EXPECT_EQ(std::isnan(e(0, i)) || std::isnan(e(1, i)) || std::isnan(e(2, i)), nan) << i;
            EXPECT_EQ(std::isnan(s(0, i)), nan) << i;
            EXPECT_EQ(std::isnan(d(0, i)), nan) << i;
        }
    }
    hwy::SetSupportedTargetsForTest(0);
}

TYPED_TEST(BatchConvert, InRangeDataStaysOnTheSimdPathOutOfRangeLanesFallBack) {
    // A kernel that silently sent everything to the scalar path would pass every accuracy test;
    // this one checks that it does not (a double sine computing its coefficients at run time
    // once did exactly that, unnoticed until the instruction counts).
    using T = TypeParam;
    test::Random rng(504);
    const std::size_t n = 200;
    for (const std::int64_t target : hwy::SupportedAndGeneratedTargets()) {
        hwy::SetSupportedTargetsForTest(target);
        SCOPED_TRACE(batch::target_name());
        for (const auto acc : {batch::Accuracy::accurate, batch::Accuracy::fast}) {
            Arrays<T> q(8, n), e(3, n), o(4, n), t(1, n), r(3, n);
            for (std::size_t i = 0; i < n; ++i) {
                q.set(i, rng.unit_quat<T>()), q.set(i, rng.unit_quat<T>(), 4);
                const auto ang = rng.euler<T>(intrinsic::ZXZ).angles;
                for (unsigned k = 0; k < 3; ++k) e(k, i) = ang[k], r(k, i) = T(rng.uniform(-3, 3));
                t(0, i) = T(rng.uniform(-0.25, 1.25));
            }
            batch::to_quat(e.cv(), intrinsic::ZXZ, o.q(), acc);
            EXPECT_EQ(batch::scalar_fallbacks(), 0u);
            batch::from_rotation_vector(r.cv(), o.q(), acc);
            EXPECT_EQ(batch::scalar_fallbacks(), 0u);
            batch::slerp(q.cq(), q.cq(4), t.cs(0), o.q(), acc);
            EXPECT_EQ(batch::scalar_fallbacks(), 0u);
            // One lane far outside the sine's range: that element, and only that one, falls back.
            e(0, 17) = T(1e9);
            batch::to_quat(e.cv(), intrinsic::ZXZ, o.q(), acc);
            EXPECT_EQ(batch::scalar_fallbacks(), 1u);
            EXPECT_EQ(o.quat(17), to_quat(EulerAngles<T>{{e(0, 17), e(1, 17), e(2, 17)}, intrinsic::ZXZ}));
        }
    }
    hwy::SetSupportedTargetsForTest(0);
}
