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
# A small grid search: each SVM's choice rule is recorded (the cluster SVM's
# own tolerance here), and with tolerance 0 the cluster SVM's chosen point
# is the grid's best.
"$fw" train --data "$work/train" --data "$work/train-patrols" --out "$work/models-cv" --threads 2 \
  --folds 2 --log2c -1:3:2 --log2g -3:1:2 --cv-samples 400 --cluster-select-tolerance 0 \
  --neg-ratio 2 --cluster-neg-ratio 1 >"$work/train-cv.log" 2>&1 \
  || { cat "$work/train-cv.log"; exit 1; }
/usr/bin/python3 - "$work/models-cv/metadata.yaml" <<'PY'
import re, sys
m = open(sys.argv[1]).read()
assert "--cluster-select-tolerance 0" in m, "command lacks the flag"
assert re.search(r"select_tolerance: 0\.0100, cluster_select_tolerance: 0\.0000", m), "tolerances not recorded"
cluster = m[m.index("\ncluster:"):]
best = re.search(r"best: \{C: ([\d.e+-]+), gamma: ([\d.e+-]+),.*f05: ([\d.]+)\}", cluster)
top = re.search(r"top: \{C: ([\d.e+-]+), gamma: ([\d.e+-]+), f05: ([\d.]+)\}", cluster)
assert best and top, cluster[:400]
assert abs(float(best.group(3)) - float(top.group(3))) < 1e-9, (best.groups(), top.groups())
# Two negatives per positive for the patch SVM, one for the cluster SVM
# (--cluster-neg-ratio), recorded and applied (patch negatives are
# plentiful; the cluster SVM may have fewer negatives than asked for).
assert "--neg-ratio 2" in m and "--cluster-neg-ratio 1" in m, "command lacks the ratios"
assert re.search(r"negatives_per_positive: 2\.00, cluster_negatives_per_positive: 1\.00", m), \
    "ratios not recorded"
def used(section):
    return (int(re.search(r"\n  used: (\d+)", section).group(1)),
            int(re.search(r"\n  used_positives: (\d+)", section).group(1)))
patch = m[m.index("\npatch:"):m.index("\ncluster:")]
u, p = used(patch)
assert p > 0 and u == 3 * p, ("patch", u, p)
u, p = used(cluster)
assert p > 0 and p < u <= 2 * p, ("cluster", u, p)
PY
# The cluster SVM's own grid (--cluster-log2c/--cluster-log2g): one point,
# so it is chosen; the patch SVM keeps --log2c/--log2g (four points).
"$fw" train --data "$work/train" --data "$work/train-patrols" --out "$work/models-cgrid" --threads 2 \
  --folds 2 --log2c -1:1:2 --log2g -3:-1:2 --cv-samples 400 --cluster-log2c 3:3:1 --cluster-log2g 1:1:1 \
  >"$work/train-cgrid.log" 2>&1 || { cat "$work/train-cgrid.log"; exit 1; }
/usr/bin/python3 - "$work/models-cgrid/metadata.yaml" <<'PY'
import re, sys
m = open(sys.argv[1]).read()
assert "--cluster-log2c 3:3:1 --cluster-log2g 1:1:1" in m, "command lacks the cluster grid"
patch = m[m.index("\npatch:"):m.index("\ncluster:")]
cluster = m[m.index("\ncluster:"):]
assert re.search(r"\n  C: 8\n  gamma: 2\n", cluster), cluster[:300]
assert len(re.findall(r"- \{log2c:", cluster)) == 1, "cluster grid is not one point"
pts = re.findall(r"- \{log2c: ([-\d.]+), log2g: ([-\d.]+)", patch)
assert sorted(set(pts)) == [("-1.00", "-1.00"), ("-1.00", "-3.00"), ("1.00", "-1.00"), ("1.00", "-3.00")], pts
print("cluster grid of its own: C = 8, gamma = 2; patch grid", len(pts), "points")
PY
expect_grid_error() {
  if "$fw" train --data "$work/train" --out "$work/bad-grid" "$@" >"$work/grid.err" 2>&1; then
    echo "train accepted $*"; exit 1
  fi
  grep -q "cluster-log2c/--cluster-log2g must be MIN:MAX:STEP" "$work/grid.err" || { cat "$work/grid.err"; exit 1; }
}
expect_grid_error --cluster-log2g 3:1:1
expect_grid_error --cluster-log2c nan:1:1
"$fw" eval --data "$work/test" --models "$work/models" --json "$work/eval.json" \
  --report "$work/eval.md" --pr-plot "$work/pr.png" --frames-log "$work/frames.jsonl" >"$work/eval.log" 2>&1 \
  || { cat "$work/eval.log"; exit 1; }
