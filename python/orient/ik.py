"""Inverse kinematics over arrays: the analytic two-bone solver (pole, hinge, soft reach,
weight), aim (look-at with an offset and an up axis), swing–twist joint limits, and n-joint
chains by CCD (Wang & Chen 1991) and FABRIK (Aristidou & Lasenby 2011). The C++ solvers of
orient/anim/ik.hpp, in double; docs/animation.md ("Inverse kinematics") has the maths.

Quaternions are (x, y, z, w), positions world-space; a solver never returns NaN for finite
input (an unreachable target gives the chain stretched towards it, with a flag).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from . import _core
from ._rotation import Rotation

__all__ = ["TwoBoneResult", "two_bone", "AimResult", "aim", "SwingTwistLimit", "ChainResult", "ccd", "fabrik",
           "fabrik_crowd"]


def _points(x, name, dtype=float):
    a = np.ascontiguousarray(np.asarray(x, dtype=dtype))
    if a.shape == (3,):
        return a[None, :], True
    if a.ndim != 2 or a.shape[1] != 3:
        raise ValueError(f"`{name}` must have shape (3,) or (N, 3), got {a.shape}")
    return a, False


def _vector(x, name):
    a = np.asarray(x, dtype=float)
    if a.shape != (3,):
        raise ValueError(f"`{name}` must have shape (3,), got {a.shape}")
    return tuple(float(v) for v in a)


def _quats(x, name):
    if isinstance(x, Rotation):
        q = x.as_quat()
    else:
        q = np.asarray(x, dtype=float)
    q = np.ascontiguousarray(q)
    if q.shape == (4,):
        return q[None, :], True
    if q.ndim != 2 or q.shape[1] != 4:
        raise ValueError(f"`{name}` must be a Rotation or quaternions of shape (4,) or (N, 4), got {q.shape}")
    return q, False


@dataclass
class TwoBoneResult:
    """What `two_bone` found, per chain.

    ``root_rotation`` turns the whole chain about the root joint (its new world rotation is
    ``root_rotation * R_root``); ``mid_rotation`` is the hinge about the mid joint, applied
    before it (the mid joint's new world rotation is ``root_rotation * mid_rotation * R_mid``).
    ``mid`` and ``end`` are the joints' new positions, ``error`` the end's distance from the
    target; ``reachable`` is False where the target was out of reach (the chain then points
    at it, fully extended) and ``ill_conditioned`` True where the bend plane was poorly defined
    (the pole within 0.01 rad of the root→target line, or a straight chain without a pole).
    """

    root_rotation: Rotation
    mid_rotation: Rotation
    mid: np.ndarray
    end: np.ndarray
    error: np.ndarray
    reachable: np.ndarray
    ill_conditioned: np.ndarray


def two_bone(root, mid, end, target, pole=None, hinge=None, soften=1.0, weight=1.0):
    """Two-bone IK (shoulder–elbow–wrist, hip–knee–ankle) for one chain or N: positions (3,) or
    (N, 3). The mid joint's interior angle from the law of cosines, then one turn about the root
    that points the chain at `target` and puts its bend plane through `pole` (a world point the
    mid joint bends towards; None keeps the current plane, turned as little as it can). `hinge`:
    the world axis a straight chain bends about. `soften` in (0, 1]: beyond that fraction of the
    reach, the end approaches full extension smoothly instead of snapping straight. `weight` in
    [0, 1] scales both turns. Bone lengths are kept exactly; the joints' twist is not touched
    (the hinge is about the bend axis). float32 arrays (without a hinge) are solved in float on the
    SIMD batch kernels; anything else in double. Returns a `TwoBoneResult` (shapes follow the input)."""
    named = {"root": root, "mid": mid, "end": end, "target": target, "pole": pole, "hinge": hinge}
    # float32 input (and no hinge) runs on the SIMD batch kernels, in float.
    single_precision = hinge is None and all(isinstance(v, np.ndarray) and v.dtype == np.float32
                                             for v in named.values() if v is not None)
    dtype = np.float32 if single_precision else float
    parsed = {k: _points(v, k, dtype) for k, v in named.items() if v is not None}
    single = all(s for _, s in parsed.values())
    n = max(a.shape[0] for a, _ in parsed.values())
    arrays = {}
    for k, (a, _) in parsed.items():
        if a.shape[0] not in (1, n):
            raise ValueError(f"`{k}` has {a.shape[0]} rows, others {n}: give one row or as many as the others")
        arrays[k] = np.ascontiguousarray(np.broadcast_to(a, (n, 3)))
    if not 0 < soften <= 1:
        raise ValueError(f"soften must be in (0, 1], got {soften}")
    if not 0 <= weight <= 1:
        raise ValueError(f"weight must be in [0, 1], got {weight}")
    if single_precision:
        d = _core.two_bone_float(arrays["root"], arrays["mid"], arrays["end"], arrays["target"], arrays.get("pole"),
                                 float(soften), float(weight))
    else:
        d = _core.two_bone(arrays["root"], arrays["mid"], arrays["end"], arrays["target"], arrays.get("pole"),
                           arrays.get("hinge"), float(soften), float(weight))
    pick = (lambda a: a[0]) if single else (lambda a: a)
    return TwoBoneResult(Rotation.from_quat(pick(d["root_rotation"])), Rotation.from_quat(pick(d["mid_rotation"])),
                         pick(d["mid"]), pick(d["end"]), pick(d["error"]), pick(d["reachable"]),
                         pick(d["ill_conditioned"]))


@dataclass
class AimResult:
    """What `aim` found: ``correction`` in the joint's local frame (its new local rotation is
    ``q * correction``), ``reached`` False where the target lay inside the sphere through the
    offset point (the joint's own axis is aimed instead), ``ill_conditioned`` True where the pole
    lay within 0.01 rad of the aim line (the roll is then poorly defined)."""

    correction: Rotation
    reached: np.ndarray
    ill_conditioned: np.ndarray


def aim(rotation, position, target, forward=(0, 0, 1), up=(0, 1, 0), pole=(0, 1, 0), offset=(0, 0, 0), weight=1.0):
    """Aim (look-at), as ozz-animation's aim job: turn a joint (world `rotation`, a Rotation or
    quaternions, and `position`) so that the ray from its local `offset` along its local
    `forward` axis passes through `target`, with its local `up` axis as near the world `pole`
    as it can go. Returns an `AimResult`."""
    q, single = _quats(rotation, "rotation")
    x, _ = _points(position, "position")
    t, _ = _points(target, "target")
    n = q.shape[0]
    x = np.ascontiguousarray(np.broadcast_to(x, (n, 3)))
    t = np.ascontiguousarray(np.broadcast_to(t, (n, 3)))
    if not 0 <= weight <= 1:
        raise ValueError(f"weight must be in [0, 1], got {weight}")
    d = _core.aim(q, x, t, _vector(forward, "forward"), _vector(up, "up"), _vector(pole, "pole"),
                  _vector(offset, "offset"), float(weight))
    pick = (lambda a: a[0]) if single else (lambda a: a)
    return AimResult(Rotation.from_quat(pick(d["correction"])), pick(d["reached"]), pick(d["ill_conditioned"]))


@dataclass
class SwingTwistLimit:
    """A joint limit in swing–twist form: the joint's local rotation q is read relative to
    `reference` (r = reference⁻¹ q) and split as r = swing · twist about `twist_axis` (the
    bone); the swing's rotation vector (s₁, s₂) on `swing_axis` and ``twist_axis × swing_axis``
    satisfies (s₁/swing_1)² + (s₂/swing_2)² ≤ 1 (an elliptical cone; equal angles: circular),
    and the twist angle stays in [twist_min, twist_max] (radians)."""

    swing_1: float = np.pi
    swing_2: float = np.pi
    twist_min: float = -np.pi
    twist_max: float = np.pi
    twist_axis: tuple = (0.0, 1.0, 0.0)
    swing_axis: tuple = (1.0, 0.0, 0.0)
    reference: Rotation | None = None

    def _tuple(self):
        ref = (0.0, 0.0, 0.0, 1.0) if self.reference is None else tuple(self.reference.as_quat())
        return (ref, _vector(self.twist_axis, "twist_axis"), _vector(self.swing_axis, "swing_axis"),
                float(self.swing_1), float(self.swing_2), float(self.twist_min), float(self.twist_max))

    def clamp(self, rotation):
        """The rotation(s) brought inside the limit: a swing outside the cone scaled back to its
        edge along its own direction, a twist clamped to the nearer end; inside, unchanged."""
        q, single = _quats(rotation, "rotation")
        out, _ = _core.limit_apply(self._tuple(), q)
        return Rotation.from_quat(out[0] if single else out)

    def violation(self, rotation):
        """How far outside the limit (radians): the swing's excess over the cone's edge or the
        twist's over its range, whichever is larger; 0 inside (and within rounding, 32 ε)."""
        q, single = _quats(rotation, "rotation")
        _, v = _core.limit_apply(self._tuple(), q)
        return float(v[0]) if single else v


