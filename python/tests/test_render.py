"""mot3d.render.frame: a non-blank image from the `mot3d render` renderer, or a clear error."""

import numpy as np
import pytest

import mot3d


def scene():
    trk = mot3d.Tracker()
    boxes = np.array([[10.0, 2.0, 0.8, 4.0, 1.8, 1.5, 0.1], [15.0, -4.0, 0.8, 4.2, 1.7, 1.5, 1.2]])
    for k in range(5):
        r = trk.step(boxes + [0.5 * k, 0, 0, 0, 0, 0, 0], [0.9, 0.8], ["Car", "Car"], k, 0.1 * k)
    rng = np.random.default_rng(1)
    points = np.c_[rng.uniform(-30, 30, (5000, 2)), rng.uniform(-1.5, 1, 5000), rng.uniform(0, 1, 5000)]
    return points.astype(np.float32), r, boxes


@pytest.mark.skipif(not mot3d.render.available, reason="mot3d built without the viewer")
def test_render_returns_a_non_blank_image():
    points, r, boxes = scene()
    img = mot3d.render.frame(points=points, result=r, detections=boxes, gt=boxes, size=(320, 200), view="bev")
    assert img.shape == (200, 320, 3) and img.dtype == np.uint8
    assert len(np.unique(img.reshape(-1, 3), axis=0)) > 10  # boxes, points and background
    empty = mot3d.render.frame(size=(320, 200))
    assert not np.array_equal(img, empty)
    with pytest.raises(ValueError, match=r"points must be \(N, 4\)"):
        mot3d.render.frame(points=np.zeros((3, 2)), size=(320, 200))
    with pytest.raises(ValueError, match="view"):
        mot3d.render.frame(size=(320, 200), view="sideways")


@pytest.mark.skipif(mot3d.render.available, reason="mot3d built with the viewer")
def test_render_without_viewer_says_so():
    with pytest.raises(RuntimeError, match="built without the viewer"):
        mot3d.render.frame(size=(320, 200))
