// Inverse kinematics (orient/anim/ik.hpp; the maths in docs/animation.md, "Inverse kinematics"):
// the analytic two-bone solver (the interior angle by the law of cosines, soft IK's exponential
// approach to full extension), aim with an offset ray, swing–twist limits, and the chain
// solvers CCD (Wang & Chen, "A combined optimization method for solving the inverse kinematics
// problem of mechanical manipulators", IEEE Trans. Robotics and Automation, 1991) and FABRIK
// (Aristidou & Lasenby, "FABRIK: A fast, iterative solver for the Inverse Kinematics problem",
// Graphical Models 73(5), 2011).
#include <orient/anim/ik.hpp>
#include <orient/axis_angle.hpp>
#include <orient/construct.hpp>
#include <orient/interpolate.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace orient::anim {
namespace {

template <class T>
constexpr T kEps = std::numeric_limits<T>::epsilon();

// Below this sine (0.01 rad) a pole or plane axis is too close to the line it should turn
// about: the answer is blended towards the fallback instead (ik.hpp: ill_conditioned).
template <class T>
constexpr T kConditioning = T(0.01);

// How far outside a limit a rotation may be and still count as inside: the rounding of one
// swing–twist split and its recomposition (ik.hpp: violation).
template <class T>
constexpr T kLimitRounding = 32 * kEps<T>;

template <class T>
bool finite(const Vec3<T>& v) noexcept {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

template <class T>
bool finite(const Quat<T>& q) noexcept {
    return std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z) && std::isfinite(q.w);
}

// The rotation by `angle` about unit `axis`.
template <class T>
Quat<T> about(const Vec3<T>& axis, T angle) noexcept {
    return Quat<T>::from_scalar_vector(std::cos(angle / 2), std::sin(angle / 2) * axis);
}

// `v` without its component along unit `axis`.
template <class T>
Vec3<T> perpendicular_part(const Vec3<T>& v, const Vec3<T>& axis) noexcept {
    return v - dot(v, axis) * axis;
}

// A unit vector perpendicular to unit `v`: `v` crossed with the coordinate axis least aligned
// with it.
template <class T>
Vec3<T> any_perpendicular(const Vec3<T>& v) noexcept {
    const T ax = std::abs(v.x), ay = std::abs(v.y), az = std::abs(v.z);
    const Vec3<T> e = ax <= ay && ax <= az ? Vec3<T>{1, 0, 0} : (ay <= az ? Vec3<T>{0, 1, 0} : Vec3<T>{0, 0, 1});
    const Vec3<T> p = cross(v, e);
    return p / norm(p);
}

// The signed angle about unit `axis` from `from` to `to` (both perpendicular to it); 0 when
// either is zero.
template <class T>
T signed_angle(const Vec3<T>& from, const Vec3<T>& to, const Vec3<T>& axis) noexcept {
    const T s = dot(cross(from, to), axis), c = dot(from, to);
    return s == T(0) && c == T(0) ? T(0) : std::atan2(s, c);
}

// A direction that blends continuously from `strong` (a vector whose length is the sine of its
// conditioning) to the unit `fallback` as that sine drops below kConditioning: full `strong`
// (made unit) above it, nothing of it at 0.
template <class T>
Vec3<T> conditioned(const Vec3<T>& strong, T sine, const Vec3<T>& fallback) noexcept {
    const T s0 = kConditioning<T>;
    return strong / std::max(sine, s0) + (T(1) - std::min(sine / s0, T(1))) * fallback;
}

// The angle between the sides l1 and l2 of a triangle whose third side is d (the law of
// cosines), by the half-angle form tan(β/2) = √((s − l1)(s − l2) / (s(s − d))), s the half
// perimeter: accurate where the chain is nearly straight (β near π), where acos of the cosine
// loses half the digits (√ε).
template <class T>
T interior_angle(T l1, T l2, T d) noexcept {
    const T s = (l1 + l2 + d) / 2;
    const T a = std::max((l2 - l1 + d) / 2, T(0)), b = std::max((l1 - l2 + d) / 2, T(0));
    const T c = std::max((l1 + l2 - d) / 2, T(0));
    return 2 * std::atan2(std::sqrt(a * b), std::sqrt(s * c));
}

template <class T>
Quat<T> weighted(const Quat<T>& q, T weight) noexcept {
    if (weight >= T(1)) return q;
    if (!(weight > T(0))) return Quat<T>::identity();
    return slerp(Quat<T>::identity(), q, weight);
}

}  // namespace