@dataclass
class ChainResult:
    """What `ccd` or `fabrik` reached: the joints' new local ``rotations`` (a Rotation of n),
    the world ``positions`` of the joints and the effector (n + 1, 3), the effector's ``error``
    (distance to the target), the ``iterations`` run and whether it ``converged`` (within
    tolerance · reach)."""

    rotations: Rotation
    positions: np.ndarray
    error: float
    iterations: int
    converged: bool


def _chain(solver, offsets, rotations, target, base_rotation, base_position, limits, iterations, tolerance):
    o = np.ascontiguousarray(np.asarray(offsets, dtype=float))
    q, _ = _quats(rotations, "rotations")
    if o.ndim != 2 or o.shape[1] != 3:
        raise ValueError(f"`offsets` must have shape (n + 1, 3), got {o.shape}")
    base = (0.0, 0.0, 0.0, 1.0) if base_rotation is None else tuple(_quats(base_rotation, "base_rotation")[0][0])
    lim = [] if limits is None else [None if l is None else l._tuple() for l in limits]
    d = _core.chain(solver, base, _vector(base_position, "base_position"), o, q, _vector(target, "target"), lim,
                    int(iterations), float(tolerance))
    return ChainResult(Rotation.from_quat(d["rotations"]), d["positions"], d["error"], d["iterations"], d["converged"])


