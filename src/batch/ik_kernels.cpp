// Two-bone IK over arrays of chains (orient/batch/ik.hpp), compiled once per SIMD target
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

}  // namespace orient::anim::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace orient::anim {
HWY_EXPORT(SolveTwoBone);
void solve_two_bone(const TwoBoneBatch& batch) noexcept { HWY_DYNAMIC_DISPATCH(SolveTwoBone)(batch); }
}  // namespace orient::anim
#endif
