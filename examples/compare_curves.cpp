// The interpolation methods side by side on one set of keys: path length, peak angular
// acceleration, continuity at the keys, and whether the keys are met. Prints the table in
// docs/interpolation.md.
#include <orient/orient.hpp>

#include <algorithm>
#include <cstdio>
#include <functional>
#include <memory>
#include <string>
#include <vector>

using namespace orient;

int main() {
    const std::vector<Quat<double>> keys = {
        Quat<double>::from_wxyz(1, 0, 0, 0),          Quat<double>::from_wxyz(0.7071, 0, 0.7071, 0),
        Quat<double>::from_wxyz(0.5, 0.5, 0.5, 0.5),  Quat<double>::from_wxyz(0, 0, 0.7071, 0.7071),
        Quat<double>::from_wxyz(0.5, 0.3, -0.1, 0.8), Quat<double>::from_wxyz(0.9, 0, 0.3, -0.3)};
    std::vector<double> times;
    for (std::size_t i = 0; i < keys.size(); ++i) times.push_back(double(i));
    std::vector<Quat<double>> unit;
    for (const auto& k : keys) unit.push_back(*try_normalize(k));
    for (std::size_t i = 1; i < unit.size(); ++i)
        if (dot(unit[i], unit[i - 1]) < 0) unit[i] = -unit[i];
    // Hermite: velocities from the neighbouring keys (central differences of the rotation).
    std::vector<Vec3<double>> vel;
    for (std::size_t i = 0; i < unit.size(); ++i) {
        const std::size_t a = i == 0 ? 0 : i - 1, b = i + 1 == unit.size() ? i : i + 1;
        vel.push_back(to_rotation_vector(unit[b] * conjugate(unit[a])).vector / (times[b] - times[a]));
    }

    struct Method {
        const char* name;
        std::function<CurvePoint<double>(double)> eval;
        double t0, t1;
    };
    std::vector<Method> methods;
    const auto track = [&](Interpolation m) {
        return std::make_shared<RotationTrack<double>>(
            *RotationTrack<double>::create(times, unit, m, Extrapolation::clamp, vel));
    };
    const char* names[] = {
        "slerp", "nlerp", "squad", "Bézier spline", "C² spline (natural)", "Hermite (central-difference ω)"};
    const Interpolation modes[] = {Interpolation::slerp, Interpolation::nlerp,  Interpolation::squad,
                                   Interpolation::bezier, Interpolation::spline, Interpolation::hermite};
    for (int m = 0; m < 6; ++m) {
        auto t = track(modes[m]);
        methods.push_back({names[m], [t](double s) { return t->evaluate(s); }, times.front(), times.back()});
    }
    auto bs = std::make_shared<CumulativeBSpline<double>>(*CumulativeBSpline<double>::create(unit, 1.0, 1.0));
    methods.push_back(
        {"B-spline (keys as controls)", [bs](double s) { return bs->evaluate(s); }, bs->start_time(), bs->end_time()});

    std::printf(
        "| method | meets the keys (max miss, rad) | path length (rad) | peak angular acceleration "
        "(rad/s²) | largest jump of ω at a key (rad/s) | largest jump of α at a key (rad/s²) |\n");
    std::printf("|---|---|---|---|---|---|\n");
    for (const auto& m : methods) {
        const int n = 20000;
        double length = 0, peak = 0;
        Quat<double> prev = m.eval(m.t0).rotation;
        for (int k = 1; k <= n; ++k) {
            const CurvePoint<double> p = m.eval(m.t0 + (m.t1 - m.t0) * k / n);
            length += angular_distance(prev, p.rotation);
            peak = std::max(peak, norm(p.angular_acceleration));
            prev = p.rotation;
        }
        double miss = 0, jw = 0, ja = 0;
        for (std::size_t i = 0; i < unit.size(); ++i) {
            if (times[i] >= m.t0 && times[i] <= m.t1)
                miss = std::max(miss, angular_distance(m.eval(times[i]).rotation, unit[i]));
            if (times[i] > m.t0 && times[i] < m.t1) {
                const CurvePoint<double> l = m.eval(times[i] - 1e-7), r = m.eval(times[i] + 1e-7);
                jw = std::max(jw, norm(l.angular_velocity - r.angular_velocity));
                ja = std::max(ja, norm(l.angular_acceleration - r.angular_acceleration));
            }
        }
        std::string meets = miss < 1e-9 ? "yes" : "no";
        char buf[64];
        std::snprintf(buf, sizeof buf, " (%.2g)", miss);
        std::printf("| %s | %s%s | %.4f | %.3f | %.3g | %.3g |\n", m.name, meets.c_str(), buf, length, peak, jw, ja);
    }
    return 0;
}
