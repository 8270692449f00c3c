// Two-bone IK and FABRIK over arrays of chains (orient/batch/ik.hpp), compiled once per SIMD target
// (Highway foreach_target) and dispatched at run time. Lane by lane the same steps as the
// scalar solver in src/anim/ik.cpp (its comments give the maths): the interior angle by the law
// of cosines, the hinge about the bend axis, the swing of the bent chain onto the target line
// and the twist about that line towards the pole, with the same blends where a pole or plane is
// ill-conditioned. The least rotation between two directions is the half-vector form
// (1 + a·b, a × b), normalised, with π about a perpendicular for opposite directions.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "batch/ik_kernels.cpp"
#include <hwy/foreach_target.h>  // must come before highway.h
#include <hwy/highway.h>

#include <orient/batch/ik.hpp>

#include "batch/driver-inl.h"  // the quaternion arithmetic shared with the batch kernels

#include <algorithm>
#include <cstring>
#include <limits>
#include <optional>
#include <vector>

#include <hwy/aligned_allocator.h>

HWY_BEFORE_NAMESPACE();
namespace orient::anim::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;
namespace hb = orient::batch::HWY_NAMESPACE;

using D = hn::ScalableTag<float>;
using VF = hn::Vec<D>;
using M = hn::Mask<D>;

struct V3 {
    VF x, y, z;
};

