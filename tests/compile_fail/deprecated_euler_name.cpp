// euler_order::XYZ and euler_order::xyz, the names of earlier releases, differ only in case but
// are different rotations: they are deprecated for orient::intrinsic::XYZ and extrinsic::xyz.
#include <orient/euler.hpp>

orient::EulerOrder order() {
#ifdef ORIENT_ACCEPTED
    return orient::intrinsic::XYZ;
#else
    return orient::euler_order::XYZ;
#endif
}
