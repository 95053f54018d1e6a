"""Headless rendering with the renderer of `mot3d render` (VTK, off-screen).

Available when mot3d was built with the viewer (-DMOT3D_WITH_VIEWER=ON, the default);
`available` says whether it was, and frame() raises RuntimeError otherwise.
"""

import numpy as _np

from ._args import path_arg
from ._mot3d import render as _render

#: True when the extension was built with the viewer.
available = bool(getattr(_render, "available", True))


def frame(points=None, result=None, detections=None, gt=None, size=(1280, 720), view="bev", style=None):
    """Renders one frame and returns it as an (h, w, 3) uint8 RGB array.

    points      None or (N, 3) / (N, 4) array [x, y, z(, intensity)], metres, ground frame
    result      None or a FrameResult (tracks coloured by confidence, prediction ellipses)
    detections  None, a DetectionFrame, or (N, 7) boxes [x, y, z, l, w, h, yaw]
    gt          None or (N, 7) ground-truth boxes
    size        (width, height) in pixels
    view        'bev' (bird's-eye), 'chase' or 'both'
    style       None or a style YAML file (examples/style/default.yaml)
    """
    if not available:
        raise RuntimeError("mot3d.render.frame: this mot3d was built without the viewer "
                           "(configure with -DMOT3D_WITH_VIEWER=ON and rebuild)")
    if points is not None and _np.ndim(points) == 2 and _np.shape(points)[1] == 3:
        points = _np.column_stack([points, _np.zeros(len(points))])  # no intensity
    categories = None
    if detections is not None and hasattr(detections, "boxes"):  # a DetectionFrame
        detections, categories = detections.boxes, detections.categories
    try:
        width, height = (int(v) for v in size)
    except (TypeError, ValueError):
        raise TypeError(f"size must be (width, height), got {size!r}") from None
    if not (1 <= width <= 16384 and 1 <= height <= 16384):
        raise ValueError(f"size must be (width, height) in pixels, 1 to 16384 each, got ({width}, {height})")
    if not isinstance(view, str):
        raise TypeError(f"view must be 'bev', 'chase' or 'both', got {type(view).__name__}")
    return _render.frame(points, result, detections, categories, gt, width, height, view,
                         "" if style is None else path_arg(style, "style"))


__all__ = ["available", "frame"]
