from typing import Any, Dict, Optional, Union

from .anim import Animation

def read(path: Any, take: Optional[Union[int, str]] = ..., units: Union[str, float] = ..., up: str = ...,
         rest: str = ...) -> Animation: ...
def info(path: Any) -> Dict[str, Any]: ...
