#!/usr/bin/env python3
"""Track a KITTI detection folder with the mot3d Python package, then evaluate and render.

    python3 examples/python/track_kitti.py --detections ../shared/data/kitti/detection \
        --category Car --output out/py_car --gt ../shared/data/kitti/label_02 \
        --calib ../shared/data/kitti/calib --render out/py_car.png

Writes OUTPUT/SSSS.txt exactly as `mot3d track` does with the same options (one Tracker
per sequence, one step per frame), prints the metrics of `mot3d eval` when --gt is given,
and renders one frame to PNG when mot3d was built with the viewer (skipped otherwise).
"""

import argparse
import os
import sys
import time

import mot3d


def track_sequence(config, seq):
    """One Tracker, one step per frame: the FrameResults of the sequence."""
    trk = mot3d.Tracker(config)
    return [trk.step(f.boxes, f.scores, f.categories, f.frame, f.time, ego_pose=f.ego_pose,
                     image_boxes=f.image_boxes) for f in seq]


def track_folder(detections, output, config, categories="all", calib=None, poses=None, sequences=None):
    """Tracks every sequence into OUTPUT/SSSS.txt; returns (frames, seconds of tracking)."""
    os.makedirs(output, exist_ok=True)
    frames, seconds = 0, 0.0
    for name in sequences or mot3d.io.list_sequences(detections, categories):
        seq = mot3d.io.read_kitti_detections(detections, calib=calib, sequence=name, categories=categories,
                                             poses=poses)
        t0 = time.perf_counter()
        results = track_sequence(config, seq)
        seconds += time.perf_counter() - t0
        frames += len(results)
        mot3d.io.write_kitti_tracking(os.path.join(output, name + ".txt"), results, calib=seq.calib)
    return frames, seconds


def render_first_busy_frame(detections, config, categories, png):
    """Renders the first frame of the first sequence that has a reported track."""
    if not mot3d.render.available:
        print("render: skipped (mot3d built without the viewer)")
        return False
    name = mot3d.io.list_sequences(detections, categories)[0]
    seq = mot3d.io.read_kitti_detections(detections, sequence=name, categories=categories)
    trk = mot3d.Tracker(config)
    for f in seq:
        r = trk.step(f.boxes, f.scores, f.categories, f.frame, f.time, image_boxes=f.image_boxes)
        if r.reported.any():
            image = mot3d.render.frame(result=r, detections=f, size=(960, 540), view="bev")
            write_png(png, image)
            print(f"render: sequence {name} frame {f.frame} -> {png}")
            return True
    return False


def write_png(path, rgb):
    """A minimal PNG writer (zlib), so that the example needs nothing beyond numpy."""
    import struct
    import zlib
    h, w, _ = rgb.shape
    raw = b"".join(b"\x00" + rgb[y].tobytes() for y in range(h))

    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0))
                + chunk(b"IDAT", zlib.compress(raw, 6)) + chunk(b"IEND", b""))


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--detections", required=True, help="detection file or folder (as mot3d track)")
    ap.add_argument("--output", required=True, help="folder for SSSS.txt results")
    ap.add_argument("--category", default="all", help="Car, Pedestrian, Cyclist, a comma list, or all")
    ap.add_argument("--preset", default=None, help="kitti (default), ground (default with --poses), seed, nuscenes")
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", help="config override")
    ap.add_argument("--calib", help="calibration folder (SSSS.txt)")
    ap.add_argument("--poses", help="ego pose folder (SSSS.txt)")
    ap.add_argument("--gt", help="label_02 folder: evaluate the results")
    ap.add_argument("--iou", type=float, default=0.25, help="3D IoU of a match in the evaluation")
    ap.add_argument("--render", metavar="PNG", help="render one frame to this PNG")
    a = ap.parse_args(argv)

    cfg = mot3d.TrackerConfig.preset(a.preset or ("ground" if a.poses else "kitti"))
    for kv in a.set:
        key, _, value = kv.partition("=")
        cfg.set(key, value)
    frames, seconds = track_folder(a.detections, a.output, cfg, a.category, a.calib, a.poses)
    print(f"track: {frames} frames in {seconds:.3f} s ({frames / max(seconds, 1e-9):.0f} frames/s) -> {a.output}")
    if a.gt:
        for cat in (["Car", "Pedestrian", "Cyclist"] if a.category == "all" else a.category.split(",")):
            c = mot3d.eval.kitti(a.gt, a.output, category=cat, iou=a.iou)["classes"][0]
            print(f"eval {cat}: sAMOTA {100 * c['sAMOTA']:.2f}  AMOTA {100 * c['AMOTA']:.2f}  HOTA {100 * c['HOTA']:.2f}")
    if a.render:
        render_first_busy_frame(a.detections, cfg, a.category, a.render)
    return 0


if __name__ == "__main__":
    sys.exit(main())
