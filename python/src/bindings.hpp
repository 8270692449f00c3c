#pragma once
// The parts of the extension module orient._core, each binding one area.

#include <pybind11/pybind11.h>

namespace orient::python {

void bind_rotation(pybind11::module_& m);
void bind_curves(pybind11::module_& m);
void bind_mocap(pybind11::module_& m);
void bind_single(pybind11::module_& m);  // single.cpp: the one-rotation fast paths
void bind_conventions(pybind11::module_& m);  // conventions.cpp: other tools' conventions
void bind_rigid(pybind11::module_& m);  // rigid.cpp: RigidTransform's kernels
void bind_edit(pybind11::module_& m);  // edit.cpp: retargeting, IK, BVH from arrays
void bind_fbx(pybind11::module_& m);  // fbx.cpp: FBX, Collada and the rest of assimp's formats

}  // namespace orient::python
