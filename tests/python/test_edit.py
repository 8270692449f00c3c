"""Editing motion from Python: retargeting (against the command line's files and the library's
invariants), IK over arrays (reach, lengths, limits, against the solvers' definitions), BVH files
built from arrays, sliced, read for end sites and world transforms, per-joint orders and nominal
rates (against the command line), the Euler filter, glTF out with another unit and up axis, and
blending into an Animation by slerp."""

import os
import pathlib
import subprocess

import numpy as np
import pytest
from numpy.testing import assert_allclose
from scipy.spatial.transform import Rotation as SR

import orient
import orient.anim
import orient.bvh
import orient.gltf
import orient.ik

ROOT = pathlib.Path(os.environ.get("ORIENT_SOURCE_DIR", pathlib.Path(__file__).parents[2]))
DATA = ROOT / "data" / "bvh"
TOOL = pathlib.Path(os.environ.get("ORIENT_TOOL", ROOT / "build" / "release" / "bin" / "orient"))


def cli(*args):
    assert TOOL.exists(), f"the orient tool is not built at {TOOL} (set ORIENT_TOOL)"
    return subprocess.run([str(TOOL), *map(str, args)], check=True, capture_output=True, text=True)


@pytest.fixture
def cmu():
    return orient.bvh.read(DATA / "cmu_walk.bvh")


@pytest.fixture
def walk():
    return orient.bvh.read(DATA / "walk01.bvh")


def angle(a, b):
    return np.arctan2(np.linalg.norm(np.cross(a, b), axis=-1), (a * b).sum(-1))


# -- retargeting -------------------------------------------------------------------------------

def test_retarget_writes_what_the_command_line_writes(cmu, walk, tmp_path):
    out, report = orient.anim.retarget(cmu, walk)
    path = tmp_path / "cli.bvh"
    printed = cli("bvh", "retarget", DATA / "cmu_walk.bvh", "--onto", DATA / "walk01.bvh", path).stdout
    assert out.text() == path.read_text()
    assert f"root path scaled by {report['scale']:.6g}" in printed
    assert ("LowerBack", "Spine") in report["map"]
    assert "LHipJoint" in report["unmapped_source"] and report["unmapped_target"] == []
    assert [f["target_joint"] for f in report["feet"]] == ["LeftFoot", "RightFoot"]
    for f in report["feet"]:
        assert f["contacts"] >= 2 and f["contact"].sum() == f["contact_frames"]
        assert f["skate_after_max"] <= 1e-9 * report["target_hip_height"] < f["skate_before_max"]
    assert_allclose(report["source_up"], [0, 1, 0]) and report["scale"] == pytest.approx(5.848, abs=1e-3)


def test_retarget_onto_its_own_skeleton_is_the_identity(walk):
    out, report = orient.anim.retarget(walk, walk.animation(), feet=False)
    assert isinstance(out, orient.anim.Animation) and report["scale"] == 1
    q, t = out.sample(walk.times)
    dots = np.abs((q * walk.rotations).sum(-1))
    assert (1 - dots).max() < 1e-12 and np.abs(t - walk.translations).max() < 1e-9