HWY_INLINE V3 Add(const V3& a, const V3& b) { return {hn::Add(a.x, b.x), hn::Add(a.y, b.y), hn::Add(a.z, b.z)}; }
HWY_INLINE V3 Sub(const V3& a, const V3& b) { return {hn::Sub(a.x, b.x), hn::Sub(a.y, b.y), hn::Sub(a.z, b.z)}; }
HWY_INLINE V3 Scale(VF s, const V3& a) { return {hn::Mul(s, a.x), hn::Mul(s, a.y), hn::Mul(s, a.z)}; }
HWY_INLINE VF Dot(const V3& a, const V3& b) { return hn::MulAdd(a.z, b.z, hn::MulAdd(a.y, b.y, hn::Mul(a.x, b.x))); }
HWY_INLINE V3 Cross(const V3& a, const V3& b) {
    return {hn::MulSub(a.y, b.z, hn::Mul(a.z, b.y)), hn::MulSub(a.z, b.x, hn::Mul(a.x, b.z)),
            hn::MulSub(a.x, b.y, hn::Mul(a.y, b.x))};
}
HWY_INLINE VF Norm(const V3& a) { return hn::Sqrt(Dot(a, a)); }
HWY_INLINE V3 Select(M m, const V3& a, const V3& b) {
    return {hn::IfThenElse(m, a.x, b.x), hn::IfThenElse(m, a.y, b.y), hn::IfThenElse(m, a.z, b.z)};
}
HWY_INLINE hb::Q<D> Select(M m, const hb::Q<D>& a, const hb::Q<D>& b) {
    return {hn::IfThenElse(m, a.x, b.x), hn::IfThenElse(m, a.y, b.y), hn::IfThenElse(m, a.z, b.z),
            hn::IfThenElse(m, a.w, b.w)};
}
HWY_INLINE V3 Rotate(const hb::Q<D>& q, const V3& v) {
    const D d;
    VF r[3];
    hb::RotateVector(d, q.x, q.y, q.z, q.w, v.x, v.y, v.z, r);
    return {r[0], r[1], r[2]};
}
// v / s where s > 0, else 0.
HWY_INLINE V3 DivideOrZero(const V3& v, VF s) {
    const D d;
    const auto ok = hn::Gt(s, hn::Zero(d));
    const VF inv = hn::IfThenElseZero(ok, hn::Div(hn::Set(d, 1.0f), hn::IfThenElse(ok, s, hn::Set(d, 1.0f))));
    return Scale(inv, v);
}
HWY_INLINE V3 PerpendicularPart(const V3& v, const V3& axis) { return Sub(v, Scale(Dot(v, axis), axis)); }
// A unit vector perpendicular to unit v: v × the coordinate axis least aligned with it.
HWY_INLINE V3 AnyPerpendicular(const V3& v) {
    const D d;
    const VF ax = hn::Abs(v.x), ay = hn::Abs(v.y), az = hn::Abs(v.z), one = hn::Set(d, 1.0f), zero = hn::Zero(d);
    const M use_x = hn::And(hn::Le(ax, ay), hn::Le(ax, az)), use_y = hn::AndNot(use_x, hn::Le(ay, az));
    const V3 e{hn::IfThenElse(use_x, one, zero), hn::IfThenElse(use_y, one, zero),
               hn::IfThenElse(hn::Or(use_x, use_y), zero, one)};
    const V3 p = Cross(v, e);
    return DivideOrZero(p, Norm(p));
}
// The rotation by `angle` (|angle| ≤ π) about unit `axis`.
HWY_INLINE hb::Q<D> About(const V3& axis, VF angle) {
    const D d;
    VF s, c;
    hb::SinCosHalfTurn(d, hn::Mul(angle, hn::Set(d, 0.5f)), s, c);
    return {hn::Mul(s, axis.x), hn::Mul(s, axis.y), hn::Mul(s, axis.z), c};
}
HWY_INLINE hb::Q<D> Normalize(const hb::Q<D>& q) {
    const D d;
    return hb::Scale<D>(hb::InvNorm4(d, q.x, q.y, q.z, q.w), q);
}
// The least rotation taking the direction of a onto the direction of b (both non-zero).
HWY_INLINE hb::Q<D> FromTwoVectors(const V3& a, const V3& b) {
    const D d;
    const V3 an = DivideOrZero(a, Norm(a)), bn = DivideOrZero(b, Norm(b));
    const VF w = hn::Add(hn::Set(d, 1.0f), Dot(an, bn));
    const V3 v = Cross(an, bn);
    const M opposite = hn::Le(w, hn::Set(d, 8 * std::numeric_limits<float>::epsilon()));
    const V3 p = AnyPerpendicular(an);
    const hb::Q<D> q{hn::IfThenElse(opposite, p.x, v.x), hn::IfThenElse(opposite, p.y, v.y),
                     hn::IfThenElse(opposite, p.z, v.z), hn::IfThenElseZero(hn::Not(opposite), w)};
    return Normalize(q);
}
HWY_INLINE VF SignedAngle(const V3& from, const V3& to, const V3& axis) {
    const D d;
    return hb::Atan2(d, Dot(Cross(from, to), axis), Dot(from, to));
}
// As the scalar `conditioned`: strong (its length the sine) blended into the unit fallback.
HWY_INLINE V3 Conditioned(const V3& strong, VF sine, const V3& fallback) {
    const D d;
    const VF s0 = hn::Set(d, 0.01f), one = hn::Set(d, 1.0f);
    return Add(Scale(hn::Div(one, hn::Max(sine, s0)), strong),
               Scale(hn::Sub(one, hn::Min(hn::Div(sine, s0), one)), fallback));
}
// slerp(identity, q, w) for w in [0, 1): the angle scaled along the same axis.
HWY_INLINE hb::Q<D> Weighted(hb::Q<D> q, VF weight) {
    const D d;
    const M flip = hn::Lt(q.w, hn::Zero(d));
    q = Select(flip, hb::Q<D>{hn::Neg(q.x), hn::Neg(q.y), hn::Neg(q.z), hn::Neg(q.w)}, q);
    const V3 v{q.x, q.y, q.z};
    const VF vn = Norm(v);
    const VF half = hb::Atan2Positive(d, vn, q.w);  // half the angle, in [0, π/2]
    VF s, c;
    hb::SinCosHalfTurn(d, hn::Mul(weight, half), s, c);
    const V3 r = Scale(s, DivideOrZero(v, vn));
    return {r.x, r.y, r.z, c};
}

struct Lanes {
    V3 a, b, c, t, pole;
};
struct Answer {
    hb::Q<D> root, mid;
    V3 mid_position, end_position;
    VF error;
    M reachable, ill;
};

