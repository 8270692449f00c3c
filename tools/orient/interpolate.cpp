#include "interpolate.hpp"

#include "common.hpp"
#include "numbers.hpp"
#include "representation.hpp"
#include "svg.hpp"

#include <orient/orient.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <numbers>
#include <optional>
#include <span>

namespace orient::cli {

namespace {

constexpr double deg = std::numbers::pi / 180;

// "1,2,3" → numbers; false with the problem on failure.
bool parse_list(const std::string& text, std::vector<double>& out, std::string& problem) {
    std::vector<Field> f;
    std::size_t col = 0;
    if (!split_numbers(text, f, problem, col)) return false;
    out.clear();
    for (const Field& x : f) out.push_back(x.value);
    return true;
}

struct Keyed {
    std::vector<double> times;
    std::vector<Quat<double>> keys;
    std::vector<Vec3<double>> velocities;  // hermite only
};

// Hermite keys without angular velocities: central differences of the keys, the world-frame
// rotation vector of q_{i+1}·q_{i−1}⁻¹ over t_{i+1} − t_{i−1} (one-sided at the two ends).
// Exact for a constant angular velocity; for others a second-order estimate.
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

// --start-velocity/--end-velocity: "WX,WY,WZ" (× unit), or empty or "natural" for none; false
// after reporting the problem.
bool parse_end_velocity(const std::string& text, const char* option, double unit, std::optional<Vec3<double>>& out,
                        std::FILE* err) {
    if (text.empty() || text == "natural") return true;
    std::vector<double> v;
    std::string problem;
    if (!parse_list(text, v, problem) || v.size() != 3) {
        report(err, option,
               problem.empty() ? "expected WX,WY,WZ (3 numbers) or natural, got '" + printable(text) + "'" : problem);
        return false;
    }
    out = Vec3<double>{v[0] * unit, v[1] * unit, v[2] * unit};
    return true;
}

// De Casteljau's construction at time t, of the Bézier spline through the keys (`bezier`: the
// segment there and its four controls) or of the Bézier curve whose controls are the keys
// (`bezier-curve`: segment 0): the segment, t's parameter u on it, the levels (the controls,
// then the slerps between them at u), and the arcs those slerps run along (each neighbouring
// pair of a level but the last, sampled).
struct Construction {
    double t = 0, u = 0;
    std::size_t segment = 0;
    std::vector<std::vector<Quat<double>>> levels;
    std::vector<std::vector<Quat<double>>> arcs;
};
constexpr int arc_samples = 16;  // intervals per arc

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
        buf += j.dump() + "\n";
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

}  // namespace

int run_interpolate(const InterpolateOptions& opt, std::FILE* in, std::FILE* out, std::FILE* err) {
    static const char* methods[] = {"slerp",        "nlerp",   "squad",  "bezier",
                                    "bezier-curve", "bspline", "spline", "hermite"};
    if (std::find_if(std::begin(methods), std::end(methods), [&](const char* m) { return opt.method == m; }) ==
        std::end(methods)) {
        report(err, "--method",
               "unknown method '" + opt.method +
                   "': use slerp, nlerp, squad, bezier, bezier-curve, bspline, spline or hermite");
        return 2;
    }
    auto rep = parse_representation(opt.from);
    if (!rep) {
        report(err, "--from", rep.error().message);
        return 2;
    }
    std::vector<double> given_times;
    std::string problem;
    if (!opt.times.empty() && !parse_list(opt.times, given_times, problem)) {
        report(err, "--times", problem);
        return 2;
    }
    const bool hermite = opt.method == "hermite";
    SplineEnds<double> ends;
    const double rate_unit = opt.degrees ? deg : 1.0;
    if ((!opt.start_velocity.empty() || !opt.end_velocity.empty()) && opt.method != "spline") {
        report(err, opt.start_velocity.empty() ? "--end-velocity" : "--start-velocity",
               "applies to --method spline (the C² spline's end conditions), not " + opt.method);
        return 2;
    }
    if (!parse_end_velocity(opt.start_velocity, "--start-velocity", rate_unit, ends.start_velocity, err) ||
        !parse_end_velocity(opt.end_velocity, "--end-velocity", rate_unit, ends.end_velocity, err))
        return 2;
    const bool bezier_curve = opt.method == "bezier-curve";
    if (opt.construction && opt.method != "bezier" && !bezier_curve) {
        report(err, "--show-construction",
               "applies to --method bezier or bezier-curve (de Casteljau's construction), not " + opt.method);
        return 2;
    }
    if (opt.construction && !std::isfinite(*opt.construction)) {
        report(err, "--show-construction", "the time must be finite, got " + format_number(*opt.construction));
        return 2;
    }

    // Read the keys: [time] rotation [ωx ωy ωz for hermite], one per line.
    std::FILE* f = in;
    const std::string name = opt.keys == "-" ? "<stdin>" : opt.keys;
    if (opt.keys != "-") {
        f = std::fopen(opt.keys.c_str(), "rb");
        if (!f) {
            report(err, opt.keys, "cannot open the keys file (" + std::string(std::strerror(errno)) + ")");
            return 2;
        }
    }
    Keyed k;
    ReadOptions read{opt.degrees, false, 1e-6};
    // The layout of a key line, from the first one: a time column unless --times gives the
    // times or the line has none (times 0, 1, 2, …); for hermite, the angular velocity unless
    // the line has none (then estimated from the keys).
    std::optional<bool> timed, with_velocity;
    std::size_t want = 0;
    const auto layout = [&] {
        return std::to_string(want) + " numbers (" + (*timed ? "time, " : "") + rep->name() +
            (*with_velocity ? ", angular velocity" : "") + ")";
    };
    char* line = nullptr;
    std::size_t cap = 0, line_no = 0;
    ssize_t len;
    int status = 0;
    std::vector<Field> fields;
    std::size_t col = 0;
    while ((len = ::getline(&line, &cap, f)) >= 0) {
        ++line_no;
        std::string_view text(line, static_cast<std::size_t>(len));
        while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.remove_suffix(1);
        const std::size_t start = text.find_first_not_of(" \t");
        if (start == std::string_view::npos || text[start] == '#') continue;
        const std::string where = name + ":" + std::to_string(line_no);
        if (!split_numbers(text, fields, problem, col)) {
            report(err, where + ":" + std::to_string(col), problem);
            status = 2;
            continue;
        }
        if (!timed) {
            for (const bool t : {true, false})
                for (const bool w : {true, false}) {
                    if ((t && !given_times.empty()) || (w && !hermite)) continue;
                    // The four counts differ (a time is 1 number, a velocity 3): one layout fits.
                    if (fields.size() == rep->count() + (t ? 1 : 0) + (w ? 3 : 0)) timed = t, with_velocity = w;
                }
            if (!timed) {
                const std::size_t n = rep->count();
                report(err, where + ":1",
                       "expected " + std::to_string(n + (given_times.empty() ? 1 : 0)) + " numbers (" +
                           (given_times.empty() ? "time, " : "") + rep->name() + ")" +
                           (hermite ? ", with 3 more for the angular velocity," : "") +
                           (given_times.empty() ? " or " + std::to_string(n + (hermite ? 3 : 0)) + " without the time"
                                                : "") +
                           ", got " + std::to_string(fields.size()));
                status = 2;
                continue;
            }
            want = fields.size();
        }
        if (fields.size() != want) {
            report(err, where + ":1",
                   "expected " + layout() + " as the first key has, got " + std::to_string(fields.size()));
            status = 2;
            continue;
        }
        std::size_t o = 0;
        k.times.push_back(*timed ? fields[o++].value : double(k.keys.size()));
        std::vector<double> v;
        for (std::size_t i = 0; i < rep->count(); ++i) v.push_back(fields[o++].value);
        std::size_t field = 0;
        auto q = to_rotation(*rep, v, read, &field);
        if (!q) {
            // The number to blame, or the rotation's first number.
            const std::size_t first = o - rep->count();
            const std::size_t c = fields[first + (field ? field - 1 : 0)].column;
            report(err, where + ":" + std::to_string(c), q.error().message);
            status = 2;
            continue;
        }
        k.keys.push_back(*q);
        if (*with_velocity)
            k.velocities.push_back(
                {fields[o].value * rate_unit, fields[o + 1].value * rate_unit, fields[o + 2].value * rate_unit});
    }
    std::free(line);
    if (f != in) std::fclose(f);
    if (status) return status;  // nothing is written when reading failed
    if (!given_times.empty()) {
        if (given_times.size() != k.keys.size()) {
            report(err, "--times",
                   std::to_string(given_times.size()) + " times for " + std::to_string(k.keys.size()) + " keys");
            return 2;
        }
        k.times = given_times;
    }
    // Hermite keys without velocities: estimated once the keys' times are final.
    if (hermite && with_velocity && !*with_velocity) k.velocities = estimated_velocities(k);
    if (k.keys.empty()) {
        report(err, name, "no keys");
        return 2;
    }

    // Build the curve: a track for the interpolating methods, the B-spline on its own.
    std::function<CurvePoint<double>(double)> curve;
    std::optional<RotationTrack<double>> track;
    std::optional<CumulativeBSpline<double>> bspline;
    std::optional<BezierCurve<double>> bezier;
    if (bezier_curve) {
        // One curve with the keys as its controls, over the first key's time to the last's (the
        // inner keys' times are not used: a control has no time of its own).
        if (k.keys.size() < 2 || !(k.times.front() < k.times.back())) {
            report(err, name, "bezier-curve needs at least 2 keys, the last one's time after the first one's");
            return 2;
        }
        auto b = BezierCurve<double>::create(k.keys, k.times.front(), k.times.back());
        if (!b) {
            report(err, name, b.error().message);
            return 2;
        }
        bezier = std::move(b).value();
        curve = [&](double t) { return bezier->evaluate(t); };
    } else if (opt.method == "bspline") {
        const double dt = k.times.size() > 1 ? k.times[1] - k.times[0] : 1.0;
        for (std::size_t i = 1; i < k.times.size(); ++i)
            if (!(std::fabs((k.times[i] - k.times[i - 1]) - dt) <= 1e-9 * std::max(1.0, std::fabs(dt)))) {
                report(err, name,
                       "bspline needs evenly spaced key times; key " + std::to_string(i) + " breaks the spacing");
                return 2;
            }
        // Control i sits at time t_i: the curve covers [t_1, t_{n−2}].
        auto b = CumulativeBSpline<double>::create(k.keys, k.times.empty() ? 0.0 : k.times[0] + dt, dt);
        if (!b) {
            report(err, name, b.error().message);
            return 2;
        }
        bspline = std::move(b).value();
        curve = [&](double t) { return bspline->evaluate(t); };
    } else {
        const Interpolation mode = opt.method == "slerp" ? Interpolation::linear
            : opt.method == "nlerp"                      ? Interpolation::nlerp
            : opt.method == "squad"                      ? Interpolation::squad
            : opt.method == "bezier"                     ? Interpolation::bezier
            : opt.method == "spline"                     ? Interpolation::spline
                                                         : Interpolation::hermite;
        auto t = RotationTrack<double>::create(k.times, k.keys, mode, Extrapolation::clamp, k.velocities, ends);
        if (!t) {
            report(err, name, t.error().message);
            return 2;
        }
        track = std::move(t).value();
        curve = [&](double s) { return track->evaluate(s); };
    }
    const double t0 = bezier ? bezier->start_time() : bspline ? bspline->start_time() : track->start_time();
    const double t1 = bezier ? bezier->end_time() : bspline ? bspline->end_time() : track->end_time();

    std::vector<double> at;
    if (!opt.at.empty()) {
        if (!parse_list(opt.at, at, problem)) {
            report(err, "--at", problem);
            return 2;
        }
    } else {
        const int n = opt.samples > 0 ? opt.samples : 11;
        for (int i = 0; i < n; ++i) at.push_back(n == 1 ? t0 : t0 + (t1 - t0) * i / (n - 1));
    }

    const double unit = opt.degrees ? 1 / deg : 1.0;
    std::string buf;
    if (opt.header && !opt.json) buf = "t w x y z omega_x omega_y omega_z alpha_x alpha_y alpha_z\n";
    std::vector<CurvePoint<double>> points;
    for (double t : at) {
        const CurvePoint<double> p = curve(t);
        points.push_back(p);
        const double nums[] = {t,
                               p.rotation.w,
                               p.rotation.x,
                               p.rotation.y,
                               p.rotation.z,
                               p.angular_velocity.x * unit,
                               p.angular_velocity.y * unit,
                               p.angular_velocity.z * unit,
                               p.angular_acceleration.x * unit,
                               p.angular_acceleration.y * unit,
                               p.angular_acceleration.z * unit};
        if (opt.json) {
            nlohmann::ordered_json j;
            j["t"] = nums[0];
            j["wxyz"] = {nums[1], nums[2], nums[3], nums[4]};
            j["angular_velocity"] = {nums[5], nums[6], nums[7]};
            j["angular_acceleration"] = {nums[8], nums[9], nums[10]};
            buf += j.dump() + "\n";
        } else {
            for (std::size_t i = 0; i < 11; ++i) {
                if (i) buf += ' ';
                append_number(buf, nums[i]);
            }
            buf += '\n';
        }
    }
    std::optional<Construction> construction;
    if (opt.construction) {
        construction = construct(k, bezier_curve, *opt.construction, name, err);
        if (!construction) return 2;
        print_construction(*construction, opt.json, buf);
    }
    std::fwrite(buf.data(), 1, buf.size(), out);

    if (!opt.svg.empty()) {
        // A dense sampling for the picture, whatever was asked to print.
        SvgFigure fig;
        fig.title = "orient interpolate --method " + opt.method + " (" + std::to_string(k.keys.size()) + " keys)";
        for (int i = 0; i <= 400; ++i) {
            const double t = t0 + (t1 - t0) * i / 400.0;
            const CurvePoint<double> p = curve(t);
            fig.path.push_back(rotate(p.rotation, Vec3<double>{1, 0, 0}));
            fig.times.push_back(t);
            fig.speeds.push_back(norm(p.angular_velocity) * unit);
        }
        for (const auto& q : k.keys) fig.keys.push_back(rotate(q, Vec3<double>{1, 0, 0}));
        if (construction) {
            // Each intermediate slerp of the construction, as the x axis's path along it.
            for (const auto& arc : construction->arcs) {
                std::vector<Vec3<double>>& path = fig.construction.arcs.emplace_back();
                for (const auto& q : arc) path.push_back(rotate(q, Vec3<double>{1, 0, 0}));
            }
            for (const auto& level : construction->levels)
                for (const auto& q : level) fig.construction.points.push_back(rotate(q, Vec3<double>{1, 0, 0}));
            fig.construction.label = "de Casteljau at t = " + format_number(construction->t, 6) + " (segment " +
                std::to_string(construction->segment) + ", u = " + format_number(construction->u, 4) + ")";
        }
        fig.speed_unit = opt.degrees ? "°/s" : "rad/s";
        if (auto e = write_svg_atomically(opt.svg, fig)) {
            report(err, opt.svg, *e);
            return 2;
        }
    }
    return 0;
}

}  // namespace orient::cli
