// Euler angles for all 24 conventions, table-driven: parsing, Euler → quaternion/matrix,
// and quaternion → Euler by the direct method of Bernardes & Viollet (PLoS ONE, 2022).
#include <orient/detail/axis_quat.hpp>
#include <orient/euler.hpp>
#include <orient/rotation_matrix.hpp>

#include "numeric.hpp"

#include <cmath>
#include <string>

namespace orient {

Result<EulerOrder> parse_euler_order(std::string_view text) {
    std::string quoted(1, '\'');  // built by appending: GCC 12's -Wrestrict misfires on "'" + s
    quoted.append(text).push_back('\'');
    if (text.size() != 3)
        return Error{ErrorCode::invalid_argument,
                     "Euler sequence " + quoted + " must have 3 axis letters, not " + std::to_string(text.size()), 0,
                     0};
    Axis axes[3]{};
    bool upper[3]{};
    for (std::size_t i = 0; i < 3; ++i) {
        const char c = text[i];
        switch (c) {
            case 'x':
            case 'X': axes[i] = Axis::x; break;
            case 'y':
            case 'Y': axes[i] = Axis::y; break;
            case 'z':
            case 'Z': axes[i] = Axis::z; break;
            default:
                return Error{ErrorCode::invalid_argument,
                             "unknown Euler sequence " + quoted + ": '" + std::string(1, c) +
                                 "' is not an axis (x, y or z; upper case intrinsic, lower case extrinsic)",
                             0, i + 1};
        }
        upper[i] = c >= 'A' && c <= 'Z';
        if (i > 0 && upper[i] != upper[0])
            return Error{
                ErrorCode::invalid_argument,
                "Euler sequence " + quoted + " mixes upper case (intrinsic) and lower case (extrinsic): use one case",
                0, i + 1};
        if (i > 0 && axes[i] == axes[i - 1])
            return Error{ErrorCode::invalid_argument,
                         "unknown Euler sequence " + quoted + ": consecutive axes must differ", 0, i + 1};
    }
    return EulerOrder{axes[0], axes[1], axes[2], upper[0] ? Frame::intrinsic : Frame::extrinsic};
}

std::string to_string(EulerOrder order) {
    const char* letters = order.frame == Frame::intrinsic ? "XYZ" : "xyz";
    std::string s(3, '?');
    for (int i = 0; i < 3; ++i) s[static_cast<std::size_t>(i)] = letters[static_cast<int>(order.axis(i))];
    return s;
}

template <std::floating_point T>
T wrap_angle(T angle) noexcept {
    if (!std::isfinite(angle)) return angle + T(0) * angle;  // NaN for ±inf too
    constexpr T pi = std::numbers::pi_v<T>;
    if (angle > -pi && angle <= pi) return angle;
    if (angle == -pi) return pi;
    // Near-exact reduction: k whole turns, removed with the split 2π.
    T r = detail::shift_by_two_pi(angle, std::round(angle / detail::TwoPi<T>::hi));
    if (r > pi) r = detail::shift_by_two_pi(r, T(1));
    if (r <= -pi) r = detail::shift_by_two_pi(r, T(-1));
    // An angle within rounding of ±π is π (the shift of −π lands an ulp off the T nearest π).
    return r > pi ? pi : r;
}

namespace {

template <std::floating_point T>
Mat3<T> axis_matrix(Axis axis, T angle) noexcept {
    const T s = std::sin(angle), c = std::cos(angle);
    switch (axis) {
        case Axis::x: return Mat3<T>::from_rows(1, 0, 0, 0, c, -s, 0, s, c);
        case Axis::y: return Mat3<T>::from_rows(c, 0, s, 0, 1, 0, -s, 0, c);
        default: return Mat3<T>::from_rows(c, -s, 0, s, c, 0, 0, 0, 1);
    }
}

// Bernardes–Viollet treat an extrinsic sequence; an intrinsic one is the reversed extrinsic
// one with the angles reversed. Which slot holds the angle that `zero` names:
// the user's third angle is the extrinsic form's third for extrinsic orders, its first for
// intrinsic ones.
template <std::floating_point T>
EulerResult<T> euler_from_quat(const Quat<T>& qt, EulerOrder order, GimbalZero zero) noexcept {
    ORIENT_ASSERT(order.is_valid(), "to_euler: invalid Euler order (consecutive axes must differ)");
    ORIENT_ASSERT(detail::unit_or_nan(qt), "to_euler: q must be a unit quaternion");
    // float is computed in double (halves the error; atan2 sized for a float result, numeric.hpp);
    // the rest in T itself.
    using C = detail::Compute<T>;
    const Quat<C> q = Quat<C>::from_xyzw(C(qt.x), C(qt.y), C(qt.z), C(qt.w));
    const bool intrinsic = order.frame == Frame::intrinsic;
    int i = static_cast<int>(intrinsic ? order.third : order.first);
    const int j = static_cast<int>(order.second);
    int k = static_cast<int>(intrinsic ? order.first : order.third);
    const bool proper = i == k;
    if (proper) k = 3 - i - j;
    // Parity of (i, j, k) as a permutation of (0, 1, 2).
    const C sign = C((i - j) * (j - k) * (k - i) / 2);
    const C v[3] = {q.x, q.y, q.z};

    // Step 1: the quaternion in the frame where the sequence is the proper i–j–i one
    // (for Tait–Bryan, a rotation by π/2 about j, scaled by √2, which the ratios ignore).
    C a, b, c, d;
    if (proper) {
        a = q.w, b = v[i], c = v[j], d = v[k] * sign;
    } else {
        a = q.w - v[j], b = v[i] + v[k] * sign, c = v[j] + q.w, d = v[k] * sign - v[i];
    }
    const auto atan2c = [](C y, C x) { return detail::atan2_for<T>(y, x); };
    // Step 2: the middle angle, from the two half-norms (never from acos). |a|, |b|, |c|, |d|
    // ≤ √2, so the squares can neither overflow nor (where it would matter: below the lock
    // tolerance, the lock branch takes over) underflow, and hypot's scaling is not needed.
    const C nab = std::sqrt(a * a + b * b), ncd = std::sqrt(c * c + d * d);
    C t2 = C(2) * atan2c(ncd, nab);

    // Step 3: first and third angles, θ1 = θ+ − θ− and θ3 = θ+ + θ− with θ+ = atan2(b, a) and
    // θ− = atan2(d, c). Each is taken as one atan2 of the angle-difference and angle-sum
    // products, so it is rounded once and lands in (−π, π] without a wrap. At the lock only
    // their sum (middle angle 0: 2θ+) or difference (middle angle π: 2θ−) is defined. "At the
    // lock" means the small half-norm is below what rounding of a unit input leaves: the
    // third-angle information it holds is then noise, and dropping it changes the rotation by
    // no more than that noise.
    const C lock_tol = C(detail::eps<T>);
    const bool at_zero = ncd <= lock_tol * nab, at_pi = nab <= lock_tol * ncd;
    const bool zero_first_slot = intrinsic == (zero == GimbalZero::third);
    C t1, t3;
    if (at_zero) {
        const C sum = wrap_angle(C(2) * atan2c(b, a));
        t1 = zero_first_slot ? C(0) : sum;
        t3 = zero_first_slot ? sum : C(0);
    } else if (at_pi) {
        const C diff = wrap_angle(C(2) * atan2c(d, c));
        t1 = zero_first_slot ? C(0) : -diff;
        t3 = zero_first_slot ? diff : C(0);
    } else {
        t1 = atan2c(b * c - a * d, a * c + b * d);
        t3 = atan2c(b * c + a * d, a * c - b * d);
    }
    if (!proper) {
        if (sign < C(0)) t3 = -t3;
        // t2 − π/2, without the subtraction: sin and cos of it are (|cd|² − |ab|²)/N and
        // 2|ab||cd|/N, and |cd|² − |ab|² = 4(w qj − sign qi qk) exactly in real arithmetic.
        // Computed from the products, the middle angle of a rotation about the first or
        // third axis alone comes out exactly 0, and no rounding of π/2 enters.
        t2 = atan2c(C(2) * (q.w * v[j] - sign * v[i] * v[k]), nab * ncd);
    }
    // At the lock the middle angle is the singular value itself (it is within rounding of
    // it by the definition of the lock): 0 or π for proper sequences, ∓π/2 for Tait–Bryan.
    if (at_zero || at_pi) {
        constexpr C pi = std::numbers::pi_v<C>;
        t2 = proper ? (at_zero ? C(0) : pi) : (at_zero ? -pi / C(2) : pi / C(2));
    }
    t1 += C(0);  // + 0 turns −0 into +0
    t3 += C(0);
    EulerResult<T> r;
    r.euler.order = order;
    // atan2 and sign flips may give −π, and rounding from the compute type may land on it:
    // outside (−π, π], that angle is π.
    const auto to_range = [](C x) {
        const T y = T(x);
        return y == -std::numbers::pi_v<T> ? -y : y;
    };
    const T a1 = to_range(t1), a2 = T(t2), a3 = to_range(t3);
    r.euler.angles = intrinsic ? std::array<T, 3>{a3, a2, a1} : std::array<T, 3>{a1, a2, a3};
    r.gimbal_lock = at_zero || at_pi;
    return r;
}

}  // namespace

template <std::floating_point T>
Quat<T> to_quat(const EulerAngles<T>& e) noexcept {
    ORIENT_ASSERT(e.order.is_valid(), "to_quat: invalid Euler order (consecutive axes must differ)");
    using C = detail::Compute<T>;
    // Half-angle sines and cosines (for a float result, the series of numeric.hpp).
    C s[3], c[3];
    for (std::size_t i = 0; i < 3; ++i) detail::sin_cos_for<T>(C(e.angles[i]) / C(2), s[i], c[i]);
    // Intrinsic q1 ⊗ q2 ⊗ q3 multiplies each next axis on the right, extrinsic q3 ⊗ q2 ⊗ q1
    // on the left.
    const bool right = e.order.frame == Frame::intrinsic;
    const Quat<C> q =
        detail::times_axis(detail::axis_pair(e.order.first, e.order.second, c[0], s[0], c[1], s[1], right),
                           e.order.third, c[2], s[2], right);
    return Quat<T>::from_xyzw(T(q.x), T(q.y), T(q.z), T(q.w));
}

template <std::floating_point T>
Mat3<T> to_matrix(const EulerAngles<T>& e) noexcept {
    ORIENT_ASSERT(e.order.is_valid(), "to_matrix: invalid Euler order (consecutive axes must differ)");
    const Mat3<T> m1 = axis_matrix(e.order.first, e.angles[0]);
    const Mat3<T> m2 = axis_matrix(e.order.second, e.angles[1]);
    const Mat3<T> m3 = axis_matrix(e.order.third, e.angles[2]);
    return e.order.frame == Frame::intrinsic ? m1 * (m2 * m3) : m3 * (m2 * m1);
}

template <std::floating_point T>
EulerResult<T> to_euler(const Quat<T>& q, EulerOrder order, GimbalZero zero) noexcept {
    return euler_from_quat(q, order, zero);
}

template <std::floating_point T>
EulerResult<T> to_euler(const Mat3<T>& m, EulerOrder order, GimbalZero zero) noexcept {
    return euler_from_quat(to_quat(m), order, zero);
}

template <std::floating_point T>
EulerResult<T> to_euler(const EulerAngles<T>& e, EulerOrder order, GimbalZero zero) noexcept {
    return euler_from_quat(to_quat(e), order, zero);
}

#define ORIENT_INST(T)                                                                 \
    template T wrap_angle(T) noexcept;                                                 \
    template Quat<T> to_quat(const EulerAngles<T>&) noexcept;                          \
    template Mat3<T> to_matrix(const EulerAngles<T>&) noexcept;                        \
    template EulerResult<T> to_euler(const Quat<T>&, EulerOrder, GimbalZero) noexcept; \
    template EulerResult<T> to_euler(const Mat3<T>&, EulerOrder, GimbalZero) noexcept; \
    template EulerResult<T> to_euler(const EulerAngles<T>&, EulerOrder, GimbalZero) noexcept;
ORIENT_INSTANTIATE(ORIENT_INST)
#undef ORIENT_INST

}  // namespace orient