/usr/bin/python3 - "$work/eval.json" "$work/frames.jsonl" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
# The frames log: one line per frame; its people and false detections add
# up to the single-view counts, its stages to single_view_stages.
frames = [json.loads(l) for l in open(sys.argv[2])]
d = j["datasets"][0]
assert len(frames) == d["frames"], (len(frames), d["frames"])
stages = {}
for f in frames:
    for p in f["people"]:
        stages[p["single_view"]] = stages.get(p["single_view"], 0) + 1
        assert p["pixels"] >= 200 and p["patches"] >= p["positive_patches"] >= p["kept_patches"] >= 0, p
        assert p["single_view"] != "no_patches" or p["patches"] == 0, p
        assert not p["single_view_map"] or p["single_view"] == "found", p
        # The demo's frames are depth images: each person has an image box.
        u0, v0, u1, v1 = p["image_box"]
        assert 0 <= u0 <= u1 and 0 <= v0 <= v1, p
        assert set(p["image_edges"]) <= {"left", "right", "top", "bottom"}, p
sv = d["methods"]["single_view"]
assert stages.get("found", 0) == sv["tp"], (stages, sv)
assert sum(stages.values()) - stages.get("found", 0) == sv["fn"], (stages, sv)
assert sum(len(f["false_detections"]) for f in frames) == sv["fp"], sv
assert {k: v for k, v in d["single_view_stages"].items() if v} == stages, (d["single_view_stages"], stages)
assert sum(p["single_view_map"] for f in frames for p in f["people"]) == d["methods"]["single_view_map"]["tp"]
print("frames log:", stages, "false detections", sv["fp"])
assert "models" in j and len(j["datasets"]) == 1, j.keys()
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
mv = d["multi_view"][0]
assert 0 <= mv["tp_seen"] <= mv["tp"] and mv["tp_seen"] <= mv["p_seen"] <= mv["p"], mv
assert "patch" in j["classifiers"] and "cluster" in j["classifiers"]
# The PR sweep scores what the detector reports: at the cluster threshold in
# use (0) it gives the single-view precision and recall, one detection per
# body included (the sweep holds every distinct score when there are < 60).
pts = d["pr_curve"]["single_view"]
if 0 < len(pts) < 60 and any(p["threshold"] >= 0 for p in pts):
    at = min((p for p in pts if p["threshold"] >= 0), key=lambda p: p["threshold"])
    sv = d["methods"]["single_view"]
    assert abs(at["precision"] - sv["precision"]) < 1e-9 and abs(at["recall"] - sv["recall"]) < 1e-9, (at, sv)
    print("PR sweep at threshold %.3f = single view (%d points)" % (at["threshold"], len(pts)))
print("train -> eval ok:", {m: round(d["methods"][m]["f05"], 3) for m in d["methods"]})
PY
[ -s "$work/pr.png" ] || { echo "no PR plot"; exit 1; }
# The bench: the keys of reports.md, the speed-up of the same frames, and
# with --filter-agreement the kept-point sets of the window and the stock
# outlier filter on the same ROIs (each band's counts add up to its
# agreement; the demo frames have a person in view).
"$fw" bench "$work/test" --models "$work/models" --frames 3 --reference-frames 2 --filter-agreement \
  --json "$work/bench.json" >"$work/bench.log" 2>&1 || { cat "$work/bench.log"; exit 1; }
grep -q "outlier filter against pcl::StatisticalOutlierRemoval" "$work/bench.log" \
  || { echo "bench printed no filter agreement"; cat "$work/bench.log"; exit 1; }
/usr/bin/python3 - "$work/bench.json" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
assert j["frames"] == 3 and j["threads"] == 1 and j["width"] > 0, j
for side in ("pipeline", "reference"):
    assert j[side]["fps"] > 0, side
    for s in ("preprocess", "supervoxels", "patch_features", "patch_svm", "clustering",
              "cluster_features", "cluster_svm"):
        assert j[side]["stages"][s]["median_ms"] >= 0, (side, s)
assert j["speedup"] > 0, j["speedup"]
assert j["speedup_frames"] == 2, j["speedup_frames"]
g = j["filter_agreement"]
assert g["frames"] == 2, g
kept = 0
for band in ("near", "far"):
    b = g[band]
    union = b["both"] + b["window_only"] + b["stock_only"]
    kept += b["both"]
    assert 0 <= b["agreement"] <= 1 and 0 <= b["person_agreement"] <= 1, b
    if union > 0:
        assert abs(b["agreement"] - b["both"] / union) < 1e-3, b
