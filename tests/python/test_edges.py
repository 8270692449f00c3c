"""The edges users found (issue 27), each as the invariant it broke: a single rotation against an
empty batch, the misleading errors, NaN times, the mocap file boundaries (names that are not
UTF-8, no frames, missing files and folders, symbolic links, cut lines), Frame Times that lose
their digits, glTF read-backs baked at their own rate, and joint names that are nearly right."""

import errno
import os
import pathlib
import pickle

import numpy as np
import pytest
from numpy.testing import assert_allclose
from scipy.spatial.transform import Rotation as SR

import orient
import orient.anim
import orient.bvh
import orient.gltf
from orient import Rotation as R
from orient import RotationSpline, Slerp

ROOT = pathlib.Path(os.environ.get("ORIENT_SOURCE_DIR", pathlib.Path(__file__).parents[2]))
DATA = ROOT / "data" / "bvh"


# -- 0 against 1 is 0, in every binary operation --------------------------------------------------
def batches():
    one = R.from_quat([0, 0, 0.3, 1])
    return [("single", one), ("none", R.from_quat(np.empty((0, 4)))), ("one", R.from_quat([[0, 0.2, 0, 1]])),
            ("three", R.random(3, random_state=4))]


@pytest.mark.parametrize("a", range(4))
@pytest.mark.parametrize("b", range(4))
def test_binary_operations_broadcast_zero_against_one_to_zero(a, b):
    (na, ra), (nb, rb) = batches()[a], batches()[b]
    sa, sb = SR.from_quat(ra.as_quat()), SR.from_quat(rb.as_quat())
    sizes = {"single": 1, "none": 0, "one": 1, "three": 3}
    n, m = sizes[na], sizes[nb]
    if n != m and 1 not in (n, m):
        with pytest.raises(ValueError):
            ra * rb
        with pytest.raises(ValueError):
            ra.approx_equal(rb)
        return
    expected = max(n, m) if 0 not in (n, m) else 0
    p = ra * rb
    assert p.single == (ra.single and rb.single)
    q = p.as_quat()
    assert q.shape == ((4,) if p.single else (expected, 4))
    assert np.all(np.isfinite(q))
    if expected:  # the same rotations as scipy's
        theirs = np.atleast_2d((sa * sb).as_quat())
        assert_allclose(np.abs(np.sum(theirs * np.atleast_2d(q), axis=-1)), 1, atol=1e-12)
    eq = ra.approx_equal(rb)
    assert np.shape(eq) == (() if p.single else (expected,))
    # apply: a single rotation against no vectors gives no vectors (scipy: (0, 3)).
    v = ra.apply(np.zeros((m, 3)) if not rb.single else np.ones(3))
    assert np.all(np.isfinite(v))


def test_empty_batches_are_empty_results():
    one, none = R.from_quat([0, 0, 0, 1]), R.from_quat(np.empty((0, 4)))
    assert one.apply(np.zeros((0, 3))).shape == (0, 3)
    assert (none * R.identity()).as_quat().shape == (0, 4)
    assert (R.identity() * none).as_quat().shape == (0, 4)
    assert none.approx_equal(R.identity()).shape == (0,)
    assert none.apply([1, 2, 3]).shape == (0, 3)
    assert none.inv().as_quat().shape == (0, 4) and none.magnitude().shape == (0,)
    assert (none ** 0.5).as_quat().shape == (0, 4) and (none ** 0).as_quat().shape == (0, 4)


# -- errors that name Rotation, and the values --------------------------------------------------
def test_composing_with_what_is_not_a_rotation_is_a_type_error_naming_rotation():
    r = R.identity()
    for other in (np.eye(3), [1, 2, 3], 2.0, "x"):
        with pytest.raises(TypeError, match="Rotation"):
            r * other
        with pytest.raises(TypeError, match="Rotation"):
            other * r
    for n in (np.array([0.5, 1]), "2", None, [1]):
        with pytest.raises(TypeError, match="Rotation"):
            r ** n
    assert_allclose((R.from_rotvec([0, 0, 1]) ** np.float32(0.5)).as_rotvec(), [0, 0, 0.5], atol=1e-7)
    assert_allclose((R.from_rotvec([0, 0, 1]) ** np.array(2.0)).as_rotvec(), [0, 0, 2], atol=1e-15)


