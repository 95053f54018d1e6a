"""mot3d: online 3D multi-object tracking of LiDAR detections.

The two-stage tracker of Dao & Fremont (2021) and the tools around it, over numpy:

    import mot3d
    cfg = mot3d.TrackerConfig.preset("kitti").set("classes.Car.beta", 5.0)
    trk = mot3d.Tracker(cfg)
    for f in mot3d.io.read_kitti_detections("detection/pointrcnn_Car/0000.txt"):
        r = trk.step(f.boxes, f.scores, f.categories, f.frame, f.time, image_boxes=f.image_boxes)

Boxes are (N, 7) [x, y, z, l, w, h, yaw] in the ground frame (x, y on the ground, z up,
z the box centre, yaw about +z from +x; metres, radians). Submodules: mot3d.io (KITTI
files, point clouds), mot3d.eval (KITTI and nuScenes metrics), mot3d.render (images).
Errors of the C++ library arrive as ValueError (mot3d.ParseError for bad files, a
subclass) or RuntimeError with the C++ message. See docs/python.md.
"""

from ._mot3d import (
    Category,
    FrameResult,
    MotionModel,
    ParseError,
    StateField,
    Tracker,
    TrackerConfig,
    TrackReport,
    __version__,
)
from . import eval, io, render  # noqa: E402  (submodules use the names above)

#: Category names by their integer value (FrameResult.categories, DetectionFrame.categories).
CATEGORIES = ("Car", "Pedestrian", "Cyclist", "Unknown")

__all__ = [
    "CATEGORIES", "Category", "FrameResult", "MotionModel", "ParseError", "StateField", "Tracker",
    "TrackerConfig", "TrackReport", "__version__", "eval", "io", "render",
]