assert kept > 0, g
assert g["near"]["person_both"] + g["far"]["person_both"] > 0, g
print("bench ok: speed-up %.1f, filter agreement near %.3f far %.3f" %
      (j["speedup"], g["near"]["agreement"], g["far"]["agreement"]))
PY
# By default the reference runs on every frame the fast build runs, so the
# speed-up is reports.md's pipeline fps / reference fps.
"$fw" bench "$work/test" --models "$work/models" --frames 3 --json "$work/bench-all.json" \
  >"$work/bench-all.log" 2>&1 || { cat "$work/bench-all.log"; exit 1; }
/usr/bin/python3 - "$work/bench-all.json" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
assert j["speedup_frames"] == 3 and j["reference"]["frames"] == 3, j
ratio = j["pipeline"]["fps"] / j["reference"]["fps"]
assert abs(j["speedup"] - ratio) <= 0.02 * ratio, (j["speedup"], ratio)
# The AVX2 paths run exactly where the CPU has AVX2 (x86-64 builds).
import platform
if platform.machine() == "x86_64":
    has_avx2 = " avx2" in open("/proc/cpuinfo").read().replace("\t", " ")
    assert j["simd"] == ("avx2" if has_avx2 else "sse2"), (j["simd"], has_avx2)
else:
    assert j["simd"] == "sse2", j["simd"]
print("bench default: speed-up %.2f = %.2f fps / %.2f fps (%s)" %
      (j["speedup"], j["pipeline"]["fps"], j["reference"]["fps"], j["simd"]))
PY
# FLOORWATCH_SIMD=sse2 keeps the SSE2 paths, and the JSON says which ran.
FLOORWATCH_SIMD=sse2 "$fw" bench "$work/test" --models "$work/models" --frames 1 \
  --json "$work/bench-sse2.json" >"$work/bench-sse2.log" 2>&1 || { cat "$work/bench-sse2.log"; exit 1; }
/usr/bin/python3 -c 'import json, sys; j = json.load(open(sys.argv[1])); assert j["simd"] == "sse2", j["simd"]' \
  "$work/bench-sse2.json"
grep -q "sse2 paths" "$work/bench-sse2.log" || { cat "$work/bench-sse2.log"; exit 1; }
# The agreement is measured with the pre-processing the detector runs: a
# setting recorded with the models (metadata `detector:`) applies as if
# given by --config, and it changes the figures.
cp -r "$work/models" "$work/models-s"
sed -i 's/^detector: .*/detector: {"classifier":{"min_positive_neighbours":5},"preprocess":{"outlier_window_stddev_mul":0.3}}/' \
  "$work/models-s/metadata.yaml"
printf 'preprocess: {outlier_window_stddev_mul: 0.3}\n' > "$work/s.yaml"
"$fw" bench "$work/test" --models "$work/models-s" --frames 2 --reference-frames 2 --filter-agreement \
  --json "$work/bench-meta.json" >/dev/null 2>&1 || { echo "bench with recorded options failed"; exit 1; }
"$fw" bench "$work/test" --models "$work/models" --frames 2 --reference-frames 2 --filter-agreement \
  --config "$work/s.yaml" --json "$work/bench-config.json" >/dev/null 2>&1 || { echo "bench --config failed"; exit 1; }
/usr/bin/python3 - "$work/bench-meta.json" "$work/bench-config.json" "$work/bench.json" <<'PY'
import json, sys
meta, config, default = (json.load(open(f))["filter_agreement"] for f in sys.argv[1:])
assert meta == config, (meta, config)
assert meta["near"] != default["near"] or meta["far"] != default["far"], "0.3 changed nothing"
print("bench applies the models' recorded pre-processing")
PY

# detect --print-config: the options the detector runs with, every field
# (the paper's values under the models' recorded ones under --config, and
# the models' top-level thresholds of metadata.yaml where neither sets one);
# the baseline uses no models. Without it, SEQUENCE is required (exit 2).
cp -r "$work/models" "$work/models-p"
sed -i 's/^detector: .*/detector: {"classifier":{"min_positive_neighbours":4},"preprocess":{"outlier_window_stddev_mul":0.3}}/' \
  "$work/models-p/metadata.yaml"
