#!/usr/bin/env bash
# dancecut segment as a user runs it: every format, every tempo source, and bad input.
. "$(dirname "$0")/lib.sh"
command -v python3 > /dev/null || { echo "skip: python3 absent (JSON checks)"; exit 77; }
"$DC" synth -q -o "$TMP/d.bvh" --seed 5 --bpm 125 --fps 40 --start 1.5 --phrases 3 --beats-out "$TMP/beats.txt" \
  || { fail "synth"; finish; }

# JSON: format, version, tempo source, parameters with units, boundaries and segments.
expect_exit 0 "$DC" segment "$TMP/d.bvh" --bpm 125 --start 1.5 --format json -o "$TMP/s.json" && pass "segment json"
python3 - "$TMP/s.json" <<'PY' && pass "json fields" || fail "json fields"
import json, sys
j = json.load(open(sys.argv[1]))
assert j["format"] == "dancecut-segments" and j["version"] == 1
assert j["tempo"]["source"] == "manual" and abs(j["tempo"]["bpm"] - 125) < 1e-9 and abs(j["tempo"]["start_s"] - 1.5) < 1e-9
assert j["method"] == "dancecut"
p = j["parameters"]
assert p["features"]["alpha_s"] == 0.175 and p["segment"]["beta_beats"] == 0.25 and "score_threshold" in p["segment"]
assert j["input"]["frames"] > 0 and j["input"]["frame_time_s"] == 0.025
b = j["boundaries"]
counts = [x["count"] for x in b]
assert counts == sorted(counts) and all(k in counts for k in (8, 16)), counts
for x in b:
    assert set(("count", "frame", "time_s", "cues", "score")) <= set(x)
    assert abs(x["time_s"] - (1.5 + x["count"] * 60 / 125)) < 1e-9
s = j["segments"]
assert s[0]["start_count"] == 0 and s[-1]["end_count"] == j["tempo"]["counts"] - 1
assert all(a["end_count"] == c["start_count"] for a, c in zip(s, s[1:]))
PY

# The same grid from a beat list and from an Audacity label track gives the same boundaries.
"$DC" segment "$TMP/d.bvh" --bpm 125 --start 1.5 --format csv -o "$TMP/a.csv"
expect_exit 0 "$DC" segment "$TMP/d.bvh" --beats "$TMP/beats.txt" --format csv -o "$TMP/b.csv" && pass "--beats"
cmp -s "$TMP/a.csv" "$TMP/b.csv" && pass "--beats equals --bpm/--start" || fail "--beats gives other boundaries"
awk '{printf "%s\t%s\tbeat\n", $1, $1}' "$TMP/beats.txt" > "$TMP/beats.labels"
"$DC" segment "$TMP/d.bvh" --beats "$TMP/beats.labels" --format csv -o "$TMP/c.csv"
cmp -s "$TMP/a.csv" "$TMP/c.csv" && pass "Audacity beat labels" || fail "Audacity labels give other boundaries"
head -1 "$TMP/a.csv" | grep -qx "count,label,frame,time_s,cues,score" && pass "csv header" || fail "csv header"

# Audacity output: one label per segment, start < end, tab separated.
"$DC" segment "$TMP/d.bvh" --bpm 125 --start 1.5 --format audacity -o "$TMP/l.txt"
nseg=$(python3 -c "import json;print(len(json.load(open('$TMP/s.json'))['segments']))")
[ "$(wc -l < "$TMP/l.txt")" -eq "$nseg" ] && awk -F'\t' 'NF != 3 || $1 >= $2 {exit 1}' "$TMP/l.txt" \
  && pass "audacity labels" || fail "audacity labels"

# Text: one line per segment after the header.
"$DC" segment "$TMP/d.bvh" --bpm 125 --start 1.5 --format text > "$TMP/t.txt"
[ "$(grep -vc '^#' "$TMP/t.txt")" -eq "$nseg" ] && grep -q "^# method: dancecut" "$TMP/t.txt" && pass "text" || fail "text"

# Every method runs; tempo is exactly the phrase starts; --phrase 4 adds count 4.
for m in tempo symmetry landing okada2015 shiratori shiratori+landing dancecut; do
  expect_exit 0 "$DC" segment "$TMP/d.bvh" --bpm 125 --start 1.5 --method "$m" --format csv -o "$TMP/m.csv" || continue
