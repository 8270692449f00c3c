"""orient: 3D orientation — representations, conversions, interpolation, motion capture.

A drop-in for scipy's rotations: ``from orient import Rotation, Slerp, RotationSpline``
where scipy users write ``from scipy.spatial.transform import ...``. Arrays of rotations run on
orient's SIMD batch kernels. Motion capture: ``orient.bvh``, ``orient.gltf``, ``orient.fbx`` (FBX and
Collada), ``orient.anim`` (with retargeting), ``orient.ik``. Other
tools' conventions (Unity, Unreal, Maya, Blender, three.js, ROS, aerospace): ``orient.conventions``.
See docs/python.md.
"""

from . import _core
from ._curves import (BezierCurve, BezierSpline, CumulativeBSpline, HermiteSpline, InterpolatingSpline,
                      RotationSpline, RotationTrack, Slerp, Squad)
from ._errors import FileFormatError
from ._euler import euler_filter
from ._geometric import geometric_slerp
from ._rigid import DecoupledSlerp, RigidTransform, ScLerp
from ._rotation import Rotation

__version__ = _core.version

__all__ = ["Rotation", "RigidTransform", "ScLerp", "DecoupledSlerp", "Slerp", "RotationSpline", "BezierCurve", "BezierSpline", "CumulativeBSpline",
           "HermiteSpline", "InterpolatingSpline", "RotationTrack", "Squad", "FileFormatError", "geometric_slerp", "euler_filter", "bvh", "gltf",
           "fbx", "anim", "ik", "conventions", "__version__"]


def __getattr__(name):
    # The motion-capture modules load on first use (they import nothing heavy, but keep
    # `import orient` minimal for the one-rotation case).
    if name in ("bvh", "gltf", "fbx", "anim", "ik", "conventions"):
        import importlib
        return importlib.import_module(f".{name}", __name__)
    raise AttributeError(f"module 'orient' has no attribute {name!r}")