echo "cluster_threshold: 0.25" >> "$work/models-p/metadata.yaml"
printf 'classifier: {min_positive_neighbours: 2}\n' > "$work/n2.yaml"
printf 'classifier: {cluster_threshold: -0.5}\n' > "$work/t.yaml"
"$fw" detect --models "$work/models-p" --print-config >"$work/pc-models.json"
"$fw" detect --models "$work/models-p" --config "$work/n2.yaml" --print-config >"$work/pc-config.json"
"$fw" detect --models "$work/models-p" --config "$work/t.yaml" --print-config >"$work/pc-threshold.json"
"$fw" detect --models "$work/models-p" --method baseline --print-config >"$work/pc-baseline.json"
/usr/bin/python3 - "$work"/pc-models.json "$work"/pc-config.json "$work"/pc-threshold.json "$work"/pc-baseline.json <<'PY'
import json, sys
models, config, threshold, baseline = (json.load(open(f)) for f in sys.argv[1:])
assert models["preprocess"]["outlier_window_stddev_mul"] == 0.3, models["preprocess"]
assert models["preprocess"]["floor_split_m"] == 3, models["preprocess"]  # a default, printed
assert models["classifier"]["min_positive_neighbours"] == 4, models["classifier"]
assert models["classifier"]["cluster_threshold"] == 0.25, models["classifier"]  # metadata's top level
assert config["classifier"]["min_positive_neighbours"] == 2, config["classifier"]
assert config["classifier"]["cluster_threshold"] == 0.25, config["classifier"]
assert config["preprocess"]["outlier_window_stddev_mul"] == 0.3, config["preprocess"]
assert threshold["classifier"]["cluster_threshold"] == -0.5, threshold["classifier"]
assert baseline["preprocess"]["outlier_window_stddev_mul"] == 0, baseline["preprocess"]
assert baseline["classifier"]["min_positive_neighbours"] == 5, baseline["classifier"]
print("detect --print-config prints the effective options")
PY
# Usage errors of any command exit 2 (not CLI11's 105/106/109): a value out
# of range, a missing argument, an unknown flag; --help and --version 0.
for args in "watch --give-up nan" "stream" "info --no-such-flag" "sim --frames -1"; do
  rc=0; "$fw" $args >"$work/usage.log" 2>&1 || rc=$?
  [ "$rc" = 2 ] || { echo "floorwatch $args: exit $rc, not 2"; cat "$work/usage.log"; exit 1; }
done
"$fw" --version >/dev/null && "$fw" detect --help >/dev/null || { echo "--version/--help not 0"; exit 1; }
if "$fw" detect --models "$work/models" >"$work/noseq.log" 2>&1; then echo "detect ran without SEQUENCE"; exit 1; fi
[ "$("$fw" detect --models "$work/models" >/dev/null 2>&1; echo $?)" = 2 ] || { echo "detect without SEQUENCE: not exit 2"; exit 1; }
grep -q "SEQUENCE is required" "$work/noseq.log" || { cat "$work/noseq.log"; exit 1; }

# --debug-png with a sequence named "../escaped/pwn": the pictures stay in
# the folder given (the name's '/' and leading '.' become '_').
mkdir -p "$work/esc/dbg/inner"
cp -r "$work/test" "$work/esc/seq"
sed -i 's|^name: .*|name: ../escaped/pwn|' "$work/esc/seq/sequence.yaml"
"$fw" detect "$work/esc/seq" --models "$work/models" --debug-png "$work/esc/dbg/inner" >/dev/null \
  || { echo "detect --debug-png failed"; exit 1; }
[ ! -e "$work/esc/dbg/escaped" ] || { echo "--debug-png wrote outside its folder"; exit 1; }
ls "$work/esc/dbg/inner"/_._escaped_pwn_000000.png >/dev/null || { echo "--debug-png picture missing"; exit 1; }
rm -rf "$work/esc"

# eval needs the labels of a sequence that lists people (every detection
# would count as false); fuse takes the sequences of one site (one map).
cp -r "$work/test" "$work/unlabelled"
rm -rf "$work/unlabelled/labels"
if "$fw" eval --data "$work/unlabelled" --models "$work/models" >/dev/null 2>"$work/unlabelled.err"; then
  echo "eval scored a sequence without labels"; exit 1
fi
grep -q "no person labels" "$work/unlabelled.err" || { echo "eval: unclear error"; cat "$work/unlabelled.err"; exit 1; }
"$fw" sim --preset demo --seed 9 --frames 2 --out "$work/other-site" 2>/dev/null
set +e
"$fw" fuse "$work/test" "$work/other-site" --models "$work/models" >/dev/null 2>"$work/fuse.err"
rc=$?
set -e
[ "$rc" = 2 ] && grep -q "different maps" "$work/fuse.err" || { echo "fuse of two sites: rc $rc"; cat "$work/fuse.err"; exit 1; }
rm -rf "$work/unlabelled" "$work/other-site"

# detect --patches: every patch with its 16 features, every cluster with the
# cluster SVM's input (9 for the paper's set), the frame's visible people.
"$fw" detect "$work/test" --models "$work/models" --patches --json "$work/patches.jsonl" >/dev/null \
  || { echo "detect --patches failed"; exit 1; }
