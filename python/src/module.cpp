// orient._core: the compiled half of the Python package (the other half, python/orient/, gives
// it scipy's interface). Everything here works on NumPy arrays; docs/python.md describes it.

#include "bindings.hpp"

#include <orient/version.hpp>

PYBIND11_MODULE(_core, m) {
    m.doc() = "orient's compiled kernels (use the orient package, not this module)";
    m.attr("version") = ORIENT_VERSION_STRING;
    orient::python::bind_rotation(m);
    orient::python::bind_curves(m);
    orient::python::bind_mocap(m);
    orient::python::bind_single(m);
    orient::python::bind_conventions(m);
    orient::python::bind_rigid(m);
    orient::python::bind_edit(m);
    orient::python::bind_fbx(m);
}
