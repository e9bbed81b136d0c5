#!/usr/bin/env bash
# End to end on a few simulated frames: sim -> train -> eval, through the
# floorwatch program, checking that the models load and the eval JSON has
# the keys of ../shared/docs/reports.md with consistent counts.
# Usage: train_eval_test.sh FLOORWATCH_BINARY
set -euo pipefail
fw="$1"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
"$fw" sim --preset part1 --seed 7 --frames 16 --out "$work/train" 2>/dev/null
# A few patrol frames too: 16 static frames of people alone can give the
# cluster SVM no negative at all (then train fails, as it should).
"$fw" sim --preset lab-a --seed 9 --frames 12 --out "$work/train-patrols" 2>/dev/null
"$fw" sim --preset demo --seed 8 --frames 24 --out "$work/test" 2>/dev/null
# Detector options given to train are recorded with the models (here the
# paper's own neighbour count, set explicitly); a misspelt key is refused.
printf 'classifier: {min_positive_neighbors: 5}\n' > "$work/bad.yaml"
if "$fw" train --data "$work/train" --out "$work/bad-models" --no-search --config "$work/bad.yaml" >"$work/bad.log" 2>&1; then
  echo "train accepted a misspelt --config key"; exit 1
fi
grep -q "min_positive_neighbors" "$work/bad.log" || { echo "train's error does not name the bad key"; cat "$work/bad.log"; exit 1; }
[ ! -e "$work/bad-models" ] || { echo "train wrote models despite the bad --config"; exit 1; }
printf 'classifier: {min_positive_neighbours: 5}\n' > "$work/detector.yaml"
"$fw" train --data "$work/train" --data "$work/train-patrols" --out "$work/models" --no-search --threads 2 \
  --config "$work/detector.yaml" >"$work/train.log" 2>&1 || { cat "$work/train.log"; exit 1; }
grep -q '^detector: {"classifier":{"min_positive_neighbours":5}}' "$work/models/metadata.yaml" \
  || { echo "metadata lacks the detector options"; grep detector "$work/models/metadata.yaml"; exit 1; }
for f in patch.svm patch.scale cluster.svm cluster.scale metadata.yaml; do
  [ -s "$work/models/$f" ] || { echo "missing $f"; exit 1; }
done
grep -q "^command: \"floorwatch train" "$work/models/metadata.yaml" || { echo "metadata lacks the command"; exit 1; }
"$fw" eval --data "$work/test" --models "$work/models" --json "$work/eval.json" \
  --report "$work/eval.md" --pr-plot "$work/pr.png" >"$work/eval.log" 2>&1 || { cat "$work/eval.log"; exit 1; }
/usr/bin/python3 - "$work/eval.json" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
assert "models" in j and len(j["datasets"]) == 1, j.keys()
d = j["datasets"][0]
assert d["frames"] == 24, d["frames"]
for m in ("baseline", "single_view", "single_view_map"):
    r = d["methods"][m]
    for k in ("accuracy", "precision", "recall", "f05", "tp", "fp", "fn", "tn"):
        assert k in r, (m, k)
    assert r["tn"] <= d["frames"], r
    total = r["tp"] + r["fp"] + r["fn"] + r["tn"]
    assert total > 0, r
    assert abs(r["accuracy"] - (r["tp"] + r["tn"]) / total) < 1e-9, r
assert len(d["multi_view"]) == 1 and d["multi_view"][0]["p"] == 4, d["multi_view"]
assert "patch" in j["classifiers"] and "cluster" in j["classifiers"]
print("train -> eval ok:", {m: round(d["methods"][m]["f05"], 3) for m in d["methods"]})
PY
[ -s "$work/pr.png" ] || { echo "no PR plot"; exit 1; }
