"""Tracker.step equals the C++ tracker: state by state against `mot3d track --export-states`,
and byte for byte against the result files of `mot3d track`."""

import json
import os

import numpy as np
import pytest

import mot3d
from conftest import KITTI_TRAIN, load_example, run_cli, same_files

example = load_example()


def python_track(tmp_path, detections, preset, category="all", calib=None, poses=None, overrides=()):
    cfg = mot3d.TrackerConfig.preset(preset)
    for k, v in overrides:
        cfg.set(k, v)
    out = str(tmp_path / f"py_{preset}")
    example.track_folder(detections, out, cfg, category, calib, poses)
    return out


def cli_track(tmp_path, detections, preset, category="all", calib=None, poses=None, overrides=(), extra=()):
    out = str(tmp_path / f"cli_{preset}")
    args = ["track", "--detections", detections, "--category", category, "--preset", preset, "--output", out, "--quiet"]
    args += ["--calib", calib] if calib else []
    args += ["--poses", poses] if poses else []
    for k, v in overrides:
        args += ["--set", f"{k}={v}"]
    run_cli(*args, *extra)
    return out


# Every branch of the result writer: detection 2D boxes (kitti), projected ones (seed),
# ego poses (ground), the detection's 3D box, and a --set override.
CASES = [
    ("kitti", True, False, ()),
    ("kitti", False, False, ()),
    ("seed", True, False, ()),
    ("ground", True, True, ()),
    ("kitti", True, True, (("output.box", "detection"), ("classes.Car.beta", "5.0"))),
]


@pytest.mark.parametrize("preset,with_calib,with_poses,overrides", CASES)
def test_result_files_byte_identical_on_simulated_data(sim, tmp_path, preset, with_calib, with_poses, overrides):
    det = os.path.join(sim, "detection")
    calib = os.path.join(sim, "calib") if with_calib else None
    poses = os.path.join(sim, "poses") if with_poses else None
    a = python_track(tmp_path, det, preset, "all", calib, poses, overrides)
    b = cli_track(tmp_path, det, preset, "all", calib, poses, overrides)
    same_files(a, b, ["0000"])
    assert os.path.getsize(os.path.join(a, "0000.txt")) > 1000  # something was tracked


def test_result_files_byte_identical_on_kitti_train(kitti, tmp_path):
    for category in ["Car", "Pedestrian", "Cyclist"]:
        det = os.path.join(kitti, "detection")
        calib = os.path.join(kitti, "calib")
        a = python_track(tmp_path / category, det, "kitti", category, calib)
        b = cli_track(tmp_path / category, det, "kitti", category, calib)
        same_files(a, b, KITTI_TRAIN)


def test_every_field_equals_the_cpp_tracker_state_export(sim, tmp_path):
    det, poses = os.path.join(sim, "detection"), os.path.join(sim, "poses")
    states = tmp_path / "states"
    cli_track(tmp_path, det, "ground", poses=poses, extra=["--export-states", states])
    with open(states / "0000.jsonl") as f:
        exported = {j["frame"]: j for j in map(json.loads, list(f)[1:])}
    seq = mot3d.io.read_kitti_detections(det, sequence="0000", poses=poses)
    results = example.track_sequence(mot3d.TrackerConfig.preset("ground"), seq)
    checked = 0
    for r in results:
        e = exported.get(r.frame)
        if e is None:  # frames `mot3d track` skips: nothing alive, nothing seen
            assert len(r) == 0
            continue
        t = e["tracks"]
        assert r.time == e["time"]
        assert r.ids.tolist() == [x["id"] for x in t]
        assert r.categories.tolist() == [mot3d.CATEGORIES.index(x["category"]) for x in t]
        assert np.array_equal(r.boxes, np.array([x["box"] for x in t]).reshape(-1, 7))
        assert r.confidence.tolist() == [x["confidence"] for x in t]
        assert r.scores.tolist() == [x["score"] for x in t]
        assert r.reported.tolist() == [x["reported"] for x in t]
        assert r.high_confidence.tolist() == [x["high"] for x in t]
        assert r.associated.tolist() == [x["associated"] for x in t]
        assert r.detection_index.tolist() == [x["det"] for x in t]
        assert np.array_equal(r.predicted_xy, np.array([x["pred_xy"] for x in t]).reshape(-1, 2))
        assert np.array_equal(r.predicted_cov_xy, np.array([x["pred_cov"] for x in t]).reshape(-1, 2, 2))
        for k, x in enumerate(t):
            tr = r.tracks[k]
            n = len(x["state"])
            assert np.array_equal(tr.state, x["state"])
            assert np.array_equal(tr.covariance, np.array(x["cov"]).reshape(n, n))
            assert np.array_equal(r.covariance[k], tr.covariance[:4, :4])
            assert (tr.birth_frame, tr.num_associated, tr.num_missed, tr.speed) == (x["birth"], x["L"], x["W"], x["speed"])
        checked += len(t)
    assert checked > 500


def test_result_attributes_and_reports(sim):
    seq = mot3d.io.read_kitti_detections(os.path.join(sim, "detection"), sequence="0000")
    trk = mot3d.Tracker()
    rs = [trk.step(f.boxes, f.scores, f.categories, f.frame, f.time, image_boxes=f.image_boxes) for f in seq]
    r = max(rs, key=len)
    m = len(r)
    assert m > 3 and len(trk) == len(rs[-1])
    for name, shape, kind in [("ids", (m,), "i"), ("boxes", (m, 7), "f"), ("categories", (m,), "i"),
                              ("scores", (m,), "f"), ("confidence", (m,), "f"), ("high_confidence", (m,), "b"),
                              ("reported", (m,), "b"), ("covariance", (m, 4, 4), "f"),
                              ("predicted_xy", (m, 2), "f"), ("predicted_cov_xy", (m, 2, 2), "f")]:
        a = getattr(r, name)
        assert a.shape == shape and a.dtype.kind == kind, name
    for k, t in enumerate(r.tracks):
        assert t.id == r.ids[k] and int(t.category) == r.categories[k]
        assert np.array_equal(t.box, r.boxes[k])
        assert (t.x(), t.y(), t.z(), t.yaw()) == tuple(t.state[:4])
        assert np.array_equal(t.pose_covariance(), r.covariance[k])
        assert t.value(mot3d.StateField.X) == t.x()
        assert np.allclose(t.covariance_of([mot3d.StateField.X, mot3d.StateField.Y]), t.covariance[:2, :2])
        assert isinstance(t.v(), float) and isinstance(t.yaw_rate(), float) and isinstance(t.vz(), float)
    tracks = r.tracks
    del r  # the reports keep their result alive
    assert tracks[0].state.shape[0] in (7, 8)
    with pytest.raises(ValueError):
        tracks[0].state[0] = 1.0  # read-only views


def test_reset_and_help():
    trk = mot3d.Tracker(mot3d.TrackerConfig.preset("seed"))
    box = np.array([[10.0, 2.0, 0.8, 4.0, 1.8, 1.5, 0.1]])
    a = trk.step(box, [0.9], ["Car"], 0, 0.0)
    trk.step(box, [0.9], ["Car"], 1, 0.1)
    trk.reset()
    b = trk.step(box, [0.9], ["Car"], 0, 0.0)
    assert a.ids.tolist() == b.ids.tolist() == [1]
    doc = mot3d.Tracker.step.__doc__
    assert "boxes" in doc and "(N, 7)" in doc and "ego_pose" in doc
    assert "Tracker(config=None, frame_rate=10.0)" in mot3d.Tracker.__doc__
