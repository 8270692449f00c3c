#pragma once
/// \file curves.hpp
/// Smooth curves of orientations, built once from control rotations and evaluated many times.
/// Each evaluation gives the rotation with its angular velocity and acceleration, in
/// closed form. The curves keyed at arbitrary times also take a cursor in `evaluate(t, cursor)`
/// (start it at 0): it remembers the segment between calls, so samples moving forward cost
/// O(1) and random access O(log n).

#include <orient/quat.hpp>
#include <orient/result.hpp>
#include <orient/vec3.hpp>

#include <array>
#include <concepts>
#include <optional>
#include <span>
#include <vector>

namespace orient {

/// A curve at one time: the rotation, and its angular velocity and angular acceleration in the
/// world (fixed) frame, in radians per unit of the curve's time (and per unit time squared).
template <std::floating_point T>
struct CurvePoint {
    /// The orientation (unit quaternion).
    Quat<T> rotation;
    /// rad/s, world frame.
    Vec3<T> angular_velocity;
    /// rad/s², world frame.
    Vec3<T> angular_acceleration;

    /// The angular velocity in the body (moving) frame: `R⁻¹ ω`.
    [[nodiscard]] Vec3<T> body_angular_velocity() const noexcept {
        return rotate(conjugate(rotation), angular_velocity);
    }
    /// The angular acceleration in the body frame: `R⁻¹ α` (the frame's own turning adds
    /// nothing, since ω × ω = 0).
    [[nodiscard]] Vec3<T> body_angular_acceleration() const noexcept {
        return rotate(conjugate(rotation), angular_acceleration);
    }
};

/// What every curve offers besides `evaluate(t)`: the rotation, angular velocity and angular
/// acceleration (world frame) at one time, each taken from `evaluate`.
template <class Curve, std::floating_point T>
class CurveAccessors {
public:
    /// The rotation at `t`.
    [[nodiscard]] Quat<T> value(T t) const noexcept { return self().evaluate(t).rotation; }
    /// The angular velocity at `t` (world frame, rad/s).
    [[nodiscard]] Vec3<T> angular_velocity(T t) const noexcept { return self().evaluate(t).angular_velocity; }
    /// The angular acceleration at `t` (world frame, rad/s²).
    [[nodiscard]] Vec3<T> angular_acceleration(T t) const noexcept { return self().evaluate(t).angular_acceleration; }

private:
    [[nodiscard]] const Curve& self() const noexcept { return static_cast<const Curve&>(*this); }
};

/// What every curve through keys at given times offers besides `evaluate(t, cursor)`: its time
/// range and segments, and `evaluate(t)` without a cursor (an O(log n) lookup).
template <class Curve, std::floating_point T>
class KeyedCurve : public CurveAccessors<Curve, T> {
public:
    /// The number of segments: keys minus one.
    [[nodiscard]] std::size_t segments() const noexcept { return times_.size() - 1; }
    /// The first key's time.
    [[nodiscard]] T start_time() const noexcept { return times_.front(); }
    /// The last key's time.
    [[nodiscard]] T end_time() const noexcept { return times_.back(); }
    /// The rotation and its derivatives at `t`, without a cursor (an O(log n) lookup).
    [[nodiscard]] CurvePoint<T> evaluate(T t) const noexcept {
        std::size_t cursor = 0;
        return static_cast<const Curve&>(*this).evaluate(t, cursor);
    }

protected:
    std::vector<T> times_;  ///< the keys' times: at least two, strictly increasing
};

/// Cumulative cubic B-spline on the unit quaternions (Kim, Kim & Shin, "A general
/// construction scheme for unit quaternion curves with simple high order derivatives",
/// SIGGRAPH 1995): `q(t) = c_i · Π_{j=1..3} exp(B̃_j(t) Ω_{i+j})` with `Ω_k = log(c_{k−1}⁻¹ c_k)`
/// taken the short way, and `B̃_j` the cumulative basis (the sum of the cubic B-spline basis
/// functions from j on). C² (so angular acceleration is continuous), approximating (it does not
/// pass through the control rotations), local (each control moves four segments), bi-invariant,
/// and blind to the signs of the controls. Angular velocity and acceleration come from the
/// product rule in closed form. n controls give n − 3 segments; times outside are clamped to the
/// curve's range (the end held, with angular velocity and acceleration 0).
///
/// Knots: uniform (`create(controls, t0, dt)`: segment i covers `[t0 + i·dt, t0 + (i + 1)·dt]`
/// and is shaped by controls i … i + 3), or at the controls' own times (`create(controls,
/// times)`: control i belongs to time t_i, the centre of its basis function, and the curve covers
/// `[t_1, t_{n−2}]`; Kim, Kim & Shin's construction holds for any B-spline basis, here the
/// non-uniform cubic one by the Cox–de Boor recursion, with the knots before t_0 and after
/// t_{n−1} reflected). With evenly spaced times the two are the same curve.
template <std::floating_point T>
class CumulativeBSpline : public CurveAccessors<CumulativeBSpline<T>, T> {
public:
    /// Validates and builds: at least 4 controls, each finite and non-zero (normalised here),
    /// `dt` positive and finite, `t0` finite. The error names the offending control.
    static Result<CumulativeBSpline> create(std::span<const Quat<T>> controls, T t0 = T(0), T dt = T(1));
    /// The same with control i at `times[i]` (as many times as controls, finite, increasing):
    /// the curve covers `[times[1], times[n − 2]]`. The error names the offending control or time.
    static Result<CumulativeBSpline> create(std::span<const Quat<T>> controls, std::span<const T> times);