template <std::floating_point T>
TwoBoneSolution<T> solve_two_bone(const Vec3<T>& a, const Vec3<T>& b, const Vec3<T>& c,
                                  const TwoBoneGoal<T>& goal) noexcept {
    TwoBoneSolution<T> s;
    s.mid = b;
    s.end = c;
    const Vec3<T> ab = b - a, bc = c - b;
    const T l1 = norm(ab), l2 = norm(bc);
    const bool inputs_finite = finite(a) && finite(b) && finite(c) && finite(goal.target) &&
        (!goal.pole || finite(*goal.pole)) && (!goal.hinge || finite(*goal.hinge)) && std::isfinite(goal.soften) &&
        std::isfinite(goal.weight);
    if (!inputs_finite || !(l1 > T(0)) || !(l2 > T(0))) {
        const T e = norm(c - goal.target);
        s.error = std::isfinite(e) ? e : std::numeric_limits<T>::infinity();
        s.reachable = false;
        s.ill_conditioned = true;
        return s;
    }
    const T reach = l1 + l2, shortest = std::abs(l1 - l2), tiny = 16 * kEps<T> * reach;
    const Vec3<T> at = goal.target - a;
    const T dt = norm(at);
    // The direction to reach along: to the target; on the root itself, the current root→end
    // line, or else the upper bone.
    Vec3<T> u;
    if (dt > tiny) {
        u = at / dt;
    } else {
        const Vec3<T> ac = c - a;
        const T dc = norm(ac);
        u = dc > tiny ? ac / dc : ab / l1;
    }
    s.reachable = dt <= reach * (1 + 8 * kEps<T>)&&dt + 8 * kEps<T> * reach >= shortest;

    // How far along u the end goes: softened near full extension, then within reach.
    T d = dt;
    const T soften = std::clamp(goal.soften, T(0), T(1));
    if (soften < T(1)) {
        const T start = soften * reach, zone = reach - start;
        if (d > start) d = start + zone * -std::expm1(-(d - start) / zone);
    }
    d = std::clamp(d, shortest, reach);

    // The bend axis: the current plane's normal, or for a straight (or folded) chain the
    // hinge, or any perpendicular (the pole's twist below still decides the plane).
    const Vec3<T> e = ab / l1;
    const Vec3<T> n = cross(ab, bc);
    const T nn = norm(n);
    Vec3<T> axis;
    if (nn > T(1000) * kEps<T> * l1 * l2) {
        axis = n / nn;
    } else {
        const Vec3<T> h = goal.hinge ? perpendicular_part(*goal.hinge, e) : Vec3<T>{};
        const T hn = norm(h);
        if (goal.hinge && hn > kConditioning<T> * norm(*goal.hinge)) {
            axis = h / hn;
        } else {
            axis = any_perpendicular(e);
            if (!goal.pole) s.ill_conditioned = true;
        }
    }

    // The interior angle at the mid joint, now (between a − b and c − b) and wanted.
    const T current = std::atan2(nn, -dot(ab, bc));
    const T weight = std::clamp(goal.weight, T(0), T(1));
    const Quat<T> hinge = about(axis, (current - interior_angle(l1, l2, d)) * weight);
    const Vec3<T> bent = ab + rotate(hinge, bc);  // the end, from the root, after bending

    // Swing the bent chain onto u, then twist about u so that the bend axis is where the pole
    // (or the current plane) puts it: a pole on the mid joint's side of the line means a bend
    // axis along pole⊥ × u.
    const T bent_length = norm(bent);
    const Quat<T> swing = bent_length > tiny ? from_two_vectors(bent, u) : Quat<T>::identity();
    const Vec3<T> swung_axis = rotate(swing, axis);
    const Vec3<T> plane = perpendicular_part(axis, u);
    const T plane_sine = norm(plane);
    Vec3<T> wanted = conditioned(plane, plane_sine, swung_axis);
    bool weak = plane_sine < kConditioning<T>;
    if (goal.pole) {
        const Vec3<T> p = *goal.pole - a;
        const T pn = norm(p);
        const Vec3<T> pole_axis = pn > T(0) ? cross(perpendicular_part(p, u), u) / pn : Vec3<T>{};
        const T pole_sine = norm(pole_axis);
        wanted = conditioned(pole_axis, pole_sine, wanted / std::max(norm(wanted), kEps<T>));
        weak = pole_sine < kConditioning<T>;
    }
    s.ill_conditioned = s.ill_conditioned || weak;
    const Quat<T> chain =
        weighted(normalize(about(u, signed_angle(swung_axis, perpendicular_part(wanted, u), u)) * swing), weight);

    s.root_rotation = chain;
    s.mid_rotation = hinge;
    s.mid = a + rotate(chain, ab);
    s.end = s.mid + rotate(chain, rotate(hinge, bc));
    s.error = norm(s.end - goal.target);
    return s;
}