def test_retarget_maps_rests_and_doubled_bones(cmu, walk, tmp_path):
    legs = {"Hips": "Hips", "LeftUpLeg": "LeftUpLeg", "LeftLeg": "LeftLeg", "LeftFoot": "LeftFoot"}
    a, ra = orient.anim.retarget(walk, walk, map=legs, feet=False)
    b, rb = orient.anim.retarget(walk, walk, map=list(legs.items()), feet=False)
    (tmp_path / "m.txt").write_text("".join(f"{k}\t{v}\n" for k, v in legs.items()))
    c, rc = orient.anim.retarget(walk, walk, map=tmp_path / "m.txt", feet=False)
    assert a.text() == b.text() == c.text() and len(ra["map"]) == 4 and "RightUpLeg" in rc["unmapped_target"]
    # A rest pose given three ways: the first frame as a number, as 'frame:0', as a BvhFile.
    x, _ = orient.anim.retarget(walk, walk, rest=0, feet=False)
    y, _ = orient.anim.retarget(walk, walk, rest="frame:0", feet=False)
    z, _ = orient.anim.retarget(walk, walk, rest=walk[0:1], feet=False)
    assert x.text() == y.text()
    # The BvhFile's first frame is baked from the one-frame slice: the same to rounding.
    assert_allclose(z.channels, x.channels, atol=1e-9)
    # The same skeleton with every bone twice as long: the hips' path doubles, directions stay.
    double = orient.bvh.from_arrays(walk.names, walk.parents, 2 * walk.offsets, walk.frame_time,
                                    rotations=walk.rotations[:1], orders=walk.orders)
    out, report = orient.anim.retarget(walk, double, feet=False)
    assert report["scale"] == pytest.approx(2, abs=1e-12)
    p, q = walk.positions(), out.positions()
    assert_allclose(q[:, 0], 2 * p[:, 0], atol=1e-9)
    bones = [(j, int(pj)) for j, pj in enumerate(walk.parents) if pj >= 0]
    for j, pj in bones:
        assert angle(p[:, j] - p[:, pj], q[:, j] - q[:, pj]).max() < 1e-6
    with pytest.raises(ValueError, match="the target skeleton has no joint 'Hipz'"):
        orient.anim.retarget(walk, walk, map={"Hips": "Hipz"})
    with pytest.raises(ValueError, match="out of range"):
        orient.anim.retarget(walk, walk, rest=5000)
    with pytest.raises(ValueError, match="no frames"):
        orient.anim.retarget(walk, walk, target_rest=0)


def test_joint_roles():
    assert orient.anim.joint_roles(["mixamorig:LeftArm", "Bip01 R Calf", "left_wrist", "Chest4", "Tail"]) == [
        "left_upper_arm", "right_lower_leg", "left_hand", "spine", ""]


# -- IK over arrays ----------------------------------------------------------------------------

def random_unit(rng, n):
    v = rng.normal(size=(n, 3))
    return v / np.linalg.norm(v, axis=1, keepdims=True)


def test_two_bone_reaches_keeps_lengths_and_uses_the_pole():
    rng = np.random.default_rng(7)
    n = 2000
    a = rng.uniform(-1, 1, (n, 3))
    l1, l2 = rng.uniform(0.3, 1.5, (2, n, 1))
    b = a + l1 * random_unit(rng, n)
    c = b + l2 * random_unit(rng, n)
    d = rng.uniform(np.abs(l1 - l2) + 0.02 * (l1 + l2), 0.98 * (l1 + l2))
    t = a + d * random_unit(rng, n)
    pole = a + rng.uniform(-3, 3, (n, 3))
    r = orient.ik.two_bone(a, b, c, t, pole=pole)
    assert r.reachable.all()
    assert (r.error <= 1e-9 * (l1 + l2)[:, 0]).all()
    assert_allclose(np.linalg.norm(r.mid - a, axis=1), l1[:, 0], rtol=1e-12)
    assert_allclose(np.linalg.norm(r.end - r.mid, axis=1), l2[:, 0], rtol=1e-12)
    # The rotations say where the joints went: the root's turns the upper bone onto the new one.
    assert_allclose(a + r.root_rotation.apply(b - a), r.mid, atol=1e-12)
    ok = ~r.ill_conditioned
    normal = np.cross(r.mid - a, r.end - a)
    cosine = (normal * (pole - a)).sum(1) / np.linalg.norm(normal, axis=1) / np.linalg.norm(pole - a, axis=1)
    assert np.abs(cosine[ok]).max() < 1e-8
    # Out of reach: stretched along the line to the target, never NaN.
    far = orient.ik.two_bone(a[0], b[0], c[0], a[0] + [100, 0, 0])
    assert not far.reachable and np.isfinite(far.end).all()
    assert_allclose(far.end, a[0] + [(l1 + l2)[0, 0], 0, 0], atol=1e-12)
    with pytest.raises(ValueError, match="soften"):
        orient.ik.two_bone(a, b, c, t, soften=0)


def test_two_bone_in_float32_runs_on_the_batch_kernels_and_agrees():
    rng = np.random.default_rng(13)
    n = 1003
    a = rng.uniform(-1, 1, (n, 3))
    b = a + 0.8 * random_unit(rng, n)
    c = b + 0.6 * random_unit(rng, n)
    t = a + rng.uniform(0.3, 1.3, (n, 1)) * random_unit(rng, n)
    p = a + rng.uniform(-3, 3, (n, 3))
    d = orient.ik.two_bone(a, b, c, t, pole=p)
    f = orient.ik.two_bone(*(x.astype(np.float32) for x in (a, b, c, t)), pole=p.astype(np.float32))
    assert f.end.dtype == np.float32
    ok = ~d.ill_conditioned
    assert np.abs(f.end - d.end).max() < 2e-5 * 1.4
    assert np.abs(f.mid[ok] - d.mid[ok]).max() < 2e-5 * 1.4
    assert (f.reachable == d.reachable).all()


