// Slerp and Euler-angle interpolation.
#include <orient/interpolate.hpp>

#include "numeric.hpp"

#include <cmath>

namespace orient {

template <std::floating_point T>
Quat<T> slerp(const Quat<T>& a, const Quat<T>& b, T t, Path path) noexcept {
    const T d = dot(a, b);
    const bool flip = path == Path::shortest ? d < T(0) : d > T(0);
    const Quat<T> bb = flip ? -b : b;
    const T plus = norm(bb + a);
    if (path == Path::longest && plus == T(0)) {
        // bb = −a: every great circle through a and −a is a longest path. Turn about the
        // axis of a's vector part: p = a·(0, u) is a unit quaternion orthogonal to a.
        const T s = norm(a.vec());
        const Vec3<T> u = s > T(0) ? a.vec() / s : Vec3<T>{T(1), T(0), T(0)};
        const Quat<T> p = a * Quat<T>::from_scalar_vector(T(0), u);
        const T angle = std::numbers::pi_v<T> * t;
        return std::cos(angle) * a + std::sin(angle) * p;
    }
    // ω, the angle between the 4-vectors, from the chord lengths: accurate at 0 and π/2.
    const T omega = T(2) * std::atan2(norm(bb - a), plus);
    const T s = detail::sinc(omega);
    const T u = T(1) - t;
    const T wa = u * detail::sinc(u * omega) / s;
    const T wb = t * detail::sinc(t * omega) / s;
    return wa * a + wb * bb;
}

template <std::floating_point T>
EulerAngles<T> lerp_euler(const EulerAngles<T>& a, const EulerAngles<T>& b, T t) noexcept {
    EulerAngles<T> r;
    r.order = a.order;
    for (std::size_t i = 0; i < 3; ++i) {
        const T delta = wrap_angle(b.angles[i] - a.angles[i]);
        r.angles[i] = wrap_angle(a.angles[i] + t * delta);
    }
    return r;
}

#define ORIENT_INST(T)                                                               \
    template Quat<T> slerp(const Quat<T>&, const Quat<T>&, T, Path) noexcept;         \
    template EulerAngles<T> lerp_euler(const EulerAngles<T>&, const EulerAngles<T>&, T) noexcept;
ORIENT_INSTANTIATE(ORIENT_INST)
#undef ORIENT_INST

}  // namespace orient
