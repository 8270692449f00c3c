// Curves of rotations for Python: Slerp's piecewise geodesic, and every orient curve behind one
// class, `_core.Curve`, evaluated at an array of times. Curves compute in double.

#include "arrays.hpp"
#include "bindings.hpp"

#include <orient/axis_angle.hpp>
#include <orient/curves.hpp>
#include <orient/track.hpp>

#include <pybind11/stl.h>

#include <algorithm>
#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace orient::python {
namespace {

using Q = Quat<double>;
using V = Vec3<double>;

std::vector<Q> quats_of(const Array<double>& a) {
    const std::size_t n = rows(a, 4);
    std::vector<Q> q(n);
    const double* p = a.data();
    for (std::size_t i = 0; i < n; ++i) q[i] = Q::from_xyzw(p[4 * i], p[4 * i + 1], p[4 * i + 2], p[4 * i + 3]);
    return q;
}

std::vector<V> vecs_of(const Array<double>& a) {
    const std::size_t n = rows(a, 3);
    std::vector<V> v(n);
    const double* p = a.data();
    for (std::size_t i = 0; i < n; ++i) v[i] = V{p[3 * i], p[3 * i + 1], p[3 * i + 2]};
    return v;
}

std::vector<double> doubles_of(const Array<double>& a) { return {a.data(), a.data() + a.size()}; }

template <class R>
auto value_or_throw(R&& r) {
    if (!r) throw py::value_error(r.error().message);
    return std::move(r).value();
}

// Slerp between keys at strictly increasing times (checked by the Python layer): segment i
// for times[i] ≤ t ≤ times[i + 1], the shorter arc, by the batch kernel. Times outside the
// range are the caller's error (scipy's Slerp raises); here they would extrapolate.
Array<double> slerp_keys(const Array<double>& keys, const Array<double>& times, const Array<double>& t) {
    const std::size_t k = rows(keys, 4), n = static_cast<std::size_t>(t.size());
    auto out = empty<double>({static_cast<py::ssize_t>(n), 4});
    const double *kt = times.data(), *pt = t.data();
    py::gil_scoped_release release;
    const Quat<double>* key_rows = as_rows<Quat<double>>(keys);
    Quat<double>* o = as_rows<Quat<double>>(out);
    for_blocks(n, [&](std::size_t first, std::size_t m) {
        std::vector<Quat<double>> a(m), b(m);
        std::array<double, block> u;
        for (std::size_t i = 0; i < m; ++i) {
            const double ti = pt[first + i];
            std::size_t seg = static_cast<std::size_t>(std::upper_bound(kt, kt + k, ti) - kt);
            seg = seg == 0 ? 0 : std::min(seg - 1, k - 2);
            a[i] = key_rows[seg], b[i] = key_rows[seg + 1];
            u[i] = (ti - kt[seg]) / (kt[seg + 1] - kt[seg]);
        }
        batch::slerp(std::span<const Quat<double>>(a), b, std::span<const double>(u.data(), m),
                     std::span(o + first, m));
    });
    return out;
}

// Any orient curve, evaluated at many times: rotations, or angular velocity or acceleration in
// the world or the body frame.
class Curve {
public:
    using Eval = std::function<CurvePoint<double>(double, std::size_t&)>;
    Curve(Eval eval, double start, double end) : eval_(std::move(eval)), start_(start), end_(end) {}

    // order 0: (n, 4) quaternions; 1: (n, 3) angular velocity; 2: (n, 3) angular acceleration.
    py::array evaluate(const Array<double>& t, int order, bool body) const {
        if (order < 0 || order > 2) throw py::value_error("`order` must be 0, 1 or 2.");
        const std::size_t n = static_cast<std::size_t>(t.size());
        const py::ssize_t width = order == 0 ? 4 : 3;
        auto out = empty<double>({static_cast<py::ssize_t>(n), width});
        const double* pt = t.data();
        double* o = out.mutable_data();
        py::gil_scoped_release release;
        parallel_for(
            n,
            [&](std::size_t b, std::size_t e) {
                std::size_t cursor = 0;
                for (std::size_t i = b; i < e; ++i) {
                    const CurvePoint<double> p = eval_(pt[i], cursor);
                    double* r = o + static_cast<std::size_t>(width) * i;
                    if (order == 0) {
                        r[0] = p.rotation.x, r[1] = p.rotation.y, r[2] = p.rotation.z, r[3] = p.rotation.w;
                        continue;
                    }
                    const V v = order == 1 ? (body ? p.body_angular_velocity() : p.angular_velocity)
                                           : (body ? p.body_angular_acceleration() : p.angular_acceleration);
                    r[0] = v.x, r[1] = v.y, r[2] = v.z;
                }
            },
            std::size_t{1} << 12);
        return out;
    }
    [[nodiscard]] double start() const { return start_; }
    [[nodiscard]] double end() const { return end_; }

private:
    Eval eval_;
    double start_, end_;
};

template <class C>
Curve keyed(C c) {
    const double s = c.start_time(), e = c.end_time();
    return {[c = std::move(c)](double t, std::size_t& cursor) { return c.evaluate(t, cursor); }, s, e};
}

template <class C>
Curve unkeyed(C c) {
    const double s = c.start_time(), e = c.end_time();
    return {[c = std::move(c)](double t, std::size_t&) { return c.evaluate(t); }, s, e};
}

Interpolation interpolation_of(const std::string& name) {
    static const std::pair<const char*, Interpolation> names[] = {
        {"step", Interpolation::step},      {"linear", Interpolation::slerp}, {"nlerp", Interpolation::nlerp},
        {"squad", Interpolation::squad},    {"bezier", Interpolation::bezier}, {"spline", Interpolation::spline},
        {"hermite", Interpolation::hermite}};
    for (const auto& [n, i] : names)
        if (name == n) return i;
    throw py::value_error("unknown interpolation '" + name +
                          "': expected step, linear, nlerp, squad, bezier, spline or hermite");
}

Extrapolation extrapolation_of(const std::string& name) {
    if (name == "clamp") return Extrapolation::clamp;
    if (name == "loop") return Extrapolation::loop;
    if (name == "ping_pong") return Extrapolation::ping_pong;
    throw py::value_error("unknown extrapolation '" + name + "': expected clamp, loop or ping_pong");
}

std::optional<V> vec_or_none(const std::optional<Array<double>>& a) {
    if (!a) return std::nullopt;
    if (a->size() != 3) throw py::value_error("an end velocity has 3 components");
    return V{a->data()[0], a->data()[1], a->data()[2]};
}

}  // namespace

