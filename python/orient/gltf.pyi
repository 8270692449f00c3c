from typing import Any, Optional, Union

from .anim import Animation
from .bvh import BvhFile

def read(path: Any, animation: int = ...) -> Animation: ...
def write(animation: Union[Animation, BvhFile], path: Any, fps: Optional[float] = ..., scale: float = ...,
          overwrite: bool = ...) -> None: ...
