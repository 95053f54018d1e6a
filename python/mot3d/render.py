"""Headless rendering with the renderer of `mot3d render` (VTK, off-screen).

Available when mot3d was built with the viewer (-DMOT3D_WITH_VIEWER=ON, the default);
`available` says whether it was, and frame() raises RuntimeError otherwise.
"""

from ._mot3d import render as _render

#: True when the extension was built with the viewer.
available = bool(getattr(_render, "available", True))


def frame(points=None, result=None, detections=None, gt=None, size=(1280, 720), view="bev", style=None):
    """Renders one frame and returns it as an (h, w, 3) uint8 RGB array.

    points      None or (N, 3+) array [x, y, z, (intensity)], metres, ground frame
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
    return _render.frame(points, result, detections, gt, size, view, style)


__all__ = ["available", "frame"]
