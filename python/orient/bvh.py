"""BVH motion capture as NumPy arrays: read a file, look at its skeleton and channels, get
every joint's local rotation per frame as quaternions, joint positions by forward
kinematics, the info report, conversion (rotation order, frame rate, interpolation), and
writing BVH or glTF.

Errors in a file raise ``orient.FileFormatError`` with its path, line and column."""

from __future__ import annotations

import errno
import os

import numpy as np

from . import _core
from ._errors import FileFormatError
from .anim import Animation

__all__ = ["BvhFile", "read", "parse"]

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
        """A new BvhFile: every joint's rotation channels in `order` (an intrinsic Tait–Bryan
        sequence such as 'ZXY'; None keeps each joint's), resampled at `fps` frames per
        second (None keeps the file's frames) by `method`, and with `filter_euler` the Euler
        angles made continuous over time."""
        _check_method(method)
        if fps is not None:
            fps = float(fps)
            if not fps > 0 or not np.isfinite(fps):
                raise ValueError(f"fps must be positive and finite, got {fps}")
        return BvhFile(self._b.convert(order, fps, method, bool(filter_euler)))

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

    def to_gltf(self, path, fps=None, method="slerp", scale=1.0, overwrite=False):
        """Write the motion as glTF (.glb, or .gltf with its .bin), keyed at `fps` (default the
        file's rate)."""
        self.animation(method).to_gltf(path, fps=fps, scale=scale, overwrite=overwrite)

    def __reduce__(self):
        return _parse_with_warnings, (self.text(), self.path, self.warnings)

    def __repr__(self):
        return (f"<orient.bvh.BvhFile {self.path!r}: {len(self.names)} joints, {self.frame_count} frames at "
                f"{self.frame_time:g} s>")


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