def test_aim_and_limits():
    rng = np.random.default_rng(8)
    n = 500
    q = SR.random(n, random_state=9)
    x = rng.uniform(-1, 1, (n, 3))
    t = x + 2 * random_unit(rng, n)
    r = orient.ik.aim(q.as_quat(), x, t, forward=(1, 0, 0), up=(0, 0, 1), pole=(0, 1, 0), offset=(0, 0.1, 0))
    assert r.reached.all()
    new = q * SR.from_quat(r.correction.as_quat())
    origin = x + new.apply([0, 0.1, 0])
    f = new.apply([1, 0, 0])
    to = t - origin
    assert np.linalg.norm(to - (to * f).sum(1, keepdims=True) * f, axis=1).max() < 1e-12
    limit = orient.ik.SwingTwistLimit(swing_1=0.5, swing_2=0.3, twist_min=-0.2, twist_max=0.4)
    qs = orient.Rotation.random(2000, random_state=10)
    clamped = limit.clamp(qs)
    assert (limit.violation(clamped) == 0).all()
    inside = limit.violation(qs) == 0
    assert_allclose(clamped.as_quat()[inside], qs.as_quat()[inside], atol=0)
    assert limit.violation(orient.Rotation.from_rotvec([0, 0.6, 0])) == pytest.approx(0.2)


def test_chains_reach_and_keep_their_limits():
    rng = np.random.default_rng(11)
    for solver in (orient.ik.ccd, orient.ik.fabrik):
        for n in (2, 4, 7):
            offsets = rng.uniform(0.2, 1, (n + 1, 1)) * random_unit(rng, n + 1)
            rot = orient.Rotation.random(n, random_state=n)
            # A reachable target: the effector of another pose.
            other = solver(offsets, orient.Rotation.random(n, random_state=n + 50), [0, 0, 0], iterations=0)
            goal = other.positions[-1]
            r = solver(offsets, rot, goal, iterations=2000)
            assert r.converged and r.error <= 1e-9 * np.linalg.norm(offsets[1:], axis=1).sum()
            lengths = np.linalg.norm(np.diff(r.positions, axis=0), axis=1)
            assert_allclose(lengths, np.linalg.norm(offsets[1:], axis=1), rtol=1e-12)
            limits = [orient.ik.SwingTwistLimit(swing_1=0.4, swing_2=0.4, twist_min=-0.1, twist_max=0.1)] * n
            lim = solver(offsets, rot, goal, limits=limits, iterations=50)
            for k in range(n):
                assert limits[k].violation(lim.rotations[k]) == 0
    with pytest.raises(ValueError, match="one row more"):
        orient.ik.ccd(np.zeros((2, 3)), orient.Rotation.random(2), [0, 0, 0])


def test_fabrik_crowd_agrees_with_the_chain_solver():
    rng = np.random.default_rng(14)
    n, count = 3, 101
    offsets = rng.uniform(0.3, 1, (n + 1, 1)) * random_unit(rng, n + 1)
    limits = [orient.ik.SwingTwistLimit(swing_1=0.8, swing_2=0.5, twist_min=-0.3, twist_max=0.3,
                                        twist_axis=tuple(offsets[1] / np.linalg.norm(offsets[1]))), None, None]
    rot = SR.random(count * n, random_state=15).as_quat().reshape(count, n, 4)
    targets = rng.uniform(-1.5, 1.5, (count, 3))
    q, err = orient.ik.fabrik_crowd(offsets, rot, targets, limits=limits, iterations=1)
    assert q.dtype == np.float32 and err.shape == (count,)
    for i in range(0, count, 10):
        one = orient.ik.fabrik(offsets, rot[i], targets[i], limits=limits, iterations=1, tolerance=1e-5)
        assert abs(one.error - err[i]) < 1e-3
        assert (one.rotations.inv() * orient.Rotation.from_quat(q[i].astype(float))).magnitude().max() < 2e-3
        assert limits[0].violation(orient.Rotation.from_quat(q[i, 0].astype(float))) < 1e-5
    with pytest.raises(ValueError, match="shape"):
        orient.ik.fabrik_crowd(offsets, rot[:, :2], targets)


