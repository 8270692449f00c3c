from dataclasses import dataclass
from typing import Any, Optional, Sequence

import numpy as np
from numpy.typing import ArrayLike

from . import Rotation

@dataclass
class TwoBoneResult:
    root_rotation: Rotation
    mid_rotation: Rotation
    mid: np.ndarray
    end: np.ndarray
    error: np.ndarray
    reachable: np.ndarray
    ill_conditioned: np.ndarray

def two_bone(root: ArrayLike, mid: ArrayLike, end: ArrayLike, target: ArrayLike, pole: Optional[ArrayLike] = ...,
             hinge: Optional[ArrayLike] = ..., soften: float = ..., weight: float = ...) -> TwoBoneResult: ...

@dataclass
class AimResult:
    correction: Rotation
    reached: np.ndarray
    ill_conditioned: np.ndarray

def aim(rotation: Any, position: ArrayLike, target: ArrayLike, forward: ArrayLike = ..., up: ArrayLike = ...,
        pole: ArrayLike = ..., offset: ArrayLike = ..., weight: float = ...) -> AimResult: ...

@dataclass
class SwingTwistLimit:
    swing_1: float = ...
    swing_2: float = ...
    twist_min: float = ...
    twist_max: float = ...
    twist_axis: tuple = ...
    swing_axis: tuple = ...
    reference: Optional[Rotation] = ...
    def clamp(self, rotation: Any) -> Rotation: ...
    def violation(self, rotation: Any) -> Any: ...

@dataclass
class ChainResult:
    rotations: Rotation
    positions: np.ndarray
    error: float
    iterations: int
    converged: bool

def ccd(offsets: ArrayLike, rotations: Any, target: ArrayLike, base_rotation: Any = ..., base_position: ArrayLike = ...,
        limits: Optional[Sequence[Optional[SwingTwistLimit]]] = ..., iterations: int = ...,
        tolerance: float = ...) -> ChainResult: ...
def fabrik(offsets: ArrayLike, rotations: Any, target: ArrayLike, base_rotation: Any = ...,
           base_position: ArrayLike = ..., limits: Optional[Sequence[Optional[SwingTwistLimit]]] = ...,
           iterations: int = ..., tolerance: float = ...) -> ChainResult: ...
def fabrik_crowd(offsets: ArrayLike, rotations: ArrayLike, targets: ArrayLike, base_rotation: Optional[ArrayLike] = ...,
                 base_position: Optional[ArrayLike] = ..., limits: Optional[Sequence[Optional[SwingTwistLimit]]] = ...,
                 iterations: int = ..., tolerance: float = ...) -> Any: ...
