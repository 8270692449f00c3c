#include "interpolate.hpp"
#include "json.hpp"

#include "common.hpp"
#include "numbers.hpp"
#include "curve_build.hpp"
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

// The picture: each curve densely sampled over its own range, the keys, the construction, and
// with --svg-euler the curves' Euler angles in that convention.
SvgFigure figure(const InterpolateOptions& opt, const std::vector<std::string>& methods,
                 const std::vector<BuiltCurve>& curves, const Keyed& k, const std::optional<Construction>& construction,
                 const std::optional<Representation>& euler) {
    const double unit = opt.degrees ? 1 / deg : 1.0;
    SvgFigure fig;
    fig.title = "orient interpolate --method " + opt.method + " (" + std::to_string(k.keys.size()) + " keys)";
    for (std::size_t m = 0; m < curves.size(); ++m) {
        const BuiltCurve& c = curves[m];
        SvgCurve& sc = fig.curves.emplace_back();
        sc.label = methods[m];
        if (!c.domain.empty()) fig.notes.push_back(c.domain);
        for (int i = 0; i <= 400; ++i) {
            const double t = c.t0 + (c.t1 - c.t0) * i / 400.0;
            const CurvePoint<double> p = c.at(t);
            sc.path.push_back(rotate(p.rotation, Vec3<double>{1, 0, 0}));
            sc.times.push_back(t);
            sc.speeds.push_back(norm(p.angular_velocity) * unit);
            if (euler) {
                bool lock = false;
                double distance = 90;
                const auto a = from_rotation(*euler, p.rotation, true, false, &lock, &distance);
                sc.euler.push_back({a[0], a[1], a[2]});
                sc.near_lock.push_back(lock || distance <= opt.lock_degrees);
            }
        }
    }
    for (const auto& q : k.keys) fig.keys.push_back(rotate(q, Vec3<double>{1, 0, 0}));
    fig.key_times = k.times;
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
    if (euler) {
        fig.euler_name = euler->name();
        const auto names = column_names(*euler);
        for (std::size_t i = 0; i < 3; ++i) fig.euler_axes[i] = names[i];
        fig.lock_degrees = opt.lock_degrees;
    }
    return fig;
}

}  // namespace