HWY_INLINE Answer SolveLanes(const Lanes& in, bool has_pole, float soften_in, float weight_in) {
    const D d;
    const VF zero = hn::Zero(d), one = hn::Set(d, 1.0f);
    constexpr float eps = std::numeric_limits<float>::epsilon();
    const V3 ab = Sub(in.b, in.a), bc = Sub(in.c, in.b);
    const VF l1 = Norm(ab), l2 = Norm(bc);
    const VF reach = hn::Add(l1, l2), shortest = hn::Abs(hn::Sub(l1, l2));
    const VF tiny = hn::Mul(hn::Set(d, 16 * eps), reach);
    const V3 at = Sub(in.t, in.a);
    const VF dt = Norm(at);
    const V3 ac = Sub(in.c, in.a);
    const VF dc = Norm(ac);
    const V3 u = Select(hn::Gt(dt, tiny), DivideOrZero(at, dt),
                        Select(hn::Gt(dc, tiny), DivideOrZero(ac, dc), DivideOrZero(ab, l1)));
    Answer s;
    s.reachable = hn::And(hn::Le(dt, hn::Mul(reach, hn::Set(d, 1 + 8 * eps))),
                          hn::Ge(hn::MulAdd(hn::Set(d, 8 * eps), reach, dt), shortest));
    VF dist = dt;
    const float soften = std::clamp(soften_in, 0.0f, 1.0f);
    if (soften < 1.0f) {
        const VF start = hn::Mul(hn::Set(d, soften), reach), zone = hn::Sub(reach, start);
        const VF soft = hn::Sub(start, hn::Mul(zone, hn::Expm1(d, hn::Neg(hn::Div(hn::Sub(dist, start), zone)))));
        dist = hn::IfThenElse(hn::Gt(dist, start), soft, dist);
    }
    dist = hn::Min(hn::Max(dist, shortest), reach);

    const V3 e = DivideOrZero(ab, l1);
    const V3 n = Cross(ab, bc);
    const VF nn = Norm(n);
    const M straight = hn::Not(hn::Gt(nn, hn::Mul(hn::Set(d, 1000 * eps), hn::Mul(l1, l2))));
    const V3 axis = Select(straight, AnyPerpendicular(e), DivideOrZero(n, nn));
    s.ill = has_pole ? hn::Lt(one, zero) : straight;

    const VF current = hb::Atan2(d, nn, hn::Neg(Dot(ab, bc)));
    // The wanted interior angle by the half-angle form (as the scalar interior_angle).
    const VF half = hn::Set(d, 0.5f);
    const VF sp = hn::Mul(half, hn::Add(hn::Add(l1, l2), dist));
    const VF ta = hn::Max(hn::Mul(half, hn::Add(hn::Sub(l2, l1), dist)), zero);
    const VF tb = hn::Max(hn::Mul(half, hn::Add(hn::Sub(l1, l2), dist)), zero);
    const VF tc = hn::Max(hn::Mul(half, hn::Sub(reach, dist)), zero);
    const VF interior =
        hn::Mul(hn::Set(d, 2.0f), hb::Atan2Positive(d, hn::Sqrt(hn::Mul(ta, tb)), hn::Sqrt(hn::Mul(sp, tc))));
    const float weight = std::clamp(weight_in, 0.0f, 1.0f);
    const hb::Q<D> hinge = About(axis, hn::Mul(hn::Sub(current, interior), hn::Set(d, weight)));
    const V3 bent = Add(ab, Rotate(hinge, bc));

    const VF bent_length = Norm(bent);
    const hb::Q<D> identity{zero, zero, zero, one};
    const hb::Q<D> swing = Select(hn::Gt(bent_length, tiny), FromTwoVectors(bent, u), identity);
    const V3 swung_axis = Rotate(swing, axis);
    const V3 plane = PerpendicularPart(axis, u);
    const VF plane_sine = Norm(plane);
    V3 wanted = Conditioned(plane, plane_sine, swung_axis);
    M weak = hn::Lt(plane_sine, hn::Set(d, 0.01f));
    if (has_pole) {
        const V3 p = Sub(in.pole, in.a);
        const V3 pole_axis = DivideOrZero(Cross(PerpendicularPart(p, u), u), Norm(p));
        const VF pole_sine = Norm(pole_axis);
        wanted = Conditioned(pole_axis, pole_sine, Scale(hn::Div(one, hn::Max(Norm(wanted), hn::Set(d, eps))), wanted));
        weak = hn::Lt(pole_sine, hn::Set(d, 0.01f));
    }
    s.ill = hn::Or(s.ill, weak);
    hb::Q<D> chain = Normalize(hb::Mul<D>(About(u, SignedAngle(swung_axis, PerpendicularPart(wanted, u), u)), swing));
    if (weight <= 0.0f) {
        chain = identity;
    } else if (weight < 1.0f) {
        chain = Weighted(chain, hn::Set(d, weight));
    }
    s.root = chain;
    s.mid = hinge;
    s.mid_position = Add(in.a, Rotate(chain, ab));
    s.end_position = Add(s.mid_position, Rotate(chain, Rotate(hinge, bc)));
    s.error = Norm(Sub(s.end_position, in.t));

    // Degenerate or non-finite lanes: identities, the current distance, both flags as the
    // scalar solver sets them.
    auto finite = hn::And(hn::Gt(l1, zero), hn::Gt(l2, zero));
    const V3* points[] = {&in.a, &in.b, &in.c, &in.t, &in.pole};
    for (std::size_t k = 0; k < (has_pole ? 5u : 4u); ++k)
        finite = hn::And(finite, hn::IsFinite(hn::Add(hn::Add(points[k]->x, points[k]->y), points[k]->z)));
    finite = hn::And(finite, hn::IsFinite(hn::Add(l1, l2)));
    const VF current_error = Norm(Sub(in.c, in.t));
    s.root = Select(finite, s.root, identity);
    s.mid = Select(finite, s.mid, identity);
    s.mid_position = Select(finite, s.mid_position, in.b);
    s.end_position = Select(finite, s.end_position, in.c);
    s.error = hn::IfThenElse(
        finite, s.error,
        hn::IfThenElse(hn::IsFinite(current_error), current_error, hn::Set(d, std::numeric_limits<float>::infinity())));
    s.reachable = hn::And(s.reachable, finite);
    s.ill = hn::Or(s.ill, hn::Not(finite));
    return s;
}

