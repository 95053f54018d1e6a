from typing import Optional, Tuple, Union

import numpy as np
import numpy.typing as npt

from . import FrameResult
from .io import DetectionFrame

available: bool

def frame(points: Optional[npt.ArrayLike] = None, result: Optional[FrameResult] = None,
          detections: Union[None, DetectionFrame, npt.ArrayLike] = None, gt: Optional[npt.ArrayLike] = None,
          size: Tuple[int, int] = (1280, 720), view: str = "bev", style: Optional[str] = None) -> npt.NDArray[np.uint8]: ...