    /// The first time the curve is defined at.
    [[nodiscard]] T start_time() const noexcept { return knots_.empty() ? t0_ : knots_[3]; }
    /// The last time the curve is defined at.
    [[nodiscard]] T end_time() const noexcept {
        return knots_.empty() ? t0_ + T(segments()) * dt_ : knots_[controls_.size()];
    }
    /// \overload
    [[nodiscard]] std::size_t segments() const noexcept { return controls_.size() - 3; }

    /// Rotation, angular velocity and angular acceleration at time `t` (clamped to the range:
    /// outside it the end is held, with angular velocity and acceleration 0).
    [[nodiscard]] CurvePoint<T> evaluate(T t) const noexcept;

private:
    CumulativeBSpline() = default;
    std::vector<Quat<T>> controls_;
    std::vector<Quat<T>> logs_;  // logs_[k] = log(c_{k}⁻¹ c_{k+1}), short way
    T t0_ = T(0), dt_ = T(1);
    std::vector<T> knots_;  // non-uniform: u_0 … u_{n+3}, u_{i+2} = t_i; empty when uniform
};

/// Bézier curve of any degree on the unit quaternions, evaluated by de Casteljau's algorithm
/// with slerp in place of linear interpolation (Shoemake, "Animating rotation with quaternion
/// curves", SIGGRAPH 1985). Control points are flipped to the short way at build time (each in
/// the hemisphere of the one before), so their signs do not matter. It starts at the first
/// control and ends at the last, tangent there to the first and last legs; degree 1 is slerp.
/// Defined on `[t0, t1]`; times outside are clamped (the end held, with angular velocity and
/// acceleration 0). Angular velocity and acceleration are
/// exact derivatives of the de Casteljau recursion (forward-mode, no finite differences).
template <std::floating_point T>
class BezierCurve : public CurveAccessors<BezierCurve<T>, T> {
public:
    /// At least 2 controls, each finite and non-zero (normalised here); `t0 < t1`, finite.
    static Result<BezierCurve> create(std::span<const Quat<T>> controls, T t0 = T(0), T t1 = T(1));