void SolveTwoBone(const TwoBoneBatch& batch) {
    const D d;
    const std::size_t N = hn::Lanes(d);
    const bool has_pole = batch.pole[0] != nullptr;
    HWY_ALIGN float tail_in[15][hn::MaxLanes(d)];
    HWY_ALIGN float tail_out[17][hn::MaxLanes(d)];
    HWY_ALIGN std::int32_t tail_flags[hn::MaxLanes(d)];
    const float* const* inputs[] = {batch.root, batch.mid, batch.end, batch.target, batch.pole};
    for (std::size_t i = 0; i < batch.count; i += N) {
        const std::size_t lanes = std::min(N, batch.count - i);
        const bool full = lanes == N;
        // A short last vector: its lanes copied, the rest repeating the last chain.
        const auto load = [&](std::size_t point, int axis) {
            const float* p = inputs[point][axis];
            if (full) return hn::LoadU(d, p + i);
            float* buffer = tail_in[point * 3 + std::size_t(axis)];
            for (std::size_t k = 0; k < N; ++k) buffer[k] = p[i + std::min(k, lanes - 1)];
            return hn::Load(d, buffer);
        };
        Lanes in;
        V3* points[] = {&in.a, &in.b, &in.c, &in.t, &in.pole};
        for (std::size_t k = 0; k < 5; ++k) {
            if (k == 4 && !has_pole) {
                in.pole = in.a;
                continue;
            }
            *points[k] = {load(k, 0), load(k, 1), load(k, 2)};
        }
        const Answer s = SolveLanes(in, has_pole, batch.soften, batch.weight);
        const VF outs[17] = {s.root.x,         s.root.y,         s.root.z,         s.root.w,         s.mid.x,
                             s.mid.y,          s.mid.z,          s.mid.w,          s.mid_position.x, s.mid_position.y,
                             s.mid_position.z, s.end_position.x, s.end_position.y, s.end_position.z, s.error,
                             hn::Zero(d),      hn::Zero(d)};
        float* const targets[15] = {batch.root_rotation[0], batch.root_rotation[1], batch.root_rotation[2],
                                    batch.root_rotation[3], batch.mid_rotation[0],  batch.mid_rotation[1],
                                    batch.mid_rotation[2],  batch.mid_rotation[3],  batch.mid_out[0],
                                    batch.mid_out[1],       batch.mid_out[2],       batch.end_out[0],
                                    batch.end_out[1],       batch.end_out[2],       batch.error};
        for (std::size_t k = 0; k < 15; ++k) {
            if (!targets[k]) continue;
            if (full) {
                hn::StoreU(outs[k], d, targets[k] + i);
            } else {
                hn::Store(outs[k], d, tail_out[k]);
                std::memcpy(targets[k] + i, tail_out[k], lanes * sizeof(float));
            }
        }
        if (batch.flags) {
            const hn::RebindToSigned<D> di;
            const auto bits = hn::Or(hn::IfThenElseZero(hn::RebindMask(di, s.reachable), hn::Set(di, 1)),
                                     hn::IfThenElseZero(hn::RebindMask(di, s.ill), hn::Set(di, 2)));
            hn::Store(bits, di, tail_flags);
            for (std::size_t k = 0; k < lanes; ++k) batch.flags[i + k] = std::uint8_t(tail_flags[k]);
        }
    }
}

