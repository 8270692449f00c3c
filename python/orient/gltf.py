"""glTF 2.0 (.gltf, .glb) animations: read into an ``orient.anim.Animation``, write from one."""

from __future__ import annotations

import os

from . import _core
from .anim import Animation
from .bvh import _check_readable

__all__ = ["read", "write"]


def read(path, animation=0):
    """Read animation number `animation` of a .gltf or .glb file: the default scene's nodes as
    the skeleton, its rotation, translation and scale channels as the clip. Raises
    ``orient.FileFormatError`` (with the path) on a file orient cannot read."""
    path = os.fspath(path)
    _check_readable(path)
    a, warnings = _core.read_gltf(path, int(animation))
    return Animation(a, warnings=warnings)


def write(animation, path, fps=None, scale=1.0, overwrite=False):
    """Write `animation` (an ``orient.anim.Animation``, or an ``orient.bvh.BvhFile``) as glTF;
    see ``Animation.to_gltf``."""
    if hasattr(animation, "animation") and not isinstance(animation, Animation):
        animation = animation.animation()
    animation.to_gltf(path, fps=fps, scale=scale, overwrite=overwrite)
