"""Interpolation of rotations over time: scipy's ``Slerp`` and ``RotationSpline``, and orient's
own curves with the same call shape (``curve(times, order=0)``), vectorised over the times.
"""

from __future__ import annotations

import numpy as np

from . import _core
from ._rotation import Rotation

__all__ = ["Slerp", "RotationSpline", "BezierCurve", "BezierSpline", "Squad", "CumulativeBSpline",
           "InterpolatingSpline", "HermiteSpline", "RotationTrack"]


def _keys(rotations, name="rotations"):
    """The keys as float64 rows (the curves compute in float64), and the dtype results are
    given back in: the rotations' own (float32 only where they were made so)."""
    if not isinstance(rotations, Rotation):
        raise TypeError(f"`{name}` must be a `Rotation` instance.")
    q = rotations.as_quat().reshape(-1, 4)
    return np.ascontiguousarray(q, dtype=np.float64), q.dtype


def _times(times, n, what="rotations"):
    t = np.asarray(times, dtype=float)
    if t.ndim != 1:
        raise ValueError(f"Expected times to be specified in a 1 dimensional array, got {t.ndim} dimensions.")
    if t.shape[0] != n:
        raise ValueError(f"Expected number of {what} to be equal to number of timestamps given, got {n} {what} "
                         f"and {t.shape[0]} timestamps.")
    if np.any(np.diff(t) <= 0):
        raise ValueError("Times must be in strictly increasing order.")
    if not np.all(np.isfinite(t)):
        raise ValueError("Times must be finite.")
    return np.ascontiguousarray(t)


def _sample_times(times):
    t = np.asarray(times, dtype=float)
    if t.ndim > 1:
        raise ValueError("`times` must be at most 1-dimensional.")
    single = t.ndim == 0
    t = np.ascontiguousarray(np.atleast_1d(t))
    if not np.all(np.isfinite(t)):
        # A NaN time has no rotation: raise, as from_quat does for a NaN quaternion, rather
        # than return a NaN rotation.
        bad = int(np.flatnonzero(~np.isfinite(t))[0])
        raise ValueError(f"Interpolation times must be finite, got {t[bad]} at index {bad}.")
    return t, single


class Slerp:
    """Spherical linear interpolation of rotations: the shorter great arc between consecutive
    keys at constant angular velocity (as scipy's ``Slerp``; orient's batch slerp kernel).

    Parameters
    ----------
    times : array_like, shape (N,)
        Times of the keys, strictly increasing.
    rotations : Rotation
        N ≥ 2 rotations, the keys.

    Calling the object with times in [times[0], times[-1]] returns the interpolated Rotation
    (a single one for a scalar time).
    """

    def __init__(self, times, rotations):
        keys, self._dtype = _keys(rotations)
        if rotations.single:
            raise ValueError("`rotations` must be a sequence of rotations.")
        if len(keys) == 1:
            raise ValueError("`rotations` must contain at least 2 rotations.")
        self.times = _times(times, len(keys))
        self.timedelta = np.diff(self.times)
        self.rotations = rotations
        self._keys = keys

    def __call__(self, times):
        t = np.asarray(times, dtype=float)
        if t.ndim > 1:
            raise ValueError("`times` must be at most 1-dimensional.")
        single = t.ndim == 0
        t = np.ascontiguousarray(np.atleast_1d(t))
        if np.any((t < self.times[0]) | (t > self.times[-1])) or np.any(np.isnan(t)):
            raise ValueError("Interpolation times must be within the range [{}, {}], both inclusive."
                             .format(self.times[0], self.times[-1]))
        q = _core.slerp_keys(self._keys, self.times, t)
        r = Rotation._wrap(q.astype(self._dtype, copy=False), False)
        return r[0] if single else r


class _Curve:
    """A curve of rotations in time: ``curve(times)`` gives the Rotation(s), ``curve(times, 1)``
    the angular velocity and ``curve(times, 2)`` the angular acceleration (rad/s, rad/s²), in
    the world frame, or with ``body=True`` in the body (moving) frame."""

    _body_default = False

    def __init__(self, curve, dtype=np.float64):
        self._curve = curve
        self._dtype = dtype  # of the rotations the curve was built from: results come back in it

    @property
    def start_time(self):
        return self._curve.start

    @property
    def end_time(self):
        return self._curve.end

    def __call__(self, times, order=0, *, body=None):
        if order not in (0, 1, 2):
            raise ValueError("`order` must be 0, 1 or 2.")
        t, single = _sample_times(times)
        body = self._body_default if body is None else bool(body)
        out = self._curve.evaluate(t, order, body).astype(self._dtype, copy=False)
        if order == 0:
            r = Rotation._wrap(out, False)
            return r[0] if single else r
        return out[0] if single else out

    def __getstate__(self):
        return self._state

    def __setstate__(self, state):
        self.__init__(*state)


