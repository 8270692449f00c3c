#include "demo.hpp"

#include "common.hpp"
#include "numbers.hpp"
#include "representation.hpp"

#include <orient/orient.hpp>

#include <numbers>
#include <string>
#include <vector>

namespace orient::cli {

namespace {

constexpr double deg = std::numbers::pi / 180.0;

std::string nums(const std::vector<double>& v, int precision = 10) {
    std::string s;
    for (std::size_t i = 0; i < v.size(); ++i) {
        if (i) s += "  ";
        append_number(s, v[i], precision);
    }
    return s;
}

std::string angles_deg(const EulerAngles<double>& e) {
    return nums({e.angles[0] / deg, e.angles[1] / deg, e.angles[2] / deg}, 8);
}

}  // namespace

int run_demo(const DemoOptions& options, std::FILE* out, std::FILE* err) {
    std::string s;
    if (const int rc = run_mocap_tour(options, s, err)) return rc;
    s += "orient demo — one orientation, every representation\n";
    s += "====================================================\n\n";
    s += "Conventions (docs/conventions.md): Hamilton quaternions, active rotations of column\n"
         "vectors (v' = R v), right-handed frames. Euler sequences: upper case intrinsic (axes move\n"
         "with the body), lower case extrinsic (fixed axes); XYZ(a,b,c) = Rx(a)·Ry(b)·Rz(c).\n\n";

    // An aircraft attitude: heading 30°, pitch 20°, bank 10° (intrinsic ZYX, aerospace order).
    const EulerAngles<double> attitude{{30 * deg, 20 * deg, 10 * deg}, intrinsic::ZYX};
    const Quat<double> q = to_quat(attitude);
    s += "The rotation: intrinsic ZYX (yaw, pitch, roll) = (30°, 20°, 10°)\n\n";
    const char* reps[][2] = {{"wxyz", "quaternion, scalar first (w x y z)"},
                             {"xyzw", "quaternion, scalar last — Eigen/glTF/scipy/Unity memory order"},
                             {"axis-angle", "unit axis, then angle (degrees)"},
                             {"rotvec", "rotation vector = axis · angle (degrees)"}};
    for (const auto& r : reps) {
        const auto rep = parse_representation(r[0]);
        const bool in_degrees = rep->kind == RepKind::axis_angle || rep->kind == RepKind::rotvec;
        s += "  " + std::string(r[1]) + ":\n    " + nums(from_rotation(*rep, q, in_degrees, false)) + "\n";
    }
    const Mat3<double> m = to_matrix(q);
    s += "  rotation matrix (row-major, for column vectors; its transpose is the row-vector form):\n";
    for (int r = 0; r < 3; ++r) s += "    " + nums({m(r, 0), m(r, 1), m(r, 2)}) + "\n";

    s += "\n  The same rotation in all 24 Euler conventions (degrees):\n";
    for (std::size_t i = 0; i < 12; ++i) {
        const EulerOrder a = euler_order::all[i], b = euler_order::all[i + 12];
        const auto ea = to_euler(q, a), eb = to_euler(q, b);
        std::string left = "    " + to_string(a) + "  " + angles_deg(ea.euler);
        left.resize(std::max<std::size_t>(left.size(), 48), ' ');
        s += left + to_string(b) + "  " + angles_deg(eb.euler) + "\n";
    }
    s += "  (ZYX and xyz list the same three numbers in reverse: XYZ(a,b,c) = zyx(c,b,a).)\n";

    s += "\nGimbal lock, worked\n-------------------\n";
    const EulerAngles<double> locked{{40 * deg, 90 * deg, 10 * deg}, intrinsic::ZYX};
    const Quat<double> ql = to_quat(locked);
    s += "Intrinsic ZYX (40°, 90°, 10°): pitch 90° lines the roll axis up with the yaw axis, so only\n"
         "yaw − roll = 30° is defined. Every (30° + t, 90°, t) is the same rotation:\n";
    for (double t : {0.0, 10.0, -50.0}) {
        const EulerAngles<double> e{{(30 + t) * deg, 90 * deg, t * deg}, intrinsic::ZYX};
        s += "    (" + nums({30 + t, 90, t}, 6) +
            ")  distance from the original: " + format_number(angular_distance(to_quat(e), ql) / deg, 3) + "°\n";
    }
    const auto r3 = to_euler(ql, intrinsic::ZYX);
    const auto r1 = to_euler(ql, intrinsic::ZYX, GimbalZero::first);
    s += "orient reports the lock and answers deterministically:\n";
    s += "    to_euler(q, ZYX)                    = (" + angles_deg(r3.euler) +
        ")  gimbal_lock = " + (r3.gimbal_lock ? "true" : "false") + "   (third angle set to 0)\n";
    s += "    to_euler(q, ZYX, GimbalZero::first) = (" + angles_deg(r1.euler) +
        ")  gimbal_lock = " + (r1.gimbal_lock ? "true" : "false") + "   (first angle set to 0)\n";
    s +=
        "    both round-trip to the same rotation: " + format_number(angular_distance(to_quat(r3.euler), ql) / deg, 3) +
        "° and " + format_number(angular_distance(to_quat(r1.euler), ql) / deg, 3) + "° away.\n";
    const auto near =
        to_euler(to_quat(EulerAngles<double>{{40 * deg, 89.999 * deg, 10 * deg}, intrinsic::ZYX}), intrinsic::ZYX);
    s += "    one millidegree from the lock, the angles come back exactly: (" + angles_deg(near.euler) +
        ")  gimbal_lock = " + (near.gimbal_lock ? "true" : "false") + "\n";

    s += "\nInterpolating across ±180°\n--------------------------\n";
    const EulerAngles<double> ea{{170 * deg, 0, 0}, intrinsic::ZYX}, eb{{-170 * deg, 0, 0}, intrinsic::ZYX};
    const auto mid = lerp_euler(ea, eb, 0.5);
    const auto mid_q = slerp(to_quat(ea), to_quat(eb), 0.5);
    s += "Yaw 170° → −170°: the naive average of the numbers is 0°, the wrong way round.\n";
    s += "    lerp_euler at t = 0.5: yaw " + format_number(mid.angles[0] / deg, 6) + "°\n";
    s += "    slerp at t = 0.5:      yaw " + format_number(to_euler(mid_q, intrinsic::ZYX).euler.angles[0] / deg, 6) +
        "° (20° of turning in all, never 340°)\n";
    s += "\nInterpolating through keys\n--------------------------\n";
    // Four keys one second apart, and what each method makes between them.
    const std::vector<Quat<double>> keys = {Quat<double>::identity(),
                                            to_quat(EulerAngles<double>{{90 * deg, 0, 0}, intrinsic::ZYX}),
                                            to_quat(EulerAngles<double>{{90 * deg, 45 * deg, 0}, intrinsic::ZYX}),
                                            to_quat(EulerAngles<double>{{0, 45 * deg, 60 * deg}, intrinsic::ZYX})};
    const std::vector<double> times = {0, 1, 2, 3};
    s += "Keys at t = 0, 1, 2, 3 s: identity, yaw 90°, then pitch 45°, then yaw back and roll 60° (ZYX).\n";
    s += "Angular speed |ω| (°/s) just before and after t = 1, and the path length (°):\n";
    const std::pair<const char*, Interpolation> modes[] = {{"slerp ", Interpolation::slerp},
                                                           {"squad ", Interpolation::squad},
                                                           {"bezier", Interpolation::bezier},
                                                           {"spline", Interpolation::spline}};
    for (const auto& [name, mode] : modes) {
        const auto track = RotationTrack<double>::create(times, keys, mode);
        if (!track) {
            report(err, "demo", track.error());
            return 1;
        }
        const double before = norm(track->evaluate(1 - 1e-6).angular_velocity) / deg;
        const double after = norm(track->evaluate(1 + 1e-6).angular_velocity) / deg;
        double length = 0;
        Quat<double> prev = track->sample(0);
        for (int k = 1; k <= 3000; ++k) {
            const Quat<double> next = track->sample(3.0 * k / 3000);
            length += angular_distance(prev, next);
            prev = next;
        }
        s += "    " + std::string(name) + "  " + format_number(before, 4) + " → " + format_number(after, 4) +
            "    path " + format_number(length / deg, 4) + "\n";
    }
    s += "slerp takes the shortest arcs but its speed jumps at every key; squad and the Bézier spline\n"
         "keep the speed continuous (C¹); the C² spline keeps the angular acceleration continuous too.\n"
         "See docs/interpolation.md, and draw any of them: orient interpolate --method spline --keys K --svg out.svg\n";

    s += "\nTry: orient convert --from euler:ZYX --to wxyz,matrix --degrees 30 20 10\n";
    std::fputs(s.c_str(), out);
    return std::ferror(out) ? 1 : 0;
}

}  // namespace orient::cli
