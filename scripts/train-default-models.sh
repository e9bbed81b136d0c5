#!/usr/bin/env bash
# Makes models/default from scratch: simulates the training, validation and
# test splits with fixed seeds (docs/simulator.md: training seeds 1-999,
# validation 1000-1999, test 2000+), trains both SVMs with 10-fold
# cross-validation grouped by sequence, and scores the held-out test split.
#
# The paper's split: training sees Part-1-like static frames and Lab-A-like
# patrols (plus training apartments); Lab B and the test apartments are never
# used for training or for choosing anything. For generalisation a share of
# the training data comes from two other sensor set-ups (scripts/sim/*.yaml:
# a Kinect v1-like structured-light camera on a low mount, the same pitched
# well down, a noisier ToF on a high mount).
#
# Usage: scripts/train-default-models.sh [OUT_DIR] [data|train|calibrate|eval|all]
#   OUT_DIR defaults to out/default-models; the step to all.
#   FLOORWATCH_TRAIN_ARGS adds flags to `floorwatch train`.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
[ -n "${FLOORWATCH_BIN:-}" ] || bash "$here/scripts/build.sh" >/dev/null  # FLOORWATCH_BIN: use that binary, no build
fw="${FLOORWATCH_BIN:-${FLOORWATCH_BUILD_DIR:-$here/build}/client/floorwatch}"
out="${1:-$here/out/default-models}"
step="${2:-all}"
data="$out/data"
cfg="$here/scripts/sim"
mkdir -p "$data"

# Bumped when the simulator's defaults change what a seed makes, so that
# folders made before are made again (laser-map: the static map holds
# geometry up to 0.4 m, not the table tops; the frames are unchanged).
sim_revision=laser-map
sim() {  # folder preset seed [extra args]; skipped when made with these arguments
  local dir=$1 preset=$2 seed=$3; shift 3
  local what="$preset $seed $* [$sim_revision]"
  if [ "$(cat "$dir/.complete" 2>/dev/null)" != "$what" ]; then
    rm -rf "$dir"
    "$fw" sim --preset "$preset" --seed "$seed" --out "$dir" "$@"
    printf '%s\n' "$what" > "$dir/.complete"
  fi
}

train_dirs=(part1 part1-k1 part1-noisy part1-noisy-2 part1-pitched lab-a lab-a-2 lab-a-k1 lab-a-noisy
            apartments apartments-2 apartments-k1 apartments-k1-2 apartments-noisy apartments-pitched)