done
"$DC" segment "$TMP/d.bvh" --bpm 125 --start 1.5 --method tempo --format csv | tail -n +2 | cut -d, -f1 | tr '\n' ' ' > "$TMP/tempo"
[ "$(cat "$TMP/tempo")" = "0 8 16 24 " ] && pass "tempo = phrase starts" || fail "tempo gave $(cat "$TMP/tempo")"
"$DC" segment "$TMP/d.bvh" --bpm 125 --start 1.5 --method tempo --phrase 4 --format csv | cut -d, -f1 | grep -qx 4 \
  && pass "--phrase 4" || fail "--phrase 4"

# No --bpm: the tempo is estimated and the output says so.
expect_exit 0 "$DC" segment "$TMP/d.bvh" --format json -o "$TMP/e.json" \
  && python3 -c "import json,sys; t=json.load(open('$TMP/e.json'))['tempo']; sys.exit(0 if t['source']=='estimated' and abs(t['bpm']-125)<3 else 1)" \
  && pass "estimated tempo" || fail "estimated tempo"

# --landing-pattern-weight reaches the parameter block (0 turns the cue off); out of 0-10 it is refused.
expect_exit 0 "$DC" segment "$TMP/d.bvh" --bpm 125 --start 1.5 --landing-pattern-weight 0 --format json -o "$TMP/lp.json" \
  && python3 -c "
import json,sys; s=json.load(open('$TMP/s.json'))['parameters']['segment']; z=json.load(open('$TMP/lp.json'))['parameters']['segment']
sys.exit(0 if s['landing_pattern_weight']==2.5 and z['landing_pattern_weight']==0 else 1)" \
  && pass "--landing-pattern-weight in the parameters" || fail "--landing-pattern-weight"
expect_exit 2 "$DC" segment "$TMP/d.bvh" --bpm 125 --start 1.5 --landing-pattern-weight 11 -o "$TMP/never_lp.json" \
  && grep -q -- "--landing-pattern-weight" "$TMP/err" && [ ! -e "$TMP/never_lp.json" ] && pass "bad --landing-pattern-weight"

# Bad input: exit 2, a message naming the problem, no output file.
expect_exit 2 "$DC" segment "$TMP/d.bvh" --bpm -3 --start 1.5 && grep -q -- "--bpm" "$TMP/err" && pass "bad --bpm"
expect_exit 2 "$DC" segment "$TMP/d.bvh" --bpm 125 --start 1.5 --method nope && grep -q "okada2015" "$TMP/err" && pass "bad --method"
expect_exit 2 "$DC" segment "$TMP/d.bvh" --bpm 125 --start 1.5 --format xml && grep -q "format" "$TMP/err" && pass "bad --format"
expect_exit 2 "$DC" segment "$TMP/d.bvh" --bpm 125 --start 1.5 --phrase 3 && grep -q "phrase" "$TMP/err" && pass "bad --phrase"
printf '1.0\n1.5\nabc\n' > "$TMP/bad_beats.txt"
expect_exit 2 "$DC" segment "$TMP/d.bvh" --beats "$TMP/bad_beats.txt" -o "$TMP/never.json" \
  && grep -q "bad_beats.txt:3" "$TMP/err" && [ ! -e "$TMP/never.json" ] && pass "bad beat file (file:line, no output)"
printf '2.0\n1.0\n' > "$TMP/dec_beats.txt"
expect_exit 2 "$DC" segment "$TMP/d.bvh" --beats "$TMP/dec_beats.txt" && pass "decreasing beats"
expect_exit 2 "$DC" segment "$TMP/d.bvh" --beats "$TMP/beats.txt" --bpm 120 && pass "--beats with --bpm"
expect_exit 2 "$DC" segment "$TMP/missing.bvh" --bpm 125 --start 1.5 && grep -q "missing.bvh" "$TMP/err" && pass "missing file"
printf 'HIERARCHY\nROOT Hips\n{\n' > "$TMP/broken.bvh"
expect_exit 2 "$DC" segment "$TMP/broken.bvh" --bpm 125 --start 1.5 && grep -q "broken.bvh" "$TMP/err" && pass "broken BVH"

# The real dance, when the shared data is there.
if [ -n "$SHARED" ] && [ -e "$SHARED/perfume/aachan.bvh" ]; then
  expect_exit 0 "$DC" segment "$SHARED/perfume/aachan.bvh" --bpm 130 --start 2.8 --format json -o "$TMP/p.json" \
    && python3 -c "
import json,sys; j=json.load(open('$TMP/p.json')); c=[b['count'] for b in j['boundaries']]
sys.exit(0 if j['input']['first_analysed_frame']==1 and all(k in c for k in range(0,j['tempo']['counts'],8)) else 1)" \
    && pass "Perfume: reference pose left out, every phrase start a boundary" || fail "Perfume segment"
fi
finish
