import os
from typing import Iterable, Optional, Sequence, Union

import numpy as np
import numpy.typing as npt

from . import FrameResult

_Path = Union[str, os.PathLike[str]]

class KittiCalib:
    @property
    def P2(self) -> npt.NDArray[np.float64]: ...  # (3, 4)
    @property
    def R_rect(self) -> npt.NDArray[np.float64]: ...  # (3, 3)
    @property
    def Tr_velo_cam(self) -> npt.NDArray[np.float64]: ...  # (3, 4)

class DetectionFrame:
    frame: int
    time: float
    ego_pose: Optional[npt.NDArray[np.float64]]  # (4,) [x, y, z, yaw]
    boxes: npt.NDArray[np.float64]  # (N, 7) ground frame
    scores: npt.NDArray[np.float64]  # (N,)
    categories: npt.NDArray[np.int64]  # (N,) Category values
    image_boxes: npt.NDArray[np.float64]  # (N, 4) pixels
    def __len__(self) -> int: ...

class DetectionSequence(list[DetectionFrame]):
    name: str
    calib: Optional[KittiCalib]

def read_kitti_detections(path: _Path, calib: Optional[_Path] = None, *, sequence: Optional[str] = None,
                          categories: Union[str, Sequence[str]] = "all", poses: Optional[_Path] = None,
                          frame_rate: float = 10.0) -> DetectionSequence: ...
def list_sequences(path: _Path, categories: Union[str, Sequence[str]] = "all") -> list[str]: ...
def write_kitti_tracking(path: _Path, results: Iterable[FrameResult],
                         calib: Union[None, _Path, KittiCalib] = None) -> None: ...
def read_kitti_calib(path: str) -> KittiCalib: ...
def read_point_cloud(path: str) -> npt.NDArray[np.float32]: ...  # (N, 4) x y z intensity