# Trained with the cluster context, cut and spread features, the models
# record the options, their cluster SVM takes 9 + 3 + 2 + 7 = 21 (a size only
# the metadata can resolve: 9 + 6 + 3 + 1 + 2 is 21 too) and detect computes
# 21, the last 7 the spread of the members' patch features.
printf 'classifier: {min_positive_neighbours: 5, cluster_context_features: true, cluster_cut_features: true, cluster_spread_features: true}\n' \
  > "$work/context.yaml"
"$fw" train --data "$work/train" --data "$work/train-patrols" --out "$work/models-context" --no-search \
  --threads 2 --config "$work/context.yaml" >"$work/train-context.log" 2>&1 \
  || { cat "$work/train-context.log"; exit 1; }
grep -q '"cluster_context_features":true' "$work/models-context/metadata.yaml" \
  || { echo "metadata lacks cluster_context_features"; exit 1; }
grep -q '"cluster_cut_features":true' "$work/models-context/metadata.yaml" \
  || { echo "metadata lacks cluster_cut_features"; exit 1; }
grep -q '"cluster_spread_features":true' "$work/models-context/metadata.yaml" \
  || { echo "metadata lacks cluster_spread_features"; exit 1; }
"$fw" detect "$work/test" --models "$work/models-context" --patches --json "$work/patches-context.jsonl" \
  >/dev/null || { echo "detect --patches with context models failed"; exit 1; }
/usr/bin/python3 - "$work/patches.jsonl" "$work/patches-context.jsonl" <<'PY'
import json, sys
for path, dims in ((sys.argv[1], 9), (sys.argv[2], 21)):
    frames = [json.loads(l) for l in open(path)]
    assert len(frames) == 24, len(frames)
    patches = [p for f in frames for p in f["patches"]]
    clusters = [c for f in frames for c in f["clusters"]]
    assert patches and clusters, (path, len(patches), len(clusters))
    assert all(len(p["features"]) == 16 for p in patches)
    assert all(len(c["features"]) == dims for c in clusters), (path, {len(c["features"]) for c in clusters})
    assert any(f["visible_people"] for f in frames)
    for c in clusters:
        assert c["features"][3] == c["num_positive"], c
        # The threshold in use is 0 (scores are printed to 4 decimals).
        assert c["positive"] == (c["score"] >= 0) or abs(c["score"]) < 1e-3, c
    # Every detection is a cluster that passed its threshold.
    for f in frames:
        for d in f["detections"]:
            assert any(c["positive"] and abs(c["x"] - d["x"]) < 1e-3 and abs(c["y"] - d["y"]) < 1e-3
                       for c in f["clusters"]), d
        if dims == 21:
            ctx, cut = c["features"][9:12], c["features"][12:14]
            assert all(0 <= v <= 1 for v in ctx) and sum(ctx) <= 1 + 1e-4, ctx
            assert all(0 <= v <= 1 for v in cut), cut
    if dims == 21:
        # The spread: each source feature's standard deviation over the
        # cluster's member patches (population, over n).
        spread_seen = 0
        for f in frames:
            for ci, c in enumerate(f["clusters"]):
                members = [p["features"] for p in f["patches"] if p["cluster"] == ci]
                assert len(members) == c["num_positive"], (len(members), c["num_positive"])
                for k, src in enumerate((3, 5, 6, 7, 8, 9, 13)):
                    v = [m[src] for m in members]
                    mean = sum(v) / len(v)
                    sd = (sum((x - mean) ** 2 for x in v) / len(v)) ** 0.5
                    got = c["features"][14 + k]
                    assert abs(got - sd) <= 1e-3 * max(1.0, sd), (k, got, sd)
                    spread_seen += got > 0
        assert spread_seen > 0
print("detect --patches writes the patch and cluster features")
PY
# Trained with the patch context and the share in points, the models record
# both, their patch SVM takes 21 features and detect computes 21 (with a
# share in points in 0..1); a patch SVM copied from a 16-feature set is refused.
printf 'classifier: {min_positive_neighbours: 5, patch_context_features: true, cluster_share_by_points: true}\n' \
  > "$work/patch-context.yaml"
"$fw" train --data "$work/train" --data "$work/train-patrols" --out "$work/models-pctx" --no-search \
  --threads 2 --config "$work/patch-context.yaml" >"$work/train-pctx.log" 2>&1 \
  || { cat "$work/train-pctx.log"; exit 1; }
grep -q '"patch_context_features":true' "$work/models-pctx/metadata.yaml" \
  && grep -q '"cluster_share_by_points":true' "$work/models-pctx/metadata.yaml" \
  || { echo "metadata lacks the patch context / share options"; exit 1; }
