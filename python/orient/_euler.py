"""The Euler filter over arrays of angles (orient/euler_filter.hpp)."""

from __future__ import annotations

import numpy as np

from . import _core


def euler_filter(angles, seq, degrees=False):
    """Make a sequence of Euler angles continuous, as animation curve editors' Euler filters do:
    `angles` (N, 3) in the convention `seq` ('ZXY' intrinsic, 'zxy' extrinsic, as scipy names
    them; any of the 24) become, row by row, the triple that denotes the same rotation and is
    closest to the previous row among its 2π shifts and the alternate solution (at gimbal lock,
    the undefined split kept close to the previous row). The first row is kept. Radians unless
    `degrees`."""
    a = np.asarray(angles, dtype=float)
    if a.ndim != 2 or a.shape[1] != 3:
        raise ValueError(f"`angles` must have shape (N, 3), got {a.shape}")
    a = np.ascontiguousarray(np.deg2rad(a) if degrees else a)
    out = _core.euler_filter(a, str(seq))
    return np.rad2deg(out) if degrees else out
