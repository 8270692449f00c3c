"""Animations as arrays: a skeleton and a clip (from a BVH or glTF file), sampled at any
times into local rotations and translations, forward kinematics into joint positions and
world transforms, blending, retargeting onto another skeleton, and BVH and glTF export."""

from __future__ import annotations

import os

import numpy as np

from . import _core
from ._rotation import Rotation

__all__ = ["Animation", "retarget", "joint_roles"]


def _times(times):
    t = np.asarray(times, dtype=float)
    if t.ndim > 1:
        raise ValueError("`times` must be at most 1-dimensional.")
    return np.ascontiguousarray(np.atleast_1d(t))


class Animation:
    """A skeleton (joint names, parents, rest transforms) and a clip of joint tracks.

    Rotations are quaternions (x, y, z, w) unless a method says otherwise; lengths are in the
    file's units; times in seconds. Made by ``orient.bvh.BvhFile.animation``,
    ``orient.gltf.read`` or ``orient.fbx.read``; pickles (a BVH-made one as the file and the
    method).
    """

    def __init__(self, core, source=None, warnings=()):
        self._a = core
        self._source = source  # (BvhFile, method) when made from a BVH, for pickling
        #: What the reader accepted but reported (a lenient BVH's, a glTF's unused channels).
        self.warnings = list(warnings)
        #: The times of the file's keys where the reader gives them (``orient.fbx.read``), else None.
        self.key_times = None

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

    @property
    def offsets(self):
        """Each joint's rest translation from its parent (J, 3): a BVH's OFFSETs, a glTF's or an
        FBX's node translations."""
        return self.rest()[1]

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

    def world(self, times):
        """World (model-space) joint transforms at each time: (rotations (T, J, 4) as quaternions
        x, y, z, w, positions (T, J, 3))."""
        r, p, _ = _core.world(self._a, _times(times), None)
        return r, p

    def world_rotations(self, times):
        """World joint rotations at each time as one Rotation of shape (T, J)."""
        r, _ = self.world(times)
        return Rotation.from_quat(r)

    def world_transforms(self, times):
        """World joint transforms at each time as 4×4 matrices (T, J, 4, 4): rotation and
        position (and no scale), column vectors, as scipy's ``RigidTransform.as_matrix``."""
        r, p = self.world(times)
        m = np.zeros(r.shape[:2] + (4, 4))
        m[..., :3, :3] = Rotation.from_quat(r.reshape(-1, 4)).as_matrix().reshape(r.shape[:2] + (3, 3))
        m[..., :3, 3] = p
        m[..., 3, 3] = 1
        return m

    def blend(self, other, weight, fps=None, mask=None):
        """This animation and `other` (the same joints) blended frame by frame into a new
        Animation at this one's frames (`fps`: another rate): `weight` of `other` (0 gives this
        one, 1 `other`), rotations by slerp (the geodesic at the weight, the shorter way; exact
        for any angle, where a normalised sum is up to 0.13 rad off for a 179° pair at 0.3),
        translations by lerp; ``orient bvh blend`` does the same. `mask`: joint names whose
        subtrees take `other`'s motion (the rest keep this one's)."""
        spf = self._seconds_per_frame(fps)
        return Animation(self._a.blend(other._a, float(weight), spf, subtree_mask(self, mask)))

    def to_bvh(self, fps=None, order=None, scale=1.0, filter_euler=True):
        """The animation as a new ``orient.bvh.BvhFile`` (a glTF's, for instance): the joints in
        their order, rest translations as OFFSETs, position channels on the roots, rotation
        channels in `order` (intrinsic Tait–Bryan, default ZXY), keyed at `fps` (default the
        file's rate, else 30); `scale` multiplies lengths (100 for metres to centimetres), and
        `filter_euler` keeps every joint's angles continuous."""
        from .bvh import BvhFile

        return BvhFile(_core.animation_to_bvh(self._a, self._seconds_per_frame(fps), order, float(scale),
                                              bool(filter_euler)))

    def to_gltf(self, path, fps=None, scale=1.0, up="y", overwrite=False):
        """Write a .glb (or a .gltf with its .bin): the skeleton as nodes, the motion as LINEAR
        channels keyed at `fps`. glTF is in metres with +Y up; lengths are written as they are
        (`scale` 1, the default) unless `scale` converts them (0.01 for centimetres, 0.001 for
        millimetres), and `up` names the animation's own up axis ('z' for a Z-up file: the whole
        motion is turned so that it comes out Y-up). Refuses to replace an existing file unless
        `overwrite`."""
        scale = float(scale)
        if not scale > 0 or not np.isfinite(scale):
            raise ValueError(f"scale must be positive and finite, got {scale}")
        self._a.to_gltf(os.fspath(path), self._seconds_per_frame(fps), scale, str(up), bool(overwrite))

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


