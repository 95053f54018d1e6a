"""TrackerConfig: presets, YAML files and set() with the keys and errors of `mot3d track --set`."""

import os
import subprocess

import pytest

import mot3d
from conftest import CLI, SOURCE


@pytest.mark.parametrize("name", ["kitti", "ground", "seed", "nuscenes"])
def test_presets_round_trip_through_yaml(tmp_path, name):
    cfg = mot3d.TrackerConfig.preset(name)
    path = tmp_path / "c.yaml"
    path.write_text(cfg.to_yaml())
    assert mot3d.TrackerConfig.from_yaml(str(path)).to_yaml() == cfg.to_yaml()


def test_presets_differ_and_examples_load():
    assert mot3d.TrackerConfig.preset("kitti").to_yaml() != mot3d.TrackerConfig.preset("seed").to_yaml()
    cfg = mot3d.TrackerConfig.from_yaml(os.path.join(SOURCE, "examples", "config", "kitti.yaml"))
    mot3d.Tracker(cfg)


def test_set_changes_the_field_and_chains():
    cfg = mot3d.TrackerConfig.preset("kitti")
    assert cfg.set("classes.Car.beta", 5).set("solver", "hungarian") is cfg
    y = cfg.to_yaml()
    assert "hungarian" in y and "beta: 5" in y
    cfg.set("output.skip_newborn", False)
    assert "skip_newborn: false" in cfg.to_yaml()


@pytest.mark.parametrize("key,value", [("classes.Car.bta", "1"), ("solver", "fastest"), ("classes.Car.beta", "x")])
def test_set_errors_are_the_cli_errors(tmp_path, key, value):
    with pytest.raises(ValueError) as e:
        mot3d.TrackerConfig.preset("kitti").set(key, value)
    det = tmp_path / "0000.txt"
    det.write_text("0,2,100,100,200,200,0.9,1.5,1.6,3.9,1.0,1.5,10.0,0.0,0.0\n")
    p = subprocess.run([CLI, "track", "--detections", str(det), "--output", str(tmp_path / "o"), "--quiet",
                        "--set", f"{key}={value}"], capture_output=True, text=True)
    assert p.returncode != 0
    assert str(e.value) in p.stderr, (str(e.value), p.stderr)
    assert isinstance(e.value, ValueError)


def test_set_type_errors():
    with pytest.raises(TypeError, match="value must be a str, bool, int or float, got list"):
        mot3d.TrackerConfig.preset("kitti").set("classes.Car.beta", [1])


def test_invalid_config_is_rejected_by_tracker():
    cfg = mot3d.TrackerConfig.preset("kitti")
    with pytest.raises(ValueError):
        cfg.set("classes.Car.tau_c", 2.0)
        mot3d.Tracker(cfg)


def test_default_config_is_the_kitti_preset():
    assert mot3d.TrackerConfig().to_yaml() == mot3d.TrackerConfig.preset("kitti").to_yaml()
    resolved = mot3d.TrackerConfig.preset("kitti")
    resolved.set("predict_dt", 0.1)  # one frame period at the default 10 Hz
    assert mot3d.Tracker().config.to_yaml() == resolved.to_yaml()
    assert mot3d.Tracker(frame_rate=2.0).config.predict_dt == 0.5