namespace {

template <class T>
bool is_below(const Skeleton<T>& skeleton, std::size_t ancestor, std::size_t joint) noexcept {
    for (int p = skeleton.parent(joint); p >= 0; p = skeleton.parent(std::size_t(p)))
        if (std::size_t(p) == ancestor) return true;
    return false;
}

template <class T>
Quat<T> parent_rotation(const Skeleton<T>& skeleton, std::span<const Transform<T>> model, std::size_t joint) noexcept {
    const int p = skeleton.parent(joint);
    return p < 0 ? Quat<T>::identity() : model[std::size_t(p)].rotation;
}

Error ik_error(const std::string& message) { return Error{ErrorCode::invalid_argument, message, 0, 0}; }

}  // namespace

template <std::floating_point T>
Result<TwoBoneSolution<T>> two_bone_ik(const Skeleton<T>& skeleton, Pose<T>& pose, const TwoBoneJoints& joints,
                                       const TwoBoneGoal<T>& goal, bool keep_end_rotation) {
    const std::size_t n = skeleton.size();
    if (joints.root >= n || joints.mid >= n || joints.end >= n)
        return ik_error("two-bone IK: a joint index is out of range (the skeleton has " + std::to_string(n) +
                        " joints)");
    if (!is_below(skeleton, joints.root, joints.mid))
        return ik_error("two-bone IK: '" + skeleton.name(joints.mid) + "' is not below '" + skeleton.name(joints.root) +
                        "'");
    if (!is_below(skeleton, joints.mid, joints.end))
        return ik_error("two-bone IK: '" + skeleton.name(joints.end) + "' is not below '" + skeleton.name(joints.mid) +
                        "'");
    std::vector<Transform<T>> model(n);
    local_to_model(skeleton, pose, std::span<Transform<T>>(model));
    const TwoBoneSolution<T> s = solve_two_bone(model[joints.root].translation, model[joints.mid].translation,
                                                model[joints.end].translation, goal);
    // A world-space turn W of joint j (its ancestors unchanged) is the local q_j ← P⁻¹ W P q_j,
    // with P the parent's world rotation; the mid joint's parent has turned with the root, and
    // its hinge is applied inside that turn, so its P is the one before the solve.
    const std::span<const Transform<T>> m(model);
    const Quat<T> pa = parent_rotation(skeleton, m, joints.root), pb = parent_rotation(skeleton, m, joints.mid);
    pose.rotations[joints.root] = normalize(conjugate(pa) * s.root_rotation * pa * pose.rotations[joints.root]);
    pose.rotations[joints.mid] = normalize(conjugate(pb) * s.mid_rotation * pb * pose.rotations[joints.mid]);
    if (keep_end_rotation) {
        const Quat<T> pc = s.root_rotation * s.mid_rotation * parent_rotation(skeleton, m, joints.end);
        pose.rotations[joints.end] = normalize(conjugate(pc) * model[joints.end].rotation);
    }
    return s;
}

