"""glTF 2.0 (.gltf, .glb) animations: read into an ``orient.anim.Animation``, write from one."""

from __future__ import annotations

import os

from . import _core
from .anim import Animation

__all__ = ["read", "write"]


def read(path, animation=0):
    """Read animation number `animation` of a .gltf or .glb file: the default scene's nodes as
    the skeleton, its rotation and translation channels as the clip. Raises
    ``orient.FileFormatError`` (with the path) on a file orient cannot read."""
    a, warnings = _core.read_gltf(os.fspath(path), int(animation))
    result = Animation(a)
    result.warnings = list(warnings)
    return result


def write(animation, path, fps=None, scale=1.0, overwrite=False):
    """Write `animation` (an ``orient.anim.Animation``, or an ``orient.bvh.BvhFile``) as glTF;
    see ``Animation.to_gltf``."""
    if hasattr(animation, "animation") and not isinstance(animation, Animation):
        animation = animation.animation()
    animation.to_gltf(path, fps=fps, scale=scale, overwrite=overwrite)
