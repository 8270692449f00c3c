"""BVH motion capture as NumPy arrays: read a file (or build one from arrays), look at its
skeleton, channels and end sites, get every joint's local rotation per frame as quaternions,
world positions and transforms by forward kinematics, the info report, slicing by frames,
conversion (rotation order per joint, frame rate, interpolation), retargeting and IK, and
writing BVH or glTF.

Errors in a file raise ``orient.FileFormatError`` with its path, line and column."""

from __future__ import annotations

import errno
import os

import numpy as np

from . import _core
from ._errors import FileFormatError
from .anim import Animation

__all__ = ["BvhFile", "read", "parse", "from_arrays"]

_METHODS = ("step", "slerp", "nlerp", "squad", "bezier", "spline")


class BvhFile:
    """A BVH file as data.

    Attributes
    ----------
    path : str
        Where it was read from.
    names : list of str
        Joint names, parents before children (End Sites are not joints).
    parents : ndarray of int, shape (J,)
        Each joint's parent index, −1 for a root.
    offsets : ndarray, shape (J, 3)
        The OFFSET of each joint (its rest translation from its parent).
    orders : list of str or None
        Each joint's rotation channel order as an intrinsic sequence ('ZXY'), None where the
        joint does not have exactly three rotation channels.
    frame_time : float
        Seconds per frame.
    channels : ndarray, shape (F, C)
        The motion values as written (degrees for rotations), ``channel_labels`` naming them.
    rotations : ndarray, shape (F, J, 4)
        Each joint's local rotation in each frame, as unit quaternions (x, y, z, w);
        ``quaternions(scalar_first=True)`` gives (w, x, y, z).
    translations : ndarray, shape (F, J, 3)
        Each joint's local translation in each frame (the OFFSET, replaced by position
        channels where the joint has them).
    warnings : list of str
        What the reader accepted but reported (with ``lenient=True``).
    """

    def __init__(self, core, warnings=()):
        self._b = core
        self.warnings = list(warnings)
        self._frames = None

    # -- the file as data ------------------------------------------------------------------
    @property
    def path(self):
        return self._b.path

    @property
    def names(self):
        return list(self._b.names)

    @property
    def parents(self):
        return np.asarray(self._b.parents, dtype=np.int64)

    @property
    def offsets(self):
        return self._b.offsets()

    @property
    def orders(self):
        return list(self._b.orders())

    @property
    def frame_time(self):
        return self._b.frame_time

    @property
    def frame_count(self):
        return self._b.frames

    @property
    def channels(self):
        return self._b.channels()

    @property
    def channel_labels(self):
        return list(self._b.channel_labels())

    def __len__(self):
        return self._b.frames

    def __getitem__(self, index):
        """Frames as a new BvhFile: ``b[10:20]`` (frames 10 to 19), ``b[::2]`` (every other frame,
        at twice the frame time), ``b[5]`` (one frame)."""
        if isinstance(index, (int, np.integer)):
            n = self.frame_count
            i = int(index) + n if index < 0 else int(index)
            if not 0 <= i < n:
                raise IndexError(f"frame {index} is out of range ({n} frames)")
            return self[i:i + 1]
        if not isinstance(index, slice):
            raise TypeError("a BvhFile is indexed by a frame number or a slice of frames")
        first, last, step = index.indices(self.frame_count)
        if step < 1:
            raise ValueError("frames run forwards: a slice step must be positive")
        return BvhFile(_core.bvh_slice(self._b, first, max(first, last), step))

    def frames(self, first, last=None):
        """Frames `first` to `last` − 1 (to the end when None) as a new BvhFile: what the command
        line's ``--frames A:B`` keeps."""
        return self[first:last]

    # -- end sites and world transforms ----------------------------------------------------
    @property
    def end_sites(self):
        """The End Site blocks: (joints (E,), the joint each belongs to, and offsets (E, 3) from
        it): the toe tips and fingertips a contact or a reach is measured at."""
        return _core.bvh_end_sites(self._b)

    def end_site_positions(self):
        """World positions (F, E, 3) of the end sites at every frame."""
        if self.frame_count == 0:
            return np.zeros((0, len(self.end_sites[0]), 3))
        return _core.world(self.animation()._a, self._baked()[0], self.end_sites)[2]

    def world(self):
        """World joint transforms at every frame: (rotations (F, J, 4) as quaternions x, y, z, w,
        positions (F, J, 3)); ``orient bvh positions --rotations`` prints the same."""
        if self.frame_count == 0:
            j = len(self.names)
            return np.zeros((0, j, 4)), np.zeros((0, j, 3))
        return self.animation().world(self._baked()[0])

    def world_rotations(self):
        """World joint rotations at every frame as a Rotation of shape (F, J)."""
        from ._rotation import Rotation

        r, _ = self.world()
        return Rotation.from_quat(r)

    def world_transforms(self):
        """World joint transforms at every frame as 4×4 matrices (F, J, 4, 4)."""
        if self.frame_count == 0:
            return np.zeros((0, len(self.names), 4, 4))
        return self.animation().world_transforms(self._baked()[0])

    # -- arrays of the motion --------------------------------------------------------------
    def _baked(self):
        if self._frames is None:
            if self.frame_count == 0:
                # No frames: nothing to bake (a clip of no duration would still give one).
                joints = len(self.names)
                self._frames = (np.zeros(0), np.zeros((0, joints, 4)), np.zeros((0, joints, 3)))
            else:
                self._frames = self.animation().bake()
        return self._frames

    @property
    def times(self):
        """The time of each frame in seconds, shape (F,)."""
        return self._baked()[0].copy()

    @property
    def rotations(self):
        return self._baked()[1].copy()

    @property
    def translations(self):
        return self._baked()[2].copy()

    def quaternions(self, scalar_first=False):
        """Local joint rotations (F, J, 4), (x, y, z, w) or with `scalar_first` (w, x, y, z)."""
        q = self._baked()[1]
        return np.roll(q, 1, axis=-1) if scalar_first else q.copy()

    def positions(self):
        """World joint positions (F, J, 3) at every frame: forward kinematics."""
        if self.frame_count == 0:
            return np.zeros((0, len(self.names), 3))
        return self.animation().positions(self._baked()[0])

    def animation(self, method="slerp"):
        """The skeleton and the motion as an ``orient.anim.Animation``, interpolated between
        frames by `method` ('step', 'slerp', 'nlerp', 'squad', 'bezier', 'spline')."""
        _check_method(method)
        result = Animation(self._b.animation(method), source=(self, method))
        result.warnings = list(self.warnings)
        return result

    # -- analysis and conversion -----------------------------------------------------------
    def info(self, lock_degrees=1.0):
        """The info report as a dict: the file's figures, and per joint its order, the frames
        within `lock_degrees` of gimbal lock and the Euler-angle jumps (what ``orient bvh
        info`` prints)."""
        joints = self._b.report(float(lock_degrees))
        return {
            "path": self.path,
            "joints": len(self.names),
            "frames": self.frame_count,
            "frame_time": self.frame_time,
            "duration": max(self.frame_count - 1, 0) * self.frame_time,
            "channels": len(self.channel_labels),
            "lock_degrees": float(lock_degrees),
            "frames_near_lock": sum(j["frames_near_lock"] for j in joints),
            "discontinuities": sum(j["discontinuities"] for j in joints),
            "frames_filter_changes": sum(j["frames_filter_changes"] for j in joints),
            "per_joint": joints,
        }

    def convert(self, order=None, fps=None, method="slerp", filter_euler=False):
        """A new BvhFile: the joints' rotation channels in `order` (an intrinsic Tait–Bryan
        sequence such as 'ZXY' for every joint; 'ZXY,Hips=ZYX' or a dict {'Hips': 'ZYX'} for some
        joints, the rest keeping theirs or taking the bare sequence; None keeps each joint's),
        resampled at `fps` frames per second (None keeps the file's frames; 'nominal' keeps them
        and writes the whole or NTSC rate the file's rounded Frame Time stands for, 0.033333: 30)
        by `method`, and with `filter_euler` the Euler angles made continuous over time."""
        _check_method(method)
        nominal = isinstance(fps, str) and fps == "nominal"
        if nominal:
            fps = None
        elif fps is not None:
            fps = float(fps)
            if not fps > 0 or not np.isfinite(fps):
                raise ValueError(f"fps must be positive and finite, got {fps}")
        default, per_joint = _orders(order, self.names)
        return BvhFile(self._b.convert(default, per_joint, fps, nominal, method, bool(filter_euler)))

    def blend(self, other, weight, method="slerp", filter_euler=False, mask=None):
        """A new BvhFile: this file's frames with `other` (the same skeleton) blended in by
        `weight` (0: this one, 1: other), written in this file's channels; `mask` names joints
        whose subtrees alone take part (``orient bvh blend``)."""
        _check_method(method)
        from .anim import subtree_mask

        return BvhFile(self._b.blend(other._b, float(weight), method, bool(filter_euler), subtree_mask(self, mask)))

    def text(self, precision=0):
        """The BVH text (precision: significant digits; 0 writes the shortest exact text)."""
        return self._b.text(int(precision))

    def write(self, path, precision=0, overwrite=False):
        """Write the BVH text to `path`, whole or not at all; refuses to replace an existing file
        unless `overwrite` (FileExistsError), and a symbolic link is written through (its target
        replaced, the link kept). Names keep the bytes they were read with."""
        path = os.fspath(path)
        _check_writable(path, overwrite)
        target = os.path.realpath(path) if os.path.islink(path) else path
        tmp = target + ".orient-tmp"
        try:
            with open(tmp, "wb") as f:
                f.write(self.text(precision).encode("utf-8", "surrogateescape"))
            os.replace(tmp, target)
        except OSError as e:
            if os.path.exists(tmp):
                os.remove(tmp)
            raise type(e)(e.errno, e.strerror, path) from None

    def to_gltf(self, path, fps=None, method="slerp", scale=1.0, up="y", overwrite=False):
        """Write the motion as glTF (.glb, or .gltf with its .bin), keyed at `fps` (default the
        file's rate). glTF is in metres and Y-up: `scale` converts the file's lengths (default 1,
        written as they are; 0.01 for centimetres, 0.001 for millimetres) and `up` names the
        file's up axis ('z' turns a Z-up capture upright)."""
        self.animation(method).to_gltf(path, fps=fps, scale=scale, up=up, overwrite=overwrite)

    def retarget(self, target, **options):
        """``orient.anim.retarget(self, target, **options)``: (result, report)."""
        from .anim import retarget

        return retarget(self, target, **options)

    def ik(self, end, target=None, path=None, solver="two-bone", root=None, pole=None, frames=None, weight=1.0,
           soften=1.0, axis=(0, 0, 1), up=(0, 1, 0), up_world=(0, 1, 0), iterations=64, tolerance=1e-10):
        """A new BvhFile with a joint chain posed by inverse kinematics over `frames` (a slice or
        (first, last); default all), as ``orient bvh ik``: `solver` 'two-bone' (`end` a wrist or
        ankle, `root` its upper joint, default end's grandparent; `pole`, `soften`), 'ccd' or
        'fabrik' (the chain from `root` down to `end`), or 'aim' (`end` turned so that its local
        `axis` points at the target, `up` towards `up_world`). The goal: one world `target`
        (3,), or `path`, one target per frame of the range (n, 3). Returns (BvhFile, report:
        the worst distance or angle, the frames missed and ill-conditioned)."""
        names = self.names
        n = self.frame_count
        first, last = (0, n) if frames is None else (
            frames.indices(n)[:2] if isinstance(frames, slice) else (int(frames[0]), int(frames[1])))

        def joint(name):
            if name not in names:
                from .anim import _unknown_joint

                raise ValueError(_unknown_joint(name, names))
            return names.index(name)

        e = joint(end)
        parents = list(self.parents)
        if solver == "two-bone":
            r = joint(root) if root is not None else (parents[parents[e]] if parents[e] >= 0 else -1)
            chain = _path(parents, r, e) if r >= 0 else None
            if not chain or len(chain) < 3:
                raise ValueError(f"no two-bone chain ends at {end!r}: name a root two or more joints above it")
            joints = [chain[0], chain[-2], chain[-1]]
        elif solver in ("ccd", "fabrik"):
            if root is None:
                raise ValueError("name the chain's first joint: root=")
            joints = _path(parents, joint(root), e)
            if not joints:
                raise ValueError(f"{root!r} is not above {end!r}")
        else:
            joints = [e]
        if (target is None) == (path is None):
            raise ValueError("give one goal: target=(x, y, z) or path=(n, 3) targets")
        goals = np.ascontiguousarray(np.atleast_2d(np.asarray(target if path is None else path, dtype=float)))
        out, report = _core.bvh_ik(self._b, str(solver), joints, first, last, goals,
                                   None if pole is None else tuple(float(v) for v in pole), float(soften),
                                   float(weight), tuple(map(float, axis)), tuple(map(float, up)),
                                   tuple(map(float, up_world)), int(iterations), float(tolerance))
        return BvhFile(out), report

    def __reduce__(self):
        return _parse_with_warnings, (self.text(), self.path, self.warnings)

    def __repr__(self):
        return (f"<orient.bvh.BvhFile {self.path!r}: {len(self.names)} joints, {self.frame_count} frames at "
                f"{self.frame_time:g} s>")


