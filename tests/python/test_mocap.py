"""orient.bvh, orient.gltf and orient.anim: motion capture as arrays."""

import os
import pathlib
import pickle

import numpy as np
import pytest
from numpy.testing import assert_allclose
from scipy.spatial.transform import Rotation as SR

import orient
import orient.bvh
import orient.gltf

ROOT = pathlib.Path(os.environ.get("ORIENT_SOURCE_DIR", pathlib.Path(__file__).parents[2]))
DATA = ROOT / "data" / "bvh"


@pytest.fixture
def walk():
    return orient.bvh.read(DATA / "cmu_walk.bvh")


def test_arrays_have_the_files_shapes(walk):
    J, F = len(walk.names), walk.frame_count
    assert walk.parents[0] == -1 and (walk.parents[1:] < np.arange(1, J)).all()
    assert walk.offsets.shape == (J, 3)
    assert walk.channels.shape == (F, len(walk.channel_labels))
    assert walk.rotations.shape == (F, J, 4) and walk.translations.shape == (F, J, 3)
    assert walk.positions().shape == (F, J, 3)
    assert_allclose(np.linalg.norm(walk.rotations, axis=-1), 1, atol=1e-15)


def test_rotations_are_the_channels_euler_angles(walk):
    # Each joint's local rotation is the product of its rotation channels in channel order
    # (intrinsic), which scipy computes independently from the same numbers.
    labels = walk.channel_labels
    for j, name in enumerate(walk.names):
        order = walk.orders[j]
        if order is None:
            continue
        cols = [labels.index(f"{name}.{axis}rotation") for axis in order]
        expected = SR.from_euler(order, walk.channels[:, cols], degrees=True).as_quat()
        got = walk.rotations[:, j]
        d = np.minimum(np.abs(got - expected).max(1), np.abs(got + expected).max(1))
        assert d.max() < 1e-14, name


def test_positions_are_forward_kinematics(walk):
    q, t = walk.rotations, walk.translations
    pos = walk.positions()
    mine = np.zeros_like(pos)
    world = [None] * len(walk.names)
    for j, parent in enumerate(walk.parents):
        r = SR.from_quat(q[:, j])
        if parent < 0:
            world[j] = r
            mine[:, j] = t[:, j]
        else:
            mine[:, j] = mine[:, parent] + world[parent].apply(t[:, j])
            world[j] = world[parent] * r
    assert_allclose(pos, mine, atol=1e-9)


def test_info_convert_write_read_back(walk, tmp_path):
    info = walk.info()
    assert info["joints"] == len(walk.names) and info["frames"] == walk.frame_count
    assert len(info["per_joint"]) == len(walk.names)
    c = walk.convert(order="XYZ", fps=60)
    assert all(o in (None, "XYZ") for o in c.orders)
    assert abs(c.frame_time - 1 / 60) < 1e-12
    out = tmp_path / "c.bvh"
    c.write(out)
    back = orient.bvh.read(out)
    assert_allclose(back.channels, c.channels, atol=0)
    with pytest.raises(FileExistsError):
        c.write(out)
    same = walk.convert()
    d = np.abs(same.rotations - walk.rotations).max()
    assert d < 1e-12


def test_errors_carry_file_line_and_column():
    with pytest.raises(orient.FileFormatError) as e:
        orient.bvh.read(DATA / "bad_number.bvh")
    assert e.value.path.endswith("bad_number.bvh") and e.value.line > 0 and e.value.column > 0
    assert f":{e.value.line}:{e.value.column}:" in str(e.value)
    with pytest.raises(orient.FileFormatError):
        orient.bvh.read(DATA / "truncated_hierarchy.bvh")
    with pytest.raises(FileNotFoundError, match="no-such"):  # an OSError, as open() raises
        orient.bvh.read(DATA / "no-such.bvh")
    with pytest.raises(ValueError, match="unknown method"):
        orient.bvh.read(DATA / "cmu_walk.bvh").convert(method="cubic")


def test_gltf_round_trip(walk, tmp_path):
    path = tmp_path / "walk.glb"
    walk.to_gltf(path)
    a = orient.gltf.read(path)
    assert a.names == walk.names
    times = walk.times
    q, t = a.sample(times)
    d = np.minimum(np.abs(q - walk.rotations).max(-1), np.abs(q + walk.rotations).max(-1))
    assert d.max() < 1e-6  # glTF stores float32
    assert_allclose(t, walk.translations, atol=1e-4)
    with pytest.raises(FileExistsError, match="exists"):  # as BvhFile.write
        walk.to_gltf(path)


def test_blend_and_pickle(walk):
    a = walk.animation()
    q0 = a.blend(a, 0.0).bake()[1]
    q1 = a.blend(a, 1.0).bake()[1]
    assert_allclose(np.abs((q0 * walk.rotations).sum(-1)), 1, atol=1e-12)
    assert_allclose(np.abs((q1 * walk.rotations).sum(-1)), 1, atol=1e-12)
    b = pickle.loads(pickle.dumps(walk))
    assert_allclose(b.channels, walk.channels, atol=0)
    a2 = pickle.loads(pickle.dumps(a))
    assert_allclose(a2.positions([0.1])[0], a.positions([0.1])[0], atol=0)


def test_blend_writes_what_the_command_line_writes(walk, tmp_path):
    # Blending the walk with itself resampled (same skeleton, other timing) through Python and
    # through `orient bvh blend` gives the same file, mask included.
    other = walk.convert(fps=45)
    other_path = tmp_path / "other.bvh"
    other.write(other_path)
    tool = pathlib.Path(os.environ.get("ORIENT_TOOL", ROOT / "build" / "release" / "bin" / "orient"))
    assert tool.exists(), f"the orient tool is not built at {tool} (set ORIENT_TOOL)"
    import subprocess

    for mask in (None, ["LeftUpLeg"]):
        out = tmp_path / "cli.bvh"
        if out.exists():
            out.unlink()
        cmd = [str(tool), "bvh", "blend", str(DATA / "cmu_walk.bvh"), str(other_path), str(out), "--weight", "0.3"]
        if mask:
            cmd += ["--mask", ",".join(mask)]
        subprocess.run(cmd, check=True, capture_output=True)
        mine = walk.blend(other, 0.3, mask=mask)
        assert mine.text() == out.read_text()
    with pytest.raises(ValueError, match="no joint called"):
        walk.blend(other, 0.3, mask=["Tail"])