class RotationSpline(_Curve):
    """A C² interpolating spline of rotations, with scipy's ``RotationSpline`` interface.

    Parameters
    ----------
    times : array_like, shape (N,)
        Times of the keys, strictly increasing.
    rotations : Rotation
        N ≥ 2 rotations, the keys.

    ``spline(times, order)`` returns the rotations (order 0), the angular rate (1) or the
    angular acceleration (2) in rad/s and rad/s², in the body frame as scipy's. The curve passes
    through every key with continuous angular rate and acceleration; at the end keys the angular
    rate is that of the end segment's geodesic, and times outside the keys continue the end
    segments, as in scipy. It is orient's ``InterpolatingSpline`` with each segment anchored at
    its first key — scipy's construction, so the curve is scipy's (docs/python.md measures the
    difference); ``InterpolatingSpline`` by default centres segments on their midpoints instead,
    which makes the spline the same read backwards in time.
    """

    _body_default = True

    def __init__(self, times, rotations):
        keys, dtype = _keys(rotations)
        if rotations.single:
            raise ValueError("`rotations` must be a sequence of rotations.")
        if len(keys) == 1:
            raise ValueError("`rotations` must contain at least 2 rotations.")
        t = _times(times, len(keys))
        self._state = (times, rotations)
        self.times = t
        self.rotations = rotations
        # End conditions: at each end, the angular velocity of the end segment's geodesic, as
        # scipy's spline has (computed in C++).
        super().__init__(_core.interpolating_spline(keys, t, None, None, True, True, True), dtype)


class InterpolatingSpline(_Curve):
    """orient's C² interpolating spline through keys at any spacing, with the end conditions
    you choose: an angular velocity (world frame) at either end, or natural (zero angular
    acceleration) where none is given. Times outside the keys are clamped, or with
    ``extend=True`` continue the end segments. Angular rates in the world frame by default."""

    def __init__(self, times, rotations, start_velocity=None, end_velocity=None, extend=False):
        keys, dtype = _keys(rotations)
        t = _times(times, len(keys))
        sv = None if start_velocity is None else np.ascontiguousarray(start_velocity, dtype=float)
        ev = None if end_velocity is None else np.ascontiguousarray(end_velocity, dtype=float)
        self._state = (times, rotations, start_velocity, end_velocity, extend)
        super().__init__(_core.interpolating_spline(keys, t, sv, ev, bool(extend), False, False), dtype)


class BezierCurve(_Curve):
    """A Bézier curve of any degree on the unit quaternions (de Casteljau with slerp), from the
    first control at `t0` to the last at `t1`."""

    def __init__(self, controls, t0=0.0, t1=1.0):
        self._state = (controls, t0, t1)
        keys, dtype = _keys(controls, "controls")
        super().__init__(_core.bezier_curve(keys, float(t0), float(t1)), dtype)


class CumulativeBSpline(_Curve):
    """Kim, Kim & Shin's cumulative cubic B-spline of rotations (C², approximating): knots `dt`
    apart from `t0`, or with `times`, control i at times[i] (any increasing times; the curve
    covers times[1] to times[-2])."""

    def __init__(self, controls, t0=0.0, dt=1.0, times=None):
        self._state = (controls, t0, dt, times)
        keys, dtype = _keys(controls, "controls")
        if times is None:
            super().__init__(_core.cumulative_bspline(keys, float(t0), float(dt)), dtype)
        else:
            super().__init__(_core.cumulative_bspline_at(keys, _times(times, len(keys))), dtype)


class BezierSpline(_Curve):
    """Cubic Bézier segments through the keys (Shoemake), C¹."""

    def __init__(self, times, rotations):
        keys, dtype = _keys(rotations)
        self._state = (times, rotations)
        super().__init__(_core.bezier_spline(keys, _times(times, len(keys))), dtype)


class Squad(_Curve):
    """Shoemake's squad through the keys, weighted for uneven spacing, C¹."""

    def __init__(self, times, rotations):
        keys, dtype = _keys(rotations)
        self._state = (times, rotations)
        super().__init__(_core.squad(keys, _times(times, len(keys))), dtype)


class HermiteSpline(_Curve):
    """Hermite interpolation through the keys with the given angular velocity (world frame,
    shape (N, 3)) at each, C¹."""

    def __init__(self, times, rotations, velocities):
        keys, dtype = _keys(rotations)
        v = np.ascontiguousarray(np.asarray(velocities, dtype=float).reshape(-1, 3))
        self._state = (times, rotations, velocities)
        super().__init__(_core.hermite_spline(keys, _times(times, len(keys)), v), dtype)


class RotationTrack(_Curve):
    """A keyframe track: keys at times, one interpolation ('step', 'linear', 'nlerp', 'squad',
    'bezier', 'spline', 'hermite' with `velocities`) and an extrapolation ('clamp', 'loop',
    'ping_pong')."""

    def __init__(self, times, rotations, interpolation="linear", extrapolation="clamp", velocities=None):
        keys, dtype = _keys(rotations)
        v = None if velocities is None else np.ascontiguousarray(np.asarray(velocities, dtype=float).reshape(-1, 3))
        self._state = (times, rotations, interpolation, extrapolation, velocities)
        super().__init__(_core.rotation_track(_times(times, len(keys)), keys, interpolation, extrapolation, v), dtype)