"$fw" detect "$work/test" --models "$work/models-pctx" --patches --json "$work/patches-pctx.jsonl" \
  >/dev/null || { echo "detect --patches with patch context models failed"; exit 1; }
/usr/bin/python3 - "$work/patches-pctx.jsonl" <<'PY'
import json, sys
frames = [json.loads(l) for l in open(sys.argv[1])]
patches = [p for f in frames for p in f["patches"]]
clusters = [c for f in frames for c in f["clusters"]]
assert patches and all(len(p["features"]) == 21 for p in patches), {len(p["features"]) for p in patches}
assert all(p["features"][16] >= 1 - 1e-4 for p in patches)  # at least the patch itself
assert all(0 < c["features"][4] <= 1 for c in clusters), [c["features"][4] for c in clusters]
print("patch context models: 21 patch features, the share in points")
PY
cp "$work/models/patch.svm" "$work/models/patch.scale" "$work/models-pctx/"
if "$fw" detect "$work/test" --models "$work/models-pctx" >"$work/pctx-swap.log" 2>&1; then
  echo "a 16-feature patch SVM was accepted in a patch-context model set"; exit 1
fi
grep -q "patch_context_features" "$work/pctx-swap.log" || { cat "$work/pctx-swap.log"; exit 1; }
# --cluster-log-counts: cluster.scale is a v2 file with log1p on the five
# patch counts (num_positive and the four bins) only, the metadata and the
# command say so, and detect applies it from the file alone.
"$fw" train --data "$work/train" --data "$work/train-patrols" --out "$work/models-log" --no-search \
  --threads 2 --config "$work/detector.yaml" --cluster-log-counts >"$work/train-log.log" 2>&1 \
  || { cat "$work/train-log.log"; exit 1; }
/usr/bin/python3 - "$work/models-log" "$work/models" <<'PY'
import sys
lines = open(sys.argv[1] + "/cluster.scale").read().split("\n")
assert lines[0] == "floorwatch-scale v2", lines[0]
flags = [int(l.split()[2]) for l in lines[2:2 + int(lines[1])]]
assert flags == [0, 0, 0, 1, 0, 1, 1, 1, 1], flags
assert open(sys.argv[2] + "/cluster.scale").read().startswith("floorwatch-scale v1\n")
assert open(sys.argv[1] + "/patch.scale").read().startswith("floorwatch-scale v1\n")
meta = open(sys.argv[1] + "/metadata.yaml").read()
assert "\ncluster_log_counts: true\n" in meta and "--cluster-log-counts" in meta
print("cluster log counts: v2 scaling, flags", flags)
PY
"$fw" detect "$work/test" --models "$work/models-log" >/dev/null \
  || { echo "detect with log-count models failed"; exit 1; }
# --patch-quantile-scaling --cluster-quantile-scaling: every dimension of
# both scalings in mode 2 with 33 nondecreasing knots; detect runs on them.
"$fw" train --data "$work/train" --data "$work/train-patrols" --out "$work/models-q" --no-search \
  --threads 2 --config "$work/detector.yaml" --patch-quantile-scaling --cluster-quantile-scaling \
  >"$work/train-q.log" 2>&1 || { cat "$work/train-q.log"; exit 1; }
/usr/bin/python3 - "$work/models-q" <<'PY'
import sys
for name, dims in (("patch", 16), ("cluster", 9)):
    lines = open("%s/%s.scale" % (sys.argv[1], name)).read().split("\n")
    assert lines[0] == "floorwatch-scale v2" and int(lines[1]) == dims, lines[:2]
    for l in lines[2:2 + dims]:
        f = l.split()
        assert f[2] == "2" and int(f[3]) == 33 and len(f) == 4 + 33, l
        k = [float(v) for v in f[4:]]
        assert k == sorted(k), l
meta = open(sys.argv[1] + "/metadata.yaml").read()
assert "\npatch_quantile_scaling: true\n" in meta and "\ncluster_quantile_scaling: true\n" in meta
print("quantile scaling: both .scale files in mode 2")
PY
"$fw" detect "$work/test" --models "$work/models-q" >/dev/null \
  || { echo "detect with quantile-scaled models failed"; exit 1; }
# --patch-bags 3: the patch SVM is the average of three SVMs on three
# draws, one libsvm model with more support vectors than one draw's; the
# metadata and the command say so, and detect runs on it.
"$fw" train --data "$work/train" --data "$work/train-patrols" --out "$work/models-bag" --no-search \
  --threads 2 --config "$work/detector.yaml" --patch-bags 3 >"$work/train-bag.log" 2>&1 \
  || { cat "$work/train-bag.log"; exit 1; }
