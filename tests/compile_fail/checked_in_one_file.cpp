// Defining ORIENT_CHECKED in one file of an unchecked build would check that file's inline
// functions only (rotate aborts, the compiled slerp returns garbage) and give two definitions of
// each inline function: it is a build property, and defining it here stops the build.
#ifndef ORIENT_ACCEPTED
#define ORIENT_CHECKED
#endif
#include <orient/quat.hpp>

orient::Vec3<double> turned(const orient::Quat<double>& q) { return q * orient::Vec3<double>{1, 0, 0}; }
