"""mot3d.eval returns exactly what `mot3d eval --json` writes."""

import json
import os

import pytest

import mot3d
from conftest import SHARED, load_example, run_cli

example = load_example()


def cli_json(tmp_path, *args):
    out = tmp_path / "cli.json"
    run_cli("eval", *args, "--json", out, "--quiet")
    with open(out) as f:
        return json.load(f)


def test_kitti_eval_equals_cli_on_simulated_data(sim, tmp_path):
    res = str(tmp_path / "res")
    example.track_folder(os.path.join(sim, "detection"), res, mot3d.TrackerConfig.preset("kitti"))
    gt = os.path.join(sim, "label_02")
    for cat in ["Car", "Pedestrian", "all"]:
        py = mot3d.eval.kitti(gt, res, category=cat, iou=0.25)
        assert py == cli_json(tmp_path, "--gt", gt, "--results", res, "--category", cat, "--iou", "0.25")
        assert py["classes"][0]["TP"] > 0
    py = mot3d.eval.kitti(gt, res, "Pedestrian", 0.5, sequences=["0000"])
    assert py == cli_json(tmp_path, "--gt", gt, "--results", res, "--category", "Pedestrian", "--iou", "0.5",
                          "--sequences", "0000")


def test_kitti_region_equals_cli(sim, tmp_path):
    res = str(tmp_path / "res")
    example.track_folder(os.path.join(sim, "detection"), res, mot3d.TrackerConfig.preset("kitti"))
    gt = os.path.join(sim, "label_02")
    py = mot3d.eval.kitti(gt, res, "all", 0.25, max_range=20, max_occlusion=1, max_bearing=30)
    assert py == cli_json(tmp_path, "--gt", gt, "--results", res, "--category", "all", "--iou", "0.25",
                          "--max-range", "20", "--max-occlusion", "1", "--max-bearing", "30")
    full = mot3d.eval.kitti(gt, res, "all", 0.25)
    assert py["classes"][0]["details"]["GT_counted"] < full["classes"][0]["details"]["GT_counted"]
    with pytest.raises(ValueError, match="max_bearing"):
        mot3d.eval.kitti(gt, res, "Car", 0.25, max_bearing=200)
    with pytest.raises(ValueError, match="max_occlusion"):
        mot3d.eval.kitti(gt, res, "Car", 0.25, max_occlusion=4)
    with pytest.raises(TypeError, match="max_range"):
        mot3d.eval.kitti(gt, res, "Car", 0.25, max_range="far")


def test_kitti_eval_equals_cli_on_kitti_train(kitti, tmp_path):
    res = os.path.join(SHARED, "reference", "kitti_train", "tracks", "twc_Car")
    gt = os.path.join(kitti, "label_02")
    py = mot3d.eval.kitti(gt, res, "Car", 0.25)
    assert py == cli_json(tmp_path, "--gt", gt, "--results", res, "--category", "Car", "--iou", "0.25")
    assert py["classes"][0]["sAMOTA"] > 0.5


def test_missing_result_file_warns_and_errors_raise(sim, tmp_path):
    gt = os.path.join(sim, "label_02")
    empty = tmp_path / "empty"
    empty.mkdir()
    with pytest.warns(UserWarning, match="0000"):
        r = mot3d.eval.kitti(gt, str(empty), "Car", 0.25)
    assert r["warnings"]
    with pytest.raises(ValueError, match="unknown class 'Truck'"):
        mot3d.eval.kitti(gt, str(empty), "Truck", 0.25)
    with pytest.raises(ValueError):
        mot3d.eval.kitti(gt, str(empty), "Car", 1.5)


def test_nuscenes_eval_equals_cli(tmp_path):
    root = os.path.join(SHARED, "reference", "nuscenes_synthetic")
    if not os.path.isdir(root):
        pytest.skip(f"nuScenes reference databases absent ({root})")
    case, version = os.path.join(root, "basic"), "v1.0-synthetic"
    sub = os.path.join(case, "tracking_pred.json")
    py = mot3d.eval.nuscenes(case, version, sub)
    cli = cli_json(tmp_path, "--format", "nuscenes", "--dataroot", case, "--version", version, "--results", sub)
    py.pop("eval_seconds"), cli.pop("eval_seconds")
    assert py == cli and "overall" in py
