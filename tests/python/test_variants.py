"""Invariants of orient.bvh and orient.gltf over the generated BVH variants (the generator of
tests/support/bvh_variants.hpp, run as ORIENT_BVH_VARIANTS: the Frame Time with 1 to 9 significant
digits at every common rate, CRLF and LF, tabs, trailing blanks, 1, 2 and 10⁴ frames):

- every frame is there: ``len``, ``times``, ``rotations``, ``positions`` all have the file's frames,
  the last time is (frames − 1) × frame_time;
- ``convert()`` with no argument is the identity on the count, the frame time and every value;
  ``convert(order=…)`` keeps the count; ``convert(fps=own rate)`` keeps every frame;
- ``read → write → read`` and pickling are the identity (the same text);
- BVH → glb → ``orient.gltf.read`` → ``bake`` at the file's rate keeps the count and the world
  positions.
The C++ side of the same invariants is tests/cli/test_variants.cpp."""

import os
import pathlib
import pickle
import subprocess

import numpy as np
import pytest

import orient.bvh
import orient.gltf

TOOL = os.environ.get("ORIENT_BVH_VARIANTS")


@pytest.fixture(scope="module")
def variants(tmp_path_factory):
    if not TOOL:
        pytest.fail("ORIENT_BVH_VARIANTS is not set: run the suite through ctest (python_tests)")
    out = tmp_path_factory.mktemp("variants")
    r = subprocess.run([TOOL, str(out)], capture_output=True, text=True, check=True)
    print(r.stdout.strip())
    rows = [line.split("\t") for line in (out / "variants.tsv").read_text().splitlines()[1:]]
    return [dict(path=out / (name + ".bvh"), name=name, base=base, kind=kind, frames=int(frames), frame_time=ft,
                 rate=float(rate)) for name, base, kind, frames, ft, rate in rows]


def same_values(a, b):
    """Channels equal: positions exactly, angles to 1e-9 of their size or by whole turns."""
    ca, cb = a.channels, b.channels
    assert ca.shape == cb.shape
    rot = np.array(["rotation" in label for label in a.channel_labels], dtype=bool)
    np.testing.assert_array_equal(ca[:, ~rot], cb[:, ~rot])
    d = ca[:, rot] - cb[:, rot]
    d -= 360 * np.round(d / 360)
    assert np.all(np.abs(d) <= 1e-9 * np.maximum(1, np.abs(ca[:, rot])))


def test_every_frame_and_the_identities_on_every_variant(variants, tmp_path):
    checked = 0
    for v in variants:
        b = orient.bvh.read(v["path"])
        what = v["name"]
        F, J = v["frames"], len(b.names)
        assert len(b) == F and b.frame_count == F, what
        assert b.frame_time == float(v["frame_time"]), what
        assert b.times.shape == (F,) and b.rotations.shape == (F, J, 4), what
        assert b.translations.shape == (F, J, 3), what
        if F:
            assert b.times[0] == 0 and abs(b.times[-1] - (F - 1) * b.frame_time) <= 1e-12 * F, what
        # convert() with no argument: the identity.
        c = b.convert()
        assert c.frame_count == F and c.frame_time == b.frame_time, what
        same_values(b, c)
        # Written and read back, and pickled: the same file.
        text = b.text()
        back = orient.bvh.parse(text)
        assert back.text() == text and back.frame_count == F and back.frame_time == b.frame_time, what
        np.testing.assert_array_equal(back.channels, b.channels)
        p = pickle.loads(pickle.dumps(b))
        assert p.text() == text and len(p) == F, what
        checked += 9
        if F > 1000 or F == 0:
            continue
        positions = b.positions()
        assert positions.shape == (F, J, 3), what
        assert b.convert(order="YZX").frame_count == F, what
        if v["kind"] == "frame-time":
            own = b.convert(fps=1 / b.frame_time)
            assert own.frame_count == F, what
            same_values(b, own)
            checked += 2
        checked += 2
        # BVH → glb → read → bake at the file's rate (three digit counts per rate: the costlier check).
        if v["kind"] == "frame-time" and v["name"].rsplit("-", 1)[-1] not in ("2", "5", "9"):
            continue
        glb = tmp_path / (what + ".glb")
        b.to_gltf(glb)
        g = orient.gltf.read(glb)
        t, _, _ = g.bake(fps=1 / b.frame_time)
        assert len(t) == F, f"{what}: {len(t)} frames baked from the glb, {F} in the file"
        far = np.abs(positions).max()
        size = np.linalg.norm(positions[0] - positions[0, :1], axis=-1).max()
        worst = np.abs(g.positions(t) - positions).max()
        assert worst <= 1e-6 * max(size, 1e-9) + 2 * far * 2.0**-24, f"{what}: world positions through glb {worst}"
        checked += 2
    print(f"{len(variants)} variants, {checked} invariants checked")
    # Every source gives its full set (68 each); data/bvh alone has 4 valid sources, and
    # ../shared/data/bvh, when beside the checkout, adds 2 (a clone without it runs the 4).
    bases = {v["base"] for v in variants}
    if not (pathlib.Path(os.environ.get("ORIENT_SOURCE_DIR", ".")) / ".." / "shared" / "data" / "bvh").is_dir():
        print("../shared/data/bvh is absent: the variants of data/bvh only")
    assert len(bases) >= 4 and len(variants) >= 60 * len(bases), (len(bases), len(variants))
