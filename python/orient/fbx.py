"""FBX and Collada (.fbx, .dae) through assimp: a take read into an ``orient.anim.Animation``,
and what a file holds. docs/file_formats.md says how pivots, units, axes and the rest pose are
read; docs/python.md shows the arrays."""

from __future__ import annotations

import os

import numpy as np

from . import _core
from .anim import Animation
from .bvh import _check_readable

__all__ = ["read", "info"]

_UNITS = {"m": 1.0, "cm": 0.01, "mm": 0.001, "in": 0.0254, "ft": 0.3048}


def _metres(units):
    if units is None or units == "file":
        return None
    if isinstance(units, str):
        if units not in _UNITS:
            raise ValueError(f"unknown unit {units!r}: use 'file', " + ", ".join(repr(u) for u in _UNITS)
                             + " or a number of metres")
        return _UNITS[units]
    x = float(units)
    if not x > 0 or not np.isfinite(x):
        raise ValueError(f"units must be positive metres per unit, got {x}")
    return x


def read(path, take=None, units="file", up="y", rest="keep"):
    """Read one take of an .fbx or .dae file (or any file assimp reads) as an Animation.

    `take`: its name or index (default the first). `units`: the lengths' unit — 'file' (the
    numbers as the file holds them, the default), 'm', 'cm', 'mm', 'in', 'ft' or metres per unit.
    `up`: 'y' (the default), 'z' or 'file'. `rest`: 'keep' (the file's rest rotations) or 'zero'
    (every joint's frame turned so that the rest has no rotation, as BVH has it).

    The Animation has ``names``, ``parents``, ``offsets``, ``rest()``, ``sample(times)``,
    ``positions(times)`` and the rest of its methods, and from the file: ``key_times`` (every time
    the take has a key, from its start: ``a.sample(a.key_times)`` gives the local rotations and
    translations at the file's keys), ``take`` (index), ``take_info`` (dict), ``metres_per_unit``
    (None when the file does not say) and ``rest_pose`` ('bind pose' or 'node transforms').
    Raises FileNotFoundError, ``orient.FileFormatError`` (with assimp's reason) or ValueError
    (a take that is not there, a unit the file cannot be converted to)."""
    path = os.fspath(path)
    _check_readable(path)
    if rest not in ("keep", "zero"):
        raise ValueError(f"rest must be 'keep' or 'zero', not {rest!r}")
    core, warnings, meta = _core.read_scene(path, "" if take is None else str(take), _metres(units), str(up),
                                            rest == "zero")
    a = Animation(core, warnings=warnings)
    a.key_times = np.asarray(meta["key_times"], dtype=float)
    a.take = meta["take"]
    a.take_info = meta["take_info"]
    a.metres_per_unit = meta["metres_per_unit"]
    a.rest_pose = meta["rest"]
    return a


def info(path):
    """What a file holds, as ``orient fbx info --json`` reports it: format, generator, units
    (``metres_per_unit``, ``unit_source``), axes (``up``, ``front``), counts, every node (its
    parent, its joint, the joint a pivot helper is folded into) and every take (duration, start,
    key counts, ``key_rate`` when evenly spaced)."""
    path = os.fspath(path)
    _check_readable(path)
    return _core.describe_scene(path)
