// A program outside orient's tree, built against an installed orient.
#include <orient/orient.hpp>

#include <cstdio>

int main() {
    const auto q = orient::to_quat(orient::EulerAngles<double>{{0.5, 0.25, -0.125}, orient::euler_order::ZYX});
    const auto e = orient::to_euler(orient::to_matrix(q), orient::euler_order::ZYX);
    const double err = orient::angular_distance(orient::to_quat(e.euler), q);
    std::printf("orient %s, round-trip error %g rad\n", ORIENT_VERSION_STRING, err);
    if (!(err < 1e-14)) return 1;
    std::printf("consumer: ok\n");
    return 0;
}