def ccd(offsets, rotations, target, base_rotation=None, base_position=(0, 0, 0), limits=None, iterations=64,
        tolerance=1e-10):
    """Cyclic coordinate descent on a chain of n joints: joint i sits at ``offsets[i]`` in its
    parent's frame (joint 0's parent is the base: `base_rotation`, `base_position`) and has local
    rotation ``rotations[i]``; ``offsets[n]`` is the effector in the last joint's frame. From the
    last joint to the first, each turns by the least rotation that points it at `target`, then is
    clamped to its `SwingTwistLimit` (``limits``: None, or one per joint, None where free). Stops
    within ``tolerance`` × reach or after ``iterations`` sweeps. Returns a `ChainResult`."""
    return _chain("ccd", offsets, rotations, target, base_rotation, base_position, limits, iterations, tolerance)


def fabrik(offsets, rotations, target, base_rotation=None, base_position=(0, 0, 0), limits=None, iterations=64,
           tolerance=1e-10):
    """FABRIK on the same chain as `ccd`: a backward pass from the target and a forward pass
    from the fixed root over the joint positions, turned into rotations joint by joint (each
    clamped to its limit) before the next sweep. Returns a `ChainResult`."""
    return _chain("fabrik", offsets, rotations, target, base_rotation, base_position, limits, iterations, tolerance)


def fabrik_crowd(offsets, rotations, targets, base_rotation=None, base_position=None, limits=None, iterations=64,
                 tolerance=1e-5):
    """FABRIK for many characters sharing one chain, in float32 on the SIMD batch kernels: the
    chain's `offsets` (n + 1, 3) and `limits` shared, each character's local `rotations`
    (C, n, 4), `targets` (C, 3) and optional `base_rotation` (C, 4) and `base_position` (C, 3)
    its own. The steps of `fabrik`, lane by lane. Returns (rotations (C, n, 4) float32, errors
    (C,) float32)."""
    f32 = lambda x: None if x is None else np.ascontiguousarray(np.asarray(x, dtype=np.float32))  # noqa: E731
    lim = [] if limits is None else [None if l is None else l._tuple() for l in limits]
    return _core.fabrik_crowd(np.ascontiguousarray(np.asarray(offsets, dtype=float)), f32(rotations), f32(targets),
                              f32(base_rotation), f32(base_position), lim, int(iterations), float(tolerance))
