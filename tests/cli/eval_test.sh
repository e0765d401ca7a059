#!/usr/bin/env bash
# dancecut eval: JSON predictions and --method all over one BVH, truth as counts / times /
# annotator CSV, table and JSON, and bad truth.
. "$(dirname "$0")/lib.sh"
command -v python3 > /dev/null || { echo "skip: python3 absent (JSON checks)"; exit 77; }
"$DC" synth -q -o "$TMP/d.bvh" --seed 3 --bpm 135 --fps 60 --start 1.5 --phrases 4 --truth-times "$TMP/times.txt" \
  || { fail "synth"; finish; }
T="$TMP/d.truth.txt"

# --method all over the BVH: a table naming every method and the left-out counts.
expect_exit 0 "$DC" eval "$TMP/d.bvh" --truth "$T" --bpm 135 --start 1.5 --method all && pass "eval --method all"
for m in tempo symmetry landing okada2015 shiratori shiratori+landing dancecut; do
  grep -q "^$m " "$TMP/out" || fail "table lacks $m"
done
grep -q "left out of the score" "$TMP/out" && pass "table says what is left out" || fail "trim note"

# JSON: tempo alone has precision 1 (phrase starts are boundaries of the synthetic dance).
"$DC" eval "$TMP/d.bvh" --truth "$T" --bpm 135 --start 1.5 --method all --format json -o "$TMP/e.json"
python3 - "$TMP/e.json" <<'PY' && pass "eval json" || fail "eval json"
import json, sys
j = json.load(open(sys.argv[1]))
assert j["format"] == "dancecut-eval" and j["version"] == 1
assert j["trim"]["left_out_counts"] == [0, 32]
names = [t["name"] for t in j["tolerances"]]
assert names == ["count_exact", "count_pm1", "time_0.5s", "time_3s"], names
r = {x["method"]: x for x in j["results"]}
assert len(r) == 7
t = r["tempo"]["scores"]["count_exact"]
assert t["precision"] == 1.0 and t["hits"] == 3, t
for x in r.values():
    s = x["scores"]
    assert s["count_exact"]["f1"] <= s["count_pm1"]["f1"] + 1e-12
    assert s["time_0.5s"]["f1"] <= s["time_3s"]["f1"] + 1e-12
assert r["dancecut"]["scores"]["count_exact"]["f1"] >= r["okada2015"]["scores"]["count_exact"]["f1"]
PY

# The truth as times gives the same scores as the truth as counts.
"$DC" eval "$TMP/d.bvh" --truth "$TMP/times.txt" --bpm 135 --start 1.5 --method all --format json -o "$TMP/e2.json"
python3 -c "
import json,sys
a=json.load(open('$TMP/e.json'))['results']; b=json.load(open('$TMP/e2.json'))['results']
sys.exit(0 if [x['scores'] for x in a]==[x['scores'] for x in b] else 1)" && pass "times truth = counts truth" || fail "times truth"

# Scoring segment JSON files gives the same numbers as --method.
"$DC" segment "$TMP/d.bvh" --bpm 135 --start 1.5 --method okada2015 --format json -o "$TMP/ok.json"
"$DC" segment "$TMP/d.bvh" --bpm 135 --start 1.5 --format json -o "$TMP/dc.json"
expect_exit 0 "$DC" eval --truth "$T" "$TMP/ok.json" "$TMP/dc.json" --format json -o "$TMP/e3.json" && python3 -c "
import json,sys
a={x['method']:x['scores'] for x in json.load(open('$TMP/e.json'))['results']}
b={x['method']:x['scores'] for x in json.load(open('$TMP/e3.json'))['results']}
sys.exit(0 if b['okada2015']==a['okada2015'] and b['dancecut']==a['dancecut'] else 1)" && pass "PRED.json = --method" || fail "PRED.json scores"

# Annotator CSV: levels all / majority / any.
printf 'count,a,b,c\n8,1,1,1\n12,1,1,0\n20,1,0,0\n16,1,1,1\n' > "$TMP/ann.csv"
expect_exit 0 "$DC" eval "$TMP/d.bvh" --truth "$TMP/ann.csv" --level every --bpm 135 --start 1.5 --method tempo --format json -o "$TMP/l.json"
python3 -c "
import json,sys
r={x['level']:x for x in json.load(open('$TMP/l.json'))['results']}
ok = r['all']['num_truth']==2 and r['majority']['num_truth']==3 and r['any']['num_truth']==4 and r['all']['scores']['count_exact']['recall']==1.0
sys.exit(0 if ok else 1)" && pass "annotator levels" || fail "annotator levels"

# Bad truth and usage: exit 2 with file:line.
printf '8\n1x\n' > "$TMP/bad.txt"
expect_exit 2 "$DC" eval "$TMP/d.bvh" --truth "$TMP/bad.txt" --bpm 135 --start 1.5 --method all && grep -q "bad.txt:2" "$TMP/err" && pass "bad truth line"
printf 'count,a\n8,2\n' > "$TMP/badvote.csv"
expect_exit 2 "$DC" eval "$TMP/d.bvh" --truth "$TMP/badvote.csv" --bpm 135 --start 1.5 --method all && grep -q "badvote.csv:2" "$TMP/err" && pass "bad vote"
printf '500\n' > "$TMP/far.txt"
expect_exit 2 "$DC" eval "$TMP/d.bvh" --truth "$TMP/far.txt" --bpm 135 --start 1.5 --method all && pass "truth past the grid"
expect_exit 2 "$DC" eval "$TMP/d.bvh" --truth "$TMP/missing.txt" --bpm 135 --start 1.5 --method all && pass "missing truth"
expect_exit 2 "$DC" eval "$TMP/d.bvh" --truth "$T" --level majority --bpm 135 --start 1.5 --method all && pass "--level on a list"
echo '{"x": 1}' > "$TMP/notseg.json"
expect_exit 2 "$DC" eval --truth "$T" "$TMP/notseg.json" && grep -q "boundaries" "$TMP/err" && pass "not a segment JSON"
expect_exit 2 "$DC" eval --truth "$T" && pass "nothing to score"
finish
