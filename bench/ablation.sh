#!/usr/bin/env bash
# The paper's ablation (Dao & Fremont 2021, table 3) on the KITTI train split: runs
# `mot3d track` with the default settings and with each ablation, evaluates Car,
# Pedestrian and Cyclist with `mot3d eval`, and prints one markdown table (values in %).
# Usage: bench/ablation.sh [BUILD_DIR]   (env: IOU=0.25, MOT3D_SHARED=../shared, KEEP=dir, PRESET=kitti)
set -euo pipefail
build=${1:-build}
root=$(cd "$(dirname "$0")/.." && pwd)
bin="$root/$build/mot3d"
shared=${MOT3D_SHARED:-$root/../shared}
data="$shared/data/kitti"
seqmap="$shared/reference/kitti_train/seqmap.train"
iou=${IOU:-0.25}
preset=${PRESET:-kitti}
[ -x "$bin" ] || { echo "ablation: $bin not found (build the mot3d target)" >&2; exit 1; }
[ -d "$data/detection" ] && [ -f "$seqmap" ] || { echo "skipped: no KITTI data under $shared"; exit 0; }
work=${KEEP:-$(mktemp -d)}
mkdir -p "$work"
[ -n "${KEEP:-}" ] || trap 'rm -rf "$work"' EXIT
sequences=$(awk 'NF {print $1}' "$seqmap" | paste -sd, -)

# label|flags (the default LAP solver is greedy; the paper's first ablation uses Hungarian)
variants=(
  "$preset|"
  "Hungarian LAP|--solver hungarian"
  "no re-identification|--no-reid"
  "global association only|--global-only"
  "constant velocity only|--cv-only"
  "no size affinity|--no-size-affinity"
)
header=--markdown-header
for i in "${!variants[@]}"; do
  label=${variants[$i]%%|*}
  flags=${variants[$i]#*|}
  out="$work/$i"
  set +e
  # shellcheck disable=SC2086  # flags is a word list on purpose
  "$bin" track --format kitti --detections "$data/detection" --calib "$data/calib" --category all \
    --sequences "$sequences" --output "$out" --quiet --preset "$preset" $flags > "$work/track_$i.log" 2>&1
  rc=$?
  set -e
  if [ $rc -eq 2 ]; then echo "ablation: mot3d track is not built yet" >&2; exit 2; fi
  if [ $rc -ne 0 ]; then echo "ablation: '$label' failed:" >&2; cat "$work/track_$i.log" >&2; exit 1; fi
  "$bin" eval --format kitti --gt "$data/label_02" --results "$out" --category all --iou "$iou" \
    --seqmap "$seqmap" --json "$work/eval_$i.json" --markdown "$label" $header 2> "$work/eval_$i.log"
  header=
done
echo
echo "KITTI train split (10 sequences, 4100 frames), PointRCNN detections, 3D IoU $iou; sAMOTA/AMOTA/AMOTP over"
echo "40 recall points, MOTA/IDS/FRAG/FP/FN at the best-MOTA threshold, HOTA over all result boxes."