def test_bvh_ik_matches_the_command_line(walk, tmp_path):
    out, report = walk.ik("RightHand", target=(20, 120, 10), frames=(10, 30))
    path = tmp_path / "cli.bvh"
    printed = cli("bvh", "ik", DATA / "walk01.bvh", path, "--end", "RightHand", "--target", "20,120,10",
                  "--frames", "10:30").stdout
    assert out.text() == path.read_text()
    assert f"{report['missed']} out of reach" in printed
    aimed, r = walk.ik("Head", target=(0, 160, 300), solver="aim")
    assert r["missed"] == 0 and r["worst"] < 1e-12


# -- BVH files as editable arrays --------------------------------------------------------------

def test_from_arrays_round_trips_and_names_its_errors(walk, tmp_path):
    sites = list(zip(*walk.end_sites))
    b = orient.bvh.from_arrays(walk.names, walk.parents, walk.offsets, walk.frame_time, rotations=walk.rotations,
                               translations=walk.translations, orders=walk.orders, end_sites=sites)
    assert np.abs(b.positions() - walk.positions()).max() < 1e-9
    assert_allclose(b.end_site_positions(), walk.end_site_positions(), atol=1e-9)
    labels = [[l.split(".")[1] for l in walk.channel_labels if l.split(".")[0] == n] for n in walk.names]
    c = orient.bvh.from_arrays(walk.names, walk.parents, walk.offsets, walk.frame_time, channels=walk.channels,
                               channel_names=labels, end_sites=sites)
    assert c.text() == walk.text()
    b.write(tmp_path / "b.bvh")
    assert orient.bvh.read(tmp_path / "b.bvh").frame_count == walk.frame_count
    with pytest.raises(ValueError, match="must come before it"):
        orient.bvh.from_arrays(["a", "b"], [1, -1], np.zeros((2, 3)), 0.1, rotations=np.tile([0, 0, 0, 1.0], (1, 2, 1)))
    with pytest.raises(ValueError, match="not a rotation"):
        orient.bvh.from_arrays(["a"], [-1], np.zeros((1, 3)), 0.1, rotations=np.zeros((1, 1, 4)))
    with pytest.raises(ValueError, match="unknown channel 'Wrotation'"):
        orient.bvh.from_arrays(["a"], [-1], np.zeros((1, 3)), 0.1, channels=np.zeros((1, 1)),
                               channel_names=[["Wrotation"]])
    with pytest.raises(ValueError, match="Tait–Bryan"):
        orient.bvh.from_arrays(["a"], [-1], np.zeros((1, 3)), 0.1, rotations=np.array([[[0, 0, 0, 1.0]]]),
                               orders="ZXZ")


def test_slices_match_the_command_lines_frames(walk, tmp_path):
    path = tmp_path / "cut.bvh"
    cli("bvh", "convert", DATA / "walk01.bvh", path, "--frames", "10:20")
    assert walk[10:20].text() == walk.frames(10, 20).text()
    # The command line rewrites the angles from the rotations; the slice keeps the file's numbers.
    assert_allclose(walk[10:20].channels, orient.bvh.read(path).channels, atol=1e-9)
    assert walk[5].frame_count == 1 and walk[-1].frame_count == 1
    every = walk[::2]
    assert every.frame_count == 51 and every.frame_time == pytest.approx(2 * walk.frame_time)
    assert_allclose(every.channels, walk.channels[::2], atol=0)
    with pytest.raises(IndexError):
        walk[1000]
    with pytest.raises(ValueError, match="positive"):
        walk[::-1]


def test_world_transforms_and_end_sites(walk):
    r, p = walk.world()
    assert_allclose(p, walk.positions(), atol=1e-12)
    m = walk.world_transforms()
    assert_allclose(m[..., :3, 3], p, atol=0)
    # Each joint's world rotation is its parent's times its local one.
    local = walk.rotations
    for j, pj in enumerate(walk.parents):
        if pj < 0:
            continue
        expect = SR.from_quat(r[:, pj]) * SR.from_quat(local[:, j])
        assert (expect.inv() * SR.from_quat(r[:, j])).magnitude().max() < 1e-12
    joints, offsets = walk.end_sites
    ends = walk.end_site_positions()
    assert_allclose(ends, p[:, joints] + SR.from_quat(r[:, joints].reshape(-1, 4)).apply(
        np.tile(offsets, (walk.frame_count, 1))).reshape(ends.shape), atol=1e-12)


