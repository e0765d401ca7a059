#!/usr/bin/env bash
# dancecut eval --takes: two takes of one choreography (the same synthetic dance, clean and with
# noise) scored against each other from BVH and from segments JSON, and the refusals.
. "$(dirname "$0")/lib.sh"
command -v python3 > /dev/null || { echo "skip: python3 absent (JSON checks)"; exit 77; }
"$DC" synth -q -o "$TMP/a.bvh" --seed 5 --bpm 125 --fps 40 --start 1.5 --phrases 4 || { fail "synth a"; finish; }
"$DC" synth -q -o "$TMP/b.bvh" --seed 5 --bpm 125 --fps 40 --start 1.5 --phrases 4 --jitter 1 --wobble 0.05 \
  || { fail "synth b"; finish; }

expect_exit 0 "$DC" eval --takes "$TMP/a.bvh" "$TMP/b.bvh" --bpm 125 --start 1.5 && pass "takes from BVH"
grep -q "^mean pairwise F1: exact count" "$TMP/out" && pass "table has the mean" || fail "no mean line"
grep -q "phrase starts left out" "$TMP/out" && pass "says phrase starts are left out" || fail "left-out note"

"$DC" eval --takes "$TMP/a.bvh" "$TMP/b.bvh" --bpm 125 --start 1.5 --format json -o "$TMP/t.json"
"$DC" segment "$TMP/a.bvh" --bpm 125 --start 1.5 --format json -o "$TMP/a.json"
"$DC" segment "$TMP/b.bvh" --bpm 125 --start 1.5 --format json -o "$TMP/b.json"
"$DC" eval --takes "$TMP/a.json" "$TMP/b.json" --format json -o "$TMP/tj.json"
"$DC" eval --takes "$TMP/a.json" "$TMP/a.json" --format json -o "$TMP/same.json"
"$DC" eval --takes "$TMP/a.json" "$TMP/b.json" --keep-phrase-starts --format json -o "$TMP/keep.json"
python3 - "$TMP" <<'PY' && pass "takes json" || fail "takes json"
import json, sys, os
d = sys.argv[1]
t = json.load(open(os.path.join(d, "t.json")))
assert t["format"] == "dancecut-take-agreement" and t["version"] == 1
assert t["counts"]["first"] == 1 and t["counts"]["last"] == 31, t["counts"]
assert t["counts"]["left_out"] == [0, 8, 16, 24, 32], t["counts"]
assert 0.0 <= t["mean_f1_exact"] <= t["mean_f1_pm1"] <= 1.0
# Every disputed count names both takes, marked by one of them.
for x in t["disagreements"]:
    assert x["marked_by"] == 1 and len(x["takes"]) == 2
    assert sum(1 for y in x["takes"] if y["marked"]) == 1
    assert all(y["score"] is not None for y in x["takes"])
# The same cuts read back from segments JSON agree as much.
j = json.load(open(os.path.join(d, "tj.json")))
assert abs(j["mean_f1_exact"] - t["mean_f1_exact"]) < 1e-12, (j["mean_f1_exact"], t["mean_f1_exact"])
assert [x["count"] for x in j["disagreements"]] == [x["count"] for x in t["disagreements"]]
s = json.load(open(os.path.join(d, "same.json")))
assert s["mean_f1_exact"] == 1.0 and s["disagreements"] == []
k = json.load(open(os.path.join(d, "keep.json")))
assert k["counts"]["left_out"] == [] and k["mean_f1_exact"] >= j["mean_f1_exact"]
PY

# Refusals: one take, a truth with --takes, BVH takes without one grid, mixed inputs, bad counts.
expect_exit 2 "$DC" eval --takes "$TMP/a.json" && grep -q "at least 2 takes" "$TMP/err" && pass "one take refused" \
  || fail "one take"
expect_exit 2 "$DC" eval --takes "$TMP/a.json" "$TMP/b.json" --truth "$TMP/a.truth.txt" && pass "truth refused" \
  || fail "truth with --takes"
expect_exit 2 "$DC" eval --takes "$TMP/a.bvh" "$TMP/b.bvh" && grep -q "one count grid" "$TMP/err" \
  && pass "BVH takes need a grid" || fail "grid needed"
expect_exit 2 "$DC" eval --takes "$TMP/a.bvh" "$TMP/b.json" --bpm 125 --start 1.5 && pass "mixed refused" || fail "mixed"
expect_exit 2 "$DC" eval --takes "$TMP/a.json" "$TMP/b.json" --last-count 99 && grep -q "last-count" "$TMP/err" \
  && pass "bad --last-count refused" || fail "bad last count"
expect_exit 2 "$DC" eval "$TMP/a.json" && grep -q "truth is required" "$TMP/err" && pass "no truth refused" \
  || fail "no truth"
finish
