// Four numbers in braces are w-last in Eigen's storage and w-first in GLM's and Eigen's
// constructors: orient refuses to guess, and the diagnostic names the two spellings that say it.
#include <orient/quat.hpp>

orient::Quat<float> identity() {
#ifdef ORIENT_ACCEPTED
    return orient::Quat<float>::from_xyzw(0, 0, 0, 1);
#else
    return orient::Quat<float>{0, 0, 0, 1};
#endif
}

orient::Quat<double> identity_of_doubles() {
#ifdef ORIENT_ACCEPTED
    return orient::Quat<double>::from_wxyz(1.0, 0.0, 0.0, 0.0);
#else
    return orient::Quat<double>(1.0, 0.0, 0.0, 0.0);
#endif
}
