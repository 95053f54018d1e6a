"""Bad arguments of Tracker.step are rejected with a message naming the argument and shape."""

import numpy as np
import pytest

import mot3d

BOX = [10.0, 2.0, 0.8, 4.0, 1.8, 1.5, 0.1]


@pytest.fixture
def trk():
    return mot3d.Tracker()


@pytest.mark.parametrize("boxes,message", [
    (np.zeros((3, 6)), r"boxes must be \(N, 7\), got \(3, 6\)"),
    (np.zeros(7), r"boxes must be \(N, 7\), got \(7,\)"),
    (np.zeros((1, 7, 1)), r"boxes must be \(N, 7\)"),
    (np.array([["a"] * 7]), r"boxes must be \(N, 7\) of real numbers, got dtype <U1"),
    (np.array([BOX]) + 1j, r"boxes must be \(N, 7\) of real numbers, got dtype complex128"),
    ([[1, 2, 3], [1, 2]], r"boxes must be \(N, 7\), got a ragged"),
    (np.array([BOX[:3] + [np.nan] + BOX[4:]]), r"boxes must be finite, got nan in row 0"),
    (np.array([BOX[:6] + [np.inf]]), r"boxes must be finite, got inf in row 0"),
])
def test_bad_boxes(trk, boxes, message):
    with pytest.raises(ValueError, match=message):
        trk.step(boxes, [0.5] * max(1, len(boxes)), ["Car"] * max(1, len(boxes)), 0, 0.0)


def test_bad_companions(trk):
    b = np.array([BOX, BOX])
    with pytest.raises(ValueError, match=r"scores must be \(N,\) with N = 2 \(the rows of boxes\), got \(3,\)"):
        trk.step(b, [0.5] * 3, ["Car"] * 2, 0, 0.0)
    with pytest.raises(ValueError, match=r"scores must be finite, got nan in row 1"):
        trk.step(b, [0.5, np.nan], ["Car"] * 2, 0, 0.0)
    with pytest.raises(ValueError, match=r"categories must be \(N,\) with N = 2"):
        trk.step(b, [0.5] * 2, ["Car"], 0, 0.0)
    with pytest.raises(ValueError, match=r"categories: unknown class 'Truck'"):
        trk.step(b, [0.5] * 2, ["Car", "Truck"], 0, 0.0)
    with pytest.raises(ValueError, match=r"categories: class index 7 out of range"):
        trk.step(b, [0.5] * 2, np.array([0, 7]), 0, 0.0)
    with pytest.raises(ValueError, match=r"categories must be \(N,\) class names or integers, got dtype float64"):
        trk.step(b, [0.5] * 2, np.array([0.0, 1.0]), 0, 0.0)
    with pytest.raises(ValueError, match=r"image_boxes must be \(N, 4\) with N = 2 \(the rows of boxes\), got \(2, 3\)"):
        trk.step(b, [0.5] * 2, ["Car"] * 2, 0, 0.0, image_boxes=np.zeros((2, 3)))
    with pytest.raises(ValueError, match=r"velocities must be \(N, 2\)"):
        trk.step(b, [0.5] * 2, ["Car"] * 2, 0, 0.0, velocities=np.zeros((1, 2)))
    with pytest.raises(ValueError, match=r"ego_pose must be \(N,\) with N = 4"):
        trk.step(b, [0.5] * 2, ["Car"] * 2, 0, 0.0, ego_pose=[0, 0, 0])


def test_wrong_types(trk):
    b = np.array([BOX])
    with pytest.raises(TypeError, match=r"boxes must be \(N, 7\) array-like, got dict"):
        trk.step({"x": 1}, [0.5], ["Car"], 0, 0.0)
    with pytest.raises(TypeError, match=r"boxes must be \(N, 7\) array-like, got str"):
        trk.step("boxes", [0.5], ["Car"], 0, 0.0)
    with pytest.raises(TypeError, match=r"scores must be \(N,\) array-like, got float"):
        trk.step(b, 0.5, ["Car"], 0, 0.0)
    with pytest.raises(TypeError, match=r"categories must hold class names or integers, got float"):
        trk.step(b, [0.5], [1.5], 0, 0.0)
    with pytest.raises(TypeError, match=r"ego_pose must be None or \[x, y, z, yaw\]"):
        trk.step(b, [0.5], ["Car"], 0, 0.0, ego_pose=3.0)
    with pytest.raises(TypeError):
        trk.step(b, [0.5], ["Car"], "zero", 0.0)
    with pytest.raises(TypeError, match="results must hold mot3d.FrameResult"):
        mot3d.io.write_kitti_tracking("/tmp/never-written.txt", [1, 2])


def test_cpp_errors_keep_their_message(trk):
    b = np.array([BOX])
    trk.step(b, [0.5], ["Car"], 0, 1.0)
    with pytest.raises(ValueError, match=r"frames must be strictly increasing: frame 1"):  # C++'s message
        trk.step(b, [0.5], ["Car"], 1, 1.0)
    with pytest.raises(ValueError, match=r"\(kitti, ground, seed, nuscenes or lidar\)"):
        mot3d.TrackerConfig.preset("fast")
    with pytest.raises(ValueError, match=r"no_such_file\.txt: detection file or folder not found"):
        mot3d.io.read_kitti_detections("/nonexistent/no_such_file.txt")


def test_accepted_forms_give_the_same_result():
    b = np.array([BOX, [5.0, -3.0, 0.8, 4.2, 1.7, 1.5, -1.0]])
    ref = mot3d.Tracker().step(b, np.array([0.9, 0.8]), np.array([0, 0]), 0, 0.0)
    wide = np.zeros((2, 14))
    wide[:, ::2] = b  # a strided view: read in place, not copied
    for boxes, scores, cats in [(b.tolist(), [0.9, 0.8], ["Car", "car"]),
                                (wide[:, ::2], np.array([0.9, 0.8]), np.array(["Car", "Car"])),
                                (b, np.array([0.9, 0.8], dtype=np.float64), [mot3d.Category.Car] * 2)]:
        r = mot3d.Tracker().step(boxes, scores, cats, 0, 0.0)
        assert np.array_equal(r.boxes, ref.boxes) and np.array_equal(r.ids, ref.ids)
    r32 = mot3d.Tracker().step(b.astype(np.float32), np.array([0.9, 0.8], np.float32), [0, 0], 0, 0.0)
    assert np.allclose(r32.boxes, ref.boxes, atol=1e-6)  # float32 is converted, not refused
    empty = mot3d.Tracker().step([], [], [], 0, 0.0)
    assert len(empty) == 0 and empty.boxes.shape == (0, 7)
