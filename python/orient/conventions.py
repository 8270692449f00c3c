"""Other tools' rotation conventions: ROS, aerospace, three.js, Blender, Maya, Unity, Unreal, GLM, Eigen.

The C++ library's ``orient/conventions.hpp`` on arrays (docs/conventions.md, "Other tools'
conventions"). ``Rotation.from_euler`` stays scipy's; these read and write the numbers as each
tool holds them::

    from orient import conventions
    r = conventions.from_tool("unity", [10, 20, 30], degrees=True)   # Quaternion.Euler(10, 20, 30)
    conventions.to_tool("maya:xyz", r, degrees=True)                  # rotateX, rotateY, rotateZ

Angles are in the tool's own order (Unreal: pitch, yaw, roll; ROS: roll, pitch, yaw; aerospace:
yaw, pitch, roll; the others per axis x, y, z), in radians unless ``degrees``. Rotations are in
orient's right-handed frame: Unity's and Unreal's left-handed ones are carried over by mirroring
one axis (z for Unity, y for Unreal), as the C++ library does.
"""

import warnings

import numpy as np

from . import _core
from ._rotation import Rotation, _GIMBAL_WARNING

__all__ = ["from_tool", "to_tool", "names", "info", "from_ros_rpy", "to_ros_rpy", "from_aerospace", "to_aerospace",
           "from_threejs", "to_threejs", "from_blender", "to_blender", "from_maya", "to_maya", "from_unity",
           "to_unity", "from_unreal", "to_unreal"]


def names():
    """One name of each tool convention (three.js, Blender and Maya take any of the six orders)."""
    return list(_core.tool_examples)


def info(name):
    """``(name, kind, number_names)``: kind ``"euler"`` or ``"xyzw"``, and the tool's names for its numbers."""
    n, kind, number_names = _core.tool_info(name)
    return n, kind, tuple(number_names)


def from_tool(name, values, degrees=False):
    """The rotation of a tool's numbers: three Euler angles per row, or GLM's/Eigen's x, y, z, w.

    ``values`` has shape (3,) or (N, 3) (four for ``glm`` and ``eigen``). An unknown name or an
    order the tool does not take is a ValueError that says what is accepted.
    """
    _, kind, _ = _core.tool_info(name)
    if kind == "xyzw":
        return Rotation.from_quat(values)
    a = np.asarray(values, dtype=np.float64)
    single = a.ndim == 1
    if a.shape[-1:] != (3,) or a.ndim > 2:
        raise ValueError(f"Expected `values` of shape (3,) or (N, 3) for {name!r}, got {a.shape}.")
    rows = np.ascontiguousarray(np.deg2rad(a) if degrees else a).reshape(-1, 3)
    q = _core.tool_from(name, rows)
    return Rotation.from_quat(q[0] if single else q)


def to_tool(name, rotation, degrees=False, *, return_gimbal_lock=False, warn=True):
    """A rotation's numbers as the tool holds them (the inverse of ``from_tool``).

    Angles follow orient's ranges (first and third in (−180°, 180°]); at the sequence's gimbal
    lock a UserWarning, as ``Rotation.as_euler`` (``warn=False`` silences it;
    ``return_gimbal_lock=True`` also returns a boolean per rotation).
    """
    _, kind, _ = _core.tool_info(name)
    if kind == "xyzw":
        return rotation.as_quat()
    q = np.ascontiguousarray(np.asarray(rotation.as_quat(), dtype=np.float64).reshape(-1, 4))
    angles, lock = _core.tool_to(name, q)
    if degrees:
        angles = np.rad2deg(angles)
    if warn and lock.any():
        warnings.warn(_GIMBAL_WARNING, UserWarning, stacklevel=2)
    if rotation.single:
        angles, lock = angles[0], bool(lock[0])
    return (angles, lock) if return_gimbal_lock else angles


def _order(tool, order, capitals):
    order = str(order)
    return f"{tool}:{order.upper() if capitals else order.lower()}"


def from_ros_rpy(angles, degrees=False):
    """tf2's ``setRPY(roll, pitch, yaw)``: ``angles`` is (roll, pitch, yaw)."""
    return from_tool("ros:rpy", angles, degrees)


def to_ros_rpy(rotation, degrees=False, **kw):
    """tf2's ``getRPY``: (roll, pitch, yaw)."""
    return to_tool("ros:rpy", rotation, degrees, **kw)


def from_aerospace(angles, degrees=False):
    """3-2-1 (body to NED): ``angles`` is (yaw, pitch, roll)."""
    return from_tool("aerospace", angles, degrees)


def to_aerospace(rotation, degrees=False, **kw):
    return to_tool("aerospace", rotation, degrees, **kw)


def from_threejs(order, angles, degrees=False):
    """three.js ``Euler(x, y, z, order)`` (intrinsic in the order named)."""
    return from_tool(_order("threejs", order, True), angles, degrees)


def to_threejs(order, rotation, degrees=False, **kw):
    return to_tool(_order("threejs", order, True), rotation, degrees, **kw)


def from_blender(order, angles, degrees=False):
    """Blender's ``rotation_euler`` in rotation mode ``order`` (extrinsic: 'XYZ' is Rz·Ry·Rx)."""
    return from_tool(_order("blender", order, True), angles, degrees)


def to_blender(order, rotation, degrees=False, **kw):
    return to_tool(_order("blender", order, True), rotation, degrees, **kw)


def from_maya(order, angles, degrees=False):
    """Maya's rotateX, rotateY, rotateZ in rotate order ``order`` (extrinsic, as Blender's)."""
    return from_tool(_order("maya", order, False), angles, degrees)


def to_maya(order, rotation, degrees=False, **kw):
    return to_tool(_order("maya", order, False), rotation, degrees, **kw)


def from_unity(angles, degrees=False):
    """Unity's ``Quaternion.Euler(x, y, z)`` (Unity's inspector shows degrees: pass ``degrees=True``)."""
    return from_tool("unity", angles, degrees)


def to_unity(rotation, degrees=False, **kw):
    """Unity's ``transform.eulerAngles`` (in (−180°, 180°] rather than Unity's [0°, 360°))."""
    return to_tool("unity", rotation, degrees, **kw)


def from_unreal(angles, degrees=False):
    """Unreal's ``FRotator(Pitch, Yaw, Roll)``: ``angles`` is (pitch, yaw, roll)."""
    return from_tool("unreal", angles, degrees)


def to_unreal(rotation, degrees=False, **kw):
    return to_tool("unreal", rotation, degrees, **kw)