def test_create_group_takes_lower_case_axes_and_reduce_gives_index_arrays():
    for axis in "xyz":
        assert_allclose(R.create_group("C4", axis=axis).as_quat(), R.create_group("C4", axis=axis.upper()).as_quat())
    g = R.create_group("C4")
    r = R.random(3, random_state=1)
    # scipy: an array of zeros for the side left out, whatever the size of the group given.
    for left in (g, R.identity(), R.create_group("C1")):
        _, li, ri = r.reduce(left, return_indices=True)
        assert isinstance(li, np.ndarray) and isinstance(ri, np.ndarray) and li.shape == ri.shape == (3,)
        assert (ri == 0).all()
    _, li, ri = r.reduce(right=R.identity(), return_indices=True)
    assert (li == 0).all() and isinstance(li, np.ndarray)
    assert r.reduce(return_indices=True)[1:] == (None, None)  # no group at all: None, as scipy


def test_curves_say_what_they_need_and_refuse_nan_times():
    with pytest.raises(ValueError, match="at least 2 rotations"):
        Slerp([0], R.random(1, random_state=1))
    with pytest.raises(ValueError, match="at least 2 rotations"):
        RotationSpline([0], R.random(1, random_state=1))
    spline = RotationSpline([0, 1, 2], R.random(3, random_state=2))
    for t in ([np.nan], np.nan, [0.5, np.inf]):
        with pytest.raises(ValueError, match="finite"):
            spline(t)
        with pytest.raises(ValueError):
            Slerp([0, 1, 2], R.random(3, random_state=2))(t)


def test_align_vectors_names_the_index_and_the_value():
    with pytest.raises(ValueError, match=r"weight at index 1 is nan"):
        R.align_vectors([[1, 0, 0], [0, 1, 0]], [[1, 0, 0], [0, 1, 0]], weights=[1, np.nan])


def test_repr_round_trips_and_names_a_chosen_dtype():
    numpy = np  # the name repr uses for the dtype
    for r in (R.random(3, random_state=5), R.random(random_state=6), R.random(2, random_state=7, dtype=np.float32),
              R.from_quat(np.empty((0, 4)))):
        text = repr(r)
        back = eval(text, {"Rotation": R, "numpy": numpy})
        np.testing.assert_array_equal(back.as_quat(), r.as_quat())
        assert back.as_quat().dtype == r.as_quat().dtype and back.single == r.single
        assert ("dtype=numpy.float32" in text) == (r.as_quat().dtype == np.float32)


# -- motion-capture files at their boundaries ------------------------------------------------------
def small_bvh(frames, ft="0.033333", name="Chest", rows=None):
    head = "HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation " \
           "Yrotation\n JOINT " + name + "\n {\n  OFFSET 0 1 0\n  CHANNELS 3 Zrotation Xrotation Yrotation\n" \
           "  End Site\n  {\n   OFFSET 0 1 0\n  }\n }\n}\nMOTION\nFrames: " + str(frames) + "\nFrame Time: " + ft + "\n"
    if rows is None:
        rows = [f"{k} 0 {k / 2} {k} {2 * k % 50} {-k}" + f" {k % 30} 1 2" for k in range(frames)]
    return head + "\n".join(rows) + ("\n" if rows else "")


def test_names_that_are_not_utf8_read_write_and_report(tmp_path):
    p = tmp_path / "latin1.bvh"
    p.write_bytes(small_bvh(3, name="B\xedceps").encode("latin-1"))
    b = orient.bvh.read(p)
    assert b.names[1] == "B\udcedceps"  # the byte kept (surrogateescape), not an exception
    assert "latin1.bvh" in repr(b) and b.info()["per_joint"][1]["joint"] == b.names[1]
    out = tmp_path / "back.bvh"
    b.write(out)
    assert b"JOINT B\xedceps" in out.read_bytes()  # the name's bytes as they were
    assert orient.bvh.read(out).names == b.names
    assert pickle.loads(pickle.dumps(b)).names == b.names
    # An error that quotes such bytes prints: \xNN in the message, the path and position kept.
    bad = tmp_path / "bad.bvh"
    bad.write_bytes(small_bvh(1).replace("Frame Time: 0.033333", "Frame Time: 0.03\xff").encode("latin-1"))
    with pytest.raises(orient.FileFormatError) as e:
        orient.bvh.read(bad)
    assert "\\xff" in str(e.value) and e.value.path == str(bad) and e.value.line > 0
    str(e.value).encode("utf-8")  # writable anywhere
    binary = tmp_path / "binary.bvh"
    binary.write_bytes(bytes(range(256)) * 4)
    with pytest.raises(orient.FileFormatError) as e:
        orient.bvh.read(binary)
    assert e.value.path == str(binary) and e.value.line >= 1


