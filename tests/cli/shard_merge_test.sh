#!/usr/bin/env bash
# --shard I/N and `mot3d merge` on a simulated dataset of four short sequences with clouds:
# the merged parts of track, detect and render are byte for byte what one run writes (frames,
# videos and state exports included), for a split into 2 and into 3 parts (3 parts of 4
# sequences: one part holds two), and those of `run` for 2 parts; merges of incomplete,
# duplicated or foreign parts are refused with their own message and write nothing. A sequence
# drawn after another in one render --sequences is drawn as it is alone.
# Usage: shard_merge_test.sh MOT3D SOURCE_DIR
set -euo pipefail
bin=$(realpath "$1")
src=$(realpath "$2")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
fail() { echo "FAIL: $*"; exit 1; }
# The dataset: bench/sim_dataset.sh with clouds, every scenario cut to 0.5 s (5 frames).
four_scenes=crosswalk,intersection,occlusion,street_drive  # the scenes these checks were written for
bash "$src/bench/sim_dataset.sh" -b "$(dirname "$bin")" -s "$four_scenes" -n 1 -c -t 0.5 ds > /dev/null
ls ds/velodyne/0003 > /dev/null || fail "the dataset has no sequence 0003"

track=(track --detections ds/detection --calib ds/calib --poses ds/poses --quiet)
detect=(detect --points ds/velodyne --sequences all --calib ds/calib --quiet)
render=(render --points ds/velodyne --tracks one/track/states --calib ds/calib --poses ds/poses --sequences all
        --size 160x90 --quiet)

"$bin" "${track[@]}" --output one/track --export-states one/track/states > /dev/null
"$bin" "${detect[@]}" --output one/detect
"$bin" "${render[@]}" --output one/render --video one/render/video.mp4
[ -f one/render/video-0002.mp4 ] || fail "render --sequences wrote no video-0002.mp4"
# A sequence is drawn the same whatever was drawn before it in the same command (in one
# process, VTK's text state changed the view titles of 0001 after 15 frames of 0003 at 640x360).
bash "$src/bench/sim_dataset.sh" -b "$(dirname "$bin")" -s "$four_scenes" -n 1 -c -t 1.5 ds15 > /dev/null
"$bin" track --detections ds15/detection --calib ds15/calib --poses ds15/poses --output order/t --export-states order/s \
  --quiet > /dev/null
for order in 0003,0001 0001; do
  "$bin" render --points ds15/velodyne --tracks order/s --calib ds15/calib --poses ds15/poses --sequences "$order" \
    --size 640x360 --output "order/$order" --quiet
done
diff -r order/0003,0001/0001 order/0001/0001 > /dev/null || fail "render of 0001 depends on drawing 0003 before it"
run=(run --points ds/velodyne --sequences all --calib ds/calib --quiet)
"$bin" "${run[@]}" --output one/run
[ -f one/run/render/0003/frames/000004.png ] && [ -f one/run/video-0003.mp4 ] && [ -f one/run/tracks/0003.txt ] ||
  fail "run --sequences did not write render/0003/, video-0003.mp4 and tracks/0003.txt"
for i in 0 1; do "$bin" "${run[@]}" --shard "$i/2" --output "p2/run.$i"; done
"$bin" merge --quiet --output m2/run p2/run.1 p2/run.0
diff -r one/run m2/run > /dev/null || fail "merged run (2 parts) differs from one run"

for n in 2 3; do
  for i in $(seq 0 $((n - 1))); do
    "$bin" "${track[@]}" --shard "$i/$n" --output "p$n/track.$i" --export-states "p$n/track.$i/states" > /dev/null
    "$bin" "${detect[@]}" --shard "$i/$n" --output "p$n/detect.$i"
    "$bin" "${render[@]}" --shard "$i/$n" --output "p$n/render.$i" --video "p$n/render.$i/video.mp4"
  done
  for c in track detect render; do
    # Parts in any order.
    parts=$(ls -d p$n/$c.* | sort -r)
    # shellcheck disable=SC2086
    "$bin" merge --quiet --output "m$n/$c" $parts
    diff -r "one/$c" "m$n/$c" > diff.txt || { head diff.txt; fail "merged $c ($n parts) differs from one run"; }
    [ "$(find "one/$c" -type f | wc -l)" -gt 3 ] || fail "one $c run wrote almost nothing"
  done
done
grep -q '"0000"' p3/track.0/mot3d-part.json && grep -q '"0003"' p3/track.0/mot3d-part.json ||
  fail "part 0/3 does not hold sequences 0000 and 0003 (round robin)"

# Refusals: exit 1, one message each, nothing under the output's name.
refused() {  # WHAT EXPECTED-MESSAGE PART...
  local what=$1 expected=$2
  shift 2
  if "$bin" merge --output bad "$@" > log.txt 2>&1; then fail "$what: merge accepted"; fi
  grep -qF -- "$expected" log.txt || { cat log.txt; fail "$what: no message '$expected'"; }
  [ ! -e bad ] || fail "$what: merge left 'bad' behind"
}
refused "a missing part" "1 of 3 parts missing (shard 2 of 3)" p3/track.0 p3/track.1
cp -r p3/track.1 copy-of-track.1
refused "a duplicated part" "part 1/3 is given twice" p3/track.0 p3/track.1 copy-of-track.1 p3/track.2
refused "another command" "are parts of different commands (detect, track)" p2/track.0 p2/detect.1
refused "another N" "split the job differently (2 and 3 parts)" p3/track.0 p2/track.1 p3/track.2
"$bin" "${track[@]}" --solver greedy --shard 1/2 --output greedy.1 > /dev/null
refused "other options" "ran with different options" p2/track.0 greedy.1
mkdir unfinished && cp p2/track.1/0001.txt unfinished/
refused "an unfinished part" "not a finished part" p2/track.0 unfinished
"$bin" "${track[@]}" --shard 0/2 --output p2x --export-states elsewhere > log.txt 2>&1 && fail "a side output outside the part accepted"
grep -qF "with --shard every output goes inside the part folder" log.txt || { cat log.txt; fail "no message for a side output outside the part"; }
"$bin" "${track[@]}" --shard 2/2 --output p2x > log.txt 2>&1 && fail "--shard 2/2 accepted"
grep -qF "part 2 does not exist in 2 parts" log.txt || { cat log.txt; fail "no message for --shard 2/2"; }
# More parts than sequences: the empty parts merge too.
for i in 0 1 2 3 4 5; do "$bin" "${track[@]}" --shard "$i/6" --output "p6/track.$i" > /dev/null; done
"$bin" merge --quiet --output m6 p6/track.*
"$bin" "${track[@]}" --output one6 > /dev/null
diff -r one6 m6 > /dev/null || fail "6 parts of 4 sequences do not merge into one run's files"
echo "shard/merge: run parts (2 of 4 sequences) and track, detect and render parts (2, 3 and 6 of 4 sequences) merge into one run's files; 6 bad merges refused"
