// The alternate Euler solution and the Euler filter.
#include <orient/euler_filter.hpp>

#include "numeric.hpp"

#include <cmath>

namespace orient {

template <std::floating_point T>
EulerAngles<T> alternate_solution(const EulerAngles<T>& e) noexcept {
    constexpr T pi = std::numbers::pi_v<T>;
    const T mid = e.order.is_proper() ? -e.angles[1] : pi - e.angles[1];
    return {{e.angles[0] + pi, mid, e.angles[2] + pi}, e.order};
}

namespace {

// `angle` moved by a multiple of 2π to within π of `near`.
template <std::floating_point T>
T closest(T angle, T near) noexcept {
    return near + wrap_angle(angle - near);
}

template <std::floating_point T>
T distance2(const EulerAngles<T>& a, const EulerAngles<T>& b) noexcept {
    T d = 0;
    for (std::size_t k = 0; k < 3; ++k) d += (a.angles[k] - b.angles[k]) * (a.angles[k] - b.angles[k]);
    return d;
}

// At gimbal lock the first and third rotations turn about the same axis, in the same or the
// opposite direction: the rotation depends on first + s·third, s = +1 or −1. For intrinsic
// E1 E2 E3, R_E2(b) maps E3 to s·E1; extrinsic orders are the reversed intrinsic ones.
// Returns 0 when the middle angle is not at a singularity.
template <std::floating_point T>
int lock_sign(const EulerAngles<T>& e) noexcept {
    const T b = e.angles[1];
    const T off = e.order.is_proper() ? std::fabs(std::sin(b)) : std::fabs(std::cos(b));
    if (!(off <= T(8) * detail::eps<T>)) return 0;
    // Which of the first and third axes rotates first, and where the middle rotation takes it.
    const bool intrinsic = e.order.frame == Frame::intrinsic;
    const Axis moved = intrinsic ? e.order.third : e.order.first;
    const Axis target = intrinsic ? e.order.first : e.order.third;
    const EulerAngles<T> middle_only{{T(0), b, T(0)}, e.order};
    const Mat3<T> r = to_matrix(middle_only);
    const T s = r(static_cast<int>(target), static_cast<int>(moved));  // target · (R moved)
    return s > T(0) ? 1 : -1;
}

}  // namespace

template <std::floating_point T>
void euler_filter(std::span<const EulerAngles<T>> in, std::span<EulerAngles<T>> out) noexcept {
    ORIENT_ASSERT(in.size() == out.size(), "euler_filter: in and out must have the same size");
    if (in.empty()) return;
    out[0] = in[0];
    for (std::size_t i = 1; i < in.size(); ++i) {
        ORIENT_ASSERT(in[i].order == in[0].order, "euler_filter: one convention throughout");
        const EulerAngles<T> prev = out[i - 1];
        EulerAngles<T> best = in[i];
        T best_d = std::numeric_limits<T>::infinity();
        for (const EulerAngles<T>& cand : {in[i], alternate_solution(in[i])}) {
            EulerAngles<T> c = cand;
            for (std::size_t k = 0; k < 3; ++k) c.angles[k] = closest(c.angles[k], prev.angles[k]);
            const T d = distance2(c, prev);
            if (d < best_d || std::isnan(d)) best = c, best_d = d;
        }
        if (const int s = lock_sign(best)) {
            // Keep first + s·third and split it as close to the previous triple as possible:
            // first += δ, third −= s·δ with δ the least-squares shift.
            const T delta = ((prev.angles[0] - best.angles[0]) - T(s) * (prev.angles[2] - best.angles[2])) / T(2);
            best.angles[0] += delta;
            best.angles[2] -= T(s) * delta;
        }
        out[i] = best;
    }
}

#define ORIENT_INST(T)                                                          \
    template EulerAngles<T> alternate_solution(const EulerAngles<T>&) noexcept; \
    template void euler_filter(std::span<const EulerAngles<T>>, std::span<EulerAngles<T>>) noexcept;
ORIENT_INSTANTIATE(ORIENT_INST)
#undef ORIENT_INST

}  // namespace orient