template <std::floating_point T>
AimSolution<T> solve_aim(const Transform<T>& joint, const AimGoal<T>& goal) noexcept {
    AimSolution<T> s;
    const T fn = norm(goal.forward);
    const Vec3<T> local_target = rotate(conjugate(joint.rotation), goal.target - joint.translation);
    const T tn = norm(local_target);
    if (!finite(joint.translation) || !finite(joint.rotation) || !finite(goal.target) || !finite(goal.up) ||
        !finite(goal.pole) || !finite(goal.offset) || !std::isfinite(goal.weight) || !(fn > T(0)) || !(tn > T(0))) {
        s.reached = false;
        s.ill_conditioned = true;
        return s;
    }
    const Vec3<T> f = goal.forward / fn, o = goal.offset;
    // The ray o + k f meets the target's sphere |x| = |target| (the rotation keeps lengths)
    // at k = −(o·f) + √((o·f)² − |o|² + |target|²): the far crossing, ahead of the offset.
    const T of = dot(o, f), disc = of * of - dot(o, o) + tn * tn;
    Vec3<T> from = f;
    if (disc >= T(0) && tn * tn >= dot(o, o)) {
        const T k = -of + std::sqrt(disc);
        from = o + k * f;
        if (!(norm(from) > T(0))) from = f;
    } else {
        s.reached = false;
    }
    const Quat<T> turn = from_two_vectors(from, local_target);
    // Roll about the joint→target line: `up` (turned) towards the pole, both seen across the
    // line; near the line the pole counts less, down to no roll.
    const Vec3<T> line = local_target / tn;
    const Vec3<T> up = perpendicular_part(rotate(turn, goal.up), line);
    const Vec3<T> pole = rotate(conjugate(joint.rotation), goal.pole);
    const T pn = norm(pole);
    const Vec3<T> pole_across = pn > T(0) ? perpendicular_part(pole, line) / pn : Vec3<T>{};
    const T sine = norm(pole_across);
    const T un = norm(up);
    s.ill_conditioned = sine < kConditioning<T> || !(un > kConditioning<T> * norm(goal.up));
    const Vec3<T> wanted = un > T(0) ? conditioned(pole_across, sine, up / un) : Vec3<T>{};
    const Quat<T> roll = about(line, signed_angle(up, wanted, line));
    s.correction = weighted(normalize(roll * turn), std::clamp(goal.weight, T(0), T(1)));
    return s;
}

namespace {

// A limit's swing (as a rotation vector on the two swing axes) and twist angle.
template <class T>
struct LimitParts {
    Vec3<T> twist_axis, e1, e2;
    T s1, s2, twist;
};

template <class T>
LimitParts<T> limit_parts(const SwingTwistLimit<T>& limit, const Quat<T>& q) noexcept {
    LimitParts<T> p;
    p.twist_axis = limit.twist_axis / norm(limit.twist_axis);
    const Vec3<T> e1 = perpendicular_part(limit.swing_axis, p.twist_axis);
    const T e1n = norm(e1);
    p.e1 = e1n > kConditioning<T> ? e1 / e1n : any_perpendicular(p.twist_axis);
    p.e2 = cross(p.twist_axis, p.e1);
    const SwingTwist<T> st = swing_twist(normalize(conjugate(limit.reference) * q), p.twist_axis);
    const Vec3<T> sv = to_rotation_vector(canonical(st.swing)).vector;
    p.s1 = dot(sv, p.e1);
    p.s2 = dot(sv, p.e2);
    p.twist = 2 * std::atan2(dot(Vec3<T>{st.twist.x, st.twist.y, st.twist.z}, p.twist_axis), st.twist.w);
    return p;
}

// The swing (s1, s2) brought inside the cone along its own direction.
template <class T>
void clamp_swing(const SwingTwistLimit<T>& limit, T& s1, T& s2) noexcept {
    const T a = std::max(limit.swing_1, T(0)), b = std::max(limit.swing_2, T(0));
    if (a == T(0)) s1 = T(0);
    if (b == T(0)) s2 = T(0);
    const T r2 = (a > T(0) ? (s1 / a) * (s1 / a) : T(0)) + (b > T(0) ? (s2 / b) * (s2 / b) : T(0));
    if (r2 > T(1)) {
        const T k = T(1) / std::sqrt(r2);
        s1 *= k;
        s2 *= k;
    }
}

}  // namespace

