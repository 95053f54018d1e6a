#!/usr/bin/env python3
"""Python loop against `mot3d track` on the KITTI train split, one run.

    PYTHONPATH=build/python python3 bench/python_track.py [--build build] [--repeats 7] [--category Car]

Each repeat tracks the 10 train sequences twice, interleaved: `mot3d track --jobs 1` and a
Python loop (one mot3d.Tracker per sequence, one step per frame, examples/python/track_kitti.py),
checks that the result files are byte-identical, and records frames/second. Prints a markdown
table of medians: CLI end to end (process wall time, start-up included) and its own tracking
rate (what it prints, inputs already read), Python end to end (read + track + write, in the
process) and the tracking loop alone (Tracker.step calls).
"""

import argparse
import filecmp
import importlib.util
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--repeats", type=int, default=7)
    ap.add_argument("--category", default="Car")
    a = ap.parse_args()
    data = os.path.join(os.environ.get("MOT3D_SHARED", os.path.join(ROOT, "..", "shared")), "data", "kitti")
    if not os.path.isdir(os.path.join(data, "detection")):
        print(f"skipped: no KITTI data at {data}")
        return 0
    sys.path.insert(0, os.path.join(a.build, "python"))
    import mot3d
    spec = importlib.util.spec_from_file_location("track_kitti", os.path.join(ROOT, "examples", "python", "track_kitti.py"))
    ex = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(ex)

    det, calib = os.path.join(data, "detection"), os.path.join(data, "calib")
    cfg = mot3d.TrackerConfig.preset("kitti")
    names = mot3d.io.list_sequences(det, a.category)
    rows = {"cli_wall": [], "cli_track": [], "py_wall": [], "py_track": []}
    frames = 0
    for _ in range(a.repeats):
        tmp = tempfile.mkdtemp()
        cli_out, py_out = os.path.join(tmp, "cli"), os.path.join(tmp, "py")
        t0 = time.perf_counter()
        p = subprocess.run([os.path.join(a.build, "mot3d"), "track", "--detections", det, "--calib", calib,
                            "--category", a.category, "--output", cli_out, "--jobs", "1", "--quiet"],
                           check=True, capture_output=True, text=True)
        cli_wall = time.perf_counter() - t0
        m = re.search(r"(\d+) frames, .*?, ([0-9.]+) s, (\d+) frames/s", p.stdout)
        t0 = time.perf_counter()
        frames, track_s = ex.track_folder(det, py_out, cfg, a.category, calib)
        py_wall = time.perf_counter() - t0
        _, mismatch, errors = filecmp.cmpfiles(cli_out, py_out, [n + ".txt" for n in names], shallow=False)
        if mismatch or errors or int(m.group(1)) != frames:
            print(f"NOT byte-identical: {mismatch + errors} (CLI {m.group(1)} frames, Python {frames})")
            return 1
        rows["cli_wall"].append(frames / cli_wall)
        rows["cli_track"].append(float(m.group(3)))
        rows["py_wall"].append(frames / py_wall)
        rows["py_track"].append(frames / track_s)
        shutil.rmtree(tmp)
    med = {k: statistics.median(v) for k, v in rows.items()}
    print(f"{len(names)} sequences, {frames} frames, {a.category}, {a.repeats} repeats: "
          f"all {len(names)} result files byte-identical to mot3d track in every repeat")
    print("| run | frames/s, median | min | max |")
    print("|---|---:|---:|---:|")
    for key, label in [("cli_wall", "`mot3d track --jobs 1`, process wall time"),
                       ("cli_track", "`mot3d track --jobs 1`, its tracking rate"),
                       ("py_wall", "Python: read + loop + write"),
                       ("py_track", "Python: `Tracker.step` loop alone")]:
        print(f"| {label} | {med[key]:,.0f} | {min(rows[key]):,.0f} | {max(rows[key]):,.0f} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
