"""Scalar arguments are checked like arrays: ValueError for a value out of range or NaN,
TypeError for a wrong type, each naming the argument (Tracker.step's frame and time, eval's
iou, read_kitti_detections' frame_rate, render's size)."""

import math

import numpy as np
import pytest

import mot3d
import mot3d.eval
import mot3d.io
import mot3d.render

BOX = [10.0, 2.0, 0.8, 4.0, 1.8, 1.5, 0.1]


@pytest.mark.parametrize("frame,time,error,message", [
    (-1, 0.0, ValueError, r"frame must be in \[0, 1000000\], got -1"),
    (1_000_001, 0.0, ValueError, r"frame must be in \[0, 1000000\], got 1000001"),
    (0, math.nan, ValueError, r"time must be a finite number of seconds, got nan"),
    (0, math.inf, ValueError, r"time must be a finite number of seconds, got inf"),
    (1.5, 0.0, TypeError, r"step\(\)"),
])
def test_step_frame_and_time(frame, time, error, message):
    with pytest.raises(error, match=message):
        mot3d.Tracker().step(np.array([BOX]), [0.5], ["Car"], frame, time)


def test_step_empty_arrays_are_no_detections():
    r = mot3d.Tracker().step(np.zeros((0, 7)), np.zeros(0), [], 0, 0.0)
    assert len(r) == 0


@pytest.mark.parametrize("iou,error,message", [
    (0.0, ValueError, r"iou must be in \(0, 1\], got 0\.0"),
    (1.5, ValueError, r"iou must be in \(0, 1\], got 1\.5"),
    (math.nan, ValueError, r"iou must be in \(0, 1\], got nan"),
    ("0.5", TypeError, r"iou must be a number, got str"),
    (True, TypeError, r"iou must be a number, got bool"),
])
def test_eval_iou(tmp_path, iou, error, message):
    with pytest.raises(error, match=message):
        mot3d.eval.kitti(tmp_path, tmp_path, iou=iou)


@pytest.mark.parametrize("rate,error,message", [
    (0, ValueError, r"frame_rate must be in \(0, 1000000\.0\], got 0\.0"),
    (math.nan, ValueError, r"frame_rate must be in \(0, 1000000\.0\], got nan"),
    ([10], TypeError, r"frame_rate must be a number, got list"),
])
def test_read_detections_frame_rate(tmp_path, rate, error, message):
    f = tmp_path / "0000.txt"
    f.write_text("0,2,0.9,0,0,0,0,0,1.5,1.8,4.5,1,1.5,10,0.1,0\n")
    with pytest.raises(error, match=message):
        mot3d.io.read_kitti_detections(f, frame_rate=rate)


@pytest.mark.skipif(not mot3d.render.available, reason="built without the viewer")
@pytest.mark.parametrize("size", [(0, 10), (10, -1), (20000, 10)])
def test_render_size(size):
    with pytest.raises(ValueError, match=r"size must be \(width, height\) in pixels, 1 to 16384 each"):
        mot3d.render.frame(points=np.zeros((1, 4)), size=size)