// ---- FABRIK over a batch of characters --------------------------------------------------------

HWY_INLINE hb::Q<D> Conj(const hb::Q<D>& q) { return {hn::Neg(q.x), hn::Neg(q.y), hn::Neg(q.z), q.w}; }

// A limit's constants as the scalar limit_parts makes them (the reference, the twist axis and
// the two swing axes), kept as plain floats (vectors in a std::vector would not be aligned for
// the wider targets) and broadcast where used.
struct LimitConstants {
    Quat<float> reference;
    Vec3<float> axis, e1, e2;
    float swing_1, swing_2, twist_min, twist_max;
};

struct Limit {
    hb::Q<D> reference;
    V3 axis, e1, e2;
    float swing_1, swing_2, twist_min, twist_max;
};

LimitConstants MakeLimitConstants(const SwingTwistLimit<float>& l) {
    const Vec3<float> a = l.twist_axis / norm(l.twist_axis);
    Vec3<float> e1 = l.swing_axis - dot(l.swing_axis, a) * a;
    if (!(norm(e1) > 0.01f)) {
        const float ax = std::abs(a.x), ay = std::abs(a.y), az = std::abs(a.z);
        const Vec3<float> e =
            ax <= ay && ax <= az ? Vec3<float>{1, 0, 0} : (ay <= az ? Vec3<float>{0, 1, 0} : Vec3<float>{0, 0, 1});
        e1 = cross(a, e);
    }
    e1 = e1 / norm(e1);
    return {normalize(l.reference),    a,           e1,         cross(a, e1), std::max(l.swing_1, 0.0f),
            std::max(l.swing_2, 0.0f), l.twist_min, l.twist_max};
}

HWY_INLINE Limit Broadcast(const LimitConstants& c) {
    const D d;
    const auto v = [&](const Vec3<float>& x) { return V3{hn::Set(d, x.x), hn::Set(d, x.y), hn::Set(d, x.z)}; };
    return {
        {hn::Set(d, c.reference.x), hn::Set(d, c.reference.y), hn::Set(d, c.reference.z), hn::Set(d, c.reference.w)},
        v(c.axis),
        v(c.e1),
        v(c.e2),
        c.swing_1,
        c.swing_2,
        c.twist_min,
        c.twist_max};
}