    /// The number of control points minus one.
    [[nodiscard]] std::size_t degree() const noexcept { return controls_.size() - 1; }
    /// The time of the first control point.
    [[nodiscard]] T start_time() const noexcept { return t0_; }
    /// The time of the last control point.
    [[nodiscard]] T end_time() const noexcept { return t1_; }
    /// The rotation and its derivatives at `t` (clamped into the curve's times).
    [[nodiscard]] CurvePoint<T> evaluate(T t) const noexcept;

private:
    BezierCurve() = default;
    std::vector<Quat<T>> controls_;
    T t0_ = T(0), t1_ = T(1);
};

/// Smooth interpolation through keys by cubic Bézier segments on the unit quaternions
/// (Shoemake 1985): segment i is the Bézier curve `q_i, a_i, b_{i+1}, q_{i+1}` with the inner
/// controls built from the neighbouring keys — `a_i` is a third of the way from `q_i` towards
/// the bisector of `q_{i+1}` and the reflection of `q_{i−1}` through `q_i`, and `b_i` is `a_i`
/// reflected through `q_i` — so that the curve passes through every key with a continuous
/// tangent (C¹). At the two end keys the inner control lies a third of the way towards the
/// neighbour. For unevenly spaced times the tangent at a key is taken per unit time over the
/// mean of its two intervals, and each leg scaled to its segment, so the angular velocity stays
/// continuous in time (for even spacing this is Shoemake's construction exactly). Keys are
/// flipped to the short way; times outside are clamped (the end held, with angular velocity and
/// acceleration 0).
template <std::floating_point T>
class BezierSpline : public KeyedCurve<BezierSpline<T>, T> {
public:
    /// Keys at times `t0 + i·dt`: at least 2 keys, each finite and non-zero (normalised here);
    /// `dt` positive, `t0` finite.
    static Result<BezierSpline> create(std::span<const Quat<T>> keys, T t0 = T(0), T dt = T(1));
    /// Keys at the given times (as many, finite, strictly increasing). Errors name the key.
    static Result<BezierSpline> create(std::span<const Quat<T>> keys, std::span<const T> times);

    /// The rotation and its derivatives at `t`; `cursor` (start it at 0) makes forward playback O(1).
    [[nodiscard]] CurvePoint<T> evaluate(T t, std::size_t& cursor) const noexcept;
    using KeyedCurve<BezierSpline<T>, T>::evaluate;

    /// The segment that time `t` falls in (clamped into the keys' range): its index i, its
    /// four controls `q_i, a_i, b_{i+1}, q_{i+1}`, and t's parameter u ∈ [0, 1] on it. The
    /// spline at t is `BezierCurve` of those controls at u; `de_casteljau_levels(controls, u)`
    /// is its construction.
    struct Segment {
        /// The segment: between key `index` and `index + 1`.
        std::size_t index = 0;
        /// Its four Bézier control points.
        std::array<Quat<T>, 4> controls;
        /// The fraction of the way through it.
        T u = T(0);
    };
    /// The segment at `t` and its control points (what the page draws).
    [[nodiscard]] Segment segment_at(T t) const noexcept;

private:
    BezierSpline() = default;
    using KeyedCurve<BezierSpline<T>, T>::times_;
    std::vector<Quat<T>> controls_;  // four per segment
};

/// De Casteljau's construction of a Bézier curve on the unit quaternions at parameter
/// u ∈ [0, 1] (clamped), as `BezierCurve` evaluates it: level 0 is the controls (normalised,
/// each flipped into the hemisphere of the one before), level k + 1 holds the slerps at u of
/// neighbouring points of level k, and the last level is the curve's point. What a figure of
/// the construction draws (`orient interpolate --show-construction`). At least 2 controls,
/// finite and non-zero; errors name the control.
template <std::floating_point T>
[[nodiscard]] Result<std::vector<std::vector<Quat<T>>>> de_casteljau_levels(std::span<const Quat<T>> controls, T u);

/// Squad through keys (Shoemake, "Quaternion calculus and fast animation", SIGGRAPH course
/// notes, 1987): on segment i, `slerp(slerp(q_i, q_{i+1}, h), slerp(s_i, s_{i+1}, h), 2h(1 − h))`
/// with the inner points `s_i = q_i exp(−(h₀ L₊ + h₁ L₋) / (2 (h₀ + h₁)))`, where
/// `L± = log(q_i⁻¹ q_{i±1})` and h₀, h₁ are the intervals before and after key i (`s = q` at the
/// ends). For even spacing that is Shoemake's `−(L₊ + L₋)/4`; for uneven spacing the weights make
/// the angular velocity continuous in time. Passes through every key, C¹ (angular velocity
/// continuous at the keys, acceleration not). Keys are flipped to the short way at build time;
/// consecutive keys a half turn apart (within 0.1 %) are an error, since either way is as short.
/// Times outside the range are clamped (the end held, with angular velocity and acceleration 0).
template <std::floating_point T>
class Squad : public KeyedCurve<Squad<T>, T> {
public:
    /// Keys at times `t0 + i·dt`: at least 2 keys, each finite and non-zero (normalised here);
    /// `dt` positive, `t0` finite.
    static Result<Squad> create(std::span<const Quat<T>> keys, T t0 = T(0), T dt = T(1));
    /// Keys at the given times (as many, finite, strictly increasing). Errors name the key.
    static Result<Squad> create(std::span<const Quat<T>> keys, std::span<const T> times);

