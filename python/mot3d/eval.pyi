import os
from typing import Any, Optional, Sequence, Union

_Path = Union[str, os.PathLike[str]]

def kitti(gt: _Path, results: _Path, category: Union[str, Sequence[str]] = "Car", iou: float = 0.25,
          sequences: Optional[Union[str, Sequence[str]]] = None, *, seqmap: Optional[_Path] = None,
          reproduce_score_drift: bool = True, keep_previous_matches: bool = False, max_range: Optional[float] = None,
          max_occlusion: int = 2, max_bearing: Optional[float] = None) -> dict[str, Any]: ...
def nuscenes(dataroot: _Path, version: str, results: _Path, scenes: Optional[Union[str, Sequence[str]]] = None,
             split: Optional[str] = None) -> dict[str, Any]: ...
