"""examples/python/track_kitti.py runs end to end and writes what `mot3d track` writes."""

import os
import subprocess
import sys

import mot3d
from conftest import KITTI_TRAIN, SOURCE, run_cli, same_files

SCRIPT = os.path.join(SOURCE, "examples", "python", "track_kitti.py")


def run_example(*args):
    p = subprocess.run([sys.executable, SCRIPT, *map(str, args)], capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    return p.stdout


def test_example_on_simulated_data(sim, tmp_path):
    d = lambda *p: os.path.join(sim, *p)  # noqa: E731
    png = tmp_path / "frame.png"
    out = run_example("--detections", d("detection"), "--calib", d("calib"), "--poses", d("poses"),
                      "--output", tmp_path / "py", "--gt", d("label_02"), "--render", png)
    assert "eval Pedestrian: sAMOTA" in out
    run_cli("track", "--detections", d("detection"), "--calib", d("calib"), "--poses", d("poses"),
            "--output", tmp_path / "cli", "--quiet")
    same_files(tmp_path / "py", tmp_path / "cli", ["0000"])
    if mot3d.render.available:
        assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and "render: sequence" in out
    else:
        assert "render: skipped" in out and not png.exists()


def test_example_on_kitti_train(kitti, tmp_path):
    out = run_example("--detections", os.path.join(kitti, "detection"), "--category", "Car",
                      "--calib", os.path.join(kitti, "calib"), "--output", tmp_path / "py",
                      "--gt", os.path.join(kitti, "label_02"))
    assert "eval Car: sAMOTA" in out
    run_cli("track", "--detections", os.path.join(kitti, "detection"), "--category", "Car",
            "--calib", os.path.join(kitti, "calib"), "--output", tmp_path / "cli", "--quiet")
    same_files(tmp_path / "py", tmp_path / "cli", KITTI_TRAIN)