    /// The rotation and its derivatives at `t`; `cursor` (start it at 0) makes forward playback O(1).
    [[nodiscard]] CurvePoint<T> evaluate(T t, std::size_t& cursor) const noexcept;
    using KeyedCurve<Squad<T>, T>::evaluate;

private:
    Squad() = default;
    using KeyedCurve<Squad<T>, T>::times_;
    std::vector<Quat<T>> keys_, inner_;
};

/// Hermite interpolation through keys at strictly increasing times with a given angular
/// velocity (world frame) at every key: each segment is a cubic Bézier curve on S³ evaluated by
/// de Casteljau with slerp (Shoemake 1985), `q_i, q_i exp(ω̂_i Δ/6), q_{i+1} exp(−ω̂_{i+1} Δ/6),
/// q_{i+1}` with ω̂ the body-frame velocities (pure quaternions) and Δ the segment's length — the
/// construction that makes a Bézier curve's end tangents the given ones. Passes through every
/// key with exactly the given angular velocity there (C¹); symmetric in time (the keys read
/// backwards with negated velocities give the same curve backwards). Keys are flipped to the
/// short way; times outside are clamped (the end held, with angular velocity and
/// acceleration 0).
template <std::floating_point T>
class HermiteSpline : public KeyedCurve<HermiteSpline<T>, T> {
public:
    /// Validates and builds: at least 2 keys, as many times and velocities, times finite and
    /// strictly increasing, keys finite and non-zero (normalised here), velocities finite and
    /// turning by less than 2π in a third of each adjacent segment. The error names the
    /// offending key.
    static Result<HermiteSpline> create(std::span<const Quat<T>> keys, std::span<const T> times,
                                        std::span<const Vec3<T>> angular_velocities);

    /// The rotation and its derivatives at `t`; `cursor` (start it at 0) makes forward playback O(1).
    [[nodiscard]] CurvePoint<T> evaluate(T t, std::size_t& cursor) const noexcept;
    using KeyedCurve<HermiteSpline<T>, T>::evaluate;

private:
    HermiteSpline() = default;
    using KeyedCurve<HermiteSpline<T>, T>::times_;
    std::vector<Quat<T>> controls_;  // four Bézier controls per segment
};

/// A glTF 2.0 CUBICSPLINE rotation track, exactly as the specification defines it (glTF 2.0,
/// Appendix C, "Interpolation"): each keyframe k has an in-tangent a_k, a value v_k and an
/// out-tangent b_k (4-vectors, stored x, y, z, w); between keys k and k + 1, with
/// t_d = t_{k+1} − t_k and s ∈ [0, 1], the component-wise Hermite polynomial
/// `(2s³ − 3s² + 1) v_k + t_d (s³ − 2s² + s) b_k + (−2s³ + 3s²) v_{k+1} + t_d (s³ − s²) a_{k+1}`
/// is normalised. No hemisphere flipping (the file's values are taken as they are); the first
/// in-tangent and the last out-tangent are unused, as in the specification.
template <std::floating_point T>
class GltfCubicSpline : public KeyedCurve<GltfCubicSpline<T>, T> {
public:
    /// `in_tangents`, `values`, `out_tangents` and `times` all of one length ≥ 2; times finite
    /// and strictly increasing; values finite and non-zero; tangents finite.
    static Result<GltfCubicSpline> create(std::span<const T> times, std::span<const Quat<T>> in_tangents,
                                          std::span<const Quat<T>> values, std::span<const Quat<T>> out_tangents);

