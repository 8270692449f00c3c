#include "curve_build.hpp"
#include "json.hpp"

#include "numbers.hpp"
#include "common.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <memory>
#include <span>

namespace orient::cli {

namespace {
constexpr int arc_samples = 16;  // intervals per arc of a construction
}  // namespace

std::optional<BuiltCurve> build_curve(const std::string& method, const Keyed& k, const SplineEnds<double>& ends,
                                      const std::string& name, std::FILE* err) {
    BuiltCurve c;
    if (method == "bezier-curve") {
        // One curve with the keys as its controls, over the first key's time to the last's (the
        // inner keys' times are not used: a control has no time of its own).
        if (k.keys.size() < 2 || !(k.times.front() < k.times.back())) {
            report(err, name, "bezier-curve needs at least 2 keys, the last one's time after the first one's");
            return std::nullopt;
        }
        auto b = BezierCurve<double>::create(k.keys, k.times.front(), k.times.back());
        if (!b) {
            report(err, name, b.error().message);
            return std::nullopt;
        }
        auto curve = std::make_shared<BezierCurve<double>>(std::move(b).value());
        c.t0 = curve->start_time(), c.t1 = curve->end_time();
        c.at = [curve](double t) { return curve->evaluate(t); };
        return c;
    }
    if (method == "bspline") {
        // Control i at the time of key i (non-uniform knots where the keys are unevenly spaced):
        // the curve covers [t_1, t_{n−2}].
        auto b = CumulativeBSpline<double>::create(k.keys, std::span<const double>(k.times));
        if (!b) {
            report(err, name, "bspline: " + b.error().message);
            return std::nullopt;
        }
        auto curve = std::make_shared<CumulativeBSpline<double>>(std::move(b).value());
        c.t0 = curve->start_time(), c.t1 = curve->end_time();
        c.domain = "bspline covers " + format_number(c.t0, 6) + " to " + format_number(c.t1, 6) +
            " (key 1's time to key " + std::to_string(k.keys.size() - 2) +
            "'s): an approximating cubic B-spline, shaped by the first and last keys without reaching them; "
            "outside it the end rotation is held (angular velocity and acceleration 0)";
        c.at = [curve](double t) { return curve->evaluate(t); };
        return c;
    }
    const Interpolation mode = method == "slerp" ? Interpolation::slerp
        : method == "nlerp"                      ? Interpolation::nlerp
        : method == "squad"                      ? Interpolation::squad
        : method == "bezier"                     ? Interpolation::bezier
        : method == "spline"                     ? Interpolation::spline
                                                 : Interpolation::hermite;
    auto t = RotationTrack<double>::create(
        k.times, k.keys, mode, Extrapolation::clamp,
        method == "hermite" ? std::span<const Vec3<double>>(k.velocities) : std::span<const Vec3<double>>(),
        method == "spline" ? ends : SplineEnds<double>{});
    if (!t) {
        report(err, name, t.error().message);
        return std::nullopt;
    }
    auto track = std::make_shared<RotationTrack<double>>(std::move(t).value());
    c.t0 = track->start_time(), c.t1 = track->end_time();
    c.at = [track](double s) { return track->evaluate(s); };
    return c;
}

std::vector<Vec3<double>> estimated_velocities(const Keyed& k) {
    const std::size_t n = k.keys.size();
    std::vector<Vec3<double>> w(n, Vec3<double>{0, 0, 0});
    for (std::size_t i = 0; n > 1 && i < n; ++i) {
        const std::size_t a = i == 0 ? 0 : i - 1, b = i + 1 == n ? i : i + 1;
        const double dt = k.times[b] - k.times[a];
        if (dt > 0) w[i] = to_rotation_vector(k.keys[b] * conjugate(k.keys[a])).vector / dt;
    }
    return w;
}

std::optional<Construction> construct(const Keyed& k, bool whole_curve, double t, const std::string& name,
                                      std::FILE* err) {
    BezierSpline<double>::Segment seg;
    std::span<const Quat<double>> controls = k.keys;
    if (whole_curve) {
        const double t0 = k.times.front(), t1 = k.times.back();
        seg.u = std::clamp((t - t0) / (t1 - t0), 0.0, 1.0);
    } else {
        auto s = BezierSpline<double>::create(k.keys, k.times);
        if (!s) {
            report(err, name, s.error().message);
            return std::nullopt;
        }
        seg = s->segment_at(t);
        controls = seg.controls;
    }
    auto levels = de_casteljau_levels<double>(controls, seg.u);
    if (!levels) {
        report(err, name, levels.error().message);
        return std::nullopt;
    }
    Construction c{t, seg.u, seg.index, std::move(levels).value(), {}};
    for (std::size_t l = 0; l + 1 < c.levels.size(); ++l)
        for (std::size_t i = 0; i + 1 < c.levels[l].size(); ++i) {
            // The construction's slerps go straight along the great circle of S³ between the
            // two points (as BezierCurve's), which for a negative dot product is slerp's long way.
            const Quat<double>& a = c.levels[l][i];
            const Quat<double>& b = c.levels[l][i + 1];
            const Path path = dot(a, b) < 0 ? Path::longest : Path::shortest;
            auto& arc = c.arcs.emplace_back();
            for (int n = 0; n <= arc_samples; ++n) arc.push_back(slerp(a, b, double(n) / arc_samples, path));
        }
    return c;
}

void print_construction(const Construction& c, bool json, std::string& buf) {
    if (json) {
        nlohmann::ordered_json j, levels = nlohmann::ordered_json::array();
        for (const auto& level : c.levels) {
            auto& l = levels.emplace_back(nlohmann::ordered_json::array());
            for (const auto& q : level) l.push_back({q.w, q.x, q.y, q.z});
        }
        nlohmann::ordered_json arcs = nlohmann::ordered_json::array();
        for (const auto& arc : c.arcs) {
            auto& a = arcs.emplace_back(nlohmann::ordered_json::array());
            for (const auto& q : arc) a.push_back({q.w, q.x, q.y, q.z});
        }
        j["construction"] = {{"t", c.t}, {"segment", c.segment}, {"u", c.u}, {"levels", levels}, {"arcs", arcs}};
        buf += json_text(j) + "\n";
        return;
    }
    buf += "# de Casteljau at t = ";
    append_number(buf, c.t);
    buf += ": segment " + std::to_string(c.segment) + ", u = ";
    append_number(buf, c.u);
    buf += "; each level's points (w x y z), separated by |\n";
    for (std::size_t l = 0; l < c.levels.size(); ++l) {
        buf += "# level " + std::to_string(l) + ":";
        for (std::size_t i = 0; i < c.levels[l].size(); ++i) {
            const auto& q = c.levels[l][i];
            buf += i ? " |" : "";
            for (double v : {q.w, q.x, q.y, q.z}) buf += ' ', append_number(buf, v);
        }
        buf += '\n';
    }
}

}  // namespace orient::cli