def _path(parents, first, last):
    """The joints from `first` down to `last`, or None when `first` is not above it."""
    out = [last]
    while out[-1] != first:
        p = parents[out[-1]]
        if p < 0:
            return None
        out.append(p)
    return out[::-1]


def _orders(order, names):
    """`order` as (the order for every joint, or None; per-joint orders, or [])."""
    if order is None:
        return None, []
    if isinstance(order, dict):
        items = list(order.items())
        default = None
    else:
        default, items = None, []
        for part in str(order).split(","):
            if "=" in part:
                joint, seq = part.rsplit("=", 1)
                items.append((joint, seq))
            else:
                default = part
    if not items:
        return default, []
    per = [None] * len(names)
    for joint, seq in items:
        if joint not in names:
            from .anim import _unknown_joint

            raise ValueError(_unknown_joint(joint, names))
        per[names.index(joint)] = seq
    return default, per


def from_arrays(names, parents, offsets, frame_time, rotations=None, translations=None, orders="ZXY",
                positions=None, channels=None, channel_names=None, end_sites=None):
    """Build a BvhFile from arrays (ML output, filtered motion) and write it with ``write``.

    `names`, `parents` (−1 for a root; a parent before its children, depth first) and `offsets`
    (J, 3) give the hierarchy, `frame_time` the seconds per frame. The motion is either
    `rotations` (F, J, 4) quaternions (x, y, z, w) or a Rotation of shape (F, J), with optional
    `translations` (F, J, 3) (default: the offsets), written as Euler angles in `orders` (one
    intrinsic Tait–Bryan sequence for all, or one per joint); `positions` (J,) says which joints
    get position channels (default: the roots); or `channels` (F, C) as a file holds them
    (degrees), with `channel_names`, one list per joint ('Xposition' … 'Zrotation').
    `end_sites`: (joint, offset) pairs. Errors are ValueErrors that name what is wrong; the
    result is read back as a file would be."""
    names = [str(n) for n in names]
    parents = [int(p) for p in parents]
    offsets = np.ascontiguousarray(np.asarray(offsets, dtype=float))
    sites = [(int(j), tuple(float(v) for v in o)) for j, o in (end_sites or [])]
    if channels is not None:
        if channel_names is None:
            raise ValueError("channels need channel_names: each joint's list of channels")
        return BvhFile(_core.bvh_from_channels(names, parents, offsets, float(frame_time),
                                               [list(c) for c in channel_names],
                                               np.ascontiguousarray(np.asarray(channels, dtype=float)), sites))
    if rotations is None:
        raise ValueError("give the motion: rotations= (F, J, 4) or channels= (F, C) with channel_names=")
    from ._rotation import Rotation

    if isinstance(rotations, Rotation):
        q = rotations.as_quat()
    else:
        q = np.asarray(rotations, dtype=float)
    q = np.ascontiguousarray(q)
    t = None if translations is None else np.ascontiguousarray(np.asarray(translations, dtype=float))
    per = [orders] * len(names) if isinstance(orders, str) else [str(o) for o in orders]
    pos = [p < 0 for p in parents] if positions is None else [bool(p) for p in positions]
    return BvhFile(_core.bvh_from_rotations(names, parents, offsets, float(frame_time), q, t, per, pos, sites))