namespace {

// Limits are split and recomposed in double for float input: in float the split of a large
// swing loses 40 ε, more than the rounding `violation` allows; one precision up, the float
// answer is off by its own rounding only.
template <class T>
SwingTwistLimit<double> wide(const SwingTwistLimit<T>& l) noexcept {
    const auto q = [](const Quat<T>& r) { return Quat<double>::from_xyzw(r.x, r.y, r.z, r.w); };
    const auto v = [](const Vec3<T>& r) { return Vec3<double>{r.x, r.y, r.z}; };
    return {q(l.reference), v(l.twist_axis), v(l.swing_axis), l.swing_1, l.swing_2, l.twist_min, l.twist_max};
}

// `q` split against the limit once: how far outside it lies (0 within `rounding`, what `clamp`'s
// own answer may show when split again), and, when outside, the rotation brought inside.
struct Judged {
    double excess = 0;
    Quat<double> clamped = Quat<double>::identity();
};

Judged judge(const SwingTwistLimit<double>& limit, const Quat<double>& q, double rounding) noexcept {
    const LimitParts<double> p = limit_parts(limit, q);
    double s1 = p.s1, s2 = p.s2;
    clamp_swing(limit, s1, s2);
    const double swing_excess = std::hypot(p.s1, p.s2) - std::hypot(s1, s2);
    const double twist_excess = std::max(p.twist - limit.twist_max, limit.twist_min - p.twist);
    Judged j;
    const double excess = std::max(swing_excess, twist_excess);
    if (!(excess > rounding)) return j;
    j.excess = excess;
    const double twist = std::clamp(p.twist, limit.twist_min, limit.twist_max);
    const Quat<double> swing = to_quat(RotationVector<double>{s1 * p.e1 + s2 * p.e2});
    j.clamped = normalize(limit.reference * swing * about(p.twist_axis, twist));
    return j;
}

template <class T>
Judged judge(const SwingTwistLimit<T>& limit, const Quat<T>& q) noexcept {
    return judge(wide(limit), Quat<double>::from_xyzw(q.x, q.y, q.z, q.w), double(kLimitRounding<T>));
}

}  // namespace

template <std::floating_point T>
T violation(const SwingTwistLimit<T>& limit, const Quat<T>& q) noexcept {
    return T(judge(limit, q).excess);
}

template <std::floating_point T>
Quat<T> clamp(const SwingTwistLimit<T>& limit, const Quat<T>& q) noexcept {
    const Judged j = judge(limit, q);
    if (j.excess == 0) return q;
    return normalize(Quat<T>::from_xyzw(T(j.clamped.x), T(j.clamped.y), T(j.clamped.z), T(j.clamped.w)));
}

template <std::floating_point T>
void chain_positions(const IkChain<T>& chain, std::span<Vec3<T>> out) noexcept {
    Quat<T> r = chain.base.rotation;
    Vec3<T> x = chain.base.translation;
    const std::size_t n = chain.rotations.size();
    for (std::size_t i = 0; i < n; ++i) {
        x = x + rotate(r, chain.offsets[i]);
        out[i] = x;
        r = r * chain.rotations[i];
    }
    out[n] = x + rotate(r, chain.offsets[n]);
}

namespace {

template <class T>
T chain_reach(const IkChain<T>& chain) noexcept {
    T reach = 0;
    for (std::size_t i = 1; i < chain.offsets.size(); ++i) reach += norm(chain.offsets[i]);
    return reach;
}

template <class T>
void apply_limit(IkChain<T>& chain, std::size_t i) noexcept {
    if (i < chain.limits.size() && chain.limits[i]) chain.rotations[i] = clamp(*chain.limits[i], chain.rotations[i]);
}

// Every limit holds before the solve starts, so that none is violated at any step.
template <class T>
void apply_limits(IkChain<T>& chain) noexcept {
    for (std::size_t i = 0; i < chain.rotations.size(); ++i) apply_limit(chain, i);
}

// The world rotation of joint i's parent (the base for joint 0).
template <class T>
Quat<T> parent_world(const IkChain<T>& chain, std::size_t i) noexcept {
    Quat<T> r = chain.base.rotation;
    for (std::size_t k = 0; k < i; ++k) r = r * chain.rotations[k];
    return r;
}

// Turns joint i by the world rotation that takes `from` onto `to` (when both are non-zero),
// then clamps it to its limit.
template <class T>
void turn_joint(IkChain<T>& chain, std::size_t i, const Vec3<T>& from, const Vec3<T>& to) noexcept {
    if (!(norm(from) > T(0)) || !(norm(to) > T(0))) return;
    const Quat<T> p = parent_world(chain, i);
    chain.rotations[i] = normalize(conjugate(p) * from_two_vectors(from, to) * p * chain.rotations[i]);
    apply_limit(chain, i);
}

template <class T>
bool chain_valid(const IkChain<T>& chain, const Vec3<T>& target) noexcept {
    if (chain.rotations.empty() || chain.offsets.size() != chain.rotations.size() + 1) return false;
    if (!chain.limits.empty() && chain.limits.size() != chain.rotations.size()) return false;
    if (!finite(target) || !finite(chain.base.translation) || !finite(chain.base.rotation)) return false;
    for (const auto& o : chain.offsets)
        if (!finite(o)) return false;
    for (const auto& q : chain.rotations)
        if (!finite(q)) return false;
    return true;
}

}  // namespace

