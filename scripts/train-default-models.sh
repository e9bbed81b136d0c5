#!/usr/bin/env bash
# Makes models/default from scratch: simulates the training and test splits
# with fixed seeds, trains both SVMs with 10-fold cross-validation, and scores
# the held-out test split. The paper's split: training sees Part-1-like static
# frames and Lab-A-like patrols (and training apartments); Lab B and the test
# apartments are never used for training.
#
# Usage: scripts/train-default-models.sh [OUT_DIR]   (default out/default-models)
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$here/scripts/build.sh" >/dev/null
fw="${FLOORWATCH_BUILD_DIR:-$here/build}/client/floorwatch"
out="${1:-$here/out/default-models}"
data="$out/data"
mkdir -p "$data"

sim() {  # preset seed folder [extra args]
  local preset=$1 seed=$2 dir=$3; shift 3
  if [ ! -f "$dir/.complete" ]; then
    rm -rf "$dir"
    "$fw" sim --preset "$preset" --seed "$seed" --out "$dir" "$@"
    touch "$dir/.complete"
  fi
}

# Training split (seeds 100..199).
sim part1      101 "$data/train/part1"
sim lab-a      111 "$data/train/lab-a"
sim apartments 121 "$data/train/apartments"
# Test split (seeds 900..999): never seen in training.
sim lab-b      901 "$data/test/lab-b"
sim apartments 911 "$data/test/apartments"

"$fw" train --data "$data/train/part1" --data "$data/train/lab-a" --data "$data/train/apartments" \
  --out "$out/models" --seed 1 ${FLOORWATCH_TRAIN_ARGS:-}
"$fw" eval --models "$out/models" --data "$data/test/lab-b" --data "$data/test/apartments" \
  --json "$out/eval.json" --report "$out/eval.md" --pr-plot "$out/pr.png"
echo "models in $out/models; copy them to models/default to ship them"