    /// The normalised polynomial and its exact derivatives. Where the polynomial passes
    /// through zero (possible only with tangents far out of scale with the values) the result
    /// is NaN.
    [[nodiscard]] CurvePoint<T> evaluate(T t, std::size_t& cursor) const noexcept;
    using KeyedCurve<GltfCubicSpline<T>, T>::evaluate;

private:
    GltfCubicSpline() = default;
    using KeyedCurve<GltfCubicSpline<T>, T>::times_;
    std::vector<Quat<T>> in_, values_, out_;
};

/// What `InterpolatingSpline` does with times outside its keys' range: hold the end keys
/// (`clamp`, every curve's behaviour), or continue the first and last segments' polynomials
/// (`extend`, as scipy's `RotationSpline` extrapolates).
enum class Outside : unsigned char { clamp, extend };

/// Where each segment of `InterpolatingSpline` takes its exponential coordinates from: the
/// geodesic midpoint of its two keys (`midpoint`: the spline is the same read backwards in
/// time), or its first key (`start`: `R(t) = R_i Exp(p_i(t))`, scipy's `RotationSpline`, which
/// with the same end conditions it then reproduces).
enum class SegmentFrame : unsigned char { midpoint, start };

/// The choices of `InterpolatingSpline` besides its end conditions.
struct SplineForm {
    /// What happens before the first knot and after the last.
    Outside outside = Outside::clamp;
    /// The frame each segment is computed in.
    SegmentFrame frame = SegmentFrame::midpoint;
};

/// End conditions of `InterpolatingSpline`: at each end either a given angular velocity
/// (world frame) or, when absent, "natural" (zero angular acceleration there).
template <std::floating_point T>
struct SplineEnds {
    /// The angular velocity at the first key (world frame, rad/s); natural (zero acceleration) when none.
    std::optional<Vec3<T>> start_velocity;
    /// The angular velocity at the last key; natural when none.
    std::optional<Vec3<T>> end_velocity;
};

/// A C² interpolating spline through keys at strictly increasing, non-uniform times, in the
/// spirit of scipy's `RotationSpline` but with end conditions the caller chooses. On segment i,
/// `R(t) = M_i Exp(p_i(t − t_i))` with M_i the geodesic midpoint of `R_i` and `R_{i+1}` and p_i
/// a cubic vector polynomial from the rotation vector of `M_i⁻¹ R_i` to that of `M_i⁻¹ R_{i+1}`;
/// its end slopes are set by the body-frame angular velocities at the keys, which are solved
/// for so that the angular acceleration is continuous at every inner key (a block-tridiagonal
/// linear system, iterated to convergence on the one term that is quadratic in the
/// velocities). Passes through every key (C² everywhere). Centring each segment on its
/// midpoint makes the spline symmetric in time: the keys read backwards give the same curve
/// backwards (`SplineForm::frame` can anchor each segment at its first key instead, as scipy
/// does). Consecutive keys must be less than π apart. Keys are flipped to the short way;
/// times outside are clamped, or extrapolated with `Outside::extend`.
template <std::floating_point T>
class InterpolatingSpline : public KeyedCurve<InterpolatingSpline<T>, T> {
public:
    /// At least 2 keys with as many times (finite, strictly increasing); keys finite and
    /// non-zero (normalised here); given end velocities finite. Errors name the offending key.
    static Result<InterpolatingSpline> create(std::span<const Quat<T>> keys, std::span<const T> times,
                                              const SplineEnds<T>& ends = {}, SplineForm form = {});

    /// The rotation and its derivatives at `t`; `cursor` (start it at 0) makes forward playback O(1).
    [[nodiscard]] CurvePoint<T> evaluate(T t, std::size_t& cursor) const noexcept;
    using KeyedCurve<InterpolatingSpline<T>, T>::evaluate;

private:
    InterpolatingSpline() = default;
    using KeyedCurve<InterpolatingSpline<T>, T>::times_;
    std::vector<Quat<T>> keys_, mid_;  // mid_: the segments' geodesic midpoints M_i
    std::vector<Vec3<T>> coef_;  // per segment: p_i's end values and end slopes (Hermite form)
    Outside outside_ = Outside::clamp;
};

}  // namespace orient