namespace {

// What both chain solvers do around their sweeps: refuse an invalid chain (an infinite error),
// clamp every joint to its limit first, then sweep until the tolerance or the iteration count.
// `sweep(x)` does one sweep and leaves `x` the chain's positions after it.
template <class T, class Sweep>
ChainSolution<T> iterate(IkChain<T>& chain, const Vec3<T>& target, const ChainOptions<T>& options, Sweep sweep) {
    ChainSolution<T> s;
    if (!chain_valid(chain, target)) {
        s.error = std::numeric_limits<T>::infinity();
        return s;
    }
    const std::size_t n = chain.rotations.size();
    const T tolerance = options.tolerance * chain_reach(chain);
    apply_limits(chain);
    std::vector<Vec3<T>> x(n + 1);
    chain_positions(chain, std::span<Vec3<T>>(x));
    s.error = norm(x[n] - target);
    while (s.error > tolerance && s.iterations < options.max_iterations) {
        sweep(x);
        ++s.iterations;
        s.error = norm(x[n] - target);
    }
    s.converged = s.error <= tolerance;
    return s;
}

}  // namespace

template <std::floating_point T>
ChainSolution<T> solve_ccd(IkChain<T>& chain, const Vec3<T>& target, const ChainOptions<T>& options) {
    return iterate(chain, target, options, [&](std::vector<Vec3<T>>& x) {
        const std::size_t n = chain.rotations.size();
        for (std::size_t k = n; k-- > 0;) {
            turn_joint(chain, k, x[n] - x[k], target - x[k]);
            chain_positions(chain, std::span<Vec3<T>>(x));
        }
    });
}

template <std::floating_point T>
ChainSolution<T> solve_fabrik(IkChain<T>& chain, const Vec3<T>& target, const ChainOptions<T>& options) {
    std::vector<T> length;  // pushed, not sized: GCC 12 warns of a huge size it cannot rule out
    for (std::size_t i = 1; i < chain.offsets.size(); ++i) length.push_back(norm(chain.offsets[i]));
    std::vector<Vec3<T>> y;
    // A point `len` from `from` towards `to`; where the two coincide, along `fallback`.
    const auto towards = [](const Vec3<T>& from, const Vec3<T>& to, T len, const Vec3<T>& fallback) {
        const Vec3<T> d = to - from;
        const T dn = norm(d);
        if (dn > T(0)) return from + (len / dn) * d;
        const T fn = norm(fallback);
        return fn > T(0) ? from + (len / fn) * fallback : from;
    };
    return iterate(chain, target, options, [&](std::vector<Vec3<T>>& x) {
        const std::size_t n = chain.rotations.size();
        y.resize(n + 1);
        // Backward from the target, then forward from the fixed root.
        y[n] = target;
        for (std::size_t i = n; i-- > 0;) y[i] = towards(y[i + 1], x[i], length[i], x[i] - x[i + 1]);
        y[0] = x[0];
        for (std::size_t i = 0; i < n; ++i) y[i + 1] = towards(y[i], y[i + 1], length[i], x[i + 1] - x[i]);
        // The new positions as rotations, root first, each limited; positions follow them.
        for (std::size_t i = 0; i < n; ++i) {
            turn_joint(chain, i, x[i + 1] - x[i], y[i + 1] - x[i]);
            chain_positions(chain, std::span<Vec3<T>>(x));
        }
    });
}

