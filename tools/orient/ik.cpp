// `orient ik two-bone` and `orient ik chain`: one IK problem given by its points, solved and
// printed (text or JSON): what a script or the page (its IK view) asks of orient/anim/ik.hpp
// without a BVH file.
#include "ik.hpp"

#include "common.hpp"
#include "numbers.hpp"

#include <orient/anim/ik.hpp>

#include <nlohmann/json.hpp>

#include <cmath>
#include <numbers>

namespace orient::cli {
namespace {

nlohmann::json js(const Vec3<double>& v) { return {v.x, v.y, v.z}; }
nlohmann::json js(const Quat<double>& q) { return {q.w, q.x, q.y, q.z}; }

std::string text(const Vec3<double>& v) {
    return format_number(v.x) + " " + format_number(v.y) + " " + format_number(v.z);
}
std::string text(const Quat<double>& q) {
    return format_number(q.w) + " " + format_number(q.x) + " " + format_number(q.y) + " " + format_number(q.z);
}

}  // namespace

std::optional<Vec3<double>> parse_point(const std::string& text, const char* option, std::FILE* err) {
    std::vector<Field> f;
    std::string problem;
    std::size_t column = 0;
    if (!split_numbers(text, f, problem, column)) {
        report(err, option, printable(text) + ": " + problem + " at column " + std::to_string(column));
        return std::nullopt;
    }
    if (f.size() != 3) {
        report(err, option, printable(text) + ": expected three numbers X,Y,Z, found " + std::to_string(f.size()));
        return std::nullopt;
    }
    return Vec3<double>{f[0].value, f[1].value, f[2].value};
}

int run_ik_two_bone(const IkTwoBoneOptions& o, std::FILE* out, std::FILE* err) {
    const auto a = parse_point(o.root, "--root", err), b = parse_point(o.mid, "--mid", err),
               c = parse_point(o.end, "--end", err), t = parse_point(o.target, "--target", err);
    if (!a || !b || !c || !t) return 2;
    anim::TwoBoneGoal<double> g;
    g.target = *t;
    if (!o.pole.empty() && !(g.pole = parse_point(o.pole, "--pole", err))) return 2;
    if (!o.hinge.empty() && !(g.hinge = parse_point(o.hinge, "--hinge", err))) return 2;
    if (!(o.soften > 0 && o.soften <= 1)) {
        report(err, "--soften", "the soften ratio must be in (0, 1], got " + format_number(o.soften));
        return 2;
    }
    if (!(o.weight >= 0 && o.weight <= 1)) {
        report(err, "--weight", "the weight must be between 0 and 1, got " + format_number(o.weight));
        return 2;
    }
    g.soften = o.soften;
    g.weight = o.weight;
    const double l1 = norm(*b - *a), l2 = norm(*c - *b);
    if (!(l1 > 0) || !(l2 > 0)) {
        report(err, l1 > 0 ? "--end" : "--mid", "the two bones must have a length: the joints coincide");
        return 2;
    }
    const auto s = anim::solve_two_bone(*a, *b, *c, g);
    if (o.json) {
        nlohmann::json j = {{"mid", js(s.mid)},
                            {"end", js(s.end)},
                            {"root_rotation", js(s.root_rotation)},
                            {"mid_rotation", js(s.mid_rotation)},
                            {"error", s.error},
                            {"reachable", s.reachable},
                            {"ill_conditioned", s.ill_conditioned},
                            {"reach", l1 + l2},
                            {"shortest", std::abs(l1 - l2)},
                            {"soften_from", o.soften * (l1 + l2)}};
        std::fprintf(out, "%s\n", j.dump(2).c_str());
        return 0;
    }
    std::fprintf(out, "mid %s\nend %s\nroot_rotation %s\nmid_rotation %s\nerror %s\n%s%s", text(s.mid).c_str(),
                 text(s.end).c_str(), text(s.root_rotation).c_str(), text(s.mid_rotation).c_str(),
                 format_number(s.error).c_str(), s.reachable ? "" : "out of reach: the chain points at the target\n",
                 s.ill_conditioned ? "ill-conditioned: the pole is near the root-target line\n" : "");
    return 0;
}

int run_ik_chain(const IkChainOptions& o, std::FILE* out, std::FILE* err) {
    if (o.solver != "ccd" && o.solver != "fabrik") {
        report(err, "--solver", "'" + printable(o.solver) + "': use ccd or fabrik");
        return 2;
    }
    anim::IkChain<double> chain;
    for (const std::string& item : split_list(o.offsets, ';')) {
        const auto v = parse_point(item, "--offsets", err);
        if (!v) return 2;
        chain.offsets.push_back(*v);
    }
    if (chain.offsets.size() < 2) {
        report(err, "--offsets", "a chain needs at least two offsets (a joint and its effector), separated by ';'");
        return 2;
    }
    chain.rotations.assign(chain.offsets.size() - 1, Quat<double>::identity());
    const auto t = parse_point(o.target, "--target", err);
    if (!t) return 2;
    const double unit = o.degrees ? std::numbers::pi / 180 : 1;
    for (const std::string& item : o.limits) {
        // JOINT:SWING1,SWING2,TWISTMIN,TWISTMAX about the bone (the joint's next offset).
        const std::size_t colon = item.find(':');
        std::size_t j = 0;
        std::vector<Field> f;
        std::string problem;
        std::size_t column = 0;
        if (colon == std::string::npos || !parse_count(item.substr(0, colon), j) ||
            !split_numbers(item.substr(colon + 1), f, problem, column) || f.size() != 4) {
            report(err, "--limit", "'" + printable(item) + "': expected JOINT:SWING1,SWING2,TWISTMIN,TWISTMAX");
            return 2;
        }
        if (j >= chain.rotations.size()) {
            report(err, "--limit",
                   "'" + printable(item) + "': joint " + std::to_string(j) + " is out of range (" +
                       std::to_string(chain.rotations.size()) + " joints)");
            return 2;
        }
        const Vec3<double> bone = chain.offsets[j + 1];
        if (!(norm(bone) > 0)) {
            report(err, "--limit", "'" + printable(item) + "': the joint's bone has no length to twist about");
            return 2;
        }
        anim::SwingTwistLimit<double> l;
        l.twist_axis = bone / norm(bone);
        l.swing_axis = std::abs(l.twist_axis.x) < 0.9 ? Vec3<double>{1, 0, 0} : Vec3<double>{0, 1, 0};
        l.swing_1 = f[0].value * unit, l.swing_2 = f[1].value * unit;
        l.twist_min = f[2].value * unit, l.twist_max = f[3].value * unit;
        if (!(l.swing_1 >= 0 && l.swing_2 >= 0 && l.twist_min <= l.twist_max)) {
            report(err, "--limit", "'" + printable(item) + "': swings must be ≥ 0 and the twist range ordered");
            return 2;
        }
        chain.limits.resize(chain.rotations.size());
        chain.limits[j] = l;
    }
    anim::ChainOptions<double> co;
    co.max_iterations = std::size_t(std::max(o.iterations, 0));
    co.tolerance = o.tolerance;
    const auto s = o.solver == "ccd" ? anim::solve_ccd(chain, *t, co) : anim::solve_fabrik(chain, *t, co);
    std::vector<Vec3<double>> x(chain.offsets.size());
    anim::chain_positions(chain, std::span<Vec3<double>>(x));
    // Each limit's cone as rays: the bone's direction (world) at the cone's edge, `cones` of them,
    // from the joint, with the joint's twist as solved.
    nlohmann::json cones = nlohmann::json::array();
    Quat<double> parent = Quat<double>::identity();
    for (std::size_t j = 0; j < chain.rotations.size(); ++j) {
        if (j < chain.limits.size() && chain.limits[j] && o.cones > 0) {
            const auto& l = *chain.limits[j];
            Vec3<double> e1 = l.swing_axis - dot(l.swing_axis, l.twist_axis) * l.twist_axis;
            if (!(norm(e1) > 1e-9)) e1 = cross(l.twist_axis, Vec3<double>{0, 0, 1});
            e1 = e1 / norm(e1);
            const Vec3<double> e2 = cross(l.twist_axis, e1);
            nlohmann::json rays = nlohmann::json::array();
            for (int k = 0; k < o.cones; ++k) {
                const double phi = 2 * std::numbers::pi * k / o.cones;
                const Vec3<double> sv = l.swing_1 * std::cos(phi) * e1 + l.swing_2 * std::sin(phi) * e2;
                const double angle = norm(sv);
                const Quat<double> swing = angle > 0
                    ? Quat<double>::from_scalar_vector(std::cos(angle / 2), std::sin(angle / 2) / angle * sv)
                    : Quat<double>::identity();
                rays.push_back(js(rotate(parent * l.reference * swing, l.twist_axis)));
            }
            cones.push_back({{"joint", j},
                             {"apex", js(x[j])},
                             {"rays", rays},
                             {"violation", anim::violation(l, chain.rotations[j])}});
        }
        parent = parent * chain.rotations[j];
    }
    if (o.json) {
        nlohmann::json pos = nlohmann::json::array(), rot = nlohmann::json::array();
        for (const auto& p : x) pos.push_back(js(p));
        for (const auto& q : chain.rotations) rot.push_back(js(q));
        nlohmann::json j = {{"positions", pos},           {"rotations", rot},         {"error", s.error},
                            {"iterations", s.iterations}, {"converged", s.converged}, {"cones", cones}};
        std::fprintf(out, "%s\n", j.dump(2).c_str());
        return 0;
    }
    for (std::size_t i = 0; i < x.size(); ++i)
        std::fprintf(out, "%s %zu %s\n", i + 1 < x.size() ? "joint" : "effector", i, text(x[i]).c_str());
    std::fprintf(out, "error %s after %zu iterations%s\n", format_number(s.error).c_str(), s.iterations,
                 s.converged ? "" : " (not converged)");
    return 0;
}

}  // namespace orient::cli
