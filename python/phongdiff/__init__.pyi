import os
from typing import Any, Dict, List, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

from ._phongdiff import Comparison as Comparison
from ._phongdiff import InputError as InputError
from ._phongdiff import RendererUnavailable as RendererUnavailable
from ._phongdiff import Scene as Scene

__version__: str

ImageLike = Union[npt.NDArray[Any], str, os.PathLike[str]]
SceneLike = Union[Scene, Dict[str, Any], str, os.PathLike[str], None]
ToleranceLike = Union[None, str, Dict[str, Any]]

def load_scene(scene: SceneLike) -> Scene: ...
def default_scene() -> Scene: ...
def render(
    scene: SceneLike,
    renderer: str = ...,
    shader: str = ...,
    size: Optional[Tuple[int, int]] = ...,
    threads: Optional[int] = ...,
    return_ids: bool = ...,
    **options: Any,
) -> Union[npt.NDArray[np.float32], Tuple[npt.NDArray[np.float32], npt.NDArray[np.int32]]]: ...
def compare(
    a: ImageLike,
    b: ImageLike,
    tolerance: ToleranceLike = ...,
    *,
    over_threshold: Optional[float] = ...,
    ignore_aa: bool = ...,
    mask: Optional[ImageLike] = ...,
    **limits: Any,
) -> Comparison: ...

class Diagnosis:
    json: Dict[str, Any]
    best: str
    finding: str
    headline: str
    ranking: List[Dict[str, Any]]
    def __init__(self, json: Dict[str, Any]) -> None: ...

def diagnose(scene: SceneLike, image: ImageLike, shader: str = ..., **options: Any) -> Diagnosis: ...
def explain(
    scene: SceneLike,
    x: int,
    y: int,
    image: Optional[ImageLike] = ...,
    shader: str = ...,
    size: Optional[Tuple[int, int]] = ...,
    **options: Any,
) -> Dict[str, Any]: ...
def read_image(path: Union[str, os.PathLike[str]]) -> npt.NDArray[np.float32]: ...
def write_image(path: Union[str, os.PathLike[str]], image: ImageLike) -> None: ...