template <std::floating_point T>
Result<IkChain<T>> chain_from_pose(const Skeleton<T>& skeleton, const Pose<T>& pose,
                                   std::span<const std::size_t> path) {
    if (path.size() < 2) return ik_error("IK chain: a chain needs at least two joints (a joint and its effector)");
    for (std::size_t i = 0; i < path.size(); ++i) {
        if (path[i] >= skeleton.size())
            return ik_error("IK chain: joint index " + std::to_string(path[i]) + " is out of range (the skeleton has " +
                            std::to_string(skeleton.size()) + " joints)");
        if (i > 0 && skeleton.parent(path[i]) != int(path[i - 1]))
            return ik_error("IK chain: '" + skeleton.name(path[i - 1]) + "' is not the parent of '" +
                            skeleton.name(path[i]) + "'");
    }
    IkChain<T> chain;
    const int root_parent = skeleton.parent(path[0]);
    if (root_parent >= 0) {
        std::vector<Transform<T>> model(skeleton.size());
        local_to_model(skeleton, pose, std::span<Transform<T>>(model));
        chain.base = model[std::size_t(root_parent)];
        chain.base.scale = {T(1), T(1), T(1)};
    }
    for (std::size_t i = 0; i < path.size(); ++i) {
        chain.offsets.push_back(pose.translations[path[i]]);
        if (i + 1 < path.size()) chain.rotations.push_back(pose.rotations[path[i]]);
    }
    return chain;
}

template <std::floating_point T>
std::optional<std::vector<std::size_t>> joint_path(const Skeleton<T>& skeleton, std::size_t from, std::size_t to) {
    if (from >= skeleton.size() || to >= skeleton.size()) return std::nullopt;
    std::vector<std::size_t> path{to};
    while (path.back() != from) {
        const int p = skeleton.parent(path.back());
        if (p < 0) return std::nullopt;
        path.push_back(std::size_t(p));
    }
    std::reverse(path.begin(), path.end());
    return path;
}