def test_a_file_without_frames_has_no_frames_anywhere(tmp_path):
    b = orient.bvh.read(DATA / "zero_frames.bvh")
    J = len(b.names)
    assert len(b) == 0
    assert b.times.shape == (0,) and b.rotations.shape == (0, J, 4) and b.translations.shape == (0, J, 3)
    assert b.positions().shape == (0, J, 3) and b.quaternions().shape == (0, J, 4)


def test_os_errors_are_os_errors_naming_the_path_asked_for(tmp_path):
    with pytest.raises(FileNotFoundError) as e:
        orient.bvh.read(tmp_path / "missing.bvh")
    assert e.value.filename == str(tmp_path / "missing.bvh") and e.value.errno == errno.ENOENT
    with pytest.raises(FileNotFoundError):
        orient.gltf.read(tmp_path / "missing.glb")
    with pytest.raises(IsADirectoryError):
        orient.bvh.read(tmp_path)
    b = orient.bvh.read(DATA / "walk01.bvh")
    for write in (b.write, b.to_gltf):
        target = tmp_path / ("exists" + ("" if write == b.write else ".glb"))
        target.write_text("mine")
        with pytest.raises(FileExistsError) as e:
            write(target)
        assert e.value.filename == str(target) and target.read_text() == "mine"  # nothing lost
        missing = tmp_path / "no" / "such" / ("folder.bvh" if write == b.write else "folder.glb")
        with pytest.raises(FileNotFoundError) as e:
            write(missing)
        assert e.value.filename == str(missing) and "orient-tmp" not in str(e.value)
    assert not list(tmp_path.glob("*orient-tmp*"))


def test_overwrite_writes_through_a_symbolic_link(tmp_path):
    b = orient.bvh.read(DATA / "walk01.bvh")
    for name, write in (("real.bvh", b.write), ("real.glb", b.to_gltf)):
        real, link = tmp_path / name, tmp_path / ("link-" + name)
        real.write_text("old")
        link.symlink_to(real)
        write(link, overwrite=True)
        assert link.is_symlink() and os.readlink(link) == str(real)
        assert real.stat().st_size > 100


def test_bad_order_is_a_value_error_and_extrinsic_orders_are_the_reversed_channels():
    b = orient.bvh.read(DATA / "walk01.bvh")
    with pytest.raises(ValueError, match="Tait–Bryan") as e:
        b.convert(order="ZXZ")
    assert not isinstance(e.value, orient.FileFormatError)
    with pytest.raises(ValueError, match="order 'QQQ'"):
        b.convert(order="QQQ")
    assert b.convert(order="yxz").orders == b.convert(order="ZXY").orders


def test_warnings_and_lenient_cut_lines(tmp_path):
    text = small_bvh(3)
    cut = text.rstrip("\n").rsplit(" ", 4)[0] + "\n"  # the last line cut mid-way
    p = tmp_path / "cut.bvh"
    p.write_text(cut)
    with pytest.raises(orient.FileFormatError, match="frame 3 has 5 values"):
        orient.bvh.read(p)
    b = orient.bvh.read(p, lenient=True)
    assert len(b) == 2 and any("cut short" in w for w in b.warnings)
    assert b.animation().warnings == b.warnings  # the Animation's own, as its stub says
    assert orient.bvh.parse(cut, lenient=True).frame_count == 2
    with pytest.raises(orient.FileFormatError):
        orient.bvh.parse(cut)
    # A short line that is not the last stays an error, lenient or not.
    rows = text.splitlines()
    rows[-2] = rows[-2].rsplit(" ", 2)[0]
    with pytest.raises(orient.FileFormatError):
        orient.bvh.parse("\n".join(rows) + "\n", lenient=True)
    assert orient.gltf.read(ROOT / "data" / "gltf" / "two_animations.gltf").warnings is not None