make_data() {
  # Training split (seeds 1..999), two lanes in parallel. Every training
  # sequence draws its sensor's correlated error from a range
  # (varied-v2.yaml, kinect-v1.yaml, noisy-v2.yaml); validation and test
  # keep the presets' fixed sensor model.
  (
    sim "$data/train/part1"           part1 11 --config "$cfg/varied-v2.yaml"
    sim "$data/train/part1-k1"        part1 12 --frames 300 --config "$cfg/kinect-v1.yaml"
    sim "$data/train/part1-noisy"     part1 13 --frames 300 --config "$cfg/noisy-v2.yaml"
    sim "$data/train/part1-noisy-2"   part1 14 --frames 300 --config "$cfg/noisy-v2.yaml"
    sim "$data/train/apartments-k1"   apartments 32 --sequences 2 --frames 300 --config "$cfg/kinect-v1.yaml"
    sim "$data/train/apartments-2"    apartments 33 --sequences 3 --frames 300 --config "$cfg/varied-v2.yaml"
    sim "$data/train/apartments-k1-2" apartments 35 --sequences 2 --frames 300 --config "$cfg/kinect-v1.yaml"
    sim "$data/train/part1-pitched"   part1 15 --frames 300 --config "$cfg/pitched-v1.yaml"
  ) &
  local lane=$!
  sim "$data/train/lab-a"            lab-a 21 --sequences 2 --frames 450 --config "$cfg/varied-v2.yaml"
  sim "$data/train/lab-a-noisy"      lab-a 22 --sequences 1 --frames 450 --config "$cfg/noisy-v2.yaml"
  sim "$data/train/lab-a-2"          lab-a 23 --sequences 2 --frames 450 --config "$cfg/varied-v2.yaml"
  sim "$data/train/lab-a-k1"         lab-a 24 --sequences 1 --frames 450 --config "$cfg/kinect-v1.yaml"
  sim "$data/train/apartments"       apartments 31 --sequences 3 --frames 300 --config "$cfg/varied-v2.yaml"
  sim "$data/train/apartments-noisy" apartments 34 --sequences 3 --frames 300 --config "$cfg/noisy-v2.yaml"
  sim "$data/train/apartments-pitched" apartments 36 --sequences 2 --frames 300 --config "$cfg/pitched-v1.yaml"
  wait "$lane"
  # Validation split (seeds 1000..1999): for looking at errors, never for
  # training.
  # The second pair (v24's round): 3 Lab A patrols and 6 apartments in all,
  # since one patrol and two apartments could not tell model sets 0.05
  # apart (docs/results.md).
  sim "$data/val/lab-a"      lab-a 1001 --sequences 1 --frames 450 &
  lane=$!
  sim "$data/val/apartments" apartments 1011 --sequences 2 --frames 300
  wait "$lane"
  sim "$data/val/lab-a-2"      lab-a 1002 --sequences 2 --frames 450 &
  lane=$!
  sim "$data/val/apartments-2" apartments 1012 --sequences 4 --frames 300
  wait "$lane"
  # The first pair again with bodies of other builds, in clothes (this
  # round's: the presets' bodies are the one slim mesh).
  sim "$data/val/lab-a-bodies" lab-a 1001 --sequences 1 --frames 450 --config "$cfg/test-bodies.yaml" &
  lane=$!
  sim "$data/val/apartments-bodies" apartments 1011 --sequences 2 --frames 300 --config "$cfg/test-bodies.yaml"
  wait "$lane"
  # Test split (seeds 2000+): Lab-B-like patrols and apartments never seen.
  sim "$data/test/lab-b"      lab-b 2001 --sequences 8 --frames 450 &
  lane=$!
  sim "$data/test/apartments" apartments 2011 --sequences 6 --frames 600
  wait "$lane"
  # The same Lab B patrols with bodies of other builds, in clothes.
  sim "$data/test/lab-b-bodies" lab-b 2001 --sequences 8 --frames 450 --config "$cfg/test-bodies.yaml"
  # The first validation pair and the test split again through a noise
  # model no training config uses (scripts/sim/test-sensor.yaml): the same
  # rooms, bodies and paths frame by frame, so the difference is the noise.
  sim "$data/val/lab-a-sensor" lab-a 1001 --sequences 1 --frames 450 --config "$cfg/test-sensor.yaml" &
  lane=$!
  sim "$data/val/apartments-sensor" apartments 1011 --sequences 2 --frames 300 --config "$cfg/test-sensor.yaml"
  wait "$lane"
  sim "$data/test/lab-b-sensor" lab-b 2001 --sequences 8 --frames 450 --config "$cfg/test-sensor.yaml" &
  lane=$!
  sim "$data/test/apartments-sensor" apartments 2011 --sequences 6 --frames 600 --config "$cfg/test-sensor.yaml"
  wait "$lane"
  sim "$data/val/lab-a-dressed" lab-a 1001 --sequences 1 --frames 450 --config "$cfg/test-dressed.yaml" &
  lane=$!
  sim "$data/val/apartments-dressed" apartments 1011 --sequences 2 --frames 300 --config "$cfg/test-dressed.yaml"
  wait "$lane"
  sim "$data/test/lab-b-dressed" lab-b 2001 --sequences 8 --frames 450 --config "$cfg/test-dressed.yaml" &
  lane=$!
  sim "$data/test/apartments-dressed" apartments 2011 --sequences 6 --frames 600 --config "$cfg/test-dressed.yaml"
  wait "$lane"
}

# The training recipe (docs/results.md, "v21"): detector options of their
# own (scripts/train/detector.yaml: 3 positive neighbours instead of the
# paper's 5; train records them in metadata.yaml and the detectors apply
# them with these models), every cluster positive, cluster samples also
# made with every patch decision raised by 0.5 and 1.0 (a patch SVM that
# fires more on an unseen sensor), cross-validation on 2,000 samples per SVM;
# the patch SVM trained on 8,000 positives and two negatives per positive
# (more kinds of non-person surface than v22's 6,000 and one, with half
# the support vectors of v30's 15,000; docs/results.md, "v31"), the
# cluster SVM on one negative per positive, so its sign stays the
# decision rule.
# This is the command of the shipped v38 (models/default/metadata.yaml),
# kept as it is. For a new default, docs/results.md ("Previous round:
# bagging the patch SVM")
# recommends fixing the cluster SVM's gamma at 2 (FLOORWATCH_TRAIN_ARGS=
# "--cluster-log2g 1:1:1 --cluster-log2c -1:-1:1"): cross-validation on the training data cannot
# tell 2 from 0.5, and the sets that got 0.5 lost 0.03 F0.5 through a noise
# model no training config uses. Its C likewise ("--cluster-log2c -1:-1:1",
# v38's 0.5): with more training scenes the grid chose 0.03, the smallest
# within its tolerance, and lost 0.015 on the held-out folders against the
# same data at 0.5 (docs/results.md, the round of "the cluster SVM's C held
# with more scenes", v68 and v72).
# `--patch-bags N` (bagging) is opt-in.
train() {
  local args=()
  for d in "${train_dirs[@]}"; do args+=(--data "$data/train/$d"); done
  # shellcheck disable=SC2086
  "$fw" train "${args[@]}" --out "$out/models" --seed 1 --cv-samples 2000 --max-cluster-positives 8000 \
    --cluster-offsets 0,0.5,1 --max-patch-positives 8000 --neg-ratio 2 --cluster-neg-ratio 1 \
    --config "$(realpath --relative-to=. "$here/scripts/train/detector.yaml")" \
    ${FLOORWATCH_TRAIN_ARGS:-}
}

