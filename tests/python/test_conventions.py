"""orient.conventions: other tools' conventions from Python, the C++ library's on arrays.

Checked against each engine's formula written out with scipy's rotations, against the CLI (the
same library code: its quaternions agree to the last bit), and there and back for every name.
"""

import os
import pathlib
import subprocess
import warnings

import numpy as np
import pytest
from numpy.testing import assert_allclose
from scipy.spatial.transform import Rotation as SR

import orient
from orient import conventions

ROOT = pathlib.Path(__file__).resolve().parents[2]
ORDERS = ["XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"]
ALL = (["ros:rpy", "aerospace", "unity", "unreal"] + [f"threejs:{o}" for o in ORDERS] +
       [f"blender:{o}" for o in ORDERS] + [f"maya:{o.lower()}" for o in ORDERS])


def angles(n, seed):
    rng = np.random.default_rng(seed)
    a = rng.uniform(-3, 3, (n, 3))
    a[:, 1] = rng.uniform(-1.5, 1.5, n)
    return a


def same_rotation(a, b, tol=1e-14):
    qa, qb = a.as_quat(), b.as_quat()
    d = np.minimum(np.abs(qa - qb).max(axis=-1), np.abs(qa + qb).max(axis=-1))
    assert np.all(d <= tol), d.max()


@pytest.mark.parametrize("name", ALL)
def test_every_convention_goes_there_and_back(name):
    r = orient.Rotation.random(200, random_state=7)
    a = conventions.to_tool(name, r)
    assert a.shape == (200, 3)
    same_rotation(conventions.from_tool(name, a), r, 1e-13)
    deg = conventions.to_tool(name, r, degrees=True)
    assert_allclose(deg, np.rad2deg(a), rtol=0, atol=1e-11)
    same_rotation(conventions.from_tool(name, deg, degrees=True), r, 1e-13)
    one = conventions.to_tool(name, r[3])
    assert one.shape == (3,)
    assert conventions.from_tool(name, one).single


def test_the_engines_formulas_with_their_mirrors():
    a = angles(100, 1)
    # Unity: Quaternion.Euler(x, y, z) = Qy·Qx·Qz in Unity's numbers; into orient's frame by
    # mirroring z, which negates the quaternion's x and y.
    q = SR.from_euler("YXZ", a[:, [1, 0, 2]]).as_quat()
    q[:, 0] *= -1
    q[:, 1] *= -1
    same_rotation(conventions.from_unity(a), orient.Rotation.from_quat(q))
    # Maya's and Blender's XYZ is orient's (and scipy's) extrinsic xyz; three.js's is intrinsic.
    same_rotation(conventions.from_maya("xyz", a), orient.Rotation.from_euler("xyz", a))
    same_rotation(conventions.from_blender("XYZ", a), orient.Rotation.from_euler("xyz", a))
    same_rotation(conventions.from_threejs("XYZ", a), orient.Rotation.from_euler("XYZ", a))
    # ROS: roll, pitch, yaw about the fixed x, y, z; aerospace: yaw, pitch, roll as ZYX.
    same_rotation(conventions.from_ros_rpy(a), orient.Rotation.from_euler("xyz", a))
    same_rotation(conventions.from_aerospace(a), orient.Rotation.from_euler("ZYX", a))
    # Turning right is +90° of yaw in Unity and Unreal: a negative turn about orient's up axis.
    same_rotation(conventions.from_unity([0, 90, 0], degrees=True), orient.Rotation.from_euler("y", -90, degrees=True))
    same_rotation(conventions.from_unreal([0, 90, 0], degrees=True), orient.Rotation.from_euler("z", -90, degrees=True))


def test_the_same_numbers_as_the_command_line():
    tool = pathlib.Path(os.environ.get("ORIENT_TOOL", ROOT / "build" / "release" / "bin" / "orient"))
    assert tool.exists(), f"the orient tool is not built at {tool} (set ORIENT_TOOL)"
    a = angles(5, 2)
    for name in ["unity", "unreal", "maya:zxy", "threejs:YZX", "ros:rpy"]:
        rows = "\n".join(" ".join(repr(float(v)) for v in row) for row in a) + "\n"
        out = subprocess.run([str(tool), "convert", "--from", name, "--to", f"xyzw,{name}", "--precision", "17"],
                             input=rows, capture_output=True, text=True, check=True).stdout
        got = np.array([[float(v) for v in line.split()] for line in out.splitlines()])
        # The library's quaternions bit for bit; Rotation.from_quat normalises them once more
        # (within an ulp), and the angles read back from that.
        assert_allclose(got[:, :4], orient._core.tool_from(name, a), rtol=0, atol=0)
        r = conventions.from_tool(name, a)
        assert_allclose(got[:, :4], r.as_quat(), rtol=0, atol=4e-16)
        assert_allclose(got[:, 4:], conventions.to_tool(name, r), rtol=0, atol=4e-15)


def test_quaternion_memory_orders_and_errors():
    r = orient.Rotation.random(4, random_state=3)
    for name in ("glm", "eigen"):
        assert conventions.info(name)[1] == "xyzw"
        assert_allclose(conventions.to_tool(name, r), r.as_quat(), rtol=0, atol=0)
        same_rotation(conventions.from_tool(name, r.as_quat()), r, 4e-16)  # from_quat normalises again
    assert conventions.info("unreal") == ("unreal", "euler", ("pitch", "yaw", "roll"))
    assert set(conventions.names()) >= {"unity", "unreal", "ros:rpy", "maya:xyz"}
    with pytest.raises(ValueError, match="in small letters, such as maya:xyz"):
        conventions.from_tool("maya:XYZ", [0, 0, 0])
    with pytest.raises(ValueError, match="unknown tool convention 'godot'"):
        conventions.from_tool("godot", [0, 0, 0])
    with pytest.raises(ValueError, match="non-finite"):
        conventions.from_unity([[0, 0, 0], [0, np.nan, 0]])
    with pytest.raises(ValueError, match="shape"):
        conventions.from_unity([0, 0, 0, 0])


def test_gimbal_lock_warns_as_as_euler_does():
    r = orient.Rotation.from_euler("x", 90, degrees=True)  # x is Unity's middle axis
    with pytest.warns(UserWarning, match="Gimbal lock"):
        conventions.to_unity(r)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        a, lock = conventions.to_unity(r, warn=False, return_gimbal_lock=True)
    assert lock is True
    same_rotation(conventions.from_unity(a), r)
