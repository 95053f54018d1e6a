"""Readers and writers: KITTI detections, results and calibrations, point clouds.

They are the C++ readers and writers of `mot3d track`, so a loop over
read_kitti_detections with Tracker.step and write_kitti_tracking writes the same bytes.
"""

import os

from ._args import categories_arg, number_arg, path_arg
from ._mot3d import io as _io

DetectionFrame = _io.DetectionFrame
KittiCalib = _io.KittiCalib
read_kitti_calib = _io.read_kitti_calib
read_point_cloud = _io.read_point_cloud


class DetectionSequence(list):
    """The frames of one sequence (a list of DetectionFrame), with its `name` and `calib`
    (KittiCalib or None)."""

    def __init__(self, name, frames, calib):
        super().__init__(frames)
        self.name = name
        self.calib = calib

    def __repr__(self):
        return f"<mot3d.io.DetectionSequence {self.name!r}: {len(self)} frames>"


def _sequence_file(folder_or_file, name, what):
    """`mot3d track`'s rule: a folder holds NAME.txt; a file is taken as it is."""
    if folder_or_file is None:
        return ""
    p = path_arg(folder_or_file, what)
    return os.path.join(p, name + ".txt") if os.path.isdir(p) else p


def read_kitti_detections(path, calib=None, *, sequence=None, categories="all", poses=None, frame_rate=10.0):
    """Reads one sequence of KITTI-format detections (AB3DMOT / PointRCNN files).

    path        a detection file SSSS.txt, or a folder (flat SSSS.txt files or AB3DMOT's
                DIR/<prefix>_<Class>/SSSS.txt layout) with `sequence` naming the sequence
    calib       None, a calibration file, or a folder holding SSSS.txt (as `--calib`):
                kept as the sequence's `calib` for write_kitti_tracking
    categories  classes read: 'all' (default), 'Car', 'Car,Cyclist' or a list (as `--category`)
    poses       None, an ego pose file or folder (as `--poses`): frames then carry ego_pose
                and the pose's time
    frame_rate  Hz; time = frame / frame_rate without poses (as `--frame-rate`)

    Returns a DetectionSequence: every frame 0 .. last that `mot3d track` steps, empty
    ones included, each a DetectionFrame with boxes in the ground frame.
    """
    p = path_arg(path, "path")
    if sequence is None:
        if os.path.isdir(p):
            raise ValueError("read_kitti_detections: `sequence` is required when path is a folder")
        name = os.path.splitext(os.path.basename(p))[0]
    else:
        name = str(sequence)
    name, frames, cal = _io._read_kitti_sequence(
        p, categories_arg(categories, "categories"), "" if sequence is None else name,
        _sequence_file(calib, name, "calib"), _sequence_file(poses, name, "poses"),
        number_arg(frame_rate, "frame_rate", 0, 1e6, low_open=True))
    return DetectionSequence(name, frames, cal)


def list_sequences(path, categories="all"):
    """Sequence names (SSSS) of a detection file or folder that hold any of `categories`,
    sorted: the sequences `mot3d track --detections PATH --category ...` tracks."""
    return _io._list_sequences(path_arg(path, "path"), categories_arg(categories, "categories"))


def write_kitti_tracking(path, results, calib=None):
    """Writes Tracker.step results as a KITTI tracking result file, exactly as `mot3d track`
    (atomically: a temporary file renamed into place).

    results  iterable of FrameResult, in frame order
    calib    None, a KittiCalib, a calibration file, or a folder holding <stem of path>.txt:
             2D boxes of tracks without a detection are projected with it
    """
    p = path_arg(path, "path")
    if calib is not None and not isinstance(calib, KittiCalib):
        calib = read_kitti_calib(_sequence_file(calib, os.path.splitext(os.path.basename(p))[0], "calib"))
    _io._write_kitti_tracking(p, results, calib)


__all__ = ["DetectionFrame", "DetectionSequence", "KittiCalib", "list_sequences", "read_kitti_calib", "read_kitti_detections",
           "read_point_cloud", "write_kitti_tracking"]