# Optional step (not part of `all`): the cluster SVM is trained on balanced
# samples and F0.5 weighs precision twice as much as recall, so its sign
# need not be the best decision rule. This chooses the threshold on the
# validation split (never the test split): the one of a coarse grid with
# the best mean single-view F0.5 over its two datasets, written to
# metadata.yaml, where the detector reads it. Measured for the shipped
# models: validation chose 0.5 (0.63 -> 0.67), and the test split then
# lost 0.03 on both datasets (docs/results.md), so the shipped models keep
# the paper's rule, the SVM's sign.
calibrate() {
  local meta="$out/models/metadata.yaml" best="" best_f=-1 t cfg_t f
  sed -i '/^cluster_threshold:/d; /^# The cluster SVM.s decision threshold/d; \|^# scripts/train-default-models.sh (mean|d; /^cluster_threshold_sweep:/d' "$meta"
  local sweep=""
  for t in 0 0.25 0.5 0.75 1; do
    cfg_t="$out/threshold-$t.yaml"
    echo "classifier: {cluster_threshold: $t}" > "$cfg_t"
    "$fw" eval --models "$out/models" --config "$cfg_t" --data "$data/val/lab-a" --data "$data/val/lab-a-2" \
      --data "$data/val/apartments" --data "$data/val/apartments-2" \
      --report "$out/val-threshold-$t.md" >/dev/null
    # Mean of the "Single-view (SV)" rows' F0.5 (5th column) over the datasets.
    f=$(awk -F'|' '$2 ~ /^ Single-view \(SV\)/ {s += $6; n++} END {if (n) printf "%.4f", s / n}' "$out/val-threshold-$t.md")
    echo "cluster threshold $t: validation single-view F0.5 (mean over the validation folders) $f"
    sweep="$sweep${sweep:+, }$t: $f"
    if awk -v a="$f" -v b="$best_f" 'BEGIN {exit !(a > b + 1e-9)}'; then best=$t; best_f=$f; fi
    rm -f "$cfg_t"
  done
  {
    echo "# The cluster SVM's decision threshold, chosen on the validation split by"
    echo "# scripts/train-default-models.sh (mean single-view F0.5 at each threshold):"
    echo "cluster_threshold_sweep: {$sweep}"
    echo "cluster_threshold: $best"
  } >> "$meta"
  echo "cluster threshold: $best (written to $meta)"
}

evaluate() {
  "$fw" eval --models "$out/models" --data "$data/test/lab-b" --data "$data/test/apartments" \
    --json "$out/eval.json" --report "$out/eval.md" --pr-plot "$out/pr.png"
  # The real negatives are a check of their own: models that score alike on
  # the simulated splits have fired on 2 to 7 of these 7 frames
  # (docs/results.md). Validation split first, then the real frames.
  "$fw" eval --models "$out/models" --data "$data/val/lab-a" --data "$data/val/lab-a-2" \
    --data "$data/val/apartments" --data "$data/val/apartments-2" --report "$out/val.md" >/dev/null
  echo "validation split: $out/val.md"
  "$fw" eval --models "$out/models" --data "$data/val/lab-a-bodies" --data "$data/val/apartments-bodies" \
    --report "$out/val-bodies.md" >/dev/null
  echo "validation with other bodies: $out/val-bodies.md"
  "$fw" eval --models "$out/models" --data "$data/test/lab-b-bodies" --report "$out/eval-bodies.md" >/dev/null
  echo "test Lab B with other bodies: $out/eval-bodies.md"
  "$fw" eval --models "$out/models" --data "$data/val/lab-a-sensor" --data "$data/val/apartments-sensor" \
    --report "$out/val-sensor.md" >/dev/null
  echo "validation through the held-out noise model: $out/val-sensor.md"
  "$fw" eval --models "$out/models" --data "$data/test/lab-b-sensor" --data "$data/test/apartments-sensor" \
    --json "$out/eval-sensor.json" --report "$out/eval-sensor.md" >/dev/null
  echo "test split through the held-out noise model: $out/eval-sensor.md"
  "$fw" eval --models "$out/models" --data "$data/val/lab-a-dressed" --data "$data/val/apartments-dressed" \
    --report "$out/val-dressed.md" >/dev/null
  echo "validation in furnished rooms: $out/val-dressed.md"
  "$fw" eval --models "$out/models" --data "$data/test/lab-b-dressed" --data "$data/test/apartments-dressed" \
    --json "$out/eval-dressed.json" --report "$out/eval-dressed.md" >/dev/null
  echo "test split in furnished rooms: $out/eval-dressed.md"
  local real="$here/../shared/data/real/pcl-real-negatives"
  if [ -d "$real" ]; then
    "$fw" detect "$real" --models "$out/models" --json "$out/real-negatives.jsonl" | tail -n 1 |
      sed 's/^/real negatives (no fallen person in any frame): /'
  else
    echo "real negatives: $real not found, skipped" >&2
  fi
}

case "$step" in
  data) make_data ;;
  train) train ;;
  calibrate) calibrate ;;
  eval) evaluate ;;
  all) make_data; train; evaluate
       echo "models in $out/models; copy them to models/default to ship them" ;;
  *) echo "unknown step '$step' (data|train|calibrate|eval|all)" >&2; exit 2 ;;
esac
