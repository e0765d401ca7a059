#!/usr/bin/env bash
# --segments FILE.json on cut, plot and view, and eval reading the same files: an edited segments
# file (a boundary removed, one added) is what gets cut, plotted and shown; a file made for another
# take is refused before anything is written.
. "$(dirname "$0")/lib.sh"
command -v python3 > /dev/null || { echo "skip: python3 absent (JSON checks)"; exit 77; }
"$DC" synth -q -o "$TMP/d.bvh" --seed 5 --bpm 120 --start 1.5 --phrases 3 || { fail "synth"; finish; }
"$DC" synth -q -o "$TMP/other.bvh" --seed 6 --bpm 120 --start 1.5 --phrases 3 || { fail "synth"; finish; }
"$DC" segment "$TMP/d.bvh" --bpm 120 --start 1.5 --format json -o "$TMP/auto.json" || { fail "segment"; finish; }

# Edit: drop the second boundary, add count 11 (what the viewer's Save writes).
python3 - "$TMP/auto.json" "$TMP/edited.json" <<'PY' || fail "edit the JSON"
import json, sys
j = json.load(open(sys.argv[1]))
assert j["source"] == "automatic" and j["input"]["content_hash"].startswith("xxh3_64:")
assert len(j["tempo"]["count_times_s"]) == j["tempo"]["counts"]
auto = j["boundaries"]
keep = [b for i, b in enumerate(auto) if i != 1 and b["count"] != 11]
keep.append({"count": 11, "cues": [], "score": 0})
keep.sort(key=lambda b: b["count"])
j.update(source="edited", automatic_boundaries=auto, boundaries=keep)
json.dump(j, open(sys.argv[2], "w"))
print(" ".join(str(b["count"]) for b in keep), file=open(sys.argv[2] + ".counts", "w"))
PY
want=$(cat "$TMP/edited.json.counts")

# cut: one clip per edited segment, named by its counts.
expect_exit 0 "$DC" cut "$TMP/d.bvh" --segments "$TMP/edited.json" -o "$TMP/clips" -q && pass "cut --segments"
python3 - "$TMP/clips/index.json" "$want" <<'PY' && pass "the clips are the edited segments" || fail "clips vs edited boundaries"
import json, sys
j = json.load(open(sys.argv[1]))
starts = [c["counts"]["start"] for c in j["clips"]]
want = [int(c) for c in sys.argv[2].split()]
last = max(c["counts"]["end"] for c in j["clips"])
assert starts == [c for c in want if c < last] or starts == [0] + [c for c in want if c < last], (starts, want)
assert 11 in starts
PY

# plot: the figure reports the edited number of boundaries.
expect_exit 0 "$DC" plot "$TMP/d.bvh" --segments "$TMP/edited.json" -o "$TMP/p.svg" && \
  grep -q "$(echo $want | wc -w) boundaries" "$TMP/err" && pass "plot --segments" || fail "plot --segments: $(cat "$TMP/err")"

# view: the page shows the edited segments and embeds the document.
if "$DC" view "$TMP/d.bvh" --segments "$TMP/edited.json" -o "$TMP/v.html" 2> "$TMP/verr"; then
  python3 - "$TMP/v.html" "$want" <<'PY' && pass "view --segments" || fail "view --segments data"
import json, re, sys
html = open(sys.argv[1]).read()
m = re.search(r'<script type="application/json" id="dancecut-data">(.*?)</script>', html, re.S)
d = json.loads(m.group(1))["dancers"][0]
starts = [s["start_count"] for s in d["segments"]]
assert 11 in starts, starts
assert d["segments_document"]["source"] == "edited"
assert d["content_hash"].startswith("xxh3_64:")
PY
elif grep -q "built without the viewer page" "$TMP/verr"; then
  echo "skip: view (no bundled page)"
else
  fail "view --segments: $(cat "$TMP/verr")"
fi

# eval reads the edited file like any prediction; the row says it was edited.
printf '%s\n' $want > "$TMP/truth.txt"
expect_exit 0 "$DC" eval --truth "$TMP/truth.txt" "$TMP/edited.json" --no-trim --format json -o "$TMP/e.json" && python3 - "$TMP/e.json" <<'PY' && pass "eval of the edited file" || fail "eval edited"
import json, sys
r = json.load(open(sys.argv[1]))["results"][0]
assert r["method"] == "edited:dancecut", r["method"]
assert r["scores"]["count_exact"]["f1"] == 1.0, r["scores"]
PY

# Another take: refused with a clear message, nothing written.
expect_exit 2 "$DC" cut "$TMP/other.bvh" --segments "$TMP/edited.json" -o "$TMP/clips2" && \
  grep -q "made for another take" "$TMP/err" && [ ! -e "$TMP/clips2" ] && pass "another take refused" || fail "another take: $(cat "$TMP/err")"
expect_exit 2 "$DC" plot "$TMP/other.bvh" --segments "$TMP/edited.json" -o "$TMP/p2.svg" && [ ! -e "$TMP/p2.svg" ] && pass "plot refuses another take"
# A file written before XXH3 records the take's FNV-1a hash: still verified, both ways.
python3 - "$TMP/edited.json" "$TMP/d.bvh" "$TMP/other.bvh" "$TMP/fnv_same.json" "$TMP/fnv_other.json" <<'PY' || fail "write the FNV-1a files"
import json, sys
def fnv1a64(path):
    h = 0xcbf29ce484222325
    for b in open(path, "rb").read():
        h = ((h ^ b) * 0x100000001b3) & 0xffffffffffffffff
    return "fnv1a64:%016x" % h
j = json.load(open(sys.argv[1]))
for take, out in ((sys.argv[2], sys.argv[4]), (sys.argv[3], sys.argv[5])):
    j["input"]["content_hash"] = fnv1a64(take)
    json.dump(j, open(out, "w"))
PY
expect_exit 0 "$DC" cut "$TMP/d.bvh" --segments "$TMP/fnv_same.json" -o "$TMP/clips_fnv" -q && pass "an FNV-1a file of the take is taken"
expect_exit 2 "$DC" cut "$TMP/d.bvh" --segments "$TMP/fnv_other.json" -o "$TMP/clips_fnv2" && \
  grep -q "made for another take" "$TMP/err" && [ ! -e "$TMP/clips_fnv2" ] && pass "an FNV-1a file of another take is refused" || fail "FNV-1a of another take: $(cat "$TMP/err")"
# The file carries its grid: tempo options with it are a usage error.
expect_exit 2 "$DC" cut "$TMP/d.bvh" --segments "$TMP/edited.json" --bpm 120 --start 1.5 -o "$TMP/clips3" && \
  grep -q "carries its own count grid" "$TMP/err" && pass "--bpm with --segments refused"
# Not a segments file.
echo '{"format": "dancecut-eval", "version": 1}' > "$TMP/eval.json"
expect_exit 2 "$DC" cut "$TMP/d.bvh" --segments "$TMP/eval.json" -o "$TMP/clips4" && grep -q "dancecut-segments" "$TMP/err" && pass "wrong format refused"
finish
