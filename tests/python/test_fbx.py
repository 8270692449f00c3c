"""FBX and Collada from Python (orient.fbx): the Blender-made fixtures of data/fbx against the BVH
clips they were made from, the file's own key times (uneven in the ASCII fixture's first take),
takes by name and index, units and axes, BVH out identical to the command line's, the report,
and every bad input as the exception a Python user expects."""

import os
import pathlib
import subprocess

import numpy as np
import pytest
from numpy.testing import assert_allclose

import orient
import orient.bvh
import orient.fbx

ROOT = pathlib.Path(os.environ.get("ORIENT_SOURCE_DIR", pathlib.Path(__file__).parents[2]))
FBX = ROOT / "data" / "fbx"
BVH = ROOT / "data" / "bvh"
TOOL = pathlib.Path(os.environ.get("ORIENT_TOOL", ROOT / "build" / "release" / "bin" / "orient"))


def cli(*args):
    assert TOOL.exists(), f"the orient tool is not built at {TOOL} (set ORIENT_TOOL)"
    return subprocess.run([str(TOOL), *map(str, args)], check=True, capture_output=True, text=True)


def size(positions):
    p = positions.reshape(-1, 3)
    return np.linalg.norm(p.max(axis=0) - p.min(axis=0))


@pytest.mark.parametrize("name,bvh", [("walk01.fbx", "walk01.bvh"), ("walk01.dae", "walk01.bvh"),
                                      ("cmu_walk.fbx", "cmu_walk.bvh")])
def test_positions_at_the_files_keys_match_the_bvh(name, bvh):
    a = orient.fbx.read(FBX / name, units="m")  # Blender read one BVH unit as a metre
    b = orient.bvh.read(BVH / bvh)
    ref = b.animation()
    frames = b.frame_count
    assert a.key_times.shape == (frames,)
    assert a.take == 0 and a.metres_per_unit == 1.0
    # Evenly spaced: FBX times are whole ticks (46186158000 a second: within one of them);
    # Collada prints its times to six or seven digits (within a millionth of the clip's length).
    atol = 1 / 46186158000 if name.endswith(".fbx") else 1e-6 * a.duration
    assert_allclose(np.diff(a.key_times), 1 / a.take_info["key_rate"], rtol=1e-9, atol=atol)
    got = a.positions(a.key_times)
    want = ref.positions(np.arange(frames) * b.frame_time)
    index = [a.names.index(n) for n in ref.names]
    err = np.abs(got[:, index] - want).max() / size(want)
    assert err < 1e-5
    q, t = a.sample(a.key_times)
    assert q.shape == (frames, len(a.names), 4) and t.shape == (frames, len(a.names), 3)
    assert a.offsets.shape == (len(a.names), 3)


def test_uneven_keys_takes_units_and_axes_of_the_ascii_fixture():
    path = FBX / "walk01_pivots_ascii.fbx"
    b = orient.bvh.read(BVH / "walk01.bvh")
    ref = b.animation()
    walk = [f for f in range(60) if f <= 30 or f % 3 != 0]
    for take, frames in (("Walk", walk), (1, list(range(60, 101)))):
        a = orient.fbx.read(path, take=take, units="cm")
        assert a.rest_pose == "bind pose"
        assert_allclose(a.key_times, (np.array(frames) - frames[0]) * b.frame_time, atol=1e-9)
        got = a.positions(a.key_times)
        want = ref.positions(np.array(frames) * b.frame_time)
        index = [a.names.index(n) for n in ref.names]
        assert np.abs(got[:, index] - want).max() < 1e-3  # cm, of a 159 cm skeleton
    # Metres and Z up: the same motion, scaled and turned.
    y = orient.fbx.read(path, take="Walk", units="cm").positions([0.5])[0]
    z = orient.fbx.read(path, take="Walk", units="m", up="z").positions([0.5])[0]
    assert_allclose(z, np.stack([y[:, 0], -y[:, 2], y[:, 1]], axis=1) / 100, atol=1e-9)
    # As stored: the file's own numbers (centimetres, Z up).
    f = orient.fbx.read(path, take="Walk", up="file")
    assert f.metres_per_unit == pytest.approx(0.01)
    assert_allclose(f.positions([0.5])[0], z * 100, atol=1e-6)


def test_bvh_out_is_the_command_lines(tmp_path):
    out = tmp_path / "cli.bvh"
    cli("fbx", "to-bvh", FBX / "walk01.fbx", out)
    a = orient.fbx.read(FBX / "walk01.fbx", rest="zero")
    mine = a.to_bvh(filter_euler=False)
    path = tmp_path / "mine.bvh"
    mine.write(path)
    assert path.read_text() == out.read_text()


def test_info_lists_takes_units_axes_and_folded_helpers():
    i = orient.fbx.info(FBX / "walk01_pivots_ascii.fbx")
    assert [t["name"] for t in i["takes"]] == ["Walk", "WalkEnd"]
    assert i["takes"][0]["key_rate"] is None and i["takes"][1]["key_rate"] == pytest.approx(24, rel=1e-5)
    assert i["up"] == (0.0, 0.0, 1.0) and i["front"] == (0.0, -1.0, 0.0)
    assert i["metres_per_unit"] == pytest.approx(0.01)
    helpers = [n for n in i["nodes"] if n["folded_into"] is not None]
    assert helpers and all("_$AssimpFbx$_" in n["name"] and n["joint"] is None for n in helpers)
    assert i["joints"] == 19
    assert orient.fbx.info(FBX / "walk01.fbx")["unit_source"] == "FBX UnitScaleFactor 1, in centimetres"


def test_a_still_rig_reads_without_a_take():
    a = orient.fbx.read(FBX / "mixamo_tpose_static.fbx")
    assert a.take is None and a.duration == 0 and len(a.key_times) == 0
    assert "mixamorig:Hips" in a.names


def test_bad_inputs(tmp_path):
    with pytest.raises(FileNotFoundError):
        orient.fbx.read(tmp_path / "missing.fbx")
    garbage = tmp_path / "garbage.fbx"
    garbage.write_bytes(b"Kaydara FBX Binary  \x00\x1a\x00 not really")
    with pytest.raises(orient.FileFormatError, match="assimp cannot read it"):
        orient.fbx.read(garbage)
    with pytest.raises(ValueError, match="there is no take 'Run'"):
        orient.fbx.read(FBX / "walk01.fbx", take="Run")
    with pytest.raises(ValueError, match="unknown unit"):
        orient.fbx.read(FBX / "walk01.fbx", units="furlong")
    with pytest.raises(ValueError, match="positive"):
        orient.fbx.read(FBX / "walk01.fbx", units=-1)
    with pytest.raises(ValueError, match="up must be"):
        orient.fbx.read(FBX / "walk01.fbx", up="x")
    with pytest.raises(ValueError, match="rest must be"):
        orient.fbx.read(FBX / "walk01.fbx", rest="bind")
    obj = tmp_path / "triangle.obj"
    obj.write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
    with pytest.raises(orient.FileFormatError, match="no skeleton"):
        orient.fbx.read(obj)