def _check_writable(path, overwrite):
    if os.path.exists(path) and not overwrite:
        raise FileExistsError(errno.EEXIST, "exists; pass overwrite=True to replace it", path)
    folder = os.path.dirname(path) or "."
    if not os.path.isdir(folder):
        raise FileNotFoundError(errno.ENOENT, f"no such folder: {folder}", path)


def _check_readable(path):
    if not os.path.exists(path):
        raise FileNotFoundError(errno.ENOENT, os.strerror(errno.ENOENT), path)
    if os.path.isdir(path):
        raise IsADirectoryError(errno.EISDIR, os.strerror(errno.EISDIR), path)


def _check_method(method):
    if method not in _METHODS:
        raise ValueError(f"unknown method {method!r}: use " + ", ".join(_METHODS))


def read(path, lenient=False):
    """Read a BVH file. With `lenient`, a ``Frames:`` count that disagrees with the motion lines,
    and a last line cut short, are reported in ``warnings`` instead of raising. Raises
    ``FileNotFoundError`` (or ``IsADirectoryError``) for a path that is not a file, and
    ``orient.FileFormatError`` (a ``ValueError``) with path, line and column for anything
    wrong in the file."""
    path = os.fspath(path)
    _check_readable(path)
    core, warnings = _core.read_bvh(path, bool(lenient))
    return BvhFile(core, warnings)


def parse(text, source="<bvh>", lenient=False):
    """Parse BVH text (str or bytes; `source` names it in errors), `lenient` as in ``read``."""
    core, warnings = _core.parse_bvh(_bytes(text), str(source), bool(lenient))
    return BvhFile(core, warnings)


def _bytes(text):
    return text.encode("utf-8", "surrogateescape") if isinstance(text, str) else bytes(text)


def _parse_with_warnings(text, source, warnings):
    core, _ = _core.parse_bvh(_bytes(text), source, False)
    return BvhFile(core, warnings)


__all__.append("FileFormatError")