def test_frame_times_keep_their_digits_through_write_and_pickle(tmp_path):
    # A 3070-frame 100 fps clip written "0.010000": written back, pickled and read again, every
    # frame is still there and the Frame Time keeps its six decimals.
    b = orient.bvh.parse(small_bvh(3070, ft="0.010000"))
    assert len(b) == 3070 and len(b.times) == 3070
    assert "Frame Time: 0.010000\n" in b.text()
    for again in (orient.bvh.parse(b.text()), pickle.loads(pickle.dumps(b)), b.convert()):
        assert len(again) == 3070 and len(again.times) == 3070 and "Frame Time: 0.010000\n" in again.text()


def test_a_real_rate_capture_keeps_its_last_frames():
    # 125 fps written "0.008", 422 frames, six channels per joint: frames 395–420 were lost.
    rows = [" ".join(f"{(k * 7 + c) % 90 - 45}.5" for c in range(6)) + " 1 2 3" for k in range(422)]
    b = orient.bvh.parse(small_bvh(422, ft="0.008", rows=rows))
    assert len(b.times) == 422 and b.positions().shape[0] == 422 and b.rotations.shape[0] == 422
    assert b.convert().frame_count == 422
    np.testing.assert_array_equal(b.convert().channels[:, :3], b.channels[:, :3])


def test_a_gltf_read_back_bakes_at_its_own_rate_to_its_own_keys(tmp_path):
    b = orient.bvh.parse(small_bvh(900, ft=repr(1 / 30)))
    glb = tmp_path / "k.glb"
    b.to_gltf(glb, fps=30)
    g = orient.gltf.read(glb)
    t, q, _ = g.bake(fps=30)
    assert len(t) == 900 and q.shape[0] == 900
    assert np.all(np.diff(t) > 1e-3)  # no frame half a microsecond after the one before


def test_info_counts_jumps_as_events_and_the_frames_the_filter_changes():
    rows = []
    for f in range(12):
        z, x, y = 10 + 2 * f, 20 + 1.5 * f, -30 + f
        if 3 <= f <= 7:  # the alternate solution: the same rotations
            z, x, y = z + 180, 180 - x, y + 180
        rows.append(f"0 0 0 {z} {x} {y} 0 0 0")
    info = orient.bvh.parse(small_bvh(12, ft="0.1", rows=rows)).info()
    assert info["discontinuities"] == 2  # into the stretch and out of it
    assert info["frames_filter_changes"] == 5  # every frame of it


def test_a_joint_that_is_nearly_named_says_which_it_could_be():
    b = orient.bvh.parse(small_bvh(2, name="mixamorig:Spine").replace("ROOT Hips", "ROOT mixamorig:Hips"))
    with pytest.raises(ValueError, match=r"no joint called 'Hips'; the closest: 'mixamorig:Hips'"):
        b.blend(b, 0.5, mask=["Hips"])
    with pytest.raises(ValueError, match=r"'mixamorig:Spine'"):
        b.blend(b, 0.5, mask=["spine"])


def test_gltf_scale_channels_reach_python():
    """The fixture's LINEAR scale channel on `child` (accessor 4, at accessor 0's times), read
    straight from the file's buffer here, is what Animation.scales gives at its keys and halfway;
    a BVH's scales are 1."""
    import base64
    import json
    import struct
    path = ROOT / "data" / "gltf" / "two_animations.gltf"
    doc = json.loads(path.read_text())
    data = base64.b64decode(doc["buffers"][0]["uri"].split(",", 1)[1])

    def floats(accessor, width):
        a = doc["accessors"][accessor]
        view = doc["bufferViews"][a["bufferView"]]
        values = struct.unpack_from(f"<{a['count'] * width}f", data, view.get("byteOffset", 0))
        return np.array(values, dtype=float).reshape(a["count"], width)

    times, scales = floats(0, 1)[:, 0], floats(4, 3)
    a = orient.gltf.read(path)
    child = a.names.index("child")
    got = a.scales(times)  # the keys' own times (the clip runs from 0, holding its first keys)
    assert got.shape == (len(times), len(a.names), 3)
    assert_allclose(got[:, child], scales, rtol=0, atol=1e-12)
    mid = a.scales([(times[1] + times[2]) / 2])[0, child]
    assert_allclose(mid, (scales[1] + scales[2]) / 2, rtol=0, atol=1e-12)
    assert not any("scale" in w for w in a.warnings)
    walk = orient.bvh.read(ROOT / "data" / "bvh" / "walk01.bvh").animation()
    assert np.all(walk.scales([0.0, 0.5]) == 1)