def test_orders_rates_and_info_as_the_command_line(walk, tmp_path):
    path = tmp_path / "o.bvh"
    cli("bvh", "convert", DATA / "walk01.bvh", path, "--order", "ZXY,Hips=ZYX")
    assert walk.convert(order="ZXY,Hips=ZYX").text() == walk.convert(order={"Hips": "ZYX"}).text() == path.read_text()
    cli("bvh", "convert", DATA / "walk01.bvh", path, "--fps", "nominal", "--force")
    assert walk.convert(fps="nominal").text() == path.read_text()
    import json

    report = json.loads(cli("bvh", "info", DATA / "cmu_walk.bvh", "--json").stdout)
    mine = orient.bvh.read(DATA / "cmu_walk.bvh").info()["per_joint"]
    assert len(report["hierarchy"]) == len(mine)
    for theirs, ours in zip(report["hierarchy"], mine):
        assert theirs.get("near_gimbal_lock_at", []) == ours["near_lock_at"]
        assert theirs.get("euler_discontinuities_at", []) == ours["discontinuities_at"]


def test_euler_filter_makes_angles_continuous():
    rng = np.random.default_rng(12)
    # Turning on past ±π, the middle angle past ±π/2: canonical angles jump there.
    smooth = np.linspace(0, 1, 500)[:, None] * [12.0, 3.0, -9.0] + rng.normal(scale=0.01, size=(500, 3))
    wrapped = SR.from_euler("ZXY", smooth).as_euler("ZXY")  # canonical: jumps at ±π and the alternate
    assert np.abs(np.diff(wrapped, axis=0)).max() > 1
    out = orient.euler_filter(wrapped, "ZXY")
    assert np.abs(np.diff(out, axis=0)).max() < 0.5
    assert (SR.from_euler("ZXY", out).inv() * SR.from_euler("ZXY", wrapped)).magnitude().max() < 1e-12
    assert_allclose(orient.euler_filter(np.rad2deg(wrapped), "ZXY", degrees=True), np.rad2deg(out), atol=1e-9)


def test_gltf_in_metres_and_y_up_from_a_millimetre_z_up_file(walk, tmp_path):
    # The walk turned Z-up and in millimetres (from centimetres), as a file from another tool.
    turn = SR.from_euler("x", 90, degrees=True)
    rot = walk.rotations.copy()
    rot[:, 0] = (turn * SR.from_quat(rot[:, 0])).as_quat()
    tr = 10 * walk.translations
    tr[:, 0] = turn.apply(tr[:, 0])
    zup = orient.bvh.from_arrays(walk.names, walk.parents, 10 * walk.offsets, walk.frame_time, rotations=rot,
                                 translations=tr, orders=walk.orders)
    path = tmp_path / "walk.glb"
    zup.to_gltf(path, scale=0.001, up="z")
    back = orient.gltf.read(path)
    p = back.positions(walk.times)
    assert_allclose(p, walk.positions() / 100, atol=1e-6)  # metres, Y-up, as the original walk


def test_blend_is_an_animation_by_slerp(walk):
    a = walk.animation()
    flipped = orient.bvh.from_arrays(walk.names, walk.parents, walk.offsets, walk.frame_time,
                                     rotations=(SR.from_quat(walk.rotations.reshape(-1, 4)) * SR.from_euler(
                                         "y", 179, degrees=True)).as_quat().reshape(walk.rotations.shape),
                                     translations=walk.translations, orders=walk.orders)
    mixed = a.blend(flipped.animation(), 0.3)
    assert isinstance(mixed, orient.anim.Animation)
    q = mixed.bake()[1].reshape(-1, 4)
    # slerp: exactly 0.3 of the 179° turn about the joint's own y axis.
    delta = SR.from_quat(walk.rotations.reshape(-1, 4)).inv() * SR.from_quat(q)
    assert_allclose(delta.magnitude(), np.deg2rad(0.3 * 179), atol=1e-9)
