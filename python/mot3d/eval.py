"""Tracking metrics: the evaluators of `mot3d eval`, returning what `--json` writes."""

import json as _json
import warnings as _warnings

from ._args import categories_arg, number_arg, path_arg
from ._mot3d import eval as _eval


def kitti(gt, results, category="Car", iou=0.25, sequences=None, *, seqmap=None, reproduce_score_drift=True,
          keep_previous_matches=False, max_range=None, max_occlusion=2, max_bearing=None):
    """KITTI 3D MOT metrics (AB3DMOT protocol: sAMOTA, AMOTA, CLEAR MOT) and HOTA.

    gt         label_02 folder (SSSS.txt)
    results    folder of result files SSSS.txt (e.g. from io.write_kitti_tracking)
    category   'Car', 'Pedestrian', 'Cyclist', 'all' or a list (as `--category`)
    iou        3D IoU threshold of a match, in (0, 1]
    sequences  None (every GT file, or `seqmap`) or a list of names such as ['0000', '0002']
    max_range, max_occlusion, max_bearing
               the region of `--max-range` (metres), `--max-occlusion` (0-3) and
               `--max-bearing` (degrees from the camera's axis); None and 2: the protocol's

    Returns the dict `mot3d eval --json` writes (same keys and values); its warnings
    (e.g. a missing result file) are also issued as Python warnings.
    """
    if sequences is not None and seqmap is not None:
        raise ValueError("sequences and seqmap exclude each other")
    if isinstance(sequences, str):
        sequences = [s for s in sequences.split(",") if s]
    if isinstance(max_occlusion, bool) or not isinstance(max_occlusion, int):
        raise TypeError(f"max_occlusion must be an int, got {type(max_occlusion).__name__}")
    if not 0 <= max_occlusion <= 3:
        raise ValueError(f"max_occlusion must be in [0, 3], got {max_occlusion}")
    region = (0.0 if max_range is None else number_arg(max_range, "max_range", 0, 1e6, low_open=True), max_occlusion,
              0.0 if max_bearing is None else number_arg(max_bearing, "max_bearing", 0, 180, low_open=True))
    report = _json.loads(_eval._kitti(
        path_arg(gt, "gt"), path_arg(results, "results"), categories_arg(category, "category"), number_arg(iou, "iou", 0, 1, low_open=True),
        [str(s) for s in (sequences or [])], "" if seqmap is None else path_arg(seqmap, "seqmap"),
        bool(reproduce_score_drift), bool(keep_previous_matches), *region))
    for w in report.get("warnings", []):
        _warnings.warn(f"mot3d.eval.kitti: {w}", stacklevel=2)
    return report


def nuscenes(dataroot, version, results, scenes=None, split=None):
    """nuScenes tracking metrics (AMOTA, AMOTP, MOTA, ...) as the devkit computes them.

    dataroot  folder holding VERSION/; version e.g. 'v1.0-mini'
    results   the tracking submission JSON
    scenes    None (every scene) or a list of scene names; split: a split of splits.json

    Returns the dict `mot3d eval --format nuscenes --json` writes.
    """
    if isinstance(scenes, str):
        scenes = [s for s in scenes.split(",") if s]
    return _json.loads(_eval._nuscenes(path_arg(dataroot, "dataroot"), str(version), path_arg(results, "results"),
                                       [str(s) for s in (scenes or [])], "" if split is None else str(split)))


__all__ = ["kitti", "nuscenes"]
