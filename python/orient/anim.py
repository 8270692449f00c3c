"""Animations as arrays: a skeleton and a clip (from a BVH or glTF file), sampled at any
times into local rotations and translations, forward kinematics into joint positions,
blending, and glTF export."""

from __future__ import annotations

import os

import numpy as np

from . import _core
from ._rotation import Rotation

__all__ = ["Animation"]


def _times(times):
    t = np.asarray(times, dtype=float)
    if t.ndim > 1:
        raise ValueError("`times` must be at most 1-dimensional.")
    return np.ascontiguousarray(np.atleast_1d(t))


class Animation:
    """A skeleton (joint names, parents, rest transforms) and a clip of joint tracks.

    Rotations are quaternions (x, y, z, w) unless a method says otherwise; lengths are in the
    file's units; times in seconds. Made by ``orient.bvh.BvhFile.animation`` or
    ``orient.gltf.read``; pickles (a BVH-made one as the file and the method).
    """

    def __init__(self, core, source=None, warnings=()):
        self._a = core
        self._source = source  # (BvhFile, method) when made from a BVH, for pickling
        #: What the reader accepted but reported (a lenient BVH's, a glTF's unused channels).
        self.warnings = list(warnings)

    @property
    def names(self):
        """Joint names, parents before children."""
        return list(self._a.names)

    @property
    def parents(self):
        """Each joint's parent index (−1 for a root), as an int array."""
        return np.asarray(self._a.parents, dtype=np.int64)

    @property
    def duration(self):
        """The clip's length in seconds."""
        return self._a.duration

    @property
    def frame_time(self):
        """Seconds per frame of the file the animation came from (0 for glTF)."""
        return self._a.frame_time

    def rest(self):
        """Rest pose: (rotations (J, 4), translations (J, 3)) — a BVH's OFFSETs, a glTF's nodes."""
        return self._a.rest()

    def sample(self, times):
        """Local rotations (T, J, 4) and translations (T, J, 3) at each time."""
        return self._a.sample(_times(times))

    def rotations(self, times):
        """Local joint rotations at each time as one Rotation per (time, joint), shape (T·J)."""
        q, _ = self.sample(times)
        return Rotation.from_quat(q.reshape(-1, 4))

    def scales(self, times):
        """Local joint scales (T, J, 3) at each time: glTF's scale channels and node scales (1 for BVH,
        which has none). `positions` already includes them."""
        return self._a.scales(_times(times))

    def positions(self, times):
        """World (model-space) joint positions (T, J, 3) at each time: forward kinematics."""
        return self._a.positions(_times(times))

    def bake(self, fps=None):
        """Frames over the whole duration at `fps` (default: the file's rate), the last at the
        end: (times (F,), rotations (F, J, 4), translations (F, J, 3))."""
        return self._a.bake(self._seconds_per_frame(fps))

    def blend(self, other, weight, fps=None, mask=None):
        """This animation and `other` (the same joints) blended frame by frame: `weight` of
        `other` (0 gives this one), rotations as quaternions (``orient bvh blend``). `mask`: joint
        names whose subtrees take `other`'s motion (the rest keep this one's). Returns
        (rotations (F, J, 4), translations (F, J, 3)) at this animation's frames."""
        return self._a.blend(other._a, float(weight), self._seconds_per_frame(fps), subtree_mask(self, mask))

    def to_gltf(self, path, fps=None, scale=1.0, overwrite=False):
        """Write a .glb (or a .gltf with its .bin): the skeleton as nodes, the motion as LINEAR
        channels keyed at `fps`. Refuses to replace an existing file unless `overwrite`."""
        self._a.to_gltf(os.fspath(path), self._seconds_per_frame(fps), float(scale), bool(overwrite))

    def _seconds_per_frame(self, fps):
        if fps is None:
            if self.frame_time > 0:
                return self.frame_time
            fps = 30.0
        fps = float(fps)
        if not fps > 0 or not np.isfinite(fps):
            raise ValueError(f"fps must be positive and finite, got {fps}")
        return 1.0 / fps

    def __reduce__(self):
        if self._source is None:
            raise TypeError("this Animation was not made from a BVH file and cannot be pickled; pickle its source")
        bvh, method = self._source
        return _animation_of, (bvh, method)


def _unknown_joint(name, names):
    """The message for a joint `name` that is not among `names`, with the closest names
    ('mixamorig:Hips' for 'Hips'), as the command line words it."""
    close = _core.similar_names(list(names), str(name))
    message = f"no joint called {name!r}"
    if close:
        message += "; the closest: " + ", ".join(repr(c) for c in close)
    return message


def subtree_mask(skeleton, names):
    """Per-joint weights: 1 for the joints named (anything with ``names`` and ``parents``) and
    everything below them, 0 elsewhere; an empty list for None (no mask)."""
    if names is None:
        return []
    if isinstance(names, str):
        names = [names]
    all_names, parents = list(skeleton.names), list(skeleton.parents)
    mask = [0.0] * len(all_names)
    for name in names:
        if name not in all_names:
            raise ValueError(_unknown_joint(name, all_names))
        mask[all_names.index(name)] = 1.0
    for j, p in enumerate(parents):  # parents come before their children
        if p >= 0 and mask[p] == 1.0:
            mask[j] = 1.0
    return mask


def _animation_of(bvh, method):
    return bvh.animation(method)