// The scalar `clamp` lane by lane: the swing (a rotation vector on e1, e2) scaled back to the
// cone's edge, the twist clamped; lanes inside keep their rotation.
HWY_INLINE hb::Q<D> ClampLimit(const Limit& l, const hb::Q<D>& q) {
    const D d;
    const VF zero = hn::Zero(d), one = hn::Set(d, 1.0f), two = hn::Set(d, 2.0f), half = hn::Set(d, 0.5f);
    const hb::Q<D> r = hb::Mul<D>(Conj(l.reference), q);
    // The twist: r's projection onto the rotations about the axis, w ≥ 0 (identity where r
    // turns the axis by π).
    const VF p = Dot(V3{r.x, r.y, r.z}, l.axis);
    const VF tn = hn::Sqrt(hn::MulAdd(r.w, r.w, hn::Mul(p, p)));
    const auto defined = hn::Gt(tn, hn::Set(d, 1e-6f));
    const VF flip = hn::IfThenElse(hn::Lt(r.w, zero), hn::Neg(one), one);
    const VF tw = hn::IfThenElse(defined, hn::Div(hn::Mul(flip, r.w), tn), one);
    const VF tp = hn::IfThenElseZero(defined, hn::Div(hn::Mul(flip, p), hn::IfThenElse(defined, tn, one)));
    const hb::Q<D> twist{hn::Mul(tp, l.axis.x), hn::Mul(tp, l.axis.y), hn::Mul(tp, l.axis.z), tw};
    hb::Q<D> swing = hb::Mul<D>(r, Conj(twist));
    const VF sflip = hn::IfThenElse(hn::Lt(swing.w, zero), hn::Neg(one), one);
    const V3 sv = Scale(sflip, V3{swing.x, swing.y, swing.z});
    const VF sw = hn::Mul(sflip, swing.w);
    const VF svn = Norm(sv);
    const VF angle = hn::Mul(two, hb::Atan2Positive(d, svn, sw));
    const V3 dir = DivideOrZero(sv, svn);
    VF s1 = hn::Mul(angle, Dot(dir, l.e1)), s2 = hn::Mul(angle, Dot(dir, l.e2));
    const VF tau = hn::Mul(two, hb::Atan2(d, tp, tw));
    auto outside = hn::Or(hn::Gt(tau, hn::Set(d, l.twist_max)), hn::Lt(tau, hn::Set(d, l.twist_min)));
    if (l.swing_1 == 0.0f) outside = hn::Or(outside, hn::Ne(s1, zero)), s1 = zero;
    if (l.swing_2 == 0.0f) outside = hn::Or(outside, hn::Ne(s2, zero)), s2 = zero;
    VF r2 = zero;
    if (l.swing_1 > 0.0f) r2 = hn::MulAdd(hn::Div(s1, hn::Set(d, l.swing_1)), hn::Div(s1, hn::Set(d, l.swing_1)), r2);
    if (l.swing_2 > 0.0f) r2 = hn::MulAdd(hn::Div(s2, hn::Set(d, l.swing_2)), hn::Div(s2, hn::Set(d, l.swing_2)), r2);
    const auto beyond = hn::Gt(r2, one);
    outside = hn::Or(outside, beyond);
    if (hn::AllFalse(d, outside)) return q;
    const VF k = hn::IfThenElse(beyond, hn::Div(one, hn::Sqrt(hn::IfThenElse(beyond, r2, one))), one);
    s1 = hn::Mul(s1, k), s2 = hn::Mul(s2, k);
    const VF t2 = hn::Min(hn::Max(tau, hn::Set(d, l.twist_min)), hn::Set(d, l.twist_max));
    const V3 nv = Add(Scale(s1, l.e1), Scale(s2, l.e2));
    const VF na = Norm(nv);
    VF ss, sc, ts, tc;
    hb::SinCosHalfTurn(d, hn::Mul(half, na), ss, sc);
    hb::SinCosHalfTurn(d, hn::Mul(half, t2), ts, tc);
    const V3 sa =
        Scale(hn::IfThenElseZero(hn::Gt(na, zero), hn::Div(ss, hn::IfThenElse(hn::Gt(na, zero), na, one))), nv);
    const hb::Q<D> new_swing{sa.x, sa.y, sa.z, sc};
    const hb::Q<D> new_twist{hn::Mul(ts, l.axis.x), hn::Mul(ts, l.axis.y), hn::Mul(ts, l.axis.z), tc};
    return Select(outside, Normalize(hb::Mul<D>(hb::Mul<D>(l.reference, new_swing), new_twist)), q);
}