/usr/bin/python3 - "$work/models-bag" "$work/models" <<'PY'
import re, sys
def patch(folder):
    m = open(folder + "/metadata.yaml").read()
    sec = m[m.index("\npatch:"):m.index("\ncluster:")]
    return m, int(re.search(r"\n  bags: (\d+)", sec).group(1)), int(re.search(r"\n  support_vectors: (\d+)", sec).group(1))
meta, bags, sv = patch(sys.argv[1])
_, one_bag, one_sv = patch(sys.argv[2])
assert "--patch-bags 3" in meta and bags == 3 and one_bag == 1, (bags, one_bag)
total = int(re.search(r"\ntotal_sv (\d+)", open(sys.argv[1] + "/patch.svm").read()).group(1))
assert total == sv and sv > one_sv, (total, sv, one_sv)
print("patch bags: 3 members, %d support vectors against %d" % (sv, one_sv))
PY
"$fw" detect "$work/test" --models "$work/models-bag" >/dev/null \
  || { echo "detect with bagged models failed"; exit 1; }
# --cluster-patrol-stride 3: the cluster SVM's samples come from every third
# frame of the patrol only, the patch SVM's from every frame, so the patch
# samples are the same as without it and the cluster samples fewer; the
# metadata and the command say so.
"$fw" train --data "$work/train" --data "$work/train-patrols" --out "$work/models-ps" --no-search \
  --threads 2 --config "$work/detector.yaml" --cluster-patrol-stride 3 >"$work/train-ps.log" 2>&1 \
  || { cat "$work/train-ps.log"; exit 1; }
/usr/bin/python3 - "$work/models-ps" "$work/models" <<'PY'
import re, sys
def counts(folder):
    m = open(folder + "/metadata.yaml").read()
    patch = m[m.index("\npatch:"):m.index("\ncluster:")]
    cluster = m[m.index("\ncluster:"):]
    n = lambda sec: int(re.search(r"\n  samples: (\d+)", sec).group(1))
    return m, n(patch), n(cluster)
meta, patch, cluster = counts(sys.argv[1])
_, patch_all, cluster_all = counts(sys.argv[2])
assert "--cluster-patrol-stride 3" in meta and "\ncluster_patrol_stride: 3\n" in meta
assert patch == patch_all, (patch, patch_all)
assert 0 < cluster < cluster_all, (cluster, cluster_all)
print("cluster patrol stride 3: %d cluster samples against %d, patch samples %d both" % (cluster, cluster_all, patch))
PY
# fuse: the ground-truth labels of the demo patrol as detections confirm the
# person in view within 1 m; with n^ raised out of reach the cluster stays
# pending, and --verbose reports it with its looks (every frame that
# detected it is one, so looks >= detections).
demo_seq="$(dirname "$(find "$work/test" -name sequence.yaml | head -1)")"
"$fw" fuse "$demo_seq" --method labels >"$work/fuse.log" 2>&1 || { cat "$work/fuse.log"; exit 1; }
grep -q "CONFIRMED person 1" "$work/fuse.log" || { echo "fuse confirmed nobody"; cat "$work/fuse.log"; exit 1; }
grep -Eq "nearest active person 0\.[0-9]+ m" "$work/fuse.log" || { echo "no confirmation within 1 m"; cat "$work/fuse.log"; exit 1; }
printf 'min_detections: 1000\n' > "$work/hold.yaml"
"$fw" fuse "$demo_seq" --method labels --verbose --fusion-config "$work/hold.yaml" >"$work/fuse-hold.log" 2>&1 \
  || { cat "$work/fuse-hold.log"; exit 1; }
