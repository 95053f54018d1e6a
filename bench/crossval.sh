#!/usr/bin/env bash
# Leave-one-sequence-out cross-validation of tracker configurations on the KITTI train split.
#
# Usage: bench/crossval.sh [-b BUILD_DIR] CANDIDATE...   (BUILD_DIR: absolute, or relative to the repository)
#   CANDIDATE = LABEL=ARGS  ARGS are `mot3d track` options, e.g. 'seed=--preset seed',
#                           'gate7=--preset seed --set classes.all.gate_log_affinity=-7'
#             | LABEL=@DIR  an existing result folder (SSSS.txt), e.g. another tracker's output
# Env: IOU=0.25, CLASSES="Car Pedestrian Cyclist", MOT3D_SHARED=../shared, KEEP=dir, JOBS=2,
#      DATA=dir: another dataset in the KITTI layout (label_02/, detection/, calib/, optional
#      poses/, used with --poses), every sequence of its label_02/ one fold; e.g. the simulator
#      scenes of bench/sim_dataset.sh
#      FOLDS=file: lines "SEQUENCE GROUP ..."; every group is one fold (leave one group out),
#      e.g. DATA's scenes.txt from bench/sim_dataset.sh, whose 5 seeds of a scene are not
#      independent of each other
#
# Every candidate is run once over all train sequences (a tracker is online and sequences are
# independent, so nothing crosses sequences), then every sequence is one fold:
#   * per candidate: the held-out sequence's sAMOTA, MOTA, IDS and HOTA; the table gives their
#     mean, worst fold and spread (max - min) and, for every candidate after the first, against
#     the first one in sAMOTA: folds won-lost (within 1e-6 points is a tie) and the mean paired
#     difference with its 95% bootstrap interval (the folds resampled with replacement, 2000
#     times, fixed seed): an interval that holds 0 says the folds cannot tell the two apart;
#   * with two or more candidates, the "selected" row: for each fold the candidate with the
#     best sAMOTA on the other 9 sequences (evaluated together, as one split) is chosen, and its
#     held-out sequence scored: this is what picking among the candidates is worth on data it
#     did not see. SHARED=1 chooses one candidate for all classes (best mean sAMOTA over them).
# Sequences without a counted GT object of a class are no fold for that class (its metrics are
# undefined there); the table says how many folds each class had.
set -euo pipefail
build=build
while getopts "b:" opt; do case $opt in b) build=$OPTARG ;; *) exit 1 ;; esac; done
shift $((OPTIND - 1))
[ $# -ge 1 ] || { sed -n '2,8p' "$0" >&2; exit 1; }
root=$(cd "$(dirname "$0")/.." && pwd)
case $build in /*) bin="$build/mot3d" ;; *) bin="$root/$build/mot3d" ;; esac
shared=${MOT3D_SHARED:-$root/../shared}
data=${DATA:-$shared/data/kitti}
seqmap="$shared/reference/kitti_train/seqmap.train"
name="the KITTI train split"
iou=${IOU:-0.25}
classes=${CLASSES:-Car Pedestrian Cyclist}
jobs=${JOBS:-2}
[ -x "$bin" ] || { echo "crossval: $bin not found (build the mot3d target)" >&2; exit 1; }
if [ -n "${DATA:-}" ]; then
  [ -d "$data/label_02" ] && [ -d "$data/detection" ] || { echo "crossval: $data has no label_02/ and detection/" >&2; exit 1; }
  name=$data
else
  [ -d "$data/detection" ] && [ -f "$seqmap" ] || { echo "skipped: no KITTI data under $shared"; exit 0; }
fi
poses=()
[ -d "$data/poses" ] && poses=(--poses "$data/poses")
command -v jq > /dev/null || { echo "crossval: jq is needed (apt-get install jq)" >&2; exit 1; }
work=${KEEP:-$(mktemp -d)}
mkdir -p "$work"
[ -n "${KEEP:-}" ] || trap 'rm -rf "$work"' EXIT
if [ -n "${DATA:-}" ]; then
  mapfile -t seqs < <(find "$data/label_02" -name '[0-9][0-9][0-9][0-9].txt' -printf '%f\n' | sed 's/\.txt$//' | sort)
else
  mapfile -t seqs < <(awk 'NF {print $1}' "$seqmap")
fi
all=$(IFS=,; echo "${seqs[*]}")
# Folds: fold_names[k] and its comma-separated sequences fold_seqs[k].
fold_names=() fold_seqs=() unit=sequence
if [ -n "${FOLDS:-}" ]; then
  [ -f "$FOLDS" ] || { echo "crossval: FOLDS=$FOLDS: no such file" >&2; exit 1; }
  unit=group
  mapfile -t fold_names < <(awk 'NF >= 2 && $1 !~ /^#/ && !seen[$2]++ {print $2}' "$FOLDS")
  for g in "${fold_names[@]}"; do
    fold_seqs+=("$(awk -v g="$g" 'NF >= 2 && $2 == g {print $1}' "$FOLDS" | paste -sd,)")
  done
  for q in "${seqs[@]}"; do
    n_in=$(awk -v q="$q" 'NF >= 2 && $1 == q' "$FOLDS" | wc -l)
    [ "$n_in" -eq 1 ] || { echo "crossval: $FOLDS: sequence $q is in $n_in groups (must be in 1)" >&2; exit 1; }
  done
  [ "$(IFS=,; echo "${fold_seqs[*]}" | tr , '\n' | sort | paste -sd,)" = "$(printf '%s\n' "${seqs[@]}" | sort | paste -sd,)" ] ||
    { echo "crossval: $FOLDS names sequences that $data/label_02 does not have" >&2; exit 1; }
else
  fold_names=("${seqs[@]}") fold_seqs=("${seqs[@]}")
fi
cats=$(echo "$classes" | tr ' ' ',')

labels=()
i=0
for cand in "$@"; do
  label=${cand%%=*}; args=${cand#*=}
  [ -n "$label" ] && [ "$label" != "$cand" ] || { echo "crossval: candidate '$cand' is not LABEL=ARGS" >&2; exit 1; }
  labels+=("$label")
  if [ "${args:0:1}" = "@" ]; then
    [ -d "${args:1}" ] || { echo "crossval: ${args:1}: no such folder" >&2; exit 1; }
    ln -sfn "$(cd "${args:1}" && pwd)" "$work/res_$i"
  else
    # shellcheck disable=SC2086  # args is a word list on purpose
    "$bin" track --format kitti --detections "$data/detection" --calib "$data/calib" --category all \
      "${poses[@]}" --sequences "$all" --output "$work/res_$i" --quiet $args > "$work/track_$i.log" 2>&1 ||
      { echo "crossval: '$label' failed:" >&2; cat "$work/track_$i.log" >&2; exit 1; }
  fi
  i=$((i + 1))
done
n=${#labels[@]}

# Evaluations: every (candidate, held-out fold), and with n > 1 every (candidate, the other folds).
evals=()
for i in $(seq 0 $((n - 1))); do
  evals+=("$i pooled all $all")
  for k in "${!fold_names[@]}"; do
    evals+=("$i held $k ${fold_seqs[$k]}")
    if [ "$n" -gt 1 ]; then
      rest=$(printf '%s\n' "${seqs[@]}" | grep -vxF -f <(tr , '\n' <<< "${fold_seqs[$k]}") | paste -sd,)
      evals+=("$i train $k $rest")
    fi
  done
done
run_eval() {  # candidate kind fold sequences
  "$bin" eval --format kitti --gt "$data/label_02" --results "$work/res_$1" --category all --iou "$iou" \
    --sequences "$4" --json "$work/eval_$1_$2_$3.json" --quiet 2> "$work/eval_$1_$2_$3.log" ||
    { echo "crossval: eval failed:" >&2; cat "$work/eval_$1_$2_$3.log" >&2; return 1; }
}
export -f run_eval; export bin data work iou
printf '%s\n' "${evals[@]}" | xargs -P "$jobs" -L 1 bash -c 'run_eval "$@"' _

# One line per (candidate, kind, fold, class): sAMOTA MOTA IDS HOTA GT_counted (values in %).
rows="$work/rows.tsv"
: > "$rows"
for f in "$work"/eval_*.json; do
  b=$(basename "$f" .json); IFS=_ read -r _ i kind k <<< "$b"
  jq -r --arg i "$i" --arg kind "$kind" --arg k "$k" '.classes[] |
    [$i, $kind, $k, .class, (.sAMOTA * 100), ((.MOTA // 0) * 100), .IDS, ((.HOTA // 0) * 100),
     .details.GT_counted] | @tsv' "$f" >> "$rows"
done

# The selected candidates' held-out results put together, per class, for one pooled evaluation.
if [ "$n" -gt 1 ]; then
  for cls in $classes; do
    lc=$(echo "$cls" | tr '[:upper:]' '[:lower:]')
    mkdir -p "$work/sel_$cls"
    for k in "${!fold_names[@]}"; do
      best=$(awk -F'\t' -v k="$k" -v c="$lc" -v shared="${SHARED:-0}" '$2 == "train" && $3 == k &&
        (shared == 1 || $4 == c) { v[$1] += $5 } END { b = 0; bv = -1e9; for (i in v) if (v[i] > bv || (v[i] == bv && i < b)) { bv = v[i]; b = i }; print b }' "$rows")
      for q in ${fold_seqs[$k]//,/ }; do
        ln -sfn "$(readlink -f "$work/res_$best")/$q.txt" "$work/sel_$cls/$q.txt"
      done
    done
    "$bin" eval --format kitti --gt "$data/label_02" --results "$work/sel_$cls" --category "$cls" --iou "$iou" \
      --sequences "$all" --json "$work/sel_$cls.json" --quiet 2> /dev/null
    jq -r --arg c "$lc" '.classes[] | ["sel", "pooled", "all", $c, (.sAMOTA * 100), ((.MOTA // 0) * 100), .IDS,
      ((.HOTA // 0) * 100), .details.GT_counted] | @tsv' "$work/sel_$cls.json" >> "$rows"
  done
fi

NAME="$name" UNIT="$unit" awk -F'\t' -v n="$n" -v labels="$(IFS='|'; echo "${labels[*]}")" -v want="$cats" -v shared="${SHARED:-0}" '
BEGIN { split(labels, L, "|"); m = split(tolower(want), W, ","); for (c = 1; c <= m; ++c) order[c] = W[c] }
$2 == "pooled" { ps[$1 SUBSEP $4] = $5; pm[$1 SUBSEP $4] = $6; next }
{ key = $1 SUBSEP $2 SUBSEP $3 SUBSEP $4; s[key] = $5; mo[key] = $6; id[key] = $7; h[key] = $8; gt[key] = $9
  folds[$3] = 1 }
function stat(arr, list, cnt,   j, v, sum, lo, hi) {
  sum = 0; lo = 1e9; hi = -1e9
  for (j = 1; j <= cnt; ++j) { v = arr[list[j]]; sum += v; if (v < lo) lo = v; if (v > hi) hi = v }
  return sprintf("%.2f", sum / cnt) SUBSEP sprintf("%.2f", lo) SUBSEP sprintf("%.2f", hi - lo) SUBSEP hi
}
END {
  printf "Leave-one-%s-out on %s, 3D IoU %s; per class over its folds: mean, worst fold, spread (max - min).\n", ENVIRON["UNIT"], ENVIRON["NAME"], ENVIRON["IOU"] == "" ? "0.25" : ENVIRON["IOU"]
  printf "Values in %% (IDS: counts, worst = highest). won-lost: folds where sAMOTA beats / trails the first candidate\n"
  printf "(by more than 1e-6); delta: mean paired sAMOTA difference to it [95%% bootstrap interval over the folds].\n"
  printf "pooled: the held-out results of all sequences evaluated together (one split).\n\n"
  printf "| class | folds | config | sAMOTA mean | worst | spread | MOTA mean | worst | spread | IDS mean | worst | spread | HOTA mean | worst | spread | won-lost | delta [95%% interval] | pooled sAMOTA | pooled MOTA |\n"
  printf "|---|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n"
  for (c = 1; c <= m; ++c) {
    cls = order[c]; cnt = 0; delete list
    for (k in folds) if (gt[0 SUBSEP "held" SUBSEP k SUBSEP cls] > 0) list[++cnt] = k
    if (cnt == 0) continue
    for (i = 0; i < n; ++i) {
      delete S; delete M; delete I; delete H; delete K
      for (j = 1; j <= cnt; ++j) {
        key = i SUBSEP "held" SUBSEP list[j] SUBSEP cls
        S[j] = s[key]; M[j] = mo[key]; I[j] = id[key]; H[j] = h[key]; K[j] = j
      }
      row(cls, cnt, L[i + 1], S, M, I, H, K, (i > 0 ? versus(S, cls, cnt) : "— | —"), ps[i SUBSEP cls], pm[i SUBSEP cls])
    }
    if (n > 1) {  # selected on the other nine, scored on the held-out one
      delete S; delete M; delete I; delete H; delete K
      for (j = 1; j <= cnt; ++j) {
        best = 0; bestv = -1e9
        for (i = 0; i < n; ++i) {
          if (shared == 1) { v = 0; for (cc = 1; cc <= m; ++cc) v += s[i SUBSEP "train" SUBSEP list[j] SUBSEP order[cc]] }
          else v = s[i SUBSEP "train" SUBSEP list[j] SUBSEP cls]
          if (v > bestv) { bestv = v; best = i }
        }
        key = best SUBSEP "held" SUBSEP list[j] SUBSEP cls
        S[j] = s[key]; M[j] = mo[key]; I[j] = id[key]; H[j] = h[key]; K[j] = j
        picked[L[best + 1]]++
      }
      p = ""; for (x in picked) p = p (p == "" ? "" : ", ") x " " picked[x]; delete picked
      row(cls, cnt, "selected (" p ")", S, M, I, H, K, versus(S, cls, cnt), ps["sel" SUBSEP cls], pm["sel" SUBSEP cls])
    }
  }
}
# "won-lost | delta [lo, hi]" of the held-out sAMOTA values V[1..cnt] against the first candidate:
# the paired differences, their mean and its 95% percentile bootstrap interval (2000 resamples of
# the folds; srand(1) so that a table is reproducible).
function versus(V, cls, cnt,   j, d, won, lost, sum, B, b, t, m, lo, hi) {
  won = 0; lost = 0; sum = 0
  for (j = 1; j <= cnt; ++j) {
    d[j] = V[j] - s[0 SUBSEP "held" SUBSEP list[j] SUBSEP cls]
    if (d[j] > 1e-6) ++won; else if (d[j] < -1e-6) ++lost
    sum += d[j]
  }
  srand(1); B = 2000
  for (b = 1; b <= B; ++b) { t = 0; for (j = 1; j <= cnt; ++j) t += d[int(rand() * cnt) + 1]; m[b] = t / cnt }
  shellsort(m, B)
  lo = m[int(0.025 * B) + 1]; hi = m[int(0.975 * B)]
  return sprintf("%d–%d | %+.2f [%+.2f, %+.2f]", won, lost, sum / cnt, lo, hi)
}
function shellsort(A, n,   gap, i, j, v) {  # ascending, in place (mawk has no asort)
  for (gap = int(n / 2); gap > 0; gap = int(gap / 2))
    for (i = gap + 1; i <= n; ++i) {
      v = A[i]
      for (j = i; j > gap && A[j - gap] > v; j -= gap) A[j] = A[j - gap]
      A[j] = v
    }
}
function row(cls, cnt, label, S, M, I, H, K, wins, pool_s, pool_m,   a, b, d, e, pa, pb, pd, pe) {
  a = stat(S, K, cnt); b = stat(M, K, cnt); d = stat(I, K, cnt); e = stat(H, K, cnt)
  split(a, pa, SUBSEP); split(b, pb, SUBSEP); split(d, pd, SUBSEP); split(e, pe, SUBSEP)
  printf "| %s | %d | %s | %s | %s | %s | %s | %s | %s | %s | %.0f | %s | %s | %s | %s | %s | %.2f | %.2f |\n", \
    cls, cnt, label, pa[1], pa[2], pa[3], pb[1], pb[2], pb[3], pd[1], pd[4], pd[3], pe[1], pe[2], pe[3], wins, pool_s, pool_m
}' "$rows"