void SolveFabrik(const ChainBatch& b) {
    const D d;
    const std::size_t N = hn::Lanes(d), n = b.joints, count = b.count;
    if (n == 0 || count == 0) return;
    const VF zero = hn::Zero(d), one = hn::Set(d, 1.0f);
    std::vector<Vec3<float>> o(n + 1);
    std::vector<float> length(n);
    float reach = 0;
    for (std::size_t j = 0; j <= n; ++j) o[j] = {b.offsets[3 * j], b.offsets[3 * j + 1], b.offsets[3 * j + 2]};
    for (std::size_t j = 0; j < n; ++j) reach += length[j] = norm(o[j + 1]);
    std::vector<std::optional<LimitConstants>> limits(n);
    if (b.limits)
        for (std::size_t j = 0; j < n; ++j)
            if (b.limits[j]) limits[j] = MakeLimitConstants(*b.limits[j]);
    const auto set3 = [&](const Vec3<float>& v) { return V3{hn::Set(d, v.x), hn::Set(d, v.y), hn::Set(d, v.z)}; };
    // Per vector of characters: rotations, positions x and the passes' y, in aligned scratch.
    auto scratch = hwy::AllocateAligned<float>((4 * n + 6 * (n + 1)) * N);
    float* qs = scratch.get();
    float* xs = qs + 4 * n * N;
    float* ys = xs + 3 * (n + 1) * N;
    const auto loadq = [&](std::size_t j) {
        return hb::Q<D>{hn::Load(d, qs + (4 * j) * N), hn::Load(d, qs + (4 * j + 1) * N),
                        hn::Load(d, qs + (4 * j + 2) * N), hn::Load(d, qs + (4 * j + 3) * N)};
    };
    const auto storeq = [&](std::size_t j, const hb::Q<D>& q) {
        hn::Store(q.x, d, qs + (4 * j) * N), hn::Store(q.y, d, qs + (4 * j + 1) * N);
        hn::Store(q.z, d, qs + (4 * j + 2) * N), hn::Store(q.w, d, qs + (4 * j + 3) * N);
    };
    const auto load3 = [&](const float* base, std::size_t j) {
        return V3{hn::Load(d, base + (3 * j) * N), hn::Load(d, base + (3 * j + 1) * N),
                  hn::Load(d, base + (3 * j + 2) * N)};
    };
    const auto store3 = [&](float* base, std::size_t j, const V3& v) {
        hn::Store(v.x, d, base + (3 * j) * N), hn::Store(v.y, d, base + (3 * j + 1) * N),
            hn::Store(v.z, d, base + (3 * j + 2) * N);
    };
    HWY_ALIGN float lane[hn::MaxLanes(d)];
    for (std::size_t i = 0; i < count; i += N) {
        const std::size_t lanes = std::min(N, count - i);
        // A short last vector repeats its last character in the spare lanes.
        const auto gather = [&](const float* p) {
            for (std::size_t k = 0; k < N; ++k) lane[k] = p[i + std::min(k, lanes - 1)];
            return hn::Load(d, lane);
        };
        const hb::Q<D> base = b.base_rotation[0]
            ? Normalize(hb::Q<D>{gather(b.base_rotation[0]), gather(b.base_rotation[1]), gather(b.base_rotation[2]),
                                 gather(b.base_rotation[3])})
            : hb::Q<D>{zero, zero, zero, one};
        const V3 base_t = b.base_position[0]
            ? V3{gather(b.base_position[0]), gather(b.base_position[1]), gather(b.base_position[2])}
            : V3{zero, zero, zero};
        const V3 target{gather(b.target[0]), gather(b.target[1]), gather(b.target[2])};
        for (std::size_t j = 0; j < n; ++j) {
            hb::Q<D> q = Normalize(hb::Q<D>{gather(b.rotations[0] + j * count), gather(b.rotations[1] + j * count),
                                            gather(b.rotations[2] + j * count), gather(b.rotations[3] + j * count)});
            if (limits[j]) q = ClampLimit(Broadcast(*limits[j]), q);  // every limit holds from the start
            storeq(j, q);
        }
        const auto forward_kinematics = [&] {
            hb::Q<D> w = base;
            V3 x = Add(base_t, Rotate(base, set3(o[0])));
            store3(xs, 0, x);
            for (std::size_t j = 0; j < n; ++j) {
                w = hb::Mul<D>(w, loadq(j));
                x = Add(x, Rotate(w, set3(o[j + 1])));
                store3(xs, j + 1, x);
            }
            return Norm(Sub(x, target));
        };
        VF error = forward_kinematics();
        const VF tolerance = hn::Set(d, b.tolerance * reach);
        for (std::size_t it = 0; it < b.max_iterations; ++it) {
            const auto active = hn::Gt(error, tolerance);
            if (hn::AllFalse(d, active)) break;
            // Backward from the target, then forward from the fixed root; where two points
            // coincide, along the bone as it is.
            const auto towards = [&](const V3& from, const V3& to, float len, const V3& fallback) {
                const V3 dv = Sub(to, from);
                const VF dn = Norm(dv);
                const V3 dir = Select(hn::Gt(dn, zero), DivideOrZero(dv, dn), DivideOrZero(fallback, Norm(fallback)));
                return Add(from, Scale(hn::Set(d, len), dir));
            };
            store3(ys, n, target);
            for (std::size_t j = n; j-- > 0;)
                store3(ys, j, towards(load3(ys, j + 1), load3(xs, j), length[j], Sub(load3(xs, j), load3(xs, j + 1))));
            store3(ys, 0, load3(xs, 0));
            for (std::size_t j = 0; j < n; ++j)
                store3(ys, j + 1,
                       towards(load3(ys, j), load3(ys, j + 1), length[j], Sub(load3(xs, j + 1), load3(xs, j))));
            // The positions as rotations, root first, each limited; the positions follow.
            hb::Q<D> wp = base;
            V3 x = load3(xs, 0);
            for (std::size_t j = 0; j < n; ++j) {
                const hb::Q<D> q = loadq(j);
                const hb::Q<D> wj = hb::Mul<D>(wp, q);
                const V3 from = Rotate(wj, set3(o[j + 1])), to = Sub(load3(ys, j + 1), x);
                const auto valid = hn::And(active, hn::And(hn::Gt(Norm(from), zero), hn::Gt(Norm(to), zero)));
                hb::Q<D> turned = Normalize(hb::Mul<D>(hb::Mul<D>(Conj(wp), FromTwoVectors(from, to)), wj));
                if (limits[j]) turned = ClampLimit(Broadcast(*limits[j]), turned);
                const hb::Q<D> next = Select(valid, turned, q);
                storeq(j, next);
                wp = hb::Mul<D>(wp, next);
                x = Add(x, Rotate(wp, set3(o[j + 1])));
                store3(xs, j + 1, x);
            }
            error = hn::IfThenElse(active, Norm(Sub(x, target)), error);
        }
        for (std::size_t j = 0; j < n; ++j) {
            const hb::Q<D> q = loadq(j);
            const VF c[4] = {q.x, q.y, q.z, q.w};
            for (int k = 0; k < 4; ++k) {
                hn::Store(c[k], d, lane);
                std::memcpy(b.rotations[k] + j * count + i, lane, lanes * sizeof(float));
            }
        }
        if (b.error) {
            hn::Store(error, d, lane);
            std::memcpy(b.error + i, lane, lanes * sizeof(float));
        }
    }
}

}  // namespace orient::anim::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace orient::anim {
HWY_EXPORT(SolveTwoBone);
HWY_EXPORT(SolveFabrik);
void solve_two_bone(const TwoBoneBatch& batch) noexcept { HWY_DYNAMIC_DISPATCH(SolveTwoBone)(batch); }
void solve_fabrik(const ChainBatch& batch) { HWY_DYNAMIC_DISPATCH(SolveFabrik)(batch); }
}  // namespace orient::anim
#endif