/usr/bin/python3 - "$work/fuse-hold.log" <<'PY'
import re, sys
text = open(sys.argv[1]).read()
assert "CONFIRMED" not in text, "confirmed with n^ = 1000"
m = re.findall(r"pending cluster \d+ at \([-\d.]+, [-\d.]+\): (\d+) detection\(s\) over [\d.]+ s, (\d+) look\(s\)", text)
assert m, "no pending cluster printed"
n, looks = max((int(a), int(b)) for a, b in m)
assert n >= 5 and looks >= n, (n, looks)
print("fuse: pending cluster with %d detections, %d looks" % (n, looks))
PY
# Bad input to the offline commands: a clear error naming the problem and
# a non-zero exit, never a run on nothing or a crash.
expect_error() {  # expect_error PATTERN COMMAND...: fails unless COMMAND fails and says PATTERN
  local pattern="$1"; shift
  if "$@" >"$work/err.log" 2>&1; then echo "accepted: $*"; exit 1; fi
  grep -q -- "$pattern" "$work/err.log" || { echo "no '$pattern' in the error of: $*"; cat "$work/err.log"; exit 1; }
}
seq_dir="$(dirname "$(find "$work/test" -name sequence.yaml | head -1)")"
cp -r "$seq_dir" "$work/empty"
grep '^#' "$seq_dir/depth.txt" > "$work/empty/depth.txt" || true
expect_error "no frames" "$fw" eval --data "$work/empty" --models "$work/models"
expect_error "no frames" "$fw" detect "$work/empty" --models "$work/models"
expect_error "no frames" "$fw" info "$work/empty"
cp -r "$seq_dir" "$work/nopose"
rm "$work/nopose/poses.txt"
sed -i 's/^kind: patrol/kind: static/' "$work/nopose/sequence.yaml"
expect_error "no poses.txt" "$fw" fuse "$work/nopose" --models "$work/models"
expect_error "no pose" "$fw" eval --data "$work/nopose" --models "$work/models"
expect_error "not in range" "$fw" sim --preset lab-a --frames -5 --out "$work/neg"
[ ! -e "$work/neg" ] || { echo "sim wrote output for --frames -5"; exit 1; }
printf 'preprocess: {outlier_window_radius_px: 100000}\n' > "$work/huge-window.yaml"
expect_error "outlier_window_radius_px" "$fw" detect "$seq_dir" --models "$work/models" --config "$work/huge-window.yaml"
# eval refuses it before any frame, naming the file, exit 2 (it had named
# the first frame after its progress bar had started).
rc=0
"$fw" eval --data "$seq_dir" --models "$work/models" --config "$work/huge-window.yaml" >"$work/err.log" 2>&1 || rc=$?
[ "$rc" -eq 2 ] && grep -q -- "outlier_window_radius_px.*under those of --config $work/huge-window.yaml" "$work/err.log" \
  && ! grep -q "depth/" "$work/err.log" \
  || { echo "eval --config out of range: rc $rc"; cat "$work/err.log"; exit 1; }
expect_error "not in range" "$fw" bench "$seq_dir" --frames -1 --models "$work/models"
printf 'min_detection_ratio: 2.0\n' > "$work/bad-fusion.yaml"
expect_error "min_detection_ratio = 2, must be in 0..1" "$fw" eval --data "$seq_dir" --models "$work/models" \
  --fusion-config "$work/bad-fusion.yaml"
expect_error "min_detection_ratio = 2, must be in 0..1" "$fw" fuse "$seq_dir" --models "$work/models" \
  --fusion-config "$work/bad-fusion.yaml"
printf 'occupied_threshold: 2\n' > "$work/bad-map.yaml"
expect_error "occupied_threshold = 2" "$fw" eval --data "$seq_dir" --models "$work/models" \
  --map-config "$work/bad-map.yaml"
expect_error "occupied_threshold = 2" "$fw" fuse "$seq_dir" --models "$work/models" \
  --map-config "$work/bad-map.yaml"
printf 'min_detection_ratio: 0.25\n' > "$work/ratio-fusion.yaml"
"$fw" eval --data "$seq_dir" --models "$work/models" --fusion-config "$work/ratio-fusion.yaml" \
  --json "$work/eval-ratio.json" >"$work/eval-ratio.log" 2>&1 || { cat "$work/eval-ratio.log"; exit 1; }
grep -q '"multi_view"' "$work/eval-ratio.json" || { echo "eval --fusion-config wrote no multi_view"; exit 1; }
# NaN passes CLI11's own range checks; every number option refuses it.
expect_error "not a finite number" "$fw" train --data "$work/train" --out "$work/nan-models" --neg-ratio nan
expect_error "not a finite number" "$fw" train --data "$work/train" --out "$work/nan-models" --cluster-offsets 0,nan
[ ! -e "$work/nan-models" ] || { echo "train wrote models for --neg-ratio nan"; exit 1; }
expect_error "not in range" "$fw" bench "$seq_dir" --reference-frames -1 --models "$work/models"
expect_error "not in range" "$fw" train --data "$work/train" --out "$work/bag-models" --patch-bags 0
[ ! -e "$work/bag-models" ] || { echo "train wrote models for --patch-bags 0"; exit 1; }
expect_error "not in range" "$fw" train --data "$work/train" --out "$work/ps-models" --cluster-patrol-stride 0
[ ! -e "$work/ps-models" ] || { echo "train wrote models for --cluster-patrol-stride 0"; exit 1; }
expect_error "not in range" "$fw" fuse "$seq_dir" --method labels --label-min-points -5
expect_error "not a finite number" "$fw" watch --give-up -1
expect_error "not a finite number" "$fw" status --health --timeout nan
echo "bad input to eval, fuse, sim, detect and bench is refused with a clear error"
