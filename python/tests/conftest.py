"""Fixtures of the Python package tests (run by ctest: python.test_*).

ctest sets PYTHONPATH to the built package, MOT3D_CLI to the `mot3d` binary and
MOT3D_SHARED_DIR to ../shared; run by hand, they default to build/ of the checkout.
"""

import importlib.util
import os
import subprocess

import pytest

SOURCE = os.environ.get("MOT3D_SOURCE_DIR", os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..")))
CLI = os.environ.get("MOT3D_CLI", os.path.join(SOURCE, "build", "mot3d"))
SHARED = os.environ.get("MOT3D_SHARED_DIR", os.path.join(SOURCE, "..", "shared"))
KITTI = os.path.join(SHARED, "data", "kitti")
KITTI_TRAIN = ["0000", "0002", "0003", "0004", "0005", "0007", "0009", "0011", "0017", "0020"]


def run_cli(*args):
    """Runs `mot3d ARGS`; the CompletedProcess (text), failing the test on a non-zero exit."""
    p = subprocess.run([CLI, *map(str, args)], capture_output=True, text=True)
    assert p.returncode == 0, f"mot3d {' '.join(map(str, args))} failed:\n{p.stderr}"
    return p


def load_example():
    """examples/python/track_kitti.py as a module (the tests and the bench use its loop)."""
    path = os.path.join(SOURCE, "examples", "python", "track_kitti.py")
    spec = importlib.util.spec_from_file_location("track_kitti", path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def same_files(a, b, names):
    """Asserts that a/NAME.txt and b/NAME.txt are byte-identical for every name."""
    for n in names:
        with open(os.path.join(a, n + ".txt"), "rb") as fa, open(os.path.join(b, n + ".txt"), "rb") as fb:
            assert fa.read() == fb.read(), f"{n}.txt differs between {a} and {b}"


@pytest.fixture(scope="session")
def kitti():
    """The KITTI train sequences in ../shared, or a skip saying where they were looked for."""
    if not os.path.isdir(os.path.join(KITTI, "detection")):
        pytest.skip(f"real KITTI data absent ({KITTI}): see ../shared/data/README.md")
    return KITTI


@pytest.fixture(scope="session")
def sim(tmp_path_factory):
    """A synthetic KITTI-like dataset made here by `mot3d simulate` (labels, detections of
    three classes, calibration, ego poses): tests that need no shared data use it."""
    out = tmp_path_factory.mktemp("sim") / "crosswalk"
    run_cli("simulate", "--scenario", os.path.join(SOURCE, "examples", "scenarios", "crosswalk.yaml"),
            "--output", out, "--no-clouds", "--quiet")
    return str(out)


def pytest_sessionfinish(session, exitstatus):
    # pytest's "no tests collected" (5) must fail ctest loudly, never pass as empty.
    if session.testscollected == 0:
        session.exitstatus = 1
