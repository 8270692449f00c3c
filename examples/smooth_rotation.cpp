// Smooth rotation with angular velocity: a body turning slowly (0.01 rad/s) about a tilted axis,
// sampled as keys, interpolated by the C² spline, and its angular velocity read back in closed
// form. With GLM, differencing quaternions (or eulerAngles) for the rate was off by 0.63 relative
// at this speed; here it is exact to rounding.
#include <orient/orient.hpp>

#include <cmath>
#include <cstdio>
#include <vector>

int main() {
    using namespace orient;
    const Vec3<double> axis = Vec3<double>{1, 2, 2} / 3.0;  // unit
    const double rate = 0.01;  // rad/s
    std::vector<double> times;
    std::vector<Quat<double>> keys;
    for (int k = 0; k <= 10; ++k) {
        times.push_back(0.5 * k);
        keys.push_back(to_quat(AxisAngle<double>{axis, rate * times.back()}));
    }
    const auto spline = InterpolatingSpline<double>::create(keys, times);
    if (!spline) {
        std::printf("%s\n", spline.error().message.c_str());
        return 1;
    }
    double worst = 0;
    for (double t = 0.1; t < 5; t += 0.7) {
        const CurvePoint<double> p = spline->evaluate(t);
        const double relative = norm(p.angular_velocity - rate * axis) / rate;
        worst = std::fmax(worst, relative);
        std::printf("t = %.1f s: ω = (%.6f %.6f %.6f) rad/s, relative error %.1e\n", t, p.angular_velocity.x,
                    p.angular_velocity.y, p.angular_velocity.z, relative);
    }
    // And the frame-to-frame step an engine applies: q ← exp(ω dt / 2) · q, by operators.
    Quat<double> q = keys.front();
    const double dt = 1.0 / 60;
    for (int frame = 0; frame < 300; ++frame)
        q = exp(Quat<double>::from_scalar_vector(0, (rate * dt / 2) * axis)) * q;
    const double drift = angular_distance(q, to_quat(AxisAngle<double>{axis, rate * 300 * dt}));
    std::printf("worst relative error of ω: %.1e; 300 integrated frames drift by %.1e rad\n", worst, drift);
    return worst < 1e-6 && drift < 1e-12 ? 0 : 1;
}