def joint_roles(names):
    """The humanoid role each joint name plays ('hips', 'spine', 'left_upper_arm', 'right_foot',
    'left_index_1', …; '' where none), as the automatic retargeting map reads them: the names of
    CMU/cgspeed, Mixamo (with or without ``mixamorig:``), Biovision, 3ds Max Biped, MotionBuilder
    and Daz, H36M and SMPL skeletons."""
    return list(_core.joint_roles([str(n) for n in names]))


def _map_text(map):
    if map is None:
        return None
    if isinstance(map, (str, os.PathLike)):
        with open(os.fspath(map), encoding="utf-8") as f:
            return f.read()
    pairs = map.items() if isinstance(map, dict) else map
    quote = lambda n: '"' + str(n) + '"'  # noqa: E731 (names may hold spaces)
    return "".join(f"{quote(a)} {quote(b)}\n" for a, b in pairs)


def _rest(rest, animation, allow_frame):
    from .bvh import BvhFile

    if rest is None or (isinstance(rest, str) and rest == "tpose"):
        return None
    if isinstance(rest, str) and rest.startswith("frame:"):
        rest = int(rest[6:])
    if isinstance(rest, (int, np.integer)):
        if not allow_frame:
            raise ValueError("the target has no frames to choose a rest pose from: give 'tpose', a BvhFile or a pose")
        return int(rest)
    if isinstance(rest, BvhFile):
        if rest.names != animation.names:
            raise ValueError("a rest pose is a BvhFile of the same skeleton (the same joints in the same order)")
        return (np.ascontiguousarray(rest.rotations[0]), np.ascontiguousarray(rest.translations[0]))
    rotations, translations = rest
    if isinstance(rotations, Rotation):
        rotations = rotations.as_quat()
    return (np.ascontiguousarray(rotations, dtype=float), np.ascontiguousarray(translations, dtype=float))


def retarget(source, target, map=None, rest="tpose", target_rest="tpose", feet=True, contact_height=0.06,
             contact_speed=0.25, contact_min_duration=0.05, contact_blend=0.1):
    """Put the motion of `source` on the skeleton of `target` (each a ``BvhFile`` or an
    ``Animation``), as ``orient bvh retarget`` does (docs/animation.md, "Retargeting").

    `map`: None for the automatic map (by the names of common rigs), a dict or a list of
    (source joint, target joint) names, or the path of a map file. `rest`: the source's rest
    pose, 'tpose' (its skeleton's zero pose), a frame number (or 'frame:N'), a BvhFile of the same
    skeleton (its first frame), or (rotations, translations); `target_rest` the same without
    frames. With `feet`, foot contacts (a foot lower than `contact_height` and slower than
    `contact_speed` hip heights per second, for at least `contact_min_duration` s) are held by
    two-bone IK, blended over `contact_blend` s.

    Returns (result, report): the result is a BvhFile in the target's channels when `target` is a
    BvhFile, an Animation otherwise, at the source's frames; the report is a dict with the map
    used, the unmapped joints of both sides, the scale (hip-height ratio), the up axes, and per
    foot the contacts and the skate before and after."""
    from .bvh import BvhFile

    src = source.animation() if isinstance(source, BvhFile) else source
    dst = target.animation() if isinstance(target, BvhFile) else target
    spf = src._seconds_per_frame(None)
    result, report = _core.retarget(src._a, spf, dst._a, _map_text(map), _rest(rest, src, True),
                                    _rest(target_rest, dst, False), bool(feet), float(contact_height),
                                    float(contact_speed), float(contact_min_duration), float(contact_blend),
                                    target._b if isinstance(target, BvhFile) else None)
    return (BvhFile(result) if isinstance(target, BvhFile) else Animation(result)), report