template <std::floating_point T>
Result<FramesIkReport<T>> ik_frames(const Skeleton<T>& skeleton, BakedClip<T>& frames, const FramesIk<T>& goal) {
    using S = typename FramesIk<T>::Solver;
    if (frames.joints != skeleton.size())
        return ik_error("IK: the frames have " + std::to_string(frames.joints) + " joints, the skeleton " +
                        std::to_string(skeleton.size()));
    if (goal.first >= goal.last || goal.last > frames.frames)
        return ik_error("IK: frames " + std::to_string(goal.first) + " to " + std::to_string(goal.last) +
                        " are not a range of the " + std::to_string(frames.frames) + " frames");
    const std::size_t range = goal.last - goal.first;
    if (goal.targets.size() != 1 && goal.targets.size() != range)
        return ik_error("IK: " + std::to_string(goal.targets.size()) + " targets for the " + std::to_string(range) +
                        " frames of the range: give one, or one per frame");
    const std::size_t need = goal.solver == S::aim ? 1 : (goal.solver == S::two_bone ? 3 : 2);
    if (goal.solver == S::two_bone ? goal.joints.size() != 3 : goal.joints.size() < need)
        return ik_error("IK: the solver needs " + std::string(goal.solver == S::two_bone ? "three joints" : "") +
                        (goal.solver == S::aim ? "a joint" : "") +
                        (goal.solver == S::ccd || goal.solver == S::fabrik ? "a chain of at least two joints" : ""));
    for (const std::size_t j : goal.joints)
        if (j >= skeleton.size()) return ik_error("IK: joint index " + std::to_string(j) + " is out of range");
    FramesIkReport<T> report;
    Pose<T> pose = Pose<T>::rest(skeleton);
    std::vector<Transform<T>> model(skeleton.size());
    for (std::size_t f = goal.first; f < goal.last; ++f) {
        for (std::size_t j = 0; j < skeleton.size(); ++j) {
            pose.rotations[j] = frames.rotation(f, j);
            pose.translations[j] = frames.translation(f, j);
            pose.scales[j] = frames.scale(f, j);
        }
        const Vec3<T> target = goal.targets.size() == 1 ? goal.targets[0] : goal.targets[f - goal.first];
        T error = 0;
        if (goal.solver == S::two_bone) {
            TwoBoneGoal<T> g;
            g.target = target;
            g.pole = goal.pole;
            g.soften = goal.soften;
            g.weight = goal.weight;
            auto r = two_bone_ik(skeleton, pose, TwoBoneJoints{goal.joints[0], goal.joints[1], goal.joints[2]}, g);
            if (!r) return r.error();
            report.missed += !r->reachable;
            report.ill_conditioned += r->ill_conditioned;
            error = r->error;
        } else if (goal.solver == S::aim) {
            const std::size_t j = goal.joints[0];
            local_to_model(skeleton, pose, std::span<Transform<T>>(model));
            AimGoal<T> g;
            g.target = target;
            g.forward = goal.forward;
            g.up = goal.up;
            g.pole = goal.world_up;
            g.weight = goal.weight;
            const AimSolution<T> r = solve_aim(model[j], g);
            pose.rotations[j] = normalize(pose.rotations[j] * r.correction);
            report.missed += !r.reached;
            report.ill_conditioned += r.ill_conditioned;
            local_to_model(skeleton, pose, std::span<Transform<T>>(model));
            const Vec3<T> axis = rotate(model[j].rotation, goal.forward), to = target - model[j].translation;
            error = std::atan2(norm(cross(axis, to)), dot(axis, to));
        } else {
            auto c = chain_from_pose(skeleton, pose, goal.joints);
            if (!c) return c.error();
            const ChainSolution<T> r =
                goal.solver == S::ccd ? solve_ccd(*c, target, goal.chain) : solve_fabrik(*c, target, goal.chain);
            for (std::size_t i = 0; i + 1 < goal.joints.size(); ++i)
                pose.rotations[goal.joints[i]] =
                    weighted(normalize(c->rotations[i] * conjugate(pose.rotations[goal.joints[i]])), goal.weight) *
                    pose.rotations[goal.joints[i]];
            report.missed += !r.converged;
            error = goal.weight >= T(1) ? r.error : T(0);
            if (goal.weight < T(1)) {
                local_to_model(skeleton, pose, std::span<Transform<T>>(model));
                error = norm(model[goal.joints.back()].translation - target);
            }
        }
        report.worst = std::max(report.worst, error);
        for (std::size_t j = 0; j < skeleton.size(); ++j) frames.rotation(f, j) = normalize(pose.rotations[j]);
    }
    return report;
}

#define ORIENT_IK(T)                                                                                               \
    template TwoBoneSolution<T> solve_two_bone(const Vec3<T>&, const Vec3<T>&, const Vec3<T>&,                     \
                                               const TwoBoneGoal<T>&) noexcept;                                    \
    template Result<TwoBoneSolution<T>> two_bone_ik(const Skeleton<T>&, Pose<T>&, const TwoBoneJoints&,            \
                                                    const TwoBoneGoal<T>&, bool);                                  \
    template AimSolution<T> solve_aim(const Transform<T>&, const AimGoal<T>&) noexcept;                            \
    template Quat<T> clamp(const SwingTwistLimit<T>&, const Quat<T>&) noexcept;                                    \
    template T violation(const SwingTwistLimit<T>&, const Quat<T>&) noexcept;                                      \
    template void chain_positions(const IkChain<T>&, std::span<Vec3<T>>) noexcept;                                 \
    template ChainSolution<T> solve_ccd(IkChain<T>&, const Vec3<T>&, const ChainOptions<T>&);                      \
    template ChainSolution<T> solve_fabrik(IkChain<T>&, const Vec3<T>&, const ChainOptions<T>&);                   \
    template Result<IkChain<T>> chain_from_pose(const Skeleton<T>&, const Pose<T>&, std::span<const std::size_t>); \
    template std::optional<std::vector<std::size_t>> joint_path(const Skeleton<T>&, std::size_t, std::size_t);     \
    template Result<FramesIkReport<T>> ik_frames(const Skeleton<T>&, BakedClip<T>&, const FramesIk<T>&);
ORIENT_IK(float)
ORIENT_IK(double)
#undef ORIENT_IK

}  // namespace orient::anim
