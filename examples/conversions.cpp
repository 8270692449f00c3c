// Conversions: one rotation through every representation and back.
#include <orient/orient.hpp>

#include <algorithm>
#include <cstdio>
#include <numbers>

int main() {
    using namespace orient;
    constexpr double deg = std::numbers::pi / 180;

    // Name the order you mean: there is no positional 4-number constructor.
    const Quat<double> q = normalize(Quat<double>::from_wxyz(0.9, 0.1, 0.3, 0.2));

    const Mat3<double> m = to_matrix(q);  // row-major, for column vectors
    const AxisAngle<double> aa = to_axis_angle(q);  // angle in [0, π]
    const RotationVector<double> rv = to_rotation_vector(q);  // axis · angle
    const auto e = to_euler(q, intrinsic::ZYX);  // intrinsic yaw, pitch, roll

    std::printf("q      = w %.6f  x %.6f  y %.6f  z %.6f\n", q.w, q.x, q.y, q.z);
    std::printf("m row0 = %.6f %.6f %.6f\n", m(0, 0), m(0, 1), m(0, 2));
    std::printf("axis   = %.6f %.6f %.6f, angle %.4f°\n", aa.axis.x, aa.axis.y, aa.axis.z, aa.angle / deg);
    std::printf("rotvec = %.6f %.6f %.6f\n", rv.vector.x, rv.vector.y, rv.vector.z);
    std::printf("ZYX    = %.4f° %.4f° %.4f°\n", e.euler.angles[0] / deg, e.euler.angles[1] / deg,
                e.euler.angles[2] / deg);

    // Every path leads back to the same rotation (q and −q are equal as rotations).
    const double worst = std::max({angular_distance(to_quat(m), q), angular_distance(to_quat(aa), q),
                                   angular_distance(to_quat(rv), q), angular_distance(to_quat(e.euler), q)});
    std::printf("largest round-trip error: %.3g rad\n", worst);
    return worst < 1e-14 ? 0 : 1;
}