void bind_curves(py::module_& m) {
    m.def("slerp_keys", &slerp_keys, py::arg("keys"), py::arg("times"), py::arg("t"));

    py::class_<Curve>(m, "Curve")
        .def("evaluate", &Curve::evaluate, py::arg("t"), py::arg("order") = 0, py::arg("body") = false)
        .def_property_readonly("start", &Curve::start)
        .def_property_readonly("end", &Curve::end);

    m.def(
        "interpolating_spline",
        [](const Array<double>& keys, const Array<double>& times, const std::optional<Array<double>>& start_velocity,
           const std::optional<Array<double>>& end_velocity, bool extend, bool anchor_at_start, bool chord_ends) {
            const auto k = quats_of(keys);
            const auto t = doubles_of(times);
            SplineEnds<double> ends{vec_or_none(start_velocity), vec_or_none(end_velocity)};
            if (chord_ends && k.size() >= 2) {
                // scipy's end conditions: at each end the angular velocity (world frame) of the
                // end segment's geodesic, in scalar arithmetic (so that equal keys give exactly 0).
                const std::size_t n = k.size();
                const auto chord = [&](std::size_t i) {
                    const Q a = normalize(k[i]), b = normalize(k[i + 1]);
                    // a⁻¹ b as (a·b, a_w b_v − b_w a_v − a_v × b_v): exactly the identity for a = b.
                    const V av{a.x, a.y, a.z}, bv{b.x, b.y, b.z};
                    const V v = a.w * bv - b.w * av - cross(av, bv);
                    const Q rel = Q::from_xyzw(v.x, v.y, v.z, a.w * b.w + dot(av, bv));
                    return to_rotation_vector(canonical(normalize(rel))).vector / (t[i + 1] - t[i]);
                };
                ends.start_velocity = rotate(normalize(k[0]), chord(0));
                ends.end_velocity = rotate(normalize(k[n - 1]), chord(n - 2));
            }
            const SplineForm form{extend ? Outside::extend : Outside::clamp,
                                  anchor_at_start ? SegmentFrame::start : SegmentFrame::midpoint};
            return keyed(value_or_throw(InterpolatingSpline<double>::create(k, t, ends, form)));
        },
        py::arg("keys"), py::arg("times"), py::arg("start_velocity"), py::arg("end_velocity"), py::arg("extend"),
        py::arg("anchor_at_start"), py::arg("chord_ends"));
    m.def(
        "bezier_curve",
        [](const Array<double>& controls, double t0, double t1) {
            return unkeyed(value_or_throw(BezierCurve<double>::create(quats_of(controls), t0, t1)));
        },
        py::arg("controls"), py::arg("t0"), py::arg("t1"));
    m.def(
        "cumulative_bspline",
        [](const Array<double>& controls, double t0, double dt) {
            return unkeyed(value_or_throw(CumulativeBSpline<double>::create(quats_of(controls), t0, dt)));
        },
        py::arg("controls"), py::arg("t0"), py::arg("dt"));
    m.def(
        "cumulative_bspline_at",
        [](const Array<double>& controls, const Array<double>& times) {
            return unkeyed(value_or_throw(CumulativeBSpline<double>::create(quats_of(controls), doubles_of(times))));
        },
        py::arg("controls"), py::arg("times"));
    m.def(
        "bezier_spline",
        [](const Array<double>& keys, const Array<double>& times) {
            return keyed(value_or_throw(BezierSpline<double>::create(quats_of(keys), doubles_of(times))));
        },
        py::arg("keys"), py::arg("times"));
    m.def(
        "squad",
        [](const Array<double>& keys, const Array<double>& times) {
            return keyed(value_or_throw(Squad<double>::create(quats_of(keys), doubles_of(times))));
        },
        py::arg("keys"), py::arg("times"));
    m.def(
        "hermite_spline",
        [](const Array<double>& keys, const Array<double>& times, const Array<double>& velocities) {
            return keyed(
                value_or_throw(HermiteSpline<double>::create(quats_of(keys), doubles_of(times), vecs_of(velocities))));
        },
        py::arg("keys"), py::arg("times"), py::arg("velocities"));
    m.def(
        "rotation_track",
        [](const Array<double>& times, const Array<double>& keys, const std::string& interpolation,
           const std::string& extrapolation, const std::optional<Array<double>>& velocities) {
            const auto v = velocities ? vecs_of(*velocities) : std::vector<V>{};
            auto track = value_or_throw(RotationTrack<double>::create(doubles_of(times), quats_of(keys),
                                                                      interpolation_of(interpolation),
                                                                      extrapolation_of(extrapolation), v));
            const double s = track.start_time(), e = track.end_time();
            return Curve([tr = std::move(track)](double t, std::size_t& cursor) { return tr.evaluate(t, cursor); }, s,
                         e);
        },
        py::arg("times"), py::arg("keys"), py::arg("interpolation"), py::arg("extrapolation"), py::arg("velocities"));
}

}  // namespace orient::python