int run_interpolate(const InterpolateOptions& opt, std::FILE* in, std::FILE* out, std::FILE* err) {
    // The methods: one, or several drawn together (each printed in its own block).
    const std::vector<std::string> methods = split_list(opt.method);
    for (std::size_t i = 0; i < methods.size(); ++i) {
        const std::string& m = methods[i];
        if (std::none_of(std::begin(curve_methods), std::end(curve_methods), [&](const char* c) { return m == c; })) {
            report(err, "--method",
                   "unknown method '" + printable(m) +
                       "': use slerp, nlerp, squad, bezier, bezier-curve, bspline, spline or hermite (or several, "
                       "comma-separated)");
            return 2;
        }
        if (std::find(methods.begin(), methods.begin() + std::ptrdiff_t(i), m) != methods.begin() + std::ptrdiff_t(i)) {
            report(err, "--method", "'" + m + "' is listed twice");
            return 2;
        }
    }
    const auto uses = [&](const char* m) { return std::find(methods.begin(), methods.end(), m) != methods.end(); };
    auto rep = parse_representation(opt.from);
    if (!rep) {
        report(err, "--from", rep.error().message);
        return 2;
    }
    std::optional<Representation> euler;
    if (!opt.svg_euler.empty()) {
        auto e = parse_representation(opt.svg_euler);
        if (!e || e->kind != RepKind::euler) {
            report(err, "--svg-euler",
                   e ? "'" + e->name() +
                           "' is not Euler angles: use euler:SEQ or a tool's angles (ros:rpy, "
                           "threejs:XYZ, …)"
                     : e.error().message);
            return 2;
        }
        if (opt.svg.empty()) {
            report(err, "--svg-euler", "draws in the --svg picture: give --svg FILE too");
            return 2;
        }
        euler = *e;
    }
    if (!(opt.lock_degrees >= 0 && opt.lock_degrees <= 90)) {
        report(err, "--lock-degrees", "must be between 0 and 90, got " + format_number(opt.lock_degrees));
        return 2;
    }
    std::vector<double> given_times;
    std::string problem;
    if (!opt.times.empty() && !parse_list(opt.times, given_times, problem)) {
        report(err, "--times", problem);
        return 2;
    }
    const bool hermite = uses("hermite");
    SplineEnds<double> ends;
    const double rate_unit = opt.degrees ? deg : 1.0;
    if ((!opt.start_velocity.empty() || !opt.end_velocity.empty()) && !uses("spline")) {
        report(err, opt.start_velocity.empty() ? "--end-velocity" : "--start-velocity",
               "applies to --method spline (the C² spline's end conditions), not " + opt.method);
        return 2;
    }
    if (!parse_end_velocity(opt.start_velocity, "--start-velocity", rate_unit, ends.start_velocity, err) ||
        !parse_end_velocity(opt.end_velocity, "--end-velocity", rate_unit, ends.end_velocity, err))
        return 2;
    // The construction belongs to the first Bézier method listed.
    const auto bezier_method = std::find_if(methods.begin(), methods.end(),
                                            [](const std::string& m) { return m == "bezier" || m == "bezier-curve"; });
    if (opt.construction && bezier_method == methods.end()) {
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

    // Build every curve before printing anything.
    std::vector<BuiltCurve> curves;
    for (const std::string& m : methods) {
        auto c = build_curve(m, k, ends, name, err);
        if (!c) return 2;
        curves.push_back(std::move(*c));
    }
    std::vector<double> at;
    if (!opt.at.empty() && !parse_list(opt.at, at, problem)) {
        report(err, "--at", problem);
        return 2;
    }
    std::optional<Construction> construction;
    if (opt.construction) {
        construction = construct(k, *bezier_method == "bezier-curve", *opt.construction, name, err);
        if (!construction) return 2;
    }

    const double unit = opt.degrees ? 1 / deg : 1.0;
    std::string buf;
    if (opt.header && !opt.json) buf = "t w x y z omega_x omega_y omega_z alpha_x alpha_y alpha_z\n";
    for (std::size_t m = 0; m < methods.size(); ++m) {
        const BuiltCurve& curve = curves[m];
        std::vector<double> times = at;
        if (opt.at.empty()) {  // evenly spaced over this curve's own range
            const int n = opt.samples > 0 ? opt.samples : 11;
            for (int i = 0; i < n; ++i)
                times.push_back(n == 1 ? curve.t0 : curve.t0 + (curve.t1 - curve.t0) * i / (n - 1));
        }
        if (methods.size() > 1 && !opt.json) buf += "# method " + methods[m] + "\n";
        for (double t : times) {
            const CurvePoint<double> p = curve.at(t);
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
                if (methods.size() > 1) j["method"] = methods[m];
                j["t"] = nums[0];
                j["wxyz"] = {nums[1], nums[2], nums[3], nums[4]};
                j["angular_velocity"] = {nums[5], nums[6], nums[7]};
                j["angular_acceleration"] = {nums[8], nums[9], nums[10]};
                buf += json_text(j) + "\n";
            } else {
                for (std::size_t i = 0; i < 11; ++i) {
                    if (i) buf += ' ';
                    append_number(buf, nums[i]);
                }
                buf += '\n';
            }
        }
    }
    if (construction) print_construction(*construction, opt.json, buf);
    std::fwrite(buf.data(), 1, buf.size(), out);
    // A curve that does not cover the keys' times says so (the B-spline), on stderr: the
    // samples on stdout stay plain.
    for (const BuiltCurve& c : curves)
        if (!c.domain.empty()) std::fprintf(err, "note: %s\n", c.domain.c_str());

    if (!opt.svg.empty()) {
        if (auto e = write_svg_atomically(opt.svg, figure(opt, methods, curves, k, construction, euler))) {
            report(err, opt.svg, *e);
            return 2;
        }
    }
    return 0;
}

}  // namespace orient::cli
